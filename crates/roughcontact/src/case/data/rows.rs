//! The shipped measurement files' rows, read into cases of the vocabulary: the sphere-flat
//! vacuum set ([`read_thermal_data`]), the flat-flat vacuum sets ([`read_conforming_data`])
//! and the gas-gap set ([`read_gas_data`]). Every value is checked as the commands check
//! it; an error names the line and column. The validations and the held-out study
//! ([`crate::study`]) run the models on them.

use std::collections::BTreeMap;

use crate::case::spec::CaseSpec;
use roughcontact_core::params::Param;
use roughcontact_model::data::datafile::{read_rows, DataError, FieldError, Fields};

/// A case input of a data row in the file's unit (`scale` to SI), checked by the
/// parameter's rules and set on `case`; returns the value as in the file.
fn input(
    row: &mut Fields,
    case: &mut CaseSpec,
    column: &str,
    param: Param,
    scale: f64,
) -> Result<f64, FieldError> {
    let value = row.number(column, false, |_| true, "a number")?;
    case.set(param, value * scale)
        .map_err(|e| FieldError::new(column, e.to_string()))?;
    row.note_input(param, column);
    Ok(value)
}

/// A step of resolving a row's case; a refused parameter names its column.
fn resolved<T>(
    row: &Fields,
    step: Result<T, roughcontact_core::ParamError>,
) -> Result<T, FieldError> {
    step.map_err(|e| {
        let column = match e.param() {
            Some(roughcontact_core::params::Name::Key(k)) => row.column_of(k.param),
            _ => None,
        };
        FieldError::new(column.unwrap_or("inputs"), e.to_string())
    })
}

/// The 205 vacuum measurements of Bahrami's thesis shipped in the library
/// (data/nonconforming-vacuum-bahrami2004.csv, a link to the crate's own copy so that a
/// packaged crate, or the Python sdist, carries it): the model error of uncertainty runs.
pub const THERMAL_DATA: &str = include_str!("../../../data/nonconforming-vacuum-bahrami2004.csv");

/// The 207 flat-flat vacuum measurements of Hegazy (1985), as `data/` ships them (the
/// learned model error of a flat joint's calibration comes from them).
pub const CONFORMING_DATA: &str = include_str!("../../../data/conforming-vacuum-hegazy1985.csv");

/// One row of a thermal data file (sphere-flat, vacuum): the case it describes and the
/// values the validation compares with. Every value was checked when the file was read.
#[derive(Debug, Clone, PartialEq)]
pub struct ThermalDataRow {
    /// Point id.
    pub case_id: String,
    /// Specimen label; its first word names the programme.
    pub test: String,
    /// The inputs as a case of the vocabulary (SI).
    pub case: CaseSpec,
    /// Radius of curvature rho, m (for the thesis' alpha and tau).
    pub rho_m: f64,
    /// Measured R_j, K/W.
    pub r_exp: f64,
    /// The thesis model's R_s, K/W (0 where not tabulated).
    pub thesis_rs: f64,
    /// The thesis model's R_L, K/W.
    pub thesis_rl: f64,
    /// The thesis model's R_j, K/W.
    pub thesis_rj: f64,
    /// Every field of the row as text (for checks of the file's rounding).
    pub text: BTreeMap<String, String>,
}

impl ThermalDataRow {
    fn read(row: &mut Fields) -> Result<Self, FieldError> {
        let mut case = CaseSpec::new();
        input(row, &mut case, "force_N", Param::Load, 1.0)?;
        input(row, &mut case, "E_eff_GPa", Param::Modulus, 1e9)?;
        let rho_m = input(row, &mut case, "rho_m", Param::Radius, 1.0)?;
        input(row, &mut case, "sigma_eff_um", Param::Roughness, 1e-6)?;
        input(row, &mut case, "slope_eff", Param::Slope, 1.0)?;
        input(row, &mut case, "c1_GPa", Param::VickersC1, 1e9)?;
        input(row, &mut case, "c2", Param::VickersC2, 1.0)?;
        input(row, &mut case, "k_s_W_mK", Param::Conductivity, 1.0)?;
        input(row, &mut case, "b_L_mm", Param::BodyRadius, 1e-3)?;
        // the rules of every parameter, as the thermal command applies them
        resolved(row, case.problem())?;
        resolved(row, case.required_microhardness())?;
        resolved(row, case.effective_conductivity())?;
        resolved(row, case.body_radius())?;
        // 0 marks a value the thesis does not tabulate
        let tabulated = |row: &mut Fields, column| {
            row.number(column, true, |x| x >= 0.0, ">= 0 (0 = not tabulated)")
        };
        Ok(Self {
            case_id: row.text("case_id")?,
            test: row.text("test")?,
            case,
            rho_m,
            r_exp: row.measured("R_exp_K_W")?,
            thesis_rs: tabulated(row, "thesis_R_s_K_W")?,
            thesis_rl: tabulated(row, "thesis_R_L_K_W")?,
            thesis_rj: tabulated(row, "thesis_R_j_K_W")?,
            text: row.all(),
        })
    }

    /// The row as a case of the vocabulary (SI).
    pub fn case(&self) -> Result<CaseSpec, roughcontact_core::ParamError> {
        Ok(self.case.clone())
    }

    /// The experimental programme, from the first word of the test label.
    pub fn programme(&self) -> String {
        let first = self.test.split_whitespace().next().unwrap_or("");
        match first {
            "CC" => "Clausing and Chao",
            "FG" => "Fletcher and Gyorog",
            "McM&M" => "McMillan and Mikic",
            "M&R" => "Mikic and Rohsenow",
            "S&G" => "Smuda and Gyorog",
            other => other,
        }
        .to_string()
    }
}

/// Reads the text of a thermal data file (header row; extra columns are ignored). Every
/// value is checked: case inputs by the parameters' rules, measured values positive and
/// finite; an error names the line and column.
pub fn read_thermal_data(text: &str) -> Result<Vec<ThermalDataRow>, DataError> {
    read_rows(text, "data", |row| ThermalDataRow::read(row).map(Some))
}

/// One row of a conforming (flat-flat) data file: the case it describes and the measured
/// conductance. Extra columns are ignored; every value was checked when the file was read.
#[derive(Debug, Clone, PartialEq)]
pub struct ConformingDataRow {
    /// Point id; the specimen pair is the part before the last `-`.
    pub case_id: String,
    /// The inputs as a flat-flat case of the vocabulary (SI).
    pub case: CaseSpec,
    /// Nominal pressure, MPa.
    pub pressure_mpa: f64,
    /// Measured contact conductance, W/(m^2 K).
    pub h_measured: f64,
    /// The specimens' material (`material_a`), if the file names it.
    pub material: Option<String>,
    /// The experimental programme: the `source` column's "data orig. NAME" (or the whole
    /// source), if the file has one.
    pub programme: Option<String>,
}

impl ConformingDataRow {
    fn read(row: &mut Fields) -> Result<Self, FieldError> {
        let mut case = CaseSpec::new();
        let pressure_mpa = input(row, &mut case, "pressure_MPa", Param::Pressure, 1e6)?;
        input(row, &mut case, "sigma_eff_um", Param::Roughness, 1e-6)?;
        input(row, &mut case, "slope_eff", Param::Slope, 1.0)?;
        input(row, &mut case, "c1_GPa", Param::VickersC1, 1e9)?;
        input(row, &mut case, "c2", Param::VickersC2, 1.0)?;
        input(row, &mut case, "k_s_W_mK", Param::Conductivity, 1.0)?;
        // optional: only the plasticity index uses it
        if row.has("E_eff_GPa") {
            input(row, &mut case, "E_eff_GPa", Param::Modulus, 1e9)?;
        }
        resolved(row, case.set(Param::Radius, f64::INFINITY))?;
        // the rules of every parameter, as the conforming command applies them
        resolved(row, case.nominal_pressure())?;
        resolved(row, case.flat_surface())?;
        resolved(row, case.required_microhardness())?;
        resolved(row, case.effective_conductivity())?;
        if row.has("E_eff_GPa") {
            resolved(row, case.effective_modulus())?;
        }
        Ok(Self {
            case_id: row.text("case_id")?,
            case,
            pressure_mpa,
            h_measured: row.measured("h_measured_W_m2K")?,
            material: if row.has("material_a") {
                Some(row.text("material_a")?)
            } else {
                None
            },
            programme: if row.has("source") {
                let s = row.text("source")?;
                Some(match s.split_once("data orig. ") {
                    Some((_, name)) => name.trim_end_matches(')').trim().to_string(),
                    None => s,
                })
            } else {
                None
            },
        })
    }

    /// The row as a flat-flat case of the vocabulary (SI).
    pub fn case(&self) -> Result<CaseSpec, roughcontact_core::ParamError> {
        Ok(self.case.clone())
    }

    /// The specimen pair: the id before its last `-`.
    pub fn specimen(&self) -> String {
        match self.case_id.rsplit_once('-') {
            Some((s, _)) => s.to_string(),
            None => self.case_id.clone(),
        }
    }
}

/// Reads the text of a conforming data file (header row; extra columns are ignored), with
/// the checks of [`read_thermal_data`].
pub fn read_conforming_data(text: &str) -> Result<Vec<ConformingDataRow>, DataError> {
    read_rows(text, "data", |row| ConformingDataRow::read(row).map(Some))
}

/// The microhardness of Hegazy's (1985) SS 304 and Ni 200 specimens as tabulated in
/// `data/conforming-vacuum-hegazy1985.csv` (the same laboratory, materials and finish
/// process as Song and Yovanovich's specimens, whose own microhardness the digitised gas
/// data do not carry): c1 (Pa), c2.
pub const GAS_DATA_MICROHARDNESS: [(&str, f64, f64); 2] =
    [("SS304", 6.27e9, -0.23), ("Ni200", 6.3e9, -0.26)];

/// One row of a gas-gap data file (conforming joints in a gas).
#[derive(Debug, Clone, PartialEq)]
pub struct GasDataRow {
    /// Point id.
    pub case_id: String,
    /// The gas.
    pub gas: roughcontact_model::heat::gas::Gas,
    /// Material of the specimen pair.
    pub material: String,
    /// The flat-flat case: pressure, surface, microhardness, gas, gas pressure,
    /// temperature, and the measured accommodation coefficients of Song and Yovanovich.
    pub case: CaseSpec,
    /// Measured joint conductance in the gas, W/(m^2 K).
    pub h_measured: f64,
    /// Measured contact conductance of the pair in a vacuum, W/(m^2 K).
    pub h_vacuum: f64,
}

impl GasDataRow {
    fn read(row: &mut Fields) -> Result<Self, FieldError> {
        use roughcontact_model::heat::gas::{AccommodationModel, Gas};
        let mut case = CaseSpec::new();
        input(row, &mut case, "pressure_MPa", Param::Pressure, 1e6)?;
        input(row, &mut case, "sigma_eff_um", Param::Roughness, 1e-6)?;
        input(row, &mut case, "slope_eff", Param::Slope, 1.0)?;
        input(row, &mut case, "temperature_K", Param::Temperature, 1.0)?;
        input(
            row,
            &mut case,
            "gas_pressure_torr",
            Param::GasPressure,
            101_325.0 / 760.0,
        )?;
        let material = row.text("material")?;
        let (_, c1, c2) = GAS_DATA_MICROHARDNESS
            .iter()
            .find(|(m, _, _)| m.eq_ignore_ascii_case(&material))
            .ok_or_else(|| {
                FieldError::new("material", format!("{material:?}: expected SS304 or Ni200"))
            })?;
        resolved(row, case.set(Param::VickersC1, *c1))?;
        resolved(row, case.set(Param::VickersC2, *c2))?;
        resolved(row, case.set(Param::Radius, f64::INFINITY))?;
        let name = row.text("gas")?;
        let gas = match name.to_ascii_lowercase().as_str() {
            "he" | "helium" => Gas::Helium,
            "ar" | "argon" => Gas::Argon,
            "n2" | "nitrogen" => Gas::Nitrogen,
            "air" => Gas::Air,
            "h2" | "hydrogen" => Gas::Hydrogen,
            "co2" => Gas::CarbonDioxide,
            _ => {
                return Err(FieldError::new(
                    "gas",
                    format!("{name:?}: expected He, Ar, N2, air, H2 or CO2"),
                ))
            }
        };
        resolved(row, case.set_choice(Param::Gas, gas))?;
        resolved(
            row,
            case.set_choice(Param::AccommodationModel, AccommodationModel::Measured),
        )?;
        // the rules of every parameter, as the thermal command applies them
        resolved(row, case.nominal_pressure())?;
        resolved(row, case.flat_surface())?;
        resolved(row, case.environment())?;
        Ok(Self {
            case_id: row.text("case_id")?,
            gas,
            material,
            case,
            h_measured: row.measured("h_joint_W_m2K")?,
            h_vacuum: row.measured("h_c_vacuum_W_m2K")?,
        })
    }
}

/// Reads the text of a gas-gap data file (header row; extra columns are ignored), with the
/// checks of [`read_thermal_data`].
pub fn read_gas_data(text: &str) -> Result<Vec<GasDataRow>, DataError> {
    read_rows(text, "data", |row| GasDataRow::read(row).map(Some))
}

#[cfg(test)]
mod tests {
    use super::*;

    const CONFORMING: &str =
        "case_id,sigma_eff_um,slope_eff,pressure_MPa,h_measured_W_m2K,k_s_W_mK,c1_GPa,c2\n\
                              X-01,0.9,0.11,0.5,3183.1,75.3,6.3,-0.26\n";

    /// The error for `CONFORMING` with `column` set to `value`.
    fn conforming_with(column: &str, value: &str) -> DataError {
        let mut lines = CONFORMING.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        let row: Vec<String> = lines
            .next()
            .unwrap()
            .split(',')
            .zip(&header)
            .map(|(v, h)| {
                if *h == column {
                    value.to_string()
                } else {
                    v.to_string()
                }
            })
            .collect();
        read_conforming_data(&format!("{}\n{}\n", header.join(","), row.join(",")))
            .expect_err(&format!("{column} = {value} must be refused"))
    }

    #[test]
    fn a_good_row_reads_into_its_case() {
        let rows = read_conforming_data(CONFORMING).unwrap();
        assert_eq!(rows.len(), 1);
        let c = &rows[0].case;
        assert_eq!(c.number(Param::Pressure), Some(0.5e6));
        assert_eq!(c.number(Param::Roughness), Some(0.9e-6));
        assert_eq!(rows[0].specimen(), "X");
    }

    #[test]
    fn every_bad_value_names_its_line_and_column() {
        for (column, value, needle) in [
            ("h_measured_W_m2K", "0", "> 0"),
            ("h_measured_W_m2K", "-3", "> 0"),
            ("h_measured_W_m2K", "NaN", "finite"),
            ("h_measured_W_m2K", "inf", "finite"),
            ("h_measured_W_m2K", "", "empty"),
            ("pressure_MPa", "-1", "pressure"),
            ("pressure_MPa", "1e400", "finite"),
            ("sigma_eff_um", "0", "roughness"),
            ("k_s_W_mK", "abc", "not a number"),
            ("c2", "0.5", "c2"),
        ] {
            let e = conforming_with(column, value);
            assert_eq!((e.line, e.column.as_deref()), (2, Some(column)), "{e}");
            assert!(e.to_string().contains(needle), "{column}={value}: {e}");
        }
    }

    #[test]
    fn files_without_rows_or_columns_are_refused() {
        let header_only = CONFORMING.lines().next().unwrap();
        assert!(read_conforming_data(header_only)
            .unwrap_err()
            .to_string()
            .contains("no data rows"));
        assert!(read_conforming_data("").is_err());
        let e = read_conforming_data("case_id,sigma_eff_um\nX-1,0.9\n").unwrap_err();
        assert!(e.to_string().contains("missing column"), "{e}");
        // a ragged row is the csv crate's error, with its line
        let e = read_conforming_data(&format!("{CONFORMING}X-02,1\n")).unwrap_err();
        assert_eq!(e.line, 3, "{e}");
    }
}

#[cfg(test)]
mod thermal_rows {
    use super::*;

    const DATA: &str = include_str!("../../../data/nonconforming-vacuum-bahrami2004.csv");

    #[test]
    fn the_shipped_file_reads_and_a_spoiled_row_is_named() {
        assert_eq!(read_thermal_data(DATA).unwrap().len(), 205);
        let mut lines: Vec<String> = DATA.lines().map(str::to_string).collect();
        // row 7 (line 8): measured R_j = -0.49
        let header: Vec<String> = lines[0].split(',').map(str::to_string).collect();
        let at = header.iter().position(|h| *h == "R_exp_K_W").unwrap();
        let mut cells: Vec<String> = lines[7].split(',').map(str::to_string).collect();
        cells[at] = format!("-{}", cells[at]);
        lines[7] = cells.join(",");
        let e = read_thermal_data(&lines.join("\n")).unwrap_err();
        assert_eq!((e.line, e.column.as_deref()), (8, Some("R_exp_K_W")), "{e}");
        // and a load the Hertz check refuses (force 0)
        let at = header.iter().position(|h| *h == "force_N").unwrap();
        let mut cells: Vec<String> = DATA
            .lines()
            .nth(3)
            .unwrap()
            .split(',')
            .map(str::to_string)
            .collect();
        cells[at] = "0".into();
        let text = format!("{}\n{}\n", lines[0], cells.join(","));
        let e = read_thermal_data(&text).unwrap_err();
        assert_eq!((e.line, e.column.as_deref()), (2, Some("force_N")), "{e}");
    }
}
