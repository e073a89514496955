//! One module per subcommand: parse typed options, call the library, hand the result to
//! an exporter.

pub mod calibrate;
pub mod compare;
pub mod deterministic;
pub mod export;
pub mod figures;
pub mod fit;
pub mod gas;
pub mod hertz;
pub mod materials;
pub mod persson;
pub mod schema;
pub mod shell;
pub mod solve;
pub mod surface;
pub mod sweep;
pub mod thermal;
pub mod uncertainty;
pub mod validate;
