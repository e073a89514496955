//! `roughcontact hertz`: the smooth (Hertz) sphere-flat contact and the dimensionless groups.

use clap::Args;
use roughcontact::nondim;
use roughcontact::surface::EquivalentContact;
use roughcontact::HertzContact;
use serde::Serialize;

use crate::case_input::CaseArgs;
use crate::error::CliError;
use crate::output::{self, Format, FormatArgs, Table};

/// Arguments of `roughcontact hertz`.
#[derive(Debug, Args)]
pub struct HertzArgs {
    #[command(flatten)]
    case: CaseArgs,
    #[command(flatten)]
    format: FormatArgs,
}

/// The inputs as resolved (SI), echoed in every JSON output.
#[derive(Debug, Serialize)]
pub struct InputEcho {
    /// Applied load, N.
    pub load: f64,
    /// The equivalent contact.
    #[serde(flatten)]
    pub contact: EquivalentContact,
}

#[derive(Serialize)]
struct HertzReport {
    command: &'static str,
    input: InputEcho,
    alpha: Option<f64>,
    tau: f64,
    hertz: HertzContact,
    notes: Vec<String>,
}

/// Runs the command.
pub fn run(args: &HertzArgs) -> Result<(), CliError> {
    let spec = args.case.spec()?;
    let contact = spec.contact(false)?;
    let load = spec.load()?;
    // Not used by Hertz, but a hardness given wrongly is still an error.
    spec.microhardness()?;
    let hertz = HertzContact::new(contact.modulus(), contact.radius(), load)?;
    let tau = nondim::geometric_parameter(contact.radius(), hertz.contact_radius);
    let alpha = spec.roughness_given().then(|| {
        nondim::roughness_parameter(contact.roughness(), contact.radius(), hertz.contact_radius)
    });
    let mut notes = Vec::new();
    if alpha.is_none() {
        notes.push("no roughness given: alpha not computed".to_string());
    }
    match args.format.format {
        Format::Json => output::print_json(&HertzReport {
            command: "hertz",
            input: InputEcho { load, contact },
            alpha,
            tau,
            hertz,
            notes,
        }),
        Format::Table => {
            let mut t = Table::new("Hertz sphere-flat contact (Bahrami et al. 2004, Eq. 16)");
            t.row("load F", output::force(load))
                .row("effective modulus E'", output::pressure(contact.modulus()))
                .row("equivalent radius rho", output::length(contact.radius()));
            if alpha.is_some() {
                t.row("roughness sigma", output::length(contact.roughness()));
            }
            t.gap()
                .row("contact radius a_Hz", output::length(hertz.contact_radius))
                .row("max pressure P0_Hz", output::pressure(hertz.max_pressure))
                .row("approach a_Hz^2/rho", output::length(hertz.approach));
            if let Some(a) = alpha {
                t.row("alpha (Eq. 22)", output::significant(a, 5));
            }
            t.row("tau (Eq. 23)", output::significant(tau, 5));
            print!("{}", t.render());
            for n in notes {
                eprintln!("note: {n}");
            }
            Ok(())
        }
    }
}
