//! The vocabulary: every parameter a user can give, defined once.
//!
//! The `params!` table (`table.rs`: [`Param`], [`ParamInfo`]) is the table of parameters: name, kind of value, whether it exists per body,
//! the group it belongs to, an example value and the help text. Every front end derives
//! from it: the command-line flags (`--vickers-c1`, `--modulus1`), the keys of a TOML
//! case file (`vickers_c1`, `[body1] modulus`), the Python keywords (`vickers_c1`,
//! `modulus1`), the web form and the messages that name a parameter. Adding a parameter
//! is one entry of the `params!` table in `table.rs` (and the code that uses its value).
//!
//! A parameter that exists per body ([`Bodies::Both`], [`Bodies::PerBody`]) has the keys
//! `body1.<name>` and `body2.<name>`; [`Key`] names one of them, and [`Key::spelled`]
//! writes it as a [`FrontEnd`] expects.
//!
//! Choices (the model, the asperity model, the correlations, the conductance law) are
//! library enums made with `choice!`: `FromStr`, `Display`, serde in
//! snake_case and [`ChoiceInfo`] (values with help texts) from one definition.

mod commands;
mod kinds;
mod table;

pub use crate::choice::{Choice, ChoiceInfo, ChoiceValue};
pub use commands::{edit_distance, Command, INPUT_CORRELATION, VARY};
pub use kinds::{
    count_rule, short_number, Alternative, Bodies, Family, Group, Kind, ParamInfo, Support,
};
pub use table::{all_keys, Body, FrontEnd, Key, Name, Param};

#[cfg(test)]
mod tests;
