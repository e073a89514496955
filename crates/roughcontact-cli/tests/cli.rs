//! The CLI's tests through the real binary, one test binary: each file of this directory
//! is a module of it (`cargo test -p roughcontact-cli --test cli -- golden::` runs one
//! file's).

mod common;

mod cli_calibrate;
mod cli_compare;
mod cli_conforming;
mod cli_conventions;
mod cli_deterministic;
mod cli_figures;
mod cli_foundation;
mod cli_gas;
mod cli_hostile;
mod cli_hostile_2;
mod cli_output_safety;
mod cli_serve;
mod cli_solve;
mod cli_surface;
mod cli_sweep;
mod cli_thermal;
mod cli_uncertainty;
mod golden;
