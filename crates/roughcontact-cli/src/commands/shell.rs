//! `roughcontact completions` and `roughcontact man`: shell completions (clap_complete) and
//! man pages (clap_mangen), both generated from the same clap definitions as the flags.

use std::path::PathBuf;

use clap::Args;
use clap_complete::Shell;

use crate::error::CliError;
use crate::output::{self, file};

/// Arguments of `roughcontact completions`.
#[derive(Debug, Args)]
pub struct CompletionsArgs {
    /// The shell: bash, zsh, fish, powershell or elvish. Install, e.g. for bash:
    /// `roughcontact completions bash > ~/.local/share/bash-completion/completions/roughcontact`.
    shell: Shell,
}

/// Arguments of `roughcontact man`.
#[derive(Debug, Args)]
pub struct ManArgs {
    /// Write roughcontact.1 and one roughcontact-COMMAND.1 per command into DIR (which
    /// must exist) instead of printing roughcontact.1.
    #[arg(long, value_name = "DIR")]
    out_dir: Option<PathBuf>,
}

/// Runs `completions` for the tool's command line `cmd` (main's `Cli::command()`: the
/// definitions of every flag).
pub fn completions(args: &CompletionsArgs, mut cmd: clap::Command) -> Result<(), CliError> {
    let mut bytes = Vec::new();
    clap_complete::generate(args.shell, &mut cmd, "roughcontact", &mut bytes);
    output::write_stdout(&String::from_utf8_lossy(&bytes))
}

fn page(cmd: clap::Command) -> Result<Vec<u8>, CliError> {
    let mut bytes = Vec::new();
    clap_mangen::Man::new(cmd)
        .render(&mut bytes)
        .map_err(|e| CliError::Other(format!("cannot write the man page: {e}")))?;
    Ok(bytes)
}

/// Runs `man` for the tool's command line `cmd` (as [`completions`]).
pub fn man(args: &ManArgs, mut cmd: clap::Command) -> Result<(), CliError> {
    cmd.build();
    let Some(dir) = &args.out_dir else {
        return output::write_stdout(&String::from_utf8_lossy(&page(cmd)?));
    };
    let dir = file::existing_dir(dir, "--out-dir")?;
    file::write_whole(&dir.join("roughcontact.1"), &page(cmd.clone())?)?;
    for sub in cmd.get_subcommands() {
        if sub.get_name() == "help" {
            continue;
        }
        let name = format!("roughcontact-{}", sub.get_name());
        let sub = sub.clone().name(name.clone());
        file::write_whole(&dir.join(format!("{name}.1")), &page(sub)?)?;
    }
    Ok(())
}
