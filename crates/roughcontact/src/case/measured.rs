//! Surfaces measured from files: a body's `surface` key names a trace (or, with `pixel`, a
//! height map); its sigma and m become the body's `roughness` and `slope`, analysed as the
//! `surface` command does, and the result echoes where they came from.
//!
//! The library reads no files: a front end hands [`CaseSpec::measure_surfaces`] a reader.

use super::origins::{MeasuredSurface, ReadResult};
use super::spec::{CaseSpec, Entry, Origin, Value};
use roughcontact_core::error::ParamError;
use roughcontact_core::message::Message;
use roughcontact_core::params::{Body, FrontEnd, Key, Name, Param};

impl CaseSpec {
    /// Measures every body's `surface` file: reads it with `read(path, origin)` (the origin
    /// of the key, so that a front end can resolve a path relative to its case file),
    /// analyses it with the case's trace options (`form`, `form_degree`, `cutoff`,
    /// `x_unit`, `z_unit`; a height map when `pixel` is given) and sets the body's
    /// `roughness` and `slope` (origin [`Origin::Measured`]). A body's surface beside its
    /// own or the effective roughness or slope is a conflict.
    pub fn measure_surfaces(
        &mut self,
        read: &mut dyn FnMut(&str, &Origin) -> ReadResult,
    ) -> Result<(), ParamError> {
        for body in Body::BOTH {
            let key = Key::body(Param::Surface, body);
            let Some(Entry {
                value: Value::Text(path),
                origin,
            }) = self.entries.get(&key).cloned()
            else {
                continue;
            };
            if self
                .measured
                .iter()
                .any(|m| m.body == body.number() && m.file == path)
            {
                continue;
            }
            let given: Vec<Name> = [Param::Roughness, Param::Slope]
                .into_iter()
                .flat_map(|p| [Key::effective(p), Key::body(p, body)])
                .filter(|k| self.contains(*k))
                .map(Name::Key)
                .collect();
            if !given.is_empty() {
                let mut why = Message::default().n(key).t(format!(
                    " gives the roughness and slope of body {} but ",
                    body.number()
                ));
                for (i, n) in given.iter().enumerate() {
                    if i > 0 {
                        why = why.t(", ");
                    }
                    why = why.n(*n);
                }
                why = why.t(" is given too: give one");
                let mut params = vec![Name::Key(key)];
                params.extend(given);
                return Err(ParamError::Conflict { params, why });
            }
            let unreadable = |why: String| ParamError::Unreadable {
                param: Name::Key(key),
                text: path.clone(),
                why,
            };
            let text = read(&path, &origin).map_err(unreadable)?;
            let located =
                |e: Result<ParamError, roughcontact_model::surfaces::trace::TraceError>| match e {
                    Ok(p) => p,
                    Err(t) => unreadable(t.render(FrontEnd::Toml)),
                };
            let measured = if self.contains(Param::Pixel) {
                let m = surface_map(self, &text).map_err(located)?;
                MeasuredSurface {
                    body: body.number(),
                    file: path.clone(),
                    roughness: m.roughness,
                    slope: m.slope,
                    trace: None,
                    height_map: Some(Box::new(m)),
                }
            } else {
                let t = surface(self, &text).map_err(located)?;
                MeasuredSurface {
                    body: body.number(),
                    file: path.clone(),
                    roughness: t.roughness,
                    slope: t.slope,
                    trace: Some(t),
                    height_map: None,
                }
            };
            for (param, v) in [
                (Param::Roughness, measured.roughness),
                (Param::Slope, measured.slope),
            ] {
                self.entries.insert(
                    Key::body(param, body),
                    Entry {
                        value: Value::Number(v),
                        origin: Origin::Measured(path.clone()),
                    },
                );
            }
            self.measured.push(measured);
        }
        self.summits_from_traces();
        Ok(())
    }

    /// The summits of the sum surface from the measured traces, when the case's law has
    /// summits and none are given, and every rough body's surface is a measured trace (a
    /// body without a surface file must be smooth: its `m4` is unknown): the profile
    /// moments of independent surfaces add (`m2 = sum slope^2`, `m4 = sum curvature^2`),
    /// and McCool's relations give `summit_radius` and `summit_density`
    /// ([`roughcontact_model::surfaces::surface::mccool_summits`]; origin: the files). The traces'
    /// `summit_sampling` note says they depend on the sampling interval.
    fn summits_from_traces(&mut self) {
        if self.measured.is_empty()
            || !self.law().capabilities().takes_summits
            || [Param::SummitRadius, Param::SummitDensity]
                .iter()
                .any(|p| self.contains(Key::effective(*p)))
        {
            return;
        }
        let (mut m2, mut m4) = (0.0, 0.0);
        let mut files = Vec::new();
        for body in Body::BOTH {
            match self.measured.iter().find(|m| m.body == body.number()) {
                Some(MeasuredSurface {
                    trace: Some(t),
                    file,
                    ..
                }) => {
                    m2 += t.slope * t.slope;
                    m4 += t.curvature * t.curvature;
                    files.push(file.clone());
                }
                Some(_) => return,
                None => {
                    if self.body_number(Param::Roughness, body) != Some(0.0) {
                        return;
                    }
                }
            }
        }
        if !(m2 > 0.0 && m4 > 0.0 && m2.is_finite() && m4.is_finite()) {
            return;
        }
        let (beta, eta) = roughcontact_model::surfaces::surface::mccool_summits(m2, m4);
        let origin = Origin::Measured(files.join(" + "));
        for (param, v) in [(Param::SummitRadius, beta), (Param::SummitDensity, eta)] {
            self.entries.insert(
                Key::effective(param),
                Entry {
                    value: Value::Number(v),
                    origin: origin.clone(),
                },
            );
        }
    }
}

/// A trace from its CSV `text` in the case's `x_unit` and `z_unit` (default metres): a
/// unit that is not positive is the parameter's error, a text that is no trace the
/// trace's.
fn read_trace(
    case: &CaseSpec,
    text: &str,
) -> Result<
    roughcontact_model::surfaces::trace::Trace,
    Result<roughcontact_core::ParamError, roughcontact_model::surfaces::trace::TraceError>,
> {
    let positive = |p: Param| {
        case.number(p)
            .map(|v| roughcontact_core::check::positive(p, v))
            .transpose()
            .map_err(Ok)
    };
    let (x_unit, z_unit) = (positive(Param::XUnit)?, positive(Param::ZUnit)?);
    roughcontact_model::surfaces::trace::Trace::from_csv(text, x_unit, z_unit).map_err(Err)
}

/// `surface`: the parameters of the measured trace `text` (CSV, `x, z`) with the case's
/// `form`, `form_degree`, `cutoff`, `x_unit` and `z_unit`. A trace that cannot be used is
/// the [`roughcontact_model::surfaces::trace::TraceError`] in `Err(Err(..))`; a parameter breaking its rule is
/// `Err(Ok(..))`.
pub fn surface(
    case: &CaseSpec,
    text: &str,
) -> Result<
    roughcontact_model::surfaces::trace::SurfaceReport,
    Result<roughcontact_core::ParamError, roughcontact_model::surfaces::trace::TraceError>,
> {
    surface_of(case, &read_trace(case, text)?)
}

/// `surface` of a height map: the matrix of heights `text` on the case's `pixel`, in units
/// of its `z_unit` (default metres).
pub fn surface_map(
    case: &CaseSpec,
    text: &str,
) -> Result<
    roughcontact_model::surfaces::heightmap::MapReport,
    Result<roughcontact_core::ParamError, roughcontact_model::surfaces::trace::TraceError>,
> {
    let pixel = case
        .number(Param::Pixel)
        .ok_or_else(|| {
            Ok(roughcontact_core::ParamError::missing(
                Param::Pixel,
                "a height map needs its pixel size",
            ))
        })
        .and_then(|v| roughcontact_core::check::positive(Param::Pixel, v).map_err(Ok))?;
    let z_unit = case
        .number(Param::ZUnit)
        .map(|v| roughcontact_core::check::positive(Param::ZUnit, v))
        .transpose()
        .map_err(Ok)?
        .unwrap_or(1.0);
    let map = roughcontact_model::surfaces::heightmap::HeightMap::from_text(text, pixel, z_unit)
        .map_err(Err)?;
    let report = map.parameters().map_err(Err)?;
    crate::finite::check(&report).map_err(|e| match e {
        roughcontact_core::SolveError::Param(p) => Ok(p),
        other => Ok(roughcontact_core::ParamError::invalid(
            Param::ZUnit,
            z_unit,
            format!("gives a result that is not finite ({other})"),
        )),
    })?;
    Ok(report)
}

/// `surface` of a trace: its parameters ([`surface`]) and its spectrum.
#[derive(Debug, Clone, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct SurfaceTraceReport {
    /// The trace's parameters.
    #[serde(flatten)]
    pub trace: roughcontact_model::surfaces::trace::SurfaceReport,
    /// The isotropic surface's spectrum from the profile's (Abel's inversion): its
    /// statistics, the Hurst exponent fitted between twice its first wavenumber and half
    /// its last.
    pub spectrum: roughcontact_model::surfaces::spectrum::SpectrumStatistics,
    /// That 2-D spectrum: C(q) in Persson's convention (m^4), what `persson --spectrum`
    /// reads.
    pub psd: roughcontact_model::surfaces::spectrum::Spectrum,
    /// The profile's own 1-D spectrum (binned periodogram, Hann window), m^3.
    pub profile_psd: roughcontact_model::surfaces::spectrum::ProfileSpectrum1d,
}

/// The `surface` command on a trace read from `text`: [`surface`]'s parameters and the
/// spectrum of its roughness profile (the form removed and the waviness filtered as for
/// the parameters).
pub fn surface_trace_report(
    case: &CaseSpec,
    text: &str,
) -> Result<
    SurfaceTraceReport,
    Result<roughcontact_core::ParamError, roughcontact_model::surfaces::trace::TraceError>,
> {
    surface_trace_report_of(case, &read_trace(case, text)?)
}

/// [`surface_trace_report`] on a trace already read (positions and heights in m).
pub fn surface_trace_report_of(
    case: &CaseSpec,
    trace: &roughcontact_model::surfaces::trace::Trace,
) -> Result<
    SurfaceTraceReport,
    Result<roughcontact_core::ParamError, roughcontact_model::surfaces::trace::TraceError>,
> {
    let report = surface_of(case, trace)?;
    let cutoff = case.number(Param::Cutoff);
    let form: roughcontact_model::surfaces::trace::Form = case.choice(Param::Form);
    let degree = case
        .count(Param::FormDegree)
        .unwrap_or(Param::FormDegree.table_default() as u64) as usize;
    let z = roughcontact_model::surfaces::trace::roughness_profile(trace, form, degree, cutoff)
        .map_err(Err)?;
    let spectrum =
        roughcontact_model::surfaces::spectrum::Spectrum::from_profile(&z, trace.spacing())
            .map_err(Err)?;
    Ok(SurfaceTraceReport {
        trace: report,
        spectrum: spectrum.surface.statistics(true),
        psd: spectrum.surface,
        profile_psd: roughcontact_model::surfaces::spectrum::ProfileSpectrum1d {
            q: spectrum.q,
            c: spectrum.c,
        },
    })
}

/// `surface` of a height map: its parameters ([`surface_map`]) and its spectrum.
#[derive(Debug, Clone, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct SurfaceMapReport {
    /// The map's parameters.
    #[serde(flatten)]
    pub map: roughcontact_model::surfaces::heightmap::MapReport,
    /// The radially averaged periodogram's statistics (Hann window, plane removed; the
    /// Hurst exponent fitted between twice its first wavenumber and half its last).
    pub spectrum: roughcontact_model::surfaces::spectrum::SpectrumStatistics,
    /// The periodogram itself: C(q) in Persson's convention (m^4) at the rings' q (rad/m),
    /// what `persson --spectrum` reads.
    pub psd: roughcontact_model::surfaces::spectrum::Spectrum,
}

/// The `surface` command on a height map: [`surface_map`]'s parameters and the map's
/// spectrum ([`roughcontact_model::surfaces::spectrum::Spectrum::from_map`] with a Hann
/// window: a measured map is not periodic).
pub fn surface_map_report(
    case: &CaseSpec,
    text: &str,
) -> Result<
    SurfaceMapReport,
    Result<roughcontact_core::ParamError, roughcontact_model::surfaces::trace::TraceError>,
> {
    use roughcontact_model::surfaces::spectrum::{Spectrum, Window};
    let map = surface_map(case, text)?;
    let pixel = map.pixel;
    let z_unit = case.number(Param::ZUnit).unwrap_or(1.0);
    let heights =
        roughcontact_model::surfaces::heightmap::HeightMap::from_text(text, pixel, z_unit)
            .map_err(Err)?;
    let psd = Spectrum::from_map(&heights, Window::Hann).map_err(Err)?;
    Ok(SurfaceMapReport {
        map,
        spectrum: psd.statistics(true),
        psd,
    })
}

/// `surface` on a trace already read (positions and heights in m): the case's `form`,
/// `form_degree` and `cutoff`.
pub fn surface_of(
    case: &CaseSpec,
    trace: &roughcontact_model::surfaces::trace::Trace,
) -> Result<
    roughcontact_model::surfaces::trace::SurfaceReport,
    Result<roughcontact_core::ParamError, roughcontact_model::surfaces::trace::TraceError>,
> {
    let cutoff = case
        .number(Param::Cutoff)
        .map(|v| roughcontact_core::check::positive(Param::Cutoff, v))
        .transpose()
        .map_err(Ok)?;
    let form: roughcontact_model::surfaces::trace::Form = case.choice(Param::Form);
    let degree = case
        .count(Param::FormDegree)
        .unwrap_or(Param::FormDegree.table_default() as u64) as usize;
    roughcontact_model::surfaces::trace::analyse(trace, form, degree, cutoff).map_err(Err)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::spec::Input;

    /// A sine of amplitude `a` (um) and wavelength `l` (um) over whole periods, 2000 points:
    /// Rq = a / sqrt 2, RMS slope = a (2 pi / l) / sqrt 2.
    fn sine(a: f64, l: f64) -> String {
        let n = 2000;
        let dx = 10.0 * l / n as f64;
        let mut s = String::from("x [um],z [um]\n");
        for i in 0..n {
            let x = i as f64 * dx;
            s.push_str(&format!(
                "{x},{}\n",
                a * (2.0 * std::f64::consts::PI * x / l).sin()
            ));
        }
        s
    }

    fn case_with(files: &[(Body, &str)]) -> CaseSpec {
        let mut c = CaseSpec::default();
        for (b, f) in files {
            c.set_input(Key::body(Param::Surface, *b), Input::Text(f), Origin::Flag)
                .unwrap();
        }
        c
    }

    #[test]
    fn traces_give_each_body_its_roughness_and_slope_combined_by_eq1() {
        let texts = [sine(1.0, 100.0), sine(2.0, 50.0)];
        let mut c = case_with(&[(Body::One, "a.csv"), (Body::Two, "b.csv")]);
        let mut asked = Vec::new();
        c.measure_surfaces(&mut |p, _| {
            asked.push(p.to_string());
            Ok(texts[usize::from(p == "b.csv")].clone())
        })
        .unwrap();
        assert_eq!(asked, ["a.csv", "b.csv"]);
        let pi2 = 2.0 * std::f64::consts::PI;
        for (b, a, l) in [(Body::One, 1.0, 100.0), (Body::Two, 2.0, 50.0)] {
            let sigma = c.body_number(Param::Roughness, b).unwrap();
            let m = c.body_number(Param::Slope, b).unwrap();
            // exactly what `surface` gives for the file
            let text = &texts[usize::from(b == Body::Two)];
            let direct = surface(&CaseSpec::default(), text).unwrap();
            assert_eq!((sigma, m), (direct.roughness, direct.slope));
            // and the sine's own values: the least-squares line of the form removal takes
            // a part of ten periods of a sine (the variance of x sin x over them, 0.3 %),
            // finite differences 4e-5 of the slope: within 1 %
            assert!(
                (sigma / (a * 1e-6 / 2f64.sqrt()) - 1.0).abs() < 1e-2,
                "{sigma}"
            );
            assert!((m / (a * pi2 / l / 2f64.sqrt()) - 1.0).abs() < 1e-2, "{m}");
            assert_eq!(
                c.entry(Key::body(Param::Roughness, b)).unwrap().origin,
                Origin::Measured(if b == Body::One { "a.csv" } else { "b.csv" }.into())
            );
        }
        // the equivalent contact combines them by Eq. 1
        let contact = c.merged_with(&{
            let mut e = CaseSpec::default();
            e.set(Param::Radius, 0.025).unwrap();
            e.set(Param::Modulus, 1e11).unwrap();
            e
        });
        let eq = contact.contact(true).unwrap();
        let (s1, s2) = (c.measured()[0].roughness, c.measured()[1].roughness);
        assert!((eq.roughness() / s1.hypot(s2) - 1.0).abs() < 1e-12);
        // measuring again reads nothing; the written case keeps the files, not the numbers
        c.measure_surfaces(&mut |_, _| panic!("read twice"))
            .unwrap();
        let toml = c.to_toml();
        assert!(
            toml.contains("surface = \"a.csv\"") && !toml.contains("roughness"),
            "{toml}"
        );
    }

    #[test]
    fn conflicts_unreadable_files_and_bad_traces_name_the_key() {
        let mut c = case_with(&[(Body::One, "a.csv")]);
        c.set(Param::Roughness, 1e-6).unwrap();
        match c.measure_surfaces(&mut |_, _| Ok(sine(1.0, 100.0))) {
            Err(ParamError::Conflict { params, why }) => {
                assert_eq!(params[0], Name::Key(Key::body(Param::Surface, Body::One)));
                assert!(why.render(FrontEnd::Cli).contains("--surface1"), "{why}");
                assert!(why.render(FrontEnd::Cli).contains("--roughness"), "{why}");
            }
            other => panic!("{other:?}"),
        }
        let mut c = case_with(&[(Body::Two, "gone.csv")]);
        let e = c
            .measure_surfaces(&mut |_, _| Err("No such file".into()))
            .unwrap_err();
        assert_eq!(
            e.param(),
            Some(Name::Key(Key::body(Param::Surface, Body::Two)))
        );
        assert!(e.render(FrontEnd::Toml).contains("No such file"));
        let e = c
            .measure_surfaces(&mut |_, _| Ok("x,z\n1,2\n".into()))
            .unwrap_err();
        assert!(
            e.render(FrontEnd::Python)
                .starts_with("surface2: cannot read \"gone.csv\""),
            "{e}"
        );
        // an empty path is not a file
        assert!(CaseSpec::default()
            .set_input(
                Key::body(Param::Surface, Body::One),
                Input::Text(" "),
                Origin::Flag
            )
            .is_err());
    }

    #[test]
    fn a_height_map_with_its_pixel_gives_the_profile_slope() {
        // z = a sin(kx) sin(ky): Sq = a/2, gradient^2 = (a k)^2/2, profile slope = that
        // / sqrt 2 (isotropic factor)
        let n = 128;
        let (a, l) = (1e-6, 32.0);
        let k = 2.0 * std::f64::consts::PI / l;
        let mut text = String::new();
        for i in 0..n {
            let row: Vec<String> = (0..n)
                .map(|j| format!("{:e}", a * (k * i as f64).sin() * (k * j as f64).sin()))
                .collect();
            text.push_str(&row.join(","));
            text.push('\n');
        }
        let mut c = case_with(&[(Body::One, "map.csv")]);
        c.set(Param::Pixel, 1e-6).unwrap();
        c.measure_surfaces(&mut |_, _| Ok(text.clone())).unwrap();
        let m = &c.measured()[0];
        assert!(m.height_map.is_some() && m.trace.is_none());
        assert!(
            (m.roughness / (a / 2.0) - 1.0).abs() < 1e-3,
            "{}",
            m.roughness
        );
        assert_eq!(c.body_number(Param::Slope, Body::One), Some(m.slope));
    }

    #[test]
    fn traces_give_the_summits_of_a_law_that_has_them() {
        use roughcontact_model::mechanics::micro::AsperityModel;
        let text = sine(1.0, 100.0);
        // body 1 measured, body 2 smooth: McCool's summits of the trace's own moments
        let mut c = case_with(&[(Body::One, "a.csv")]);
        c.set_body(Param::Roughness, Body::Two, 0.0).unwrap();
        c.set_choice(Param::AsperityModel, AsperityModel::Elastoplastic)
            .unwrap();
        c.measure_surfaces(&mut |_, _| Ok(text.clone())).unwrap();
        let t = surface(&CaseSpec::default(), &text).unwrap();
        assert_eq!(c.number(Param::SummitRadius), Some(t.summit_radius));
        assert!((c.number(Param::SummitDensity).unwrap() / t.summit_density - 1.0).abs() < 1e-12);
        assert_eq!(
            c.entry(Key::effective(Param::SummitRadius)).unwrap().origin,
            Origin::Measured("a.csv".into())
        );
        // two traces: the moments add
        let mut c = case_with(&[(Body::One, "a.csv"), (Body::Two, "b.csv")]);
        c.set_choice(Param::AsperityModel, AsperityModel::Elastic)
            .unwrap();
        c.measure_surfaces(&mut |_, _| Ok(text.clone())).unwrap();
        let (beta, eta) = roughcontact_model::surfaces::surface::mccool_summits(
            2.0 * t.slope * t.slope,
            2.0 * t.curvature * t.curvature,
        );
        assert_eq!(c.number(Param::SummitRadius), Some(beta));
        assert_eq!(c.number(Param::SummitDensity), Some(eta));
        // the plastic law takes none; a body of unknown m4 (roughness given) gives none;
        // summits given are kept
        let mut c = case_with(&[(Body::One, "a.csv")]);
        c.measure_surfaces(&mut |_, _| Ok(text.clone())).unwrap();
        assert_eq!(c.number(Param::SummitRadius), None);
        let mut c = case_with(&[(Body::One, "a.csv")]);
        c.set_body(Param::Roughness, Body::Two, 1e-6).unwrap();
        c.set_choice(Param::AsperityModel, AsperityModel::Elastoplastic)
            .unwrap();
        c.measure_surfaces(&mut |_, _| Ok(text.clone())).unwrap();
        assert_eq!(c.number(Param::SummitRadius), None);
        let mut c = case_with(&[(Body::One, "a.csv")]);
        c.set_body(Param::Roughness, Body::Two, 0.0).unwrap();
        c.set(Param::SummitRadius, 3e-5).unwrap();
        c.set(Param::SummitDensity, 1e9).unwrap();
        c.set_choice(Param::AsperityModel, AsperityModel::Elastoplastic)
            .unwrap();
        c.measure_surfaces(&mut |_, _| Ok(text.clone())).unwrap();
        assert_eq!(c.number(Param::SummitRadius), Some(3e-5));
    }
}
