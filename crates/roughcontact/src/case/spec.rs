//! [`CaseSpec`]: the values a user gave, keyed by [`Key`], each with its [`Origin`]; the
//! readers of a front end's native values ([`read_value`], [`Input`]) and of TOML. The
//! module docs of [`crate::case`] give the rules; the resolution is `resolve.rs`.

use std::collections::BTreeMap;

use super::origins::{LibraryValues, MeasuredSurface};
use std::fmt::Write as _;

use roughcontact_core::error::ParamError;
use roughcontact_core::params::{Body, Choice, FrontEnd, Key, Kind, Name, Param};
use roughcontact_core::units;

/// Where a value came from (so that a front end can say where to fix it).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Origin {
    /// A command-line flag.
    Flag,
    /// A case file (its path as given).
    File(String),
    /// A Python keyword argument.
    Keyword,
    /// A request to the web API.
    Request,
    /// Measured: from the file of a body's `surface` key (its path as given).
    Measured(String),
    /// From the materials library: the entry of a body's `material` key.
    Library(String),
    /// Set by a program through the library.
    Program,
}

/// A stored value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A number, SI (a flat radius is `INFINITY`).
    Number(f64),
    /// A whole number.
    Count(u64),
    /// The name of a choice's value.
    Choice(&'static str),
    /// A file's path, as given.
    Text(String),
}

/// A value with its origin.
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    /// The value.
    pub value: Value,
    /// Where it came from.
    pub origin: Origin,
}

/// A value as a front end has it, before it is checked against the key's kind.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Input<'a> {
    /// Text: a number with an optional unit (`"25mm"`), `"flat"`, a choice's name.
    Text(&'a str),
    /// A floating-point number, SI.
    Number(f64),
    /// An integer.
    Integer(i64),
    /// Any other type (its name, for the message): a boolean, a list, a table.
    Other(&'a str),
}

/// A case as given by the user: see the module docs.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CaseSpec {
    pub(super) entries: BTreeMap<Key, Entry>,
    pub(super) measured: Vec<MeasuredSurface>,
    pub(super) materials: Vec<LibraryValues>,
}

/// The name of a JSON case that is not an object of case keys, in its error
/// ([`CaseSpec::from_json`]).
pub const BODY: &str = "body";

/// Keys that may appear in a case file without being parameters (descriptive text).
pub const DESCRIPTIVE_KEYS: [&str; 3] = ["title", "description", "source"];

pub use roughcontact_core::params::{INPUT_CORRELATION, VARY};

/// Tables of a case file that describe an uncertainty study (`[vary]`, `[input_correlation]`):
/// read by `uncertainty` ([`crate::study::study_from_toml`]), left alone by the case.
pub const STUDY_TABLES: [&str; 2] = [VARY, INPUT_CORRELATION];

/// What a value of `kind` is, for messages ("a length (a number, or a string with a unit)").
pub fn expected(kind: Kind) -> String {
    match kind {
        Kind::Quantity(q) => format!("{} (a number, or a string with a unit)", q.name()),
        Kind::Curvature => "a length (a number, a string with a unit, or \"flat\")".into(),
        Kind::Count { .. } => "a whole number".into(),
        Kind::Choice(info) => format!("one of {}", info.names()),
        Kind::File => "a file's path (text)".into(),
        Kind::Material => "the name of a material of the library".into(),
    }
}

pub use roughcontact_core::params::count_rule;

/// A JSON object's members in order, refused when a key comes twice (after its escapes:
/// `"load"` and `"\u006coad"` are one key): serde_json's maps keep the last, which would
/// answer a request with a value the client may not have meant, where the CLI refuses a
/// repeated flag and TOML a repeated key.
struct UniqueKeys(Vec<(String, Box<serde_json::value::RawValue>)>);

impl<'de> serde::Deserialize<'de> for UniqueKeys {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct Visit;
        impl<'de> serde::de::Visitor<'de> for Visit {
            type Value = UniqueKeys;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a JSON object")
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(
                self,
                mut m: A,
            ) -> Result<UniqueKeys, A::Error> {
                let mut out: Vec<(String, Box<serde_json::value::RawValue>)> = Vec::new();
                while let Some(k) = m.next_key::<String>()? {
                    if out.iter().any(|(seen, _)| *seen == k) {
                        return Err(serde::de::Error::custom(format!(
                            "the key {k:?} is given twice"
                        )));
                    }
                    let v: Box<serde_json::value::RawValue> = m.next_value()?;
                    out.push((k, v));
                }
                Ok(UniqueKeys(out))
            }
        }
        d.deserialize_map(Visit)
    }
}

impl CaseSpec {
    /// An empty case.
    pub fn new() -> Self {
        Self::default()
    }

    /// Reads `input` for `key`, checks it against the key's kind and stores it.
    ///
    /// Text is a number in SI or with a unit suffix of the key's kind (`"25mm"`), `"flat"`
    /// (or `"inf"`) for a radius of curvature, a choice's name, or a whole number. Physical
    /// rules (signs, ranges) are checked when the case is resolved, except for whole
    /// numbers and choices, which are checked here.
    pub fn set_input(
        &mut self,
        key: Key,
        input: Input<'_>,
        origin: Origin,
    ) -> Result<(), ParamError> {
        let value = parse_input(key, input)?;
        self.entries.insert(key, Entry { value, origin });
        Ok(())
    }

    /// Sets a number (SI) for `key` (a program's value; no text parsing).
    pub fn set(&mut self, key: impl Into<Key>, value: f64) -> Result<(), ParamError> {
        let key = key.into();
        self.set_input(key, Input::Number(value), Origin::Program)
    }

    /// Sets a number for a body's key.
    pub fn set_body(&mut self, param: Param, body: Body, value: f64) -> Result<(), ParamError> {
        self.set(Key::body(param, body), value)
    }

    /// Sets a choice.
    pub fn set_choice<C: Choice>(&mut self, param: Param, value: C) -> Result<(), ParamError> {
        self.set_input(
            Key::effective(param),
            Input::Text(value.name()),
            Origin::Program,
        )
    }

    /// Removes the value of `key`.
    pub fn remove(&mut self, key: impl Into<Key>) {
        self.entries.remove(&key.into());
    }

    /// The case with only the keys `command` takes (a form's case for another command).
    pub fn for_command(&self, command: roughcontact_core::params::Command) -> CaseSpec {
        let mut out = self.clone();
        out.entries.retain(|key, _| command.takes(*key));
        out
    }

    /// Whether `key` has a value.
    pub fn contains(&self, key: impl Into<Key>) -> bool {
        self.entries.contains_key(&key.into())
    }

    /// The entry of `key`.
    pub fn entry(&self, key: impl Into<Key>) -> Option<&Entry> {
        self.entries.get(&key.into())
    }

    /// Every entry, in table order.
    pub fn entries(&self) -> impl Iterator<Item = (&Key, &Entry)> {
        self.entries.iter()
    }

    /// Where the value of `name` came from, if it names a key with a value.
    pub fn origin(&self, name: Name) -> Option<&Origin> {
        name.key()
            .and_then(|k| self.entries.get(&k))
            .map(|e| &e.origin)
    }

    /// The number of `key`, if set (whole numbers as `f64`; `None` for a choice).
    pub fn get(&self, key: impl Into<Key>) -> Option<f64> {
        match self.entries.get(&key.into())?.value {
            Value::Number(v) => Some(v),
            Value::Count(n) => Some(n as f64),
            Value::Choice(_) | Value::Text(_) => None,
        }
    }

    /// The text of `key` (a file's path), if set.
    pub fn text(&self, key: impl Into<Key>) -> Option<&str> {
        match &self.entries.get(&key.into())?.value {
            Value::Text(t) => Some(t),
            _ => None,
        }
    }

    /// The values taken from the materials library ([`CaseSpec::apply_materials`]).
    pub fn library_values(&self) -> &[LibraryValues] {
        &self.materials
    }

    /// The surfaces measured from files so far ([`CaseSpec::measure_surfaces`]).
    pub fn measured(&self) -> &[MeasuredSurface] {
        &self.measured
    }

    /// The number of the effective key of `param`.
    pub fn number(&self, param: Param) -> Option<f64> {
        self.get(Key::effective(param))
    }

    /// The number of body `body`'s key of `param`.
    pub fn body_number(&self, param: Param, body: Body) -> Option<f64> {
        self.get(Key::body(param, body))
    }

    /// The whole number of `param`, if set.
    pub fn count(&self, param: Param) -> Option<u64> {
        match self.entries.get(&Key::effective(param))?.value {
            Value::Count(n) => Some(n),
            _ => None,
        }
    }

    /// The choice of `param` (its default when not set).
    pub fn choice<C: Choice>(&self, param: Param) -> C {
        match self.entries.get(&Key::effective(param)).map(|e| &e.value) {
            // The name was checked against the choice when it was stored.
            Some(Value::Choice(name)) => name.parse().unwrap_or_default(),
            _ => C::default(),
        }
    }

    /// Whether the choice of `param` was given.
    pub fn choice_given(&self, param: Param) -> bool {
        self.contains(Key::effective(param))
    }

    /// `self` with every value of `overrides` replacing its own. A value of one alternative
    /// of a family (a constant hardness, say) also removes `self`'s values of the other
    /// alternatives (the Vickers coefficients); values of the same alternative are kept
    /// (`vickers_c1` on top of a file keeps the file's `vickers_c2`).
    pub fn merged_with(&self, overrides: &CaseSpec) -> CaseSpec {
        let mut out = self.clone();
        for key in overrides.entries.keys() {
            if let Some((family, alternative)) = key.alternative() {
                out.entries.retain(|k, _| match k.alternative() {
                    Some((f, a)) => f != family || a == alternative,
                    None => true,
                });
            }
        }
        for (key, entry) in &overrides.entries {
            out.entries.insert(*key, entry.clone());
        }
        out.measured.extend(overrides.measured.iter().cloned());
        out.materials.extend(overrides.materials.iter().cloned());
        out
    }

    /// Reads the text of a TOML case file: keys of the parameter table (per-body values in
    /// `[body1]`, `[body2]` tables), numbers in SI or strings with units; `title`,
    /// `description` and `source` may hold text. `origin` names the file in messages.
    pub fn from_toml(text: &str, origin: &str) -> Result<CaseSpec, ParamError> {
        let table: toml::Table =
            text.parse()
                .map_err(|e: toml::de::Error| ParamError::Unreadable {
                    param: Name::Other("case file"),
                    text: origin.to_string(),
                    why: e.message().to_string(),
                })?;
        Self::from_table(&table, Origin::File(origin.to_string()))
    }

    /// Reads a case given as a JSON object with the TOML keys (the web API's request body:
    /// `{"radius": "25mm", "load": 50, "body1": {"modulus": "207GPa"}}`), by the same rules
    /// as [`CaseSpec::from_toml`]; `origin` names the source in messages. Each value is
    /// read on its own, so a value that is not one (`null`, `1e309`, an array, an object)
    /// is refused naming its key; only a body that is not a JSON object at all is refused
    /// as a whole.
    pub fn from_json(text: &str, origin: &str) -> Result<CaseSpec, ParamError> {
        type Raw = UniqueKeys;
        let top: Raw =
            serde_json::from_str(text).map_err(|e: serde_json::Error| ParamError::Unreadable {
                param: Name::Other(BODY),
                text: origin.to_string(),
                why: format!("not a JSON object of case keys ({e})"),
            })?;
        let mut table = toml::Table::new();
        for (name, raw) in top.0 {
            if name == "body1" || name == "body2" {
                let body: Raw =
                    serde_json::from_str(raw.get()).map_err(|e| ParamError::Unreadable {
                        param: Name::Other(BODY),
                        text: raw.get().chars().take(40).collect(),
                        why: format!(
                            "{name} must be an object of the body's keys, each once, e.g. \
                             {{\"modulus\": \"207GPa\"}} ({e})"
                        ),
                    })?;
                let mut inner = toml::Table::new();
                for (k, v) in body.0 {
                    inner.insert(k.clone(), json_value(&format!("{name}.{k}"), &v)?);
                }
                table.insert(name, toml::Value::Table(inner));
            } else {
                let value = json_value(&name, &raw)?;
                table.insert(name, value);
            }
        }
        Self::from_table(&table, Origin::Request)
    }

    fn from_table(table: &toml::Table, origin: Origin) -> Result<CaseSpec, ParamError> {
        let mut spec = CaseSpec::default();
        let mut put = |name: String, value: &toml::Value| -> Result<(), ParamError> {
            let key =
                Key::parse(&name, FrontEnd::Toml).ok_or_else(|| unknown(&name, FrontEnd::Toml))?;
            let input = match value {
                toml::Value::String(s) => Input::Text(s),
                toml::Value::Integer(i) => Input::Integer(*i),
                toml::Value::Float(f) => Input::Number(*f),
                other => Input::Other(other.type_str()),
            };
            spec.set_input(key, input, origin.clone())
        };
        for (name, value) in table {
            match (name.as_str(), value) {
                ("body1" | "body2", toml::Value::Table(body)) => {
                    for (k, v) in body {
                        put(format!("{name}.{k}"), v)?;
                    }
                }
                (n, toml::Value::String(_)) if DESCRIPTIVE_KEYS.contains(&n) => {}
                (n, toml::Value::Table(_)) if STUDY_TABLES.contains(&n) => {}
                _ => put(name.clone(), value)?,
            }
        }
        Ok(spec)
    }

    /// The case as the text of a TOML case file (SI numbers, choices by name), readable by
    /// [`CaseSpec::from_toml`].
    pub fn to_toml(&self) -> String {
        let mut top = String::new();
        let mut bodies = [String::new(), String::new()];
        // values measured from a file or taken from the library are written as the key
        // they came from (`surface`, `material`), not as numbers
        for (key, entry) in self
            .entries
            .iter()
            .filter(|(_, e)| !matches!(e.origin, Origin::Measured(_) | Origin::Library(_)))
        {
            let value = match &entry.value {
                Value::Number(v) if v.is_infinite() => "\"flat\"".to_string(),
                Value::Number(v) => format!("{v:e}"),
                Value::Count(n) => n.to_string(),
                Value::Choice(c) => format!("\"{c}\""),
                Value::Text(t) => toml::Value::String(t.clone()).to_string(),
            };
            let name = key.param.info().name;
            match key.body {
                None => {
                    let _ = writeln!(top, "{name} = {value}");
                }
                Some(b) => {
                    let _ = writeln!(bodies[b.number() as usize - 1], "{name} = {value}");
                }
            }
        }
        for (i, body) in bodies.iter().enumerate() {
            if !body.is_empty() {
                let _ = write!(top, "\n[body{}]\n{body}", i + 1);
            }
        }
        top
    }
}

/// One value of a JSON case as a TOML value, or the error naming its key: `null`, a number
/// outside the range of a double (`1e309`) and a whole number beyond `i64` are read here
/// (the last as a double, whose range check names the key).
fn json_value(name: &str, raw: &serde_json::value::RawValue) -> Result<toml::Value, ParamError> {
    use serde_json::Value as J;
    let text: String = raw.get().chars().take(40).collect();
    let key = || Key::parse(name, FrontEnd::Toml).ok_or_else(|| unknown(name, FrontEnd::Toml));
    let unreadable = |why: &str| -> Result<toml::Value, ParamError> {
        Err(ParamError::Unreadable {
            param: Name::Key(key()?),
            text: text.clone(),
            why: why.to_string(),
        })
    };
    let value: J = match serde_json::from_str(raw.get()) {
        Ok(v) => v,
        Err(_) => {
            return unreadable("not a value JSON can hold (a number beyond the range of a double?)")
        }
    };
    fn convert(v: &J) -> Option<toml::Value> {
        Some(match v {
            J::Null => return None,
            J::Bool(b) => toml::Value::Boolean(*b),
            J::Number(n) => match (n.as_i64(), n.as_f64()) {
                (Some(i), _) => toml::Value::Integer(i),
                (None, Some(f)) if f.is_finite() => toml::Value::Float(f),
                _ => return None,
            },
            J::String(s) => toml::Value::String(s.clone()),
            J::Array(a) => toml::Value::Array(a.iter().map(convert).collect::<Option<_>>()?),
            J::Object(m) => toml::Value::Table(
                m.iter()
                    .map(|(k, v)| Some((k.clone(), convert(v)?)))
                    .collect::<Option<_>>()?,
            ),
        })
    }
    match convert(&value) {
        Some(v) => Ok(v),
        None if value.is_null() => {
            unreadable("null is not a value: give one, or leave the key out")
        }
        None => unreadable("not a value of a case key"),
    }
}

/// The error for a name that is not a key, with close matches.
pub fn unknown(name: &str, front_end: FrontEnd) -> ParamError {
    let scored: Vec<(usize, Key)> = roughcontact_core::params::all_keys()
        .into_iter()
        .map(|k| (edit_distance(name, &k.spelled(front_end)), k))
        .filter(|(d, _)| *d <= 2)
        .collect();
    let best = scored.iter().map(|(d, _)| *d).min().unwrap_or(0);
    ParamError::Unknown {
        name: name.to_string(),
        suggestions: scored
            .into_iter()
            .filter(|(d, _)| *d == best)
            .take(3)
            .map(|(_, k)| k)
            .collect(),
    }
}

pub(crate) use roughcontact_core::params::edit_distance;

/// Reads `input` as a value of `key` (the check [`CaseSpec::set_input`] makes), without
/// storing it.
pub fn read_value(key: Key, input: Input<'_>) -> Result<Value, ParamError> {
    parse_input(key, input)
}

fn parse_input(key: Key, input: Input<'_>) -> Result<Value, ParamError> {
    let kind = key.param.info().kind;
    let name = Name::Key(key);
    let wrong_type = |got: &str| ParamError::Unreadable {
        param: name,
        text: got.to_string(),
        why: format!("expected {}", expected(kind)),
    };
    match kind {
        Kind::Quantity(_) | Kind::Curvature => {
            let q = match kind {
                Kind::Quantity(q) => q,
                _ => units::Quantity::Length,
            };
            match input {
                Input::Text(t) if kind == Kind::Curvature && is_flat(t) => {
                    Ok(Value::Number(f64::INFINITY))
                }
                Input::Text(t) => {
                    units::parse(t, q)
                        .map(Value::Number)
                        .map_err(|e| ParamError::Unreadable {
                            param: name,
                            text: t.to_string(),
                            why: match kind {
                                Kind::Curvature => format!("{} (or \"flat\")", e.reason()),
                                _ => e.reason().to_string(),
                            },
                        })
                }
                Input::Number(v) => Ok(Value::Number(v)),
                Input::Integer(i) => Ok(Value::Number(i as f64)),
                Input::Other(t) => Err(wrong_type(t)),
            }
        }
        Kind::Count { min, max } => {
            let bad = |v: f64| ParamError::invalid(name, v, count_rule(min, max));
            let n: f64 = match input {
                Input::Text(t) => {
                    let t = t.trim();
                    match t.parse::<i128>() {
                        Ok(i) => i as f64,
                        Err(_) => t.parse::<f64>().map_err(|_| ParamError::Unreadable {
                            param: name,
                            text: t.to_string(),
                            why: "expected a whole number".into(),
                        })?,
                    }
                }
                Input::Number(v) => v,
                Input::Integer(i) => i as f64,
                Input::Other(t) => return Err(wrong_type(t)),
            };
            if !(n.fract() == 0.0 && n >= min as f64 && n <= max as f64) {
                return Err(bad(n));
            }
            Ok(Value::Count(n as u64))
        }
        Kind::Choice(info) => match input {
            Input::Text(t) => info
                .values
                .iter()
                .find(|v| v.name == t.trim())
                .map(|v| Value::Choice(v.name))
                .ok_or_else(|| ParamError::Unreadable {
                    param: name,
                    text: t.to_string(),
                    why: format!("expected {}", expected(kind)),
                }),
            Input::Number(v) => Err(wrong_type(&v.to_string())),
            Input::Integer(i) => Err(wrong_type(&i.to_string())),
            Input::Other(t) => Err(wrong_type(t)),
        },
        Kind::Material => match input {
            Input::Text(t) => roughcontact_model::data::materials::find(t)
                .map(|m| Value::Text(m.name.clone()))
                .map_err(|close| ParamError::Unreadable {
                    param: name,
                    text: t.to_string(),
                    why: if close.is_empty() {
                        "not a material of the library (the materials command lists them)".into()
                    } else {
                        format!(
                            "not a material of the library; did you mean {}?",
                            close.join(", ")
                        )
                    },
                }),
            Input::Number(v) => Err(wrong_type(&v.to_string())),
            Input::Integer(i) => Err(wrong_type(&i.to_string())),
            Input::Other(t) => Err(wrong_type(t)),
        },
        Kind::File => match input {
            Input::Text(t) if !t.trim().is_empty() && !t.contains('\0') => {
                Ok(Value::Text(t.trim().to_string()))
            }
            Input::Text(t) => Err(ParamError::Unreadable {
                param: name,
                text: t.to_string(),
                why: "expected a file's path (not empty, no NUL)".into(),
            }),
            Input::Number(v) => Err(wrong_type(&v.to_string())),
            Input::Integer(i) => Err(wrong_type(&i.to_string())),
            Input::Other(t) => Err(wrong_type(t)),
        },
    }
}

/// `flat`, `inf`, `infinity` (any case, with an optional `+`): a flat surface.
fn is_flat(text: &str) -> bool {
    let t = text.trim().trim_start_matches('+');
    ["flat", "inf", "infinity"]
        .iter()
        .any(|w| t.eq_ignore_ascii_case(w))
}

#[cfg(test)]
mod tests {
    use super::*;
    use roughcontact_core::params::Param as P;

    #[test]
    fn inputs_by_kind() {
        let mut c = CaseSpec::new();
        let k = |p| Key::effective(p);
        c.set_input(k(P::Radius), Input::Text("25mm"), Origin::Flag)
            .unwrap();
        assert_eq!(c.number(P::Radius), Some(0.025));
        c.set_input(
            Key::body(P::Radius, Body::Two),
            Input::Text("flat"),
            Origin::Flag,
        )
        .unwrap();
        assert_eq!(c.body_number(P::Radius, Body::Two), Some(f64::INFINITY));
        c.set_input(
            Key::body(P::Radius, Body::One),
            Input::Text("Infinity"),
            Origin::Flag,
        )
        .unwrap();
        let e = c
            .set_input(k(P::Load), Input::Text("25mm"), Origin::Flag)
            .unwrap_err();
        assert!(e.to_string().contains("is a unit of a length"), "{e}");
        assert!(
            e.to_string().starts_with("load: cannot read \"25mm\""),
            "{e}"
        );
        let e = c
            .set_input(k(P::Load), Input::Other("boolean"), Origin::Keyword)
            .unwrap_err();
        assert!(e.to_string().contains("expected a force"), "{e}");
        c.set_input(k(P::GridPoints), Input::Text("400"), Origin::Flag)
            .unwrap();
        assert_eq!(c.count(P::GridPoints), Some(400));
        let e = c
            .set_input(k(P::GridPoints), Input::Text("-1"), Origin::Flag)
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "grid_points = -1: must be an integer from 16 to 20000"
        );
        assert!(c
            .set_input(k(P::GridPoints), Input::Number(20.5), Origin::Flag)
            .is_err());
        c.set_input(k(P::Model), Input::Text("approx"), Origin::Flag)
            .unwrap();
        assert_eq!(
            c.choice::<roughcontact_core::choices::Model>(P::Model),
            roughcontact_core::choices::Model::Approx
        );
        let e = c
            .set_input(k(P::Model), Input::Text("magic"), Origin::Flag)
            .unwrap_err();
        assert_eq!(
            e.to_string(),
            "model: cannot read \"magic\": expected one of full, approx, both"
        );
    }

    #[test]
    fn merge_replaces_alternatives_only() {
        let mut base = CaseSpec::new();
        base.set(P::VickersC1, 6.27e9).unwrap();
        base.set(P::VickersC2, -0.15).unwrap();
        base.set(P::Load, 50.0).unwrap();
        let mut over = CaseSpec::new();
        over.set(P::VickersC1, 7e9).unwrap();
        let m = base.merged_with(&over);
        assert_eq!(m.number(P::VickersC1), Some(7e9));
        assert_eq!(m.number(P::VickersC2), Some(-0.15));
        let mut over = CaseSpec::new();
        over.set(P::Hardness, 3e9).unwrap();
        let m = base.merged_with(&over);
        assert_eq!(m.number(P::VickersC1), None);
        assert_eq!(m.number(P::VickersC2), None);
        assert_eq!(m.number(P::Hardness), Some(3e9));
        assert_eq!(m.number(P::Load), Some(50.0));
        // Per-body moduli replace the effective one and vice versa.
        let mut base = CaseSpec::new();
        base.set(P::Modulus, 1e11).unwrap();
        let mut over = CaseSpec::new();
        over.set_body(P::Modulus, Body::One, 2e11).unwrap();
        assert_eq!(base.merged_with(&over).number(P::Modulus), None);
    }

    #[test]
    fn toml_round_trip_and_refusals() {
        let spec = CaseSpec::from_toml(
            r#"
            title = "test"
            load = "50N"
            radius = 0.025
            model = "approx"
            grid_points = 300
            [body1]
            modulus = "200GPa"
            poisson = 0.3
            radius = "flat"
            "#,
            "t.toml",
        )
        .unwrap();
        assert_eq!(spec.number(P::Load), Some(50.0));
        assert_eq!(spec.body_number(P::Modulus, Body::One), Some(200e9));
        assert_eq!(spec.body_number(P::Radius, Body::One), Some(f64::INFINITY));
        assert_eq!(
            spec.entry(P::Load).unwrap().origin,
            Origin::File("t.toml".into())
        );
        let back = CaseSpec::from_toml(&spec.to_toml(), "t.toml").unwrap();
        assert_eq!(back, spec);
        let e = CaseSpec::from_toml("lod = 1", "t").unwrap_err().to_string();
        assert_eq!(e, "unknown parameter \"lod\"; did you mean load?");
        assert!(CaseSpec::from_toml("load = true", "t")
            .unwrap_err()
            .to_string()
            .contains("expected a force"));
        assert!(CaseSpec::from_toml("[body1]\nbogus = 1", "t").is_err());
        assert!(CaseSpec::from_toml("x = [", "t").is_err());
    }

    #[test]
    fn json_cases_read_as_their_toml() {
        let toml = "load = \"50N\"\nradius = 0.025\ngrid_points = 64\nmodel = \"approx\"\n\
                    [body1]\nmodulus = \"207GPa\"\n";
        let nested = r#"{"load": "50N", "radius": 0.025, "grid_points": 64, "model": "approx",
                         "body1": {"modulus": "207GPa"}, "title": "x"}"#;
        let flat = r#"{"load": "50N", "radius": 0.025, "grid_points": 64, "model": "approx",
                       "body1.modulus": "207GPa"}"#;
        let reference = CaseSpec::from_toml(toml, "t").unwrap();
        for text in [nested, flat] {
            let case = CaseSpec::from_json(text, "request").unwrap();
            assert_eq!(case.to_toml(), reference.to_toml(), "{text}");
            assert_eq!(
                case.origin(Key::effective(P::Load).into()),
                Some(&Origin::Request)
            );
        }
        // not an object (the body), null, a number beyond a double, an object for a value
        // (the key), an unknown key, a wrong kind: each refused by name
        for (text, name) in [
            ("[1]", BODY),
            ("", BODY),
            ("{\"load\": null}", "load"),
            ("{\"load\": 1e999}", "load"),
            ("{\"body1\": {\"modulus\": -1e999}}", "body1.modulus"),
            ("{\"body1\": 3}", BODY),
        ] {
            match CaseSpec::from_json(text, "request") {
                Err(ParamError::Unreadable { param, .. }) => assert_eq!(param.name(), name),
                other => panic!("{text}: {other:?}"),
            }
        }
        // a key given twice, also through an escape, is refused (issue 39)
        for text in [
            "{\"load\": 1, \"load\": 5000}",
            "{\"load\": 1, \"\\u006coad\": 5000}",
            "{\"body1\": {\"modulus\": 1, \"modulus\": 2}}",
        ] {
            let e = CaseSpec::from_json(text, "r").unwrap_err().to_string();
            assert!(e.contains("given twice"), "{text}: {e}");
        }
        assert!(matches!(
            CaseSpec::from_json("{\"lod\": 1}", "r"),
            Err(ParamError::Unknown { .. })
        ));
        assert_eq!(
            CaseSpec::from_json("{\"radius\": [1]}", "r")
                .unwrap_err()
                .param()
                .map(|n| n.name()),
            Some("radius".to_string())
        );
    }
}
