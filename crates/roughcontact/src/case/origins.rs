//! The records a case keeps of where its values came from: the surfaces measured from
//! files ([`MeasuredSurface`]) and the materials library's values ([`LibraryValues`]). The
//! readers that fill them are `measured.rs` and `library.rs`.

use schemars::JsonSchema;
use serde::Serialize;

use roughcontact_model::surfaces::heightmap::MapReport;
use roughcontact_model::surfaces::trace::SurfaceReport;

/// One value taken from the library.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct LibraryValue {
    /// The key it was given for (TOML spelling: `body1.modulus`, `vickers_c1`).
    pub key: String,
    /// The value, SI.
    pub value: f64,
    /// The citation key of its source (docs/references.md).
    pub source: String,
}

/// The values a body's material gave the case.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct LibraryValues {
    /// The body (1 or 2).
    pub body: u8,
    /// The library entry.
    pub material: String,
    /// What the entry is.
    pub title: String,
    /// Whether the entry is its alloy's default (its specimens' values vary: see
    /// `alloy_c1_range`) rather than a measured specimen.
    pub alloy_default: bool,
    /// The values taken (keys the case gave itself are not).
    pub values: Vec<LibraryValue>,
    /// The temperature the conductivity was evaluated at, K (null: the source gives one
    /// value without its temperature).
    #[schemars(extend("x-unit" = "K"))]
    pub conductivity_temperature: Option<f64>,
    /// The conductivity table's range when the temperature was outside it (its end value
    /// was used), K.
    pub conductivity_outside: Option<[f64; 2]>,
    /// The range of the Vickers coefficient c1 over the alloy's entries, Pa.
    #[schemars(extend("x-unit" = "Pa"))]
    pub alloy_c1_range: [f64; 2],
}

/// A body's surface measured from a file.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct MeasuredSurface {
    /// The body (1 or 2).
    pub body: u8,
    /// The file, as given.
    pub file: String,
    /// The body's RMS roughness from the file (its `roughness`), m.
    #[schemars(extend("x-unit" = "m"))]
    pub roughness: f64,
    /// The body's RMS profile slope from the file (its `slope`).
    #[schemars(extend("x-unit" = "-"))]
    pub slope: f64,
    /// The trace's statistics (`surface TRACE.csv`), for a trace.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub trace: Option<SurfaceReport>,
    /// The height map's statistics (`surface MAP.csv --pixel`), for a height map.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub height_map: Option<Box<MapReport>>,
}

/// What a front end's reader gives for a path: the text, or why it cannot.
pub type ReadResult = Result<String, String>;
