//! The one check that no number in a result is NaN or infinite: a serde serializer that
//! walks any report and returns the first non-finite `f64` with its path
//! (`contact.max_pressure`, `profile.pressure[17]`). Every report goes through it before
//! it is returned ([`check`]), so a new result field is covered without being listed.
//!
//! Values that are +infinite by meaning are exempt by name: a radius of curvature of a flat
//! body (`flat` as input) and the body radius of a half-space are echoed as infinity, and
//! the macrocontact conductance `1 / R_L` of a joint without constriction (`R_L = 0`: a
//! flat joint, or a macrocontact that fills the flux tube) is infinite, as is the
//! microcontact conductance `1 / R_s` where the microcontacts merge (`A_r/A_a -> 1`: the
//! exact CMY conductance grows without bound, `R_s = 0`; the A_r/A_a warning says so).
//! NaN is never exempt.

use serde::ser::{self, Serialize};

use roughcontact_core::error::SolveError;

/// Fields whose value may be +infinity by meaning (a flat surface, an unbounded body).
const MAY_BE_INFINITE: [&str; 6] = [
    "radius",
    "radius1",
    "radius2",
    "body_radius",
    "macro_conductance",
    "micro_conductance",
];

/// The first non-finite number in `value`, with its path.
pub fn first_non_finite<T: Serialize + ?Sized>(value: &T) -> Option<(String, f64)> {
    let mut finder = Finder::default();
    let _ = value.serialize(&mut finder);
    finder.found
}

/// `Ok` if every number in `value` is finite, else [`SolveError::NonFinite`] naming it.
pub fn check<T: Serialize + ?Sized>(value: &T) -> Result<(), SolveError> {
    match first_non_finite(value) {
        None => Ok(()),
        Some((path, value)) => Err(SolveError::NonFinite {
            quantity: leak(path),
            value,
        }),
    }
}

/// The quantity's name for the error (`&'static str`): paths are few and short, and an
/// error ends the command, so the leak is bounded by one per failing call.
fn leak(path: String) -> &'static str {
    Box::leak(path.into_boxed_str())
}

/// One step of the path: kept unformatted, so that the walk of a finite report (every
/// report, and a calibration's model evaluations by the hundred thousand) formats nothing.
enum Seg {
    /// A struct's field, or a variant.
    Field(&'static str),
    /// A map's string key.
    Key(String),
    /// A sequence's element.
    Index(usize),
    /// A map's key that is not a string.
    Unknown,
}

impl Seg {
    /// The name of a field or a key.
    fn name(&self) -> Option<&str> {
        match self {
            Seg::Field(f) => Some(f),
            Seg::Key(k) => Some(k),
            Seg::Index(_) | Seg::Unknown => None,
        }
    }
}

#[derive(Default)]
struct Finder {
    path: Vec<Seg>,
    found: Option<(String, f64)>,
}

/// Stops the walk once something is found.
#[derive(Debug)]
struct Stop;

impl std::fmt::Display for Stop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("stop")
    }
}

impl std::error::Error for Stop {}

impl ser::Error for Stop {
    fn custom<M: std::fmt::Display>(_: M) -> Self {
        Stop
    }
}

impl Finder {
    fn number(&mut self, v: f64) -> Result<(), Stop> {
        if v.is_finite() {
            return Ok(());
        }
        let field = self.path.iter().rev().find_map(Seg::name);
        if v == f64::INFINITY && field.is_some_and(|f| MAY_BE_INFINITE.contains(&f)) {
            return Ok(());
        }
        let mut path = String::new();
        for p in &self.path {
            match p {
                Seg::Index(i) => path.push_str(&format!("[{i}]")),
                Seg::Unknown => path.push_str("[?]"),
                Seg::Field(_) | Seg::Key(_) => {
                    if !path.is_empty() {
                        path.push('.');
                    }
                    path.push_str(p.name().unwrap_or_default());
                }
            }
        }
        self.found = Some((path, v));
        Err(Stop)
    }

    fn enter<T: Serialize + ?Sized>(&mut self, name: Seg, value: &T) -> Result<(), Stop> {
        self.path.push(name);
        let r = value.serialize(&mut *self);
        self.path.pop();
        r
    }
}

macro_rules! ignore {
    ($($f:ident($t:ty)),*) => {
        $(fn $f(self, _: $t) -> Result<(), Stop> { Ok(()) })*
    };
}

impl<'a> ser::Serializer for &'a mut Finder {
    type Ok = ();
    type Error = Stop;
    type SerializeSeq = Seq<'a>;
    type SerializeTuple = Seq<'a>;
    type SerializeTupleStruct = Seq<'a>;
    type SerializeTupleVariant = Seq<'a>;
    type SerializeMap = Map<'a>;
    type SerializeStruct = &'a mut Finder;
    type SerializeStructVariant = &'a mut Finder;

    ignore!(
        serialize_bool(bool),
        serialize_i8(i8),
        serialize_i16(i16),
        serialize_i32(i32),
        serialize_i64(i64),
        serialize_u8(u8),
        serialize_u16(u16),
        serialize_u32(u32),
        serialize_u64(u64),
        serialize_char(char),
        serialize_str(&str),
        serialize_bytes(&[u8]),
        serialize_unit_struct(&'static str)
    );

    fn serialize_f32(self, v: f32) -> Result<(), Stop> {
        self.number(f64::from(v))
    }
    fn serialize_f64(self, v: f64) -> Result<(), Stop> {
        self.number(v)
    }
    fn serialize_none(self) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_some<T: Serialize + ?Sized>(self, v: &T) -> Result<(), Stop> {
        v.serialize(self)
    }
    fn serialize_unit(self) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_unit_variant(self, _: &'static str, _: u32, _: &'static str) -> Result<(), Stop> {
        Ok(())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        v: &T,
    ) -> Result<(), Stop> {
        v.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        v: &T,
    ) -> Result<(), Stop> {
        self.enter(Seg::Field(variant), v)
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Seq<'a>, Stop> {
        Ok(Seq { f: self, i: 0 })
    }
    fn serialize_tuple(self, _: usize) -> Result<Seq<'a>, Stop> {
        Ok(Seq { f: self, i: 0 })
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Seq<'a>, Stop> {
        Ok(Seq { f: self, i: 0 })
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Seq<'a>, Stop> {
        Ok(Seq { f: self, i: 0 })
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Map<'a>, Stop> {
        Ok(Map {
            f: self,
            key: Seg::Unknown,
        })
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<&'a mut Finder, Stop> {
        Ok(self)
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<&'a mut Finder, Stop> {
        Ok(self)
    }
}

/// A sequence: elements are `[i]` in the path.
struct Seq<'a> {
    f: &'a mut Finder,
    i: usize,
}

impl Seq<'_> {
    fn element<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Stop> {
        let name = Seg::Index(self.i);
        self.i += 1;
        self.f.enter(name, v)
    }
}

macro_rules! seq_impl {
    ($($tr:ident :: $m:ident),*) => {
        $(impl ser::$tr for Seq<'_> {
            type Ok = ();
            type Error = Stop;
            fn $m<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Stop> {
                self.element(v)
            }
            fn end(self) -> Result<(), Stop> {
                Ok(())
            }
        })*
    };
}

seq_impl!(
    SerializeSeq::serialize_element,
    SerializeTuple::serialize_element,
    SerializeTupleStruct::serialize_field,
    SerializeTupleVariant::serialize_field
);

/// A map: string keys name the path; other keys are `[?]`.
struct Map<'a> {
    f: &'a mut Finder,
    key: Seg,
}

impl ser::SerializeMap for Map<'_> {
    type Ok = ();
    type Error = Stop;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, k: &T) -> Result<(), Stop> {
        self.key = serde_json::to_value(k)
            .ok()
            .and_then(|v| v.as_str().map(|k| Seg::Key(k.to_string())))
            .unwrap_or(Seg::Unknown);
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), Stop> {
        let key = std::mem::replace(&mut self.key, Seg::Unknown);
        self.f.enter(key, v)
    }
    fn end(self) -> Result<(), Stop> {
        Ok(())
    }
}

macro_rules! struct_impl {
    ($($tr:ident),*) => {
        $(impl ser::$tr for &mut Finder {
            type Ok = ();
            type Error = Stop;
            fn serialize_field<T: Serialize + ?Sized>(
                &mut self,
                name: &'static str,
                v: &T,
            ) -> Result<(), Stop> {
                self.enter(Seg::Field(name), v)
            }
            fn end(self) -> Result<(), Stop> {
                Ok(())
            }
        })*
    };
}

struct_impl!(SerializeStruct, SerializeStructVariant);

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(serde::Serialize)]
    struct Inner {
        pressure: Vec<f64>,
        radius: f64,
    }

    #[derive(serde::Serialize)]
    struct Outer {
        load: f64,
        maybe: Option<f64>,
        profile: Inner,
        #[serde(flatten)]
        flat: Inner,
    }

    fn outer(p: f64, radius: f64) -> Outer {
        Outer {
            load: 1.0,
            maybe: None,
            profile: Inner {
                pressure: vec![1.0, 2.0, p],
                radius,
            },
            flat: Inner {
                pressure: vec![],
                radius: 1.0,
            },
        }
    }

    #[test]
    fn finds_the_first_non_finite_number_with_its_path() {
        assert_eq!(first_non_finite(&outer(3.0, 1.0)), None);
        let (path, v) = first_non_finite(&outer(f64::NAN, 1.0)).unwrap();
        assert_eq!(path, "profile.pressure[2]");
        assert!(v.is_nan());
        assert_eq!(
            first_non_finite(&outer(f64::NEG_INFINITY, 1.0)).map(|f| f.0),
            Some("profile.pressure[2]".to_string())
        );
        // a flat radius is infinite by meaning; NaN there is still an error
        assert_eq!(first_non_finite(&outer(1.0, f64::INFINITY)), None);
        assert!(first_non_finite(&outer(1.0, f64::NAN)).is_some());
        let e = check(&outer(f64::INFINITY, 1.0)).unwrap_err();
        assert!(
            e.to_string().contains("profile.pressure[2] came out inf"),
            "{e}"
        );
    }
}
