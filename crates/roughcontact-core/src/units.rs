//! Parsing of quantities with unit suffixes, for the command-line and Python edges.
//!
//! The library itself works in SI `f64` throughout; this module turns user text such as
//! `"25mm"`, `"1.41 um"`, `"112.1GPa"`, `"50N"` or a plain SI number (`"0.025"`) into SI
//! values, checking that the unit is of the expected kind.
//!
//! ```
//! use roughcontact_core::units::{parse, Quantity};
//! assert_eq!(parse("25mm", Quantity::Length).unwrap(), 0.025);
//! assert!((parse("1.41um", Quantity::Length).unwrap() - 1.41e-6).abs() < 1e-20);
//! assert_eq!(parse("112.1GPa", Quantity::Pressure).unwrap(), 112.1e9);
//! assert!(parse("50mm", Quantity::Force).is_err()); // a length is not a force
//! ```

use std::fmt;

/// The kind of quantity a text must denote.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// Metres: m, cm, mm, um (also µm, μm, micron), nm, in.
    Length,
    /// Newtons: N, mN, kN, MN, lbf.
    Force,
    /// Pascals: Pa, kPa, MPa, GPa, psi.
    Pressure,
    /// Thermal conductivity, W/(m K): W/mK, W/m/K, W/(m K), W/(m·K).
    Conductivity,
    /// Number per area, 1/m^2: 1/m^2, 1/mm^2, 1/um^2 (also /mm^2, mm^-2).
    Density,
    /// Kelvin: K, or degrees Celsius (degC, °C: 0 degC = 273.15 K).
    Temperature,
    /// Dynamic viscosity, Pa s: Pa s, Pa·s, mPa s, uPa s (also µPa s), cP.
    Viscosity,
    /// Molar mass, kg/mol: kg/mol, g/mol.
    MolarMass,
    /// A pure number; no unit allowed.
    Dimensionless,
}

impl Quantity {
    /// What the quantity is, for messages: "a length", "a force", ...
    pub fn name(self) -> &'static str {
        match self {
            Quantity::Length => "a length",
            Quantity::Force => "a force",
            Quantity::Pressure => "a pressure",
            Quantity::Conductivity => "a thermal conductivity",
            Quantity::Density => "a number per area",
            Quantity::Temperature => "a temperature",
            Quantity::Viscosity => "a dynamic viscosity",
            Quantity::MolarMass => "a molar mass",
            Quantity::Dimensionless => "a dimensionless number",
        }
    }

    fn examples(self) -> &'static str {
        match self {
            Quantity::Length => "m, cm, mm, um, nm, in",
            Quantity::Force => "N, mN, kN, MN, lbf",
            Quantity::Pressure => "Pa, kPa, MPa, GPa, psi, mbar, bar, atm, torr",
            Quantity::Conductivity => "W/mK",
            Quantity::Density => "1/m^2, 1/mm^2, 1/um^2",
            Quantity::Temperature => "K, degC",
            Quantity::Viscosity => "Pa s, mPa s, uPa s, cP",
            Quantity::MolarMass => "kg/mol, g/mol",
            Quantity::Dimensionless => "no unit",
        }
    }

    /// Every kind.
    pub const ALL: [Quantity; 9] = [
        Quantity::Length,
        Quantity::Force,
        Quantity::Pressure,
        Quantity::Conductivity,
        Quantity::Density,
        Quantity::Temperature,
        Quantity::Viscosity,
        Quantity::MolarMass,
        Quantity::Dimensionless,
    ];

    /// The units of the kind: name and factor to SI (a temperature's offset is
    /// [`Quantity::offset`]).
    pub fn units(self) -> &'static [(&'static str, f64)] {
        match self {
            Quantity::Length => &[
                ("m", 1.0),
                ("cm", 1e-2),
                ("mm", 1e-3),
                ("um", 1e-6),
                ("µm", 1e-6),
                ("μm", 1e-6),
                ("micron", 1e-6),
                ("microns", 1e-6),
                ("nm", 1e-9),
                ("in", 0.0254),
            ],
            Quantity::Force => &[
                ("N", 1.0),
                ("mN", 1e-3),
                ("kN", 1e3),
                ("MN", 1e6),
                ("lbf", 4.448_221_615_260_5),
            ],
            Quantity::Pressure => &[
                ("Pa", 1.0),
                ("mPa", 1e-3),
                ("kPa", 1e3),
                ("MPa", 1e6),
                ("GPa", 1e9),
                ("psi", 6_894.757_293_168_361),
                ("mbar", 100.0),
                ("bar", 1e5),
                // standard atmosphere and torr (1/760 atm), exact by definition
                ("atm", 101_325.0),
                ("torr", 101_325.0 / 760.0),
                ("Torr", 101_325.0 / 760.0),
            ],
            Quantity::Conductivity => &[
                ("W/mK", 1.0),
                ("W/m/K", 1.0),
                ("W/(mK)", 1.0),
                ("W/(m K)", 1.0),
                ("W/(m·K)", 1.0),
                ("W/m·K", 1.0),
            ],
            Quantity::Density => &[
                ("1/m^2", 1.0),
                ("/m^2", 1.0),
                ("m^-2", 1.0),
                ("1/mm^2", 1e6),
                ("/mm^2", 1e6),
                ("mm^-2", 1e6),
                ("1/um^2", 1e12),
                ("/um^2", 1e12),
                ("um^-2", 1e12),
            ],
            Quantity::Temperature => &[("K", 1.0), ("degC", 1.0), ("°C", 1.0)],
            Quantity::Viscosity => &[
                ("Pa s", 1.0),
                ("Pa·s", 1.0),
                ("Pas", 1.0),
                ("mPa s", 1e-3),
                ("mPa·s", 1e-3),
                ("cP", 1e-3),
                ("uPa s", 1e-6),
                ("µPa s", 1e-6),
                ("μPa s", 1e-6),
                ("uPa·s", 1e-6),
                ("µPa·s", 1e-6),
            ],
            Quantity::MolarMass => &[("kg/mol", 1.0), ("g/mol", 1e-3)],
            Quantity::Dimensionless => &[],
        }
    }

    /// What the unit adds after its factor: 273.15 K for degrees Celsius, else 0.
    pub fn offset(self, unit: &str) -> f64 {
        match (self, unit) {
            (Quantity::Temperature, "degC" | "°C") => 273.15,
            _ => 0.0,
        }
    }
}

/// A text that is not a number of the expected kind.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnitError {
    text: String,
    message: String,
}

impl UnitError {
    /// What is wrong with the text (without the text itself).
    pub fn reason(&self) -> &str {
        &self.message
    }
}

impl fmt::Display for UnitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "cannot read {:?}: {}", self.text, self.message)
    }
}

impl std::error::Error for UnitError {}

/// Largest decimal exponent kept when a unit prefix is folded into the number's exponent:
/// beyond it every f64 is 0 or infinite anyway, and the physical rules refuse those.
const MAX_EXPONENT: i64 = 9999;

/// `number * factor`, where `number` is the text of a number. For a power-of-ten factor the
/// decimal exponent of the text is shifted and the text parsed once, so that "1.41um" is
/// the double nearest 1.41e-6 (not 1.41 * 1e-6, which rounds twice). Exponents of any
/// size are read (saturating): `1e99999999999` is infinite, not 1.
fn scale(number: &str, value: f64, factor: f64) -> f64 {
    let k = factor.log10().round();
    if (10f64.powi(k as i32) / factor - 1.0).abs() < 1e-15 {
        let (mantissa, exponent) = match number.find(['e', 'E']) {
            Some(i) => (&number[..i], exponent_of(&number[i + 1..])),
            None => (number, 0),
        };
        let shifted = exponent
            .saturating_add(k as i64)
            .clamp(-MAX_EXPONENT, MAX_EXPONENT);
        if let Ok(v) = format!("{mantissa}e{shifted}").parse::<f64>() {
            return v;
        }
    }
    value * factor
}

/// The value of an exponent's digits (with an optional sign), saturating at +-MAX_EXPONENT.
fn exponent_of(text: &str) -> i64 {
    let (sign, digits) = match text.strip_prefix('-') {
        Some(d) => (-1, d),
        None => (1, text.strip_prefix('+').unwrap_or(text)),
    };
    let mut e: i64 = 0;
    for d in digits.bytes() {
        e = (e * 10 + i64::from(d - b'0')).min(MAX_EXPONENT + 1);
    }
    sign * e
}

/// Splits "1.41um" into ("1.41", "um"): the longest prefix that is a decimal number
/// (sign, digits with an optional point, optional exponent), or one of the words `inf`,
/// `infinity`, `nan` (any case, optional sign), which the parameter checks then judge.
/// Works on characters, so any text (of any script) is split without panicking.
fn split_number(text: &str) -> (&str, &str) {
    let b = text.as_bytes();
    let mut i = 0;
    if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
        i += 1;
    }
    let sign = i;
    let mut digits = 0;
    let mut end = 0;
    while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'.') {
        digits += usize::from(b[i].is_ascii_digit());
        i += 1;
        end = i;
    }
    if digits > 0 && i < b.len() && (b[i] == b'e' || b[i] == b'E') {
        let mut j = i + 1;
        if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
            j += 1;
        }
        let start = j;
        while j < b.len() && b[j].is_ascii_digit() {
            j += 1;
        }
        if j > start {
            end = j;
        }
    }
    if digits == 0 {
        // Longest word first ("infinity" before "inf"); only ASCII is compared, and every
        // index used is a char boundary because the prefix compared is ASCII.
        let rest = &b[sign..];
        for word in ["infinity", "inf", "nan"] {
            if rest.len() >= word.len() && rest[..word.len()].eq_ignore_ascii_case(word.as_bytes())
            {
                let n = sign + word.len();
                return (&text[..n], &text[n..]);
            }
        }
        return ("", text);
    }
    // `end` is after ASCII bytes only, so it is a char boundary.
    (&text[..end], &text[end..])
}

/// Parses `text` as a fraction: a dimensionless number, or a percentage (`0.5%` = 0.005).
pub fn parse_fraction(text: &str) -> Result<f64, UnitError> {
    match text.trim().strip_suffix('%') {
        Some(p) => parse(p.trim(), Quantity::Dimensionless).map(|v| v * 0.01),
        None => parse(text, Quantity::Dimensionless),
    }
}

/// Parses `text` as a quantity of kind `kind` and returns its SI value.
///
/// A bare number is taken as SI. Whitespace between number and unit is allowed. Units are
/// case-sensitive (`mm` is not `MM`) except that `GPA`/`gpa` style typos are refused with
/// the list of accepted units.
pub fn parse(text: &str, kind: Quantity) -> Result<f64, UnitError> {
    let trimmed = text.trim();
    let err = |message: String| UnitError {
        text: text.to_string(),
        message,
    };
    if trimmed.is_empty() {
        return Err(err(format!("expected {}, got nothing", kind.name())));
    }
    let (number, unit) = split_number(trimmed);
    let value: f64 = number.to_ascii_lowercase().parse().map_err(|_| {
        err(format!(
            "expected {} (a number, optionally with a unit: {})",
            kind.name(),
            kind.examples()
        ))
    })?;
    let unit = unit.trim();
    if unit.is_empty() {
        return Ok(value);
    }
    if let Some((_, factor)) = kind.units().iter().find(|(name, _)| *name == unit) {
        let scaled = scale(number, value, *factor);
        // (an offset of 0 is not added: -0 + 0 would lose the sign of zero)
        return Ok(match kind.offset(unit) {
            0.0 => scaled,
            offset => scaled + offset,
        });
    }
    // Say what the unit is if it belongs to another kind.
    for other in Quantity::ALL {
        if other != kind && other.units().iter().any(|(name, _)| *name == unit) {
            return Err(err(format!(
                "'{unit}' is a unit of {}, expected {} ({})",
                other.name(),
                kind.name(),
                kind.examples()
            )));
        }
    }
    Err(err(format!(
        "unknown unit '{unit}', expected {} ({})",
        kind.name(),
        kind.examples()
    )))
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn suffixes_and_plain_numbers() {
        let cases = [
            ("25mm", Quantity::Length, 0.025),
            ("25 mm", Quantity::Length, 0.025),
            ("1.41um", Quantity::Length, 1.41e-6),
            ("1.41µm", Quantity::Length, 1.41e-6),
            ("1.41e-6", Quantity::Length, 1.41e-6),
            ("1e3nm", Quantity::Length, 1e-6),
            ("112.1GPa", Quantity::Pressure, 112.1e9),
            ("6.27GPa", Quantity::Pressure, 6.27e9),
            ("50N", Quantity::Force, 50.0),
            ("10kN", Quantity::Force, 1e4),
            ("-3.5", Quantity::Dimensionless, -3.5),
            ("16.6W/mK", Quantity::Conductivity, 16.6),
            ("1in", Quantity::Length, 0.0254),
            ("2e4/mm^2", Quantity::Density, 2e10),
            ("0.01 1/um^2", Quantity::Density, 1e10),
        ];
        for (text, kind, want) in cases {
            let got = parse(text, kind).unwrap();
            assert_relative_eq!(got, want, max_relative = 1e-15);
        }
    }

    #[test]
    fn decimal_prefixes_are_exact() {
        assert_eq!(
            parse("20um", Quantity::Length).unwrap().to_string(),
            "0.00002"
        );
        assert_eq!(
            parse("1.41um", Quantity::Length).unwrap().to_string(),
            "0.00000141"
        );
        assert_eq!(
            parse("25mm", Quantity::Length).unwrap().to_string(),
            "0.025"
        );
    }

    #[test]
    fn infinities_reach_the_checks() {
        assert!(parse("inf", Quantity::Length).unwrap().is_infinite());
        assert!(parse("Infinity", Quantity::Length).unwrap().is_infinite());
        assert!(parse("-INF mm", Quantity::Length).unwrap() < 0.0);
        assert!(parse("nan", Quantity::Force).unwrap().is_nan());
    }

    #[test]
    fn huge_exponents_saturate_instead_of_wrapping() {
        assert!(parse("1e99999999999N", Quantity::Force)
            .unwrap()
            .is_infinite());
        assert!(parse("1e2147483647GPa", Quantity::Pressure)
            .unwrap()
            .is_infinite());
        assert_eq!(
            parse("1e-99999999999N", Quantity::Force).unwrap().to_bits(),
            0
        );
        assert_eq!(
            parse("1e-320", Quantity::Force).unwrap().to_bits(),
            1e-320f64.to_bits()
        );
    }

    #[test]
    fn any_script_is_refused_without_panicking() {
        for t in [
            "５０N", "😀", "1.41µ", "1e5😀", "ñ", "inf😀", "+", "-", ".", "e5", "1e", "1e+",
        ] {
            let _ = parse(t, Quantity::Length);
        }
        assert!(parse("５０N", Quantity::Force)
            .unwrap_err()
            .to_string()
            .contains("expected a force"));
    }

    #[test]
    fn refusals_name_the_problem() {
        let e = parse("25mm", Quantity::Force).unwrap_err().to_string();
        assert!(e.contains("'mm' is a unit of a length"), "{e}");
        let e = parse("25 furlongs", Quantity::Length)
            .unwrap_err()
            .to_string();
        assert!(e.contains("unknown unit 'furlongs'"), "{e}");
        let e = parse("abc", Quantity::Length).unwrap_err().to_string();
        assert!(e.contains("expected a length"), "{e}");
        assert!(parse("", Quantity::Length).is_err());
        assert!(parse("0.1mm", Quantity::Dimensionless).is_err());
        assert!(parse("1.2.3mm", Quantity::Length).is_err());
    }
}
