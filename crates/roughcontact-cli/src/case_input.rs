//! Case input shared by every command: a TOML case file and/or flags, resolved into the
//! library's [`CaseSpec`]. Flags override the file, key by key (a hardness on the command
//! line replaces the file's hardness as a whole).

use std::path::{Path, PathBuf};

use clap::Args;
use roughcontact::case::{self, CaseSpec};

use crate::error::CliError;

/// Flags that describe the contact (effective values or per body), all with optional
/// unit suffixes. The same names are the keys of a TOML case file.
#[derive(Debug, Clone, Default, Args)]
pub struct CaseArgs {
    /// TOML case file with the same keys as the flags (e.g. `radius = "25mm"`;
    /// per-body values in [body1] and [body2] tables). Flags override it.
    #[arg(value_name = "CASE.toml")]
    pub case: Option<PathBuf>,

    /// Applied load F, e.g. 50N, 2kN.
    #[arg(long, allow_hyphen_values = true, help_heading = "Contact")]
    pub load: Option<String>,
    /// Equivalent radius of curvature rho (Eq. 5), e.g. 25mm.
    #[arg(long, allow_hyphen_values = true, help_heading = "Contact")]
    pub radius: Option<String>,
    /// Equivalent RMS roughness sigma (Eq. 1), e.g. 1.41um; 0 for a smooth surface.
    #[arg(long, allow_hyphen_values = true, help_heading = "Contact")]
    pub roughness: Option<String>,
    /// Equivalent mean absolute slope m (Eq. 1). Without it, Lambert's Eq. (20).
    #[arg(long, allow_hyphen_values = true, help_heading = "Contact")]
    pub slope: Option<String>,
    /// Effective elastic modulus E' (Eq. 4), e.g. 112.1GPa.
    #[arg(long, allow_hyphen_values = true, help_heading = "Contact")]
    pub modulus: Option<String>,
    /// Constant microhardness H_mic of the softer body, e.g. 3GPa.
    #[arg(long, allow_hyphen_values = true, help_heading = "Contact")]
    pub hardness: Option<String>,
    /// Vickers microhardness coefficient c1 (Eq. 3), e.g. 6.27GPa.
    #[arg(
        long = "vickers-c1",
        allow_hyphen_values = true,
        help_heading = "Contact"
    )]
    pub vickers_c1: Option<String>,
    /// Vickers microhardness exponent c2 (Eq. 3), e.g. -0.15.
    #[arg(
        long = "vickers-c2",
        allow_hyphen_values = true,
        help_heading = "Contact"
    )]
    pub vickers_c2: Option<String>,

    /// Radius of the bodies (flux tube) b_L, e.g. 12.5mm: finite-body effects (Eqs. 27-30).
    #[arg(long, allow_hyphen_values = true, help_heading = "Contact")]
    pub body_radius: Option<String>,
    /// Maximum out-of-flatness delta instead of a radius: rho = b_L^2/(2 delta) (Eq. 31).
    #[arg(long, allow_hyphen_values = true, help_heading = "Contact")]
    pub out_of_flatness: Option<String>,

    /// Summit radius beta of elastic asperities (Greenwood-Tripp), e.g. 20um.
    #[arg(long, allow_hyphen_values = true, help_heading = "Contact")]
    pub summit_radius: Option<String>,
    /// Summit density eta of elastic asperities, e.g. 2000/mm^2 or 2e9 (1/m^2).
    #[arg(long, allow_hyphen_values = true, help_heading = "Contact")]
    pub summit_density: Option<String>,
    /// Effective (harmonic-mean) thermal conductivity k_s, e.g. 16.6W/mK.
    #[arg(long, allow_hyphen_values = true, help_heading = "Contact")]
    pub conductivity: Option<String>,

    /// Young's modulus of body 1 (key body1.modulus).
    #[arg(long, allow_hyphen_values = true, help_heading = "Per body (1 and 2)")]
    pub modulus1: Option<String>,
    /// Poisson's ratio of body 1, in (-1, 0.5].
    #[arg(long, allow_hyphen_values = true, help_heading = "Per body (1 and 2)")]
    pub poisson1: Option<String>,
    /// Radius of curvature of body 1 ("flat" allowed; absent = flat).
    #[arg(long, allow_hyphen_values = true, help_heading = "Per body (1 and 2)")]
    pub radius1: Option<String>,
    /// RMS roughness of body 1 (absent = smooth).
    #[arg(long, allow_hyphen_values = true, help_heading = "Per body (1 and 2)")]
    pub roughness1: Option<String>,
    /// Mean absolute slope of body 1.
    #[arg(long, allow_hyphen_values = true, help_heading = "Per body (1 and 2)")]
    pub slope1: Option<String>,
    /// Thermal conductivity of body 1.
    #[arg(long, allow_hyphen_values = true, help_heading = "Per body (1 and 2)")]
    pub conductivity1: Option<String>,
    /// Young's modulus of body 2.
    #[arg(long, allow_hyphen_values = true, help_heading = "Per body (1 and 2)")]
    pub modulus2: Option<String>,
    /// Poisson's ratio of body 2.
    #[arg(long, allow_hyphen_values = true, help_heading = "Per body (1 and 2)")]
    pub poisson2: Option<String>,
    /// Radius of curvature of body 2.
    #[arg(long, allow_hyphen_values = true, help_heading = "Per body (1 and 2)")]
    pub radius2: Option<String>,
    /// RMS roughness of body 2.
    #[arg(long, allow_hyphen_values = true, help_heading = "Per body (1 and 2)")]
    pub roughness2: Option<String>,
    /// Mean absolute slope of body 2.
    #[arg(long, allow_hyphen_values = true, help_heading = "Per body (1 and 2)")]
    pub slope2: Option<String>,
    /// Thermal conductivity of body 2.
    #[arg(long, allow_hyphen_values = true, help_heading = "Per body (1 and 2)")]
    pub conductivity2: Option<String>,
}

impl CaseArgs {
    /// (flag, key, value) for every flag that was given.
    fn given(&self) -> Vec<(&'static str, &'static str, &str)> {
        let table: &[(&'static str, &'static str, &Option<String>)] = &[
            ("--load", "load", &self.load),
            ("--radius", "radius", &self.radius),
            ("--roughness", "roughness", &self.roughness),
            ("--slope", "slope", &self.slope),
            ("--modulus", "modulus", &self.modulus),
            ("--hardness", "hardness", &self.hardness),
            ("--vickers-c1", "vickers_c1", &self.vickers_c1),
            ("--vickers-c2", "vickers_c2", &self.vickers_c2),
            ("--body-radius", "body_radius", &self.body_radius),
            (
                "--out-of-flatness",
                "out_of_flatness",
                &self.out_of_flatness,
            ),
            ("--modulus1", "body1.modulus", &self.modulus1),
            ("--poisson1", "body1.poisson", &self.poisson1),
            ("--radius1", "body1.radius", &self.radius1),
            ("--roughness1", "body1.roughness", &self.roughness1),
            ("--slope1", "body1.slope", &self.slope1),
            ("--modulus2", "body2.modulus", &self.modulus2),
            ("--poisson2", "body2.poisson", &self.poisson2),
            ("--radius2", "body2.radius", &self.radius2),
            ("--roughness2", "body2.roughness", &self.roughness2),
            ("--slope2", "body2.slope", &self.slope2),
            ("--conductivity", "conductivity", &self.conductivity),
            ("--summit-radius", "summit_radius", &self.summit_radius),
            ("--summit-density", "summit_density", &self.summit_density),
            ("--conductivity1", "body1.conductivity", &self.conductivity1),
            ("--conductivity2", "body2.conductivity", &self.conductivity2),
        ];
        table
            .iter()
            .filter_map(|&(flag, key, v)| v.as_deref().map(|v| (flag, key, v)))
            .collect()
    }

    /// The case: the file (if any) with the flags on top.
    pub fn spec(&self) -> Result<CaseSpec, CliError> {
        self.spec_with(&[])
    }

    /// As [`Self::spec`], with extra (flag, key, value) triples from command-specific flags.
    pub fn spec_with(&self, extra: &[(&str, &str, &str)]) -> Result<CaseSpec, CliError> {
        let base = match &self.case {
            Some(path) => read_case_file(path)?,
            None => CaseSpec::default(),
        };
        let mut flags = CaseSpec::default();
        let given = self.given();
        for (flag, key, text) in given.iter().copied().chain(extra.iter().copied()) {
            let value = case::parse_value(key, text)
                .map_err(|e| CliError::Input(format!("{flag}: {e}")))?;
            flags
                .set(key, value)
                .map_err(|e| CliError::Input(e.to_string()))?;
        }
        Ok(base.merged_with(&flags))
    }
}

/// Reads a TOML case file into a [`CaseSpec`]. Values are numbers (SI) or strings with
/// units; per-body values sit in `[body1]` and `[body2]` tables.
pub fn read_case_file(path: &Path) -> Result<CaseSpec, CliError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::Input(format!("cannot read case file {}: {e}", path.display())))?;
    parse_case_toml(&text).map_err(|e| CliError::Input(format!("{}: {e}", path.display())))
}

/// Parses the text of a TOML case file.
pub fn parse_case_toml(text: &str) -> Result<CaseSpec, String> {
    let table: toml::Table = text.parse().map_err(|e: toml::de::Error| e.to_string())?;
    let mut spec = CaseSpec::default();
    fn put(spec: &mut CaseSpec, key: &str, value: &toml::Value) -> Result<(), String> {
        let v = match value {
            toml::Value::String(s) => case::parse_value(key, s)?,
            toml::Value::Integer(i) => *i as f64,
            toml::Value::Float(f) => {
                case::parse_value(key, "0")?; // unknown keys are refused
                *f
            }
            other => {
                return Err(format!(
                    "{key}: expected a number or a string with a unit, got {}",
                    other.type_str()
                ))
            }
        };
        spec.set(key, v).map_err(|e| e.to_string())
    }
    for (key, value) in &table {
        match (key.as_str(), value) {
            ("body1" | "body2", toml::Value::Table(body)) => {
                for (k, v) in body {
                    put(&mut spec, &format!("{key}.{k}"), v)?;
                }
            }
            ("title" | "description" | "source", toml::Value::String(_)) => {}
            _ => put(&mut spec, key, value)?,
        }
    }
    Ok(spec)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn toml_units_numbers_and_bodies() {
        let spec = parse_case_toml(
            r#"
            title = "test"
            load = "50N"
            radius = 0.025
            [body1]
            modulus = "200GPa"
            poisson = 0.3
            radius = "flat"
            "#,
        )
        .unwrap();
        assert_eq!(spec.load, Some(50.0));
        assert_eq!(spec.radius, Some(0.025));
        assert_eq!(spec.body1.modulus, Some(200e9));
        assert_eq!(spec.body1.radius, Some(f64::INFINITY));
        assert!(parse_case_toml("bogus = 1")
            .unwrap_err()
            .contains("unknown parameter"));
        assert!(parse_case_toml("bogus = 1.5")
            .unwrap_err()
            .contains("unknown parameter"));
        assert!(parse_case_toml("load = true")
            .unwrap_err()
            .contains("expected a number"));
        assert!(parse_case_toml("load = \"5mm\"")
            .unwrap_err()
            .contains("unit of a length"));
    }
}

/// `--asperity-model`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, Default)]
pub enum AsperityArg {
    /// Plastic microcontacts (Cooper-Mikic-Yovanovich; the paper's model).
    #[default]
    Plastic,
    /// Elastic Hertzian summits (Greenwood-Williamson; Greenwood and Tripp's model).
    Elastic,
}

impl From<AsperityArg> for roughcontact::case::Asperities {
    fn from(a: AsperityArg) -> Self {
        match a {
            AsperityArg::Plastic => Self::Plastic,
            AsperityArg::Elastic => Self::Elastic,
        }
    }
}

/// The full model's problem for a case with plastic asperities (the default model).
pub fn plastic_problem(spec: &CaseSpec) -> Result<roughcontact::solver::Problem, CliError> {
    Ok(spec.problem(roughcontact::case::Asperities::Plastic)?)
}

/// Numerical settings of the full model.
#[derive(Debug, Clone, Default, Args)]
pub struct SolverArgs {
    /// Number of rings of the radial grid (default: automatic, 200 for alpha >= 1e-3).
    #[arg(long, value_name = "N", help_heading = "Solver")]
    pub grid_points: Option<usize>,
    /// Maximum Newton iterations per pass (default 60).
    #[arg(long, value_name = "N", help_heading = "Solver")]
    pub max_iterations: Option<usize>,
    /// Residual tolerance in units of sqrt(2) sigma (default 1e-9).
    #[arg(
        long,
        value_name = "TOL",
        allow_hyphen_values = true,
        help_heading = "Solver"
    )]
    pub tolerance: Option<f64>,
}

impl SolverArgs {
    /// The solver these settings describe.
    pub fn solver(&self) -> Result<roughcontact::solver::Solver, CliError> {
        use roughcontact::solver::{Solver, SolverConfig};
        let mut config = SolverConfig::default();
        if let Some(n) = self.grid_points {
            config = config.grid_points(n)?;
        }
        if let Some(n) = self.max_iterations {
            config = config.max_iterations(n)?;
        }
        if let Some(t) = self.tolerance {
            config = config.tolerance(t)?;
        }
        Ok(Solver::new(config))
    }
}
