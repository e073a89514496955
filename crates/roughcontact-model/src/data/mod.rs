//! Data: the materials library, the paper's reference values and the reader of data tables.

pub mod datafile;
pub mod materials;
pub mod reference;
