//! The materials library: named bodies with the properties the models need (Young's
//! modulus, Poisson's ratio, conductivity, Vickers coefficients), each with its source.
//!
//! The data are `data/materials.toml` in this crate, compiled in; its header says where
//! the values come from. A name is case-insensitive and may be an alias (`304`); an alloy's
//! default is the entry named like the alloy, its measured specimens are `alloy/label`.

use std::sync::OnceLock;

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The library's text (TOML).
pub const LIBRARY: &str = include_str!("../../data/materials.toml");

/// Poisson's ratio the library assumes where the sources give only E' (its citation key).
pub const ASSUMED_NU: &str = "assumed nu";

/// A conductivity: one value (the temperature not given by the source), or a table over
/// the temperature.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(untagged)]
pub enum Conductivity {
    /// W/(m K), at the source's test temperature (not given).
    Constant(f64),
    /// `[temperature K, conductivity W/(m K)]` rows, temperatures increasing.
    Table(Vec<[f64; 2]>),
}

/// The citation key of each value (`docs/references.md`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Sources {
    /// Of `pair_modulus`.
    pub pair_modulus: String,
    /// Of `poisson`.
    pub poisson: String,
    /// Of `conductivity`.
    pub conductivity: String,
    /// Of `vickers_c1` and `vickers_c2`.
    pub vickers: String,
}

/// One entry of the library.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Material {
    /// The name (lowercase; `alloy/label` for a specimen).
    pub name: String,
    /// The alloy (the default entry's name).
    pub alloy: String,
    /// What it is and whose specimens.
    pub title: String,
    /// Other names of an alloy default.
    #[serde(default)]
    pub aliases: Vec<String>,
    /// Rows of the measured data sets whose values this entry reproduces (`test` column of
    /// the sphere-flat data, case-id prefix of Hegazy's).
    pub tests: Vec<String>,
    /// E' of a pair of two such bodies, Pa, as the source gives it.
    #[schemars(extend("x-unit" = "Pa"))]
    pub pair_modulus: f64,
    /// Poisson's ratio.
    #[schemars(extend("x-unit" = "-"))]
    pub poisson: f64,
    /// Thermal conductivity, W/(m K).
    pub conductivity: Conductivity,
    /// Vickers coefficient c1 (Eq. 3), Pa.
    #[schemars(extend("x-unit" = "Pa"))]
    pub vickers_c1: f64,
    /// Vickers exponent c2 (Eq. 3).
    #[schemars(extend("x-unit" = "-"))]
    pub vickers_c2: f64,
    /// Where each value comes from.
    pub sources: Sources,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    entry: Vec<Material>,
}

impl Material {
    /// Young's modulus, Pa: `E = 2 (1 - nu^2) E'`, so that a pair of two such bodies has
    /// the source's E' exactly.
    pub fn modulus(&self) -> f64 {
        2.0 * (1.0 - self.poisson * self.poisson) * self.pair_modulus
    }

    /// Whether this is its alloy's default entry.
    pub fn is_default(&self) -> bool {
        self.name == self.alloy
    }

    /// The conductivity at `temperature` (K): the table interpolated linearly, its end
    /// value outside it (`outside` says so); a constant at any temperature (it was measured
    /// at one the source does not give).
    pub fn conductivity_at(&self, temperature: Option<f64>) -> ConductivityValue {
        match (&self.conductivity, temperature) {
            (Conductivity::Constant(k), _) => ConductivityValue {
                value: *k,
                temperature: None,
                outside: None,
            },
            (Conductivity::Table(rows), t) => {
                let (lo, hi) = (rows[0], rows[rows.len() - 1]);
                // without a temperature: the table's middle (its tests' mean temperature)
                let t = t.unwrap_or(0.5 * (lo[0] + hi[0]));
                let value = if t <= lo[0] {
                    lo[1]
                } else if t >= hi[0] {
                    hi[1]
                } else {
                    rows.windows(2).find(|w| t <= w[1][0]).map_or(hi[1], |w| {
                        let f = (t - w[0][0]) / (w[1][0] - w[0][0]);
                        w[0][1] + f * (w[1][1] - w[0][1])
                    })
                };
                ConductivityValue {
                    value,
                    temperature: Some(t),
                    outside: (t < lo[0] || t > hi[0]).then_some((lo[0], hi[0])),
                }
            }
        }
    }

    /// The Vickers microhardness at a 10 um diagonal, Pa (which of two bodies is softer).
    pub fn hardness_at_10um(&self) -> f64 {
        self.vickers_c1 * 10f64.powf(self.vickers_c2)
    }
}

/// A conductivity as evaluated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConductivityValue {
    /// W/(m K).
    pub value: f64,
    /// The temperature it was evaluated at (none for a constant).
    pub temperature: Option<f64>,
    /// The table's range when the temperature was outside it (its end value used).
    pub outside: Option<(f64, f64)>,
}

/// Every entry, in the file's order (empty only if the compiled-in file were invalid,
/// which a test rules out).
pub fn library() -> &'static [Material] {
    static LIB: OnceLock<Vec<Material>> = OnceLock::new();
    LIB.get_or_init(|| parse(LIBRARY).unwrap_or_default())
}

/// Reads a materials file (the format of [`LIBRARY`]): a missing, unknown or mistyped
/// property is an error naming it and its line.
pub fn parse(text: &str) -> Result<Vec<Material>, String> {
    toml::from_str::<File>(text)
        .map(|f| f.entry)
        .map_err(|e| e.to_string().trim().to_string())
}

/// The entry named `name` (case-insensitive; an alias names its alloy's default), or the
/// close matches.
pub fn find(name: &str) -> Result<&'static Material, Vec<&'static str>> {
    let wanted = name.trim().to_ascii_lowercase();
    let lib = library();
    if let Some(m) = lib
        .iter()
        .find(|m| m.name == wanted || m.aliases.contains(&wanted))
    {
        return Ok(m);
    }
    let mut scored: Vec<(usize, &'static str)> = lib
        .iter()
        .map(|m| {
            let d = std::iter::once(m.name.as_str())
                .chain(m.aliases.iter().map(String::as_str))
                .map(|n| roughcontact_core::params::edit_distance(&wanted, n))
                .min()
                .unwrap_or(usize::MAX);
            // a prefix or a part of the name is close too (`ss` -> ss304, ss303, ...)
            let d = if !wanted.is_empty() && m.name.contains(&wanted) {
                d.min(1)
            } else {
                d
            };
            (d, m.name.as_str())
        })
        .filter(|(d, _)| *d <= 3)
        .collect();
    scored.sort();
    Err(scored.into_iter().take(5).map(|(_, n)| n).collect())
}

/// The range of the Vickers coefficient c1 over an alloy's entries, Pa.
pub fn c1_range(alloy: &str) -> (f64, f64) {
    library()
        .iter()
        .filter(|m| m.alloy == alloy)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), m| {
            (lo.min(m.vickers_c1), hi.max(m.vickers_c1))
        })
}

/// One entry as `materials` reports it: the entry and its Young's modulus.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct MaterialView {
    /// The entry.
    #[serde(flatten)]
    pub entry: Material,
    /// Young's modulus E = 2 (1 - nu^2) E', Pa.
    #[schemars(extend("x-unit" = "Pa"))]
    pub modulus: f64,
    /// Whether the entry is its alloy's default.
    pub alloy_default: bool,
}

/// `materials`: the library.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct MaterialsReport {
    /// "materials".
    pub command: &'static str,
    /// Every entry.
    pub materials: Vec<MaterialView>,
    /// Alloys the project has no sourced values for yet.
    pub not_yet: Vec<&'static str>,
}

/// Alloys asked for that the library does not hold yet (no sourced values available).
pub const NOT_YET: [&str; 6] = [
    "Al 6061-T6",
    "copper",
    "Inconel 718",
    "Ti-6Al-4V",
    "Zircaloy-4",
    "Zr-2.5Nb",
];

/// The library as a report.
pub fn report() -> MaterialsReport {
    MaterialsReport {
        command: "materials",
        materials: library()
            .iter()
            .map(|m| MaterialView {
                entry: m.clone(),
                modulus: m.modulus(),
                alloy_default: m.is_default(),
            })
            .collect(),
        not_yet: NOT_YET.to_vec(),
    }
}
