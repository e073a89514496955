//! Puts the commit this binary was built from into `--version`
//! (`ROUGHCONTACT_COMMIT`): the commit HEAD names when built from a checkout (local edits
//! not committed are not marked: the build script does not rerun for every source file),
//! "unknown" without git (a crates.io source). A `ROUGHCONTACT_COMMIT` in the build's
//! environment wins (packagers).

use std::process::Command;

fn git(args: &[&str]) -> Option<String> {
    let out = Command::new("git").args(args).output().ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
}

fn main() {
    println!("cargo:rerun-if-env-changed=ROUGHCONTACT_COMMIT");
    let commit = std::env::var("ROUGHCONTACT_COMMIT").ok().or_else(|| {
        let head = git(&["rev-parse", "--short=12", "HEAD"])?;
        // rerun when HEAD moves (a commit, a checkout)
        if let Some(dir) = git(&["rev-parse", "--absolute-git-dir"]) {
            println!("cargo:rerun-if-changed={dir}/HEAD");
            if let Some(reference) = git(&["symbolic-ref", "-q", "HEAD"]) {
                println!("cargo:rerun-if-changed={dir}/{reference}");
            }
        }
        Some(head)
    });
    println!(
        "cargo:rustc-env=ROUGHCONTACT_COMMIT={}",
        commit.unwrap_or_else(|| "unknown".into())
    );
}
