//! A body's `material`: the library's values for the keys the case does not give.

use super::origins::{LibraryValue, LibraryValues, ReadResult};
use super::spec::{CaseSpec, Entry, Origin, Value};
use roughcontact_core::error::ParamError;
use roughcontact_core::params::{Body, FrontEnd, Key, Param};
use roughcontact_model::data::materials::{self, Material};

impl CaseSpec {
    /// The library's values of each body's `material` for the keys the case does not
    /// give: per body `modulus` and `poisson` (unless the effective `modulus` is given),
    /// `conductivity` (unless the effective one is given; evaluated at the case's
    /// `temperature`), and the softer body's Vickers coefficients (the lower hardness at a
    /// 10 um diagonal; unless a `hardness` or `vickers_c1`/`vickers_c2` is given). Values
    /// taken have origin [`Origin::Library`]; [`CaseSpec::library_values`] lists them.
    pub fn apply_materials(&mut self) -> Result<(), ParamError> {
        let mut chosen: Vec<(Body, &'static Material)> = Vec::new();
        for body in Body::BOTH {
            let key = Key::body(Param::Material, body);
            let Some(name) = self.text(key) else { continue };
            if self.materials.iter().any(|v| v.body == body.number()) {
                continue; // applied already
            }
            let m = materials::find(name).map_err(|_| ParamError::Unreadable {
                param: key.into(),
                text: name.to_string(),
                why: "not a material of the library".into(),
            })?;
            chosen.push((body, m));
        }
        let given = |case: &CaseSpec, key: Key| {
            case.entries
                .get(&key)
                .is_some_and(|e| !matches!(e.origin, Origin::Library(_)))
        };
        let temperature = self.library_temperature()?;
        let mut records = Vec::new();
        for &(body, m) in &chosen {
            let mut values = Vec::new();
            let mut put = |case: &mut CaseSpec, key: Key, value: f64, source: &str| {
                case.set_from_library(key, value, m);
                values.push(LibraryValue {
                    key: key.spelled(FrontEnd::Toml),
                    value,
                    source: source.to_string(),
                });
            };
            if !given(self, Key::effective(Param::Modulus)) {
                for (param, value, source) in [
                    (Param::Modulus, m.modulus(), &m.sources.pair_modulus),
                    (Param::Poisson, m.poisson, &m.sources.poisson),
                ] {
                    let key = Key::body(param, body);
                    if !given(self, key) {
                        put(self, key, value, source);
                    }
                }
            }
            let mut conductivity = None;
            let key = Key::body(Param::Conductivity, body);
            if !given(self, Key::effective(Param::Conductivity)) && !given(self, key) {
                let k = m.conductivity_at(temperature);
                put(self, key, k.value, &m.sources.conductivity);
                conductivity = Some(k);
            }
            let (lo, hi) = materials::c1_range(&m.alloy);
            records.push(LibraryValues {
                body: body.number(),
                material: m.name.clone(),
                title: m.title.clone(),
                alloy_default: m.is_default(),
                values,
                conductivity_temperature: conductivity.and_then(|k| k.temperature),
                conductivity_outside: conductivity.and_then(|k| k.outside).map(|(a, b)| [a, b]),
                alloy_c1_range: [lo, hi],
            });
        }
        let hardness_given = [Param::Hardness, Param::VickersC1, Param::VickersC2]
            .into_iter()
            .any(|p| given(self, Key::effective(p)));
        let softer = chosen.iter().enumerate().min_by(|a, b| {
            a.1 .1
                .hardness_at_10um()
                .total_cmp(&b.1 .1.hardness_at_10um())
        });
        if let (false, Some((i, &(_, m)))) = (hardness_given, softer) {
            for (param, value) in [
                (Param::VickersC1, m.vickers_c1),
                (Param::VickersC2, m.vickers_c2),
            ] {
                let key = Key::effective(param);
                self.set_from_library(key, value, m);
                records[i].values.push(LibraryValue {
                    key: key.spelled(FrontEnd::Toml),
                    value,
                    source: m.sources.vickers.clone(),
                });
            }
        }
        self.materials.extend(records);
        Ok(())
    }

    /// The library's conductivities evaluated again at the case's `temperature` (after a
    /// change of the temperature, e.g. a sample of an uncertainty run); values the case
    /// gives itself are kept.
    pub fn refresh_library_conductivities(&mut self) -> Result<(), ParamError> {
        let temperature = self.library_temperature()?;
        for record in &mut self.materials {
            let Ok(m) = materials::find(&record.material) else {
                continue;
            };
            let Some(body) = Body::BOTH.into_iter().find(|b| b.number() == record.body) else {
                continue;
            };
            let key = Key::body(Param::Conductivity, body);
            let from_library = self
                .entries
                .get(&key)
                .is_some_and(|e| matches!(&e.origin, Origin::Library(n) if *n == m.name));
            if !from_library {
                continue;
            }
            let k = m.conductivity_at(temperature);
            self.entries.insert(key, library_entry(k.value, m));
            let name = key.spelled(FrontEnd::Toml);
            for v in record.values.iter_mut().filter(|v| v.key == name) {
                v.value = k.value;
            }
            record.conductivity_temperature = k.temperature;
            record.conductivity_outside = k.outside.map(|(a, b)| [a, b]);
        }
        Ok(())
    }

    /// The case's `temperature`, if given, by its rule (the library's k(T) is evaluated
    /// at it).
    fn library_temperature(&self) -> Result<Option<f64>, ParamError> {
        self.number(Param::Temperature)
            .map(|t| roughcontact_core::check::positive(Param::Temperature, t))
            .transpose()
    }

    /// Sets `key` to `value` from library entry `m` (origin [`Origin::Library`]).
    fn set_from_library(&mut self, key: Key, value: f64, m: &Material) {
        self.entries.insert(key, library_entry(value, m));
    }

    /// Everything a front end does to a case before it is resolved: the library's values
    /// of the bodies' materials ([`CaseSpec::apply_materials`]), then the measured
    /// surfaces read with `read` ([`CaseSpec::measure_surfaces`]).
    pub fn complete(
        &mut self,
        read: &mut dyn FnMut(&str, &Origin) -> ReadResult,
    ) -> Result<(), ParamError> {
        self.apply_materials()?;
        self.measure_surfaces(read)
    }
}

/// The entry of `value` taken from library entry `m`.
fn library_entry(value: f64, m: &Material) -> Entry {
    Entry {
        value: Value::Number(value),
        origin: Origin::Library(m.name.clone()),
    }
}
