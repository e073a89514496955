//! `roughcontact validate thermal DATA.csv`: the thermal model against measured joint
//! resistances, per experimental programme and overall, for the compact model and the
//! full-model variant, and against the thesis' own model columns.

use std::path::PathBuf;

use clap::{Args, Subcommand};
use roughcontact::micro::AsperityModel;
use roughcontact::Solver;

use crate::datasets::{
    calibration_validation, conforming_validation, gas_validation, thermal_validation,
};
use crate::error::CliError;
use crate::output::{self, FormatArgs};

/// `roughcontact validate ...`.
#[derive(Debug, Args)]
pub struct ValidateArgs {
    #[command(subcommand)]
    what: ValidateWhat,
}

#[derive(Debug, Subcommand)]
enum ValidateWhat {
    /// Thermal joint resistance against measurements (e.g. data/nonconforming-vacuum-bahrami2004.csv).
    Thermal(ThermalValidateArgs),
    /// Contact conductance of flat-flat joints against measurements (e.g. data/conforming-vacuum-hegazy1985.csv).
    Conforming(ThermalValidateArgs),
    /// Joints in a gas against measurements (e.g. data/gas-gap-conforming-song1989-digitised.csv).
    Gas(ThermalValidateArgs),
    /// Calibration judged on held-out measurements: c1 fitted on a few points of each
    /// series (by default the lowest, middle and highest load), the rest predicted with the
    /// error learned from the other series (a sphere-flat or a flat-flat vacuum file).
    Calibration(CalibrationValidateArgs),
}

/// Arguments of `validate calibration`.
#[derive(Debug, Args)]
pub struct CalibrationValidateArgs {
    /// The data file: sphere-flat (force_N, R_exp_K_W) or flat-flat (pressure_MPa,
    /// h_measured_W_m2K) in a vacuum, columns as in data/README.md.
    #[arg(value_name = "DATA.csv")]
    data: PathBuf,
    /// Which points of each series to calibrate on: spread (lowest, middle, highest:
    /// N points evenly spread by rank), lowest (the N lowest), ends (the lowest and
    /// highest).
    #[arg(long, value_name = "RULE", default_value = "spread")]
    calibrate_on: roughcontact::choices::CalibrateOn,
    /// How many points of each series to calibrate on (series need two more).
    #[arg(long, value_name = "N", default_value_t = roughcontact::study::held_out::CALIBRATION_POINTS)]
    calibration_points: usize,
    /// The prior of each series' c1: none (uniform, a third to three times the row's) or
    /// material (pooled from the other series of its material, random effects).
    #[arg(long, value_name = "CHOICE", default_value = "none")]
    pooling: roughcontact::choices::Pooling,
    /// Resamples of the series bootstrap of the overall scores (100 to 1 000 000).
    #[arg(long, value_name = "N", default_value_t = 2000)]
    bootstrap: usize,
    /// Seed of the bootstrap.
    #[arg(long, value_name = "N", default_value_t = 0)]
    seed: u64,
    #[command(flatten)]
    format: FormatArgs,
}

/// Arguments of `validate thermal` and `validate conforming`.
#[derive(Debug, Args)]
pub struct ThermalValidateArgs {
    /// The data file (columns as in data/README.md).
    #[arg(value_name = "DATA.csv")]
    data: PathBuf,
    /// Also run the full model with this asperity law beside CMY's (elastoplastic: its
    /// summits from each row's sigma and m, see docs/elastoplastic.md); plastic: CMY only
    #[arg(long, value_name = "LAW", default_value = "plastic")]
    asperity_model: AsperityModel,
    #[command(flatten)]
    format: FormatArgs,
}

impl ThermalValidateArgs {
    /// The law of the extra column, named by the library's choice.
    fn law(&self) -> Result<AsperityModel, CliError> {
        let law = self.asperity_model;
        roughcontact::study::validation::check_validation_law(law)
            .map_err(|e| CliError::from(roughcontact::SolveError::Param(e)))?;
        Ok(law)
    }
}

/// Runs the command.
pub fn run(args: &ValidateArgs) -> Result<(), CliError> {
    match &args.what {
        ValidateWhat::Thermal(a) => {
            let report = thermal_validation(&a.data, &Solver::default(), a.law()?)?;
            output::emit(&report, a.format.format)
        }
        ValidateWhat::Conforming(a) => {
            let report = conforming_validation(&a.data, &Solver::default(), a.law()?)?;
            output::emit(&report, a.format.format)
        }
        ValidateWhat::Calibration(a) => {
            let options = roughcontact::study::held_out::HeldOutOptions {
                calibrate_on: a.calibrate_on,
                points: a.calibration_points,
                pooling: a.pooling,
                bootstrap: a.bootstrap,
                seed: a.seed,
            };
            let report = calibration_validation(&a.data, &Solver::default(), &options)?;
            output::emit(&report, a.format.format)
        }
        ValidateWhat::Gas(a) => {
            let report = gas_validation(&a.data)?;
            output::emit(&report, a.format.format)
        }
    }
}
