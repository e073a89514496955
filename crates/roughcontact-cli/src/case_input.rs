//! Case input shared by every command: a TOML case file and/or flags, read into the
//! library's [`CaseSpec`]. The flags are built from the library's parameter table
//! (`roughcontact::params`): one flag per key the command takes, with the table's help
//! text; nothing here names a parameter. Flags override the file key by key (a value of
//! one alternative, such as `--hardness`, replaces the file's other alternatives, such as
//! its Vickers coefficients).

use std::ffi::OsString;
use std::path::{Path, PathBuf};

use clap::builder::OsStringValueParser;
use clap::{Arg, ArgAction, ArgMatches};
use roughcontact::case::{CaseSpec, Input, Origin};
use roughcontact::params::{Command, FrontEnd, Key, Kind};
use roughcontact::units::Quantity;

use crate::error::CliError;

/// Largest case file read, bytes.
pub const MAX_CASE_FILE: u64 = 1 << 20;

/// The case a command was given: a file and the flags, as text.
#[derive(Debug, Clone, Default)]
pub struct CaseInput {
    /// The TOML case file, if any.
    pub file: Option<PathBuf>,
    /// `(key, text)` of every flag given.
    pub flags: Vec<(Key, String)>,
}

const FILE_ARG: &str = "case";

fn value_name(kind: Kind) -> &'static str {
    match kind {
        Kind::Quantity(Quantity::Length) => "LENGTH",
        Kind::Quantity(Quantity::Force) => "FORCE",
        Kind::Quantity(Quantity::Pressure) => "PRESSURE",
        Kind::Quantity(Quantity::Conductivity) => "CONDUCTIVITY",
        Kind::Quantity(Quantity::Density) => "DENSITY",
        Kind::Quantity(Quantity::Temperature) => "TEMPERATURE",
        Kind::Quantity(Quantity::Viscosity) => "VISCOSITY",
        Kind::Quantity(Quantity::MolarMass) => "MOLAR_MASS",
        Kind::Quantity(Quantity::Dimensionless) => "NUMBER",
        Kind::Curvature => "LENGTH|flat",
        Kind::Count { .. } => "N",
        Kind::Choice(_) => "CHOICE",
        Kind::File => "FILE",
        Kind::Material => "MATERIAL",
    }
}

/// The flag of `key` (its id is the key's canonical name).
pub fn flag(key: Key) -> Arg {
    let info = key.param.info();
    let long = key.spelled(FrontEnd::Cli);
    let heading = match key.body {
        Some(_) => "Per body (1 and 2)",
        None => info.group.heading(),
    };
    let mut arg = Arg::new(key.name())
        .long(long.trim_start_matches("--").to_string())
        .help(key.help())
        .help_heading(heading)
        .action(ArgAction::Set)
        .allow_hyphen_values(true)
        .value_name(value_name(info.kind))
        .value_parser(OsStringValueParser::new());
    if let Kind::Choice(choice) = info.kind {
        // Checked by the library (its message names the key), not by clap.
        let values: Vec<&str> = choice.values.iter().map(|v| v.name).collect();
        let long: Vec<String> = choice
            .values
            .iter()
            .map(|v| format!("  {}: {}", v.name, v.help))
            .collect();
        arg = arg
            .help(format!(
                "{}: {} [default: {}]",
                key.help(),
                values.join(" | "),
                choice.default
            ))
            .long_help(format!(
                "{} [default: {}]\n{}",
                key.help(),
                choice.default,
                long.join("\n")
            ));
    }
    arg
}

impl CaseInput {
    /// Adds the case file argument and the flags of `command` to `cmd`.
    pub fn augment(cmd: clap::Command, command: Command) -> clap::Command {
        let mut cmd = cmd.arg(
            Arg::new(FILE_ARG)
                .value_name("CASE.toml")
                .help(
                    "TOML case file with the flags' names as keys (e.g. radius = \"25mm\"; \
                     per-body values in [body1] and [body2] tables). Flags override it.",
                )
                .value_parser(clap::value_parser!(PathBuf)),
        );
        for key in command.keys() {
            cmd = cmd.arg(flag(key));
        }
        cmd
    }

    /// Reads the file argument and the flags of `command` from `m`.
    pub fn from_matches(m: &ArgMatches, command: Command) -> Result<Self, clap::Error> {
        let mut flags = Vec::new();
        for key in command.keys() {
            let id = key.name();
            let text = match m.get_one::<OsString>(&id) {
                None => None,
                Some(os) => Some(os.to_str().map(str::to_string).ok_or_else(|| {
                    clap::Error::raw(
                        clap::error::ErrorKind::InvalidUtf8,
                        format!(
                            "{}: the value is not valid UTF-8\n",
                            key.spelled(FrontEnd::Cli)
                        ),
                    )
                })?),
            };
            if let Some(t) = text {
                flags.push((key, t));
            }
        }
        Ok(Self {
            file: m.get_one::<PathBuf>(FILE_ARG).cloned(),
            flags,
        })
    }

    /// Whether the flag of `key` was given.
    pub fn given(&self, key: Key) -> Option<&str> {
        self.flags
            .iter()
            .find(|(k, _)| *k == key)
            .map(|(_, t)| t.as_str())
    }

    /// The case and, when the flag of `key` is a range (`1MPa:100MPa:log:3`), its values:
    /// the case then without that key (the command runs over the range itself).
    pub fn spec_with_range(&self, key: Key) -> Result<(CaseSpec, Option<Vec<f64>>), CliError> {
        match self.given(key).filter(|t| crate::ranges::is_range(t)) {
            Some(text) => {
                let flag = key.spelled(FrontEnd::Cli);
                let values = crate::ranges::parse(&flag, Some(key), text)?;
                Ok((self.spec_without(&[key])?, Some(values)))
            }
            None => Ok((self.spec()?, None)),
        }
    }

    /// The case: the file (if any) with the flags on top; `skip` keys are left out (a
    /// command reads them itself, e.g. a load range).
    pub fn spec_without(&self, skip: &[Key]) -> Result<CaseSpec, CliError> {
        let base = match &self.file {
            Some(path) => read_case_file(path)?,
            None => CaseSpec::default(),
        };
        let mut flags = CaseSpec::default();
        for (key, text) in self.flags.iter().filter(|(k, _)| !skip.contains(k)) {
            flags
                .set_input(*key, Input::Text(text), Origin::Flag)
                .map_err(|e| CliError::Param(e, Some(Origin::Flag)))?;
        }
        let mut case = base.merged_with(&flags);
        complete(&mut case)?;
        Ok(case)
    }

    /// The case: the file (if any) with the flags on top.
    pub fn spec(&self) -> Result<CaseSpec, CliError> {
        self.spec_without(&[])
    }
}

/// Reads a TOML case file into a [`CaseSpec`] (at most [`MAX_CASE_FILE`] bytes).
pub fn read_case_file(path: &Path) -> Result<CaseSpec, CliError> {
    let text = read_text(path, MAX_CASE_FILE, "case file")?;
    CaseSpec::from_toml(&text, &path.display().to_string())
        .map_err(|e| CliError::Param(e, Some(Origin::File(path.display().to_string()))))
}

/// Completes `case` before it is resolved: the bodies' materials from the library, then
/// their `surface` files measured (a path in a case file is relative to the file's
/// directory). A file that cannot be read is an I/O error (exit code 1).
pub fn complete(case: &mut CaseSpec) -> Result<(), CliError> {
    let mut io_error = None;
    let result = case.complete(&mut |path, origin| {
        let mut full = PathBuf::from(path);
        if let Origin::File(file) = origin {
            if full.is_relative() {
                if let Some(dir) = Path::new(file).parent() {
                    full = dir.join(path);
                }
            }
        }
        read_limited(&full, roughcontact::limits::MAX_TRACE_FILE).map_err(|e| {
            io_error = Some(CliError::Other(format!(
                "cannot read the surface {}: {e}",
                full.display()
            )));
            e
        })
    });
    match (result, io_error) {
        (Ok(()), _) => Ok(()),
        (Err(_), Some(io)) => Err(io),
        (Err(e), None) => {
            let origin = e.param().and_then(|n| case.origin(n)).cloned();
            Err(CliError::Param(e, origin))
        }
    }
}

/// Reads a regular text file of at most `limit` bytes, or says why it cannot.
pub fn read_limited(path: &Path, limit: u64) -> Result<String, String> {
    roughcontact::limits::read_input(path, limit).map_err(|e| e.to_string())
}

/// Reads an input text file of at most `limit` bytes (a leading byte-order mark dropped);
/// `what` names it in messages.
pub fn read_text(path: &Path, limit: u64, what: &str) -> Result<String, CliError> {
    // A file that cannot be read is an I/O error (exit code 1), not invalid input.
    read_limited(path, limit)
        .map_err(|e| CliError::Other(format!("cannot read {what} {}: {e}", path.display())))
}

/// Reads a file this program wrote and resumes, byte for byte (its offsets are the
/// file's); `what` names it in messages.
pub fn read_resumed(path: &Path, limit: u64, what: &str) -> Result<String, CliError> {
    roughcontact::limits::read_bounded(path, limit)
        .map_err(|e| CliError::Other(format!("cannot read {what} {}: {e}", path.display())))
}

/// Defines a clap argument group of the case for one command.
macro_rules! case_args {
    ($(#[$doc:meta])* $name:ident, $command:expr) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Default)]
        pub struct $name(pub CaseInput);

        impl clap::FromArgMatches for $name {
            fn from_arg_matches(m: &clap::ArgMatches) -> Result<Self, clap::Error> {
                Ok(Self(CaseInput::from_matches(m, $command)?))
            }
            fn update_from_arg_matches(&mut self, m: &clap::ArgMatches) -> Result<(), clap::Error> {
                self.0 = CaseInput::from_matches(m, $command)?;
                Ok(())
            }
        }

        impl clap::Args for $name {
            fn augment_args(cmd: clap::Command) -> clap::Command {
                CaseInput::augment(cmd, $command)
            }
            fn augment_args_for_update(cmd: clap::Command) -> clap::Command {
                CaseInput::augment(cmd, $command)
            }
        }

        impl std::ops::Deref for $name {
            type Target = CaseInput;
            fn deref(&self) -> &CaseInput {
                &self.0
            }
        }
    };
}

case_args!(
    /// The case of `hertz`.
    HertzCase,
    Command::Hertz
);
case_args!(
    /// The case of `solve`.
    SolveCase,
    Command::Solve
);
case_args!(
    /// The case of `thermal`.
    ThermalCase,
    Command::Thermal
);
case_args!(
    /// The case of `compare`.
    CompareCase,
    Command::Compare
);
case_args!(
    /// The case of `sweep`.
    SweepCase,
    Command::Sweep
);
case_args!(
    /// The case of `gas`.
    GasCase,
    Command::Gas
);
case_args!(
    /// The case of `uncertainty`.
    UncertaintyCase,
    Command::Uncertainty
);
case_args!(
    /// The case of `deterministic`.
    DeterministicCase,
    Command::Deterministic
);
case_args!(
    /// The case of `persson`.
    PerssonCase,
    Command::Persson
);

/// A measured height map (a matrix of heights, one row per line) on the case's `pixel`
/// in units of its `z_unit`, streamed and counted as it is read: a map beyond the limits
/// is refused before it is held. `flag` names the option in messages.
pub fn read_height_map(
    path: &Path,
    case: &CaseSpec,
    flag: &str,
) -> Result<roughcontact::heightmap::HeightMap, CliError> {
    let pixel = case
        .number(roughcontact::Param::Pixel)
        .ok_or_else(|| CliError::Input(format!("{flag} needs --pixel (the map's pixel size)")))?;
    let unit = case.number(roughcontact::Param::ZUnit).unwrap_or(1.0);
    let file = roughcontact::limits::open_bounded(path, roughcontact::limits::MAX_MAP_FILE)
        .map_err(|e| CliError::Other(format!("cannot read height map {}: {e}", path.display())))?;
    use roughcontact::heightmap::{HeightMap, MapReadError};
    HeightMap::from_reader(file, pixel, unit).map_err(|e| match e {
        MapReadError::Map(e) => CliError::Input(format!(
            "{}: {}",
            path.display(),
            e.render(roughcontact::FrontEnd::Cli)
        )),
        MapReadError::Io(e) => {
            CliError::Other(format!("cannot read height map {}: {e}", path.display()))
        }
    })
}
