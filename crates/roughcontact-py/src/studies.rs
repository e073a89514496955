//! Many cases: sweeps, batches, uncertainty, calibration and its held-out validation, the
//! deterministic boundary-element study and Sobol' indices of given samples.

use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};

use crate::convert::*;
use roughcontact::case::CaseSpec;
use roughcontact::params::{Command, FrontEnd, Key, Kind};
use roughcontact::report;
use roughcontact::study;
use roughcontact::study::UncertaintyRun;
use roughcontact::sweep::{self, DimensionlessCase, Record};
use roughcontact::uncertainty::{self, Evaluate, Sample};
use roughcontact::ParamError;

/// The rough sphere on realised surfaces (boundary elements) beside the full model: the
/// `deterministic` command's result; with `height_map` (a 2-D array of heights, m, on
/// `pixel`) that surface instead; with a flat case (`radius = "flat"`) and `pressures`
/// (Pa) or `pressure`, the flat contact.
#[pyfunction]
#[pyo3(signature = (height_map=None, pressures=None, **kwargs))]
pub(crate) fn _deterministic<'py>(
    py: Python<'py>,
    height_map: Option<numpy::PyReadonlyArray2<'py, f64>>,
    pressures: Option<PyReadonlyArray1<'py, f64>>,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let pressures = pressures
        .map(|p| p.as_slice().map(<[f64]>::to_vec))
        .transpose()?;
    let map = match height_map {
        None => None,
        Some(a) => {
            let case = case_from(Command::Deterministic, kwargs)?;
            let pixel = case.number(roughcontact::Param::Pixel).ok_or_else(|| {
                PyValueError::new_err("height_map needs pixel (the map's pixel size)")
            })?;
            let view = a.as_array();
            let (rows, columns) = view.dim();
            let z = view.iter().copied().collect::<Vec<f64>>();
            Some(
                roughcontact::heightmap::HeightMap::new(rows, columns, z, pixel)
                    .map_err(|e| PyValueError::new_err(e.render(FrontEnd::Python)))?,
            )
        }
    };
    command(py, Command::Deterministic, kwargs, move |c, s| {
        study::deterministic_run(c, map.as_ref(), pressures.as_deref(), s, &|| {})
    })
}

/// Full-model sweep over flat arrays of (alpha, tau, E'/H_mic), in parallel without the GIL.
/// Returns a dict of numpy arrays (one per numeric field of a sweep record; NaN where a case
/// failed), the list of error messages and the warnings of the whole.
#[pyfunction]
pub(crate) fn _sweep<'py>(
    py: Python<'py>,
    alpha: PyReadonlyArray1<'py, f64>,
    tau: PyReadonlyArray1<'py, f64>,
    modulus_to_hardness: PyReadonlyArray1<'py, f64>,
) -> PyResult<Columns<'py>> {
    let (a, t, e) = (
        alpha.as_slice()?,
        tau.as_slice()?,
        modulus_to_hardness.as_slice()?,
    );
    if a.len() != t.len() || a.len() != e.len() {
        return Err(PyValueError::new_err(
            "alpha, tau and modulus_to_hardness must have the same length",
        ));
    }
    let problems = (0..a.len())
        .map(|i| DimensionlessCase::new(a[i], t[i], e[i]).and_then(|c| c.problem()))
        .collect::<Result<Vec<_>, _>>()
        .map_err(param_error)?;
    let results = py.detach(|| sweep::run_collect(default_solver(), &problems));
    let errors: Vec<Option<String>> = results
        .iter()
        .map(|r| r.as_ref().err().map(|e| e.render(FrontEnd::Python)))
        .collect();
    let failed = errors.iter().filter(|e| e.is_some()).count();
    let warnings = if failed > 0 {
        let d = roughcontact::diagnostics::Diagnostic::CasesFailed {
            failed,
            cases: errors.len(),
        };
        vec![d.message().render(FrontEnd::Python)]
    } else {
        Vec::new()
    };
    let records: Vec<Option<Record>> = results.into_iter().map(Result::ok).collect();
    let d = PyDict::new(py);
    for (k, v) in report::numeric_columns(&records) {
        d.set_item(k, PyArray1::from_vec(py, v))?;
    }
    Ok((d, errors, warnings))
}

/// The full model for many variations of one case: `scalars` are keywords as for
/// `_solve`; `arrays` maps keywords to float64 arrays (SI) of one length, one case per
/// element. Solved on all cores without the GIL. Returns the numeric columns of the
/// library's batch record and the error messages (None where solved).
#[pyfunction]
#[pyo3(signature = (arrays, **scalars))]
pub(crate) fn _solve_batch<'py>(
    py: Python<'py>,
    arrays: &Bound<'py, PyDict>,
    scalars: Option<&Bound<'py, PyDict>>,
) -> PyResult<Columns<'py>> {
    let base = case_from(Command::Solve, scalars)?;
    let mut columns = Vec::new();
    for (k, v) in arrays.iter() {
        let name: String = k.extract()?;
        let key = match Key::parse(&name, FrontEnd::Python) {
            Some(key) if Command::Solve.takes(key) => key,
            _ => {
                return Err(PyTypeError::new_err(format!(
                    "unexpected keyword argument '{name}'"
                )))
            }
        };
        if !matches!(key.param.info().kind, Kind::Quantity(_) | Kind::Curvature) {
            return Err(PyTypeError::new_err(format!(
                "{name}: only numeric parameters can vary in a batch"
            )));
        }
        let values: PyReadonlyArray1<'py, f64> = v.extract()?;
        columns.push((key, values.as_slice()?.to_vec()));
    }
    let results = py
        .detach(|| report::solve_batch(&base, &columns, default_solver()))
        .map_err(|(element, e)| {
            let message = e.render(FrontEnd::Python);
            let message = match element {
                Some(i) => format!("{message} (element {i})"),
                None => message,
            };
            match e {
                ParamError::Unknown { .. } => PyTypeError::new_err(message),
                _ => PyValueError::new_err(message),
            }
        })?;
    let errors: Vec<Option<String>> = results
        .iter()
        .map(|r| r.as_ref().err().map(|e| e.render(FrontEnd::Python)))
        .collect();
    let failed = errors.iter().filter(|e| e.is_some()).count();
    let warnings = if failed > 0 {
        let d = roughcontact::diagnostics::Diagnostic::CasesFailed {
            failed,
            cases: errors.len(),
        };
        vec![d.message().render(FrontEnd::Python)]
    } else {
        Vec::new()
    };
    let records: Vec<Option<report::BatchRecord>> = results.into_iter().map(Result::ok).collect();
    let d = PyDict::new(py);
    for (k, v) in report::numeric_columns(&records) {
        d.set_item(k, PyArray1::from_vec(py, v))?;
    }
    Ok((d, errors, warnings))
}

/// The `(key, distribution)` pairs of a `vary` dict and the `(key, key, rho)` triples of
/// an `input_correlation` dict (keys `"a,b"` or tuples `("a", "b")`), Python spellings.
#[allow(clippy::type_complexity)]
pub(crate) fn vary_of(
    case: &CaseSpec,
    vary: &Bound<'_, PyDict>,
    input_correlation: Option<&Bound<'_, PyDict>>,
) -> PyResult<(Vec<(Key, String)>, Vec<(Key, Key, f64)>)> {
    let evaluate: Evaluate = case.choice(roughcontact::Param::Evaluate);
    let key = |name: &str| {
        study::vary_key(name, evaluate, FrontEnd::Python)
            .map_err(|e| PyTypeError::new_err(format!("vary: {}", e.render(FrontEnd::Python))))
    };
    let mut out = Vec::new();
    for (k, v) in vary.iter() {
        let name: String = k
            .extract()
            .map_err(|_| PyTypeError::new_err("vary: keys must be parameter names (str)"))?;
        let text: String = v.extract().map_err(|_| {
            PyTypeError::new_err(format!(
                "vary[{name:?}]: expected a distribution as a string, e.g. \"10%\" or \"normal:0.107:0.015\""
            ))
        })?;
        out.push((key(&name)?, text));
    }
    let mut pairs = Vec::new();
    for (k, v) in input_correlation.into_iter().flat_map(|c| c.iter()) {
        let pair: String = match k.extract::<(String, String)>() {
            Ok((a, b)) => format!("{a},{b}"),
            Err(_) => k.extract().map_err(|_| {
                PyTypeError::new_err("input_correlation: keys are \"a,b\" or (\"a\", \"b\")")
            })?,
        };
        // a name that is not a parameter is a TypeError, as for vary
        let (a, b) = study::correlation_keys(&pair, evaluate, FrontEnd::Python)
            .map_err(|e| PyTypeError::new_err(e.render(FrontEnd::Python)))?;
        let rho: f64 = v.extract().map_err(|_| {
            PyTypeError::new_err(format!("input_correlation[{pair}]: expected a number"))
        })?;
        pairs.push((a, b, rho));
    }
    Ok((out, pairs))
}

/// The samples as columns: rows, each factor's and each output's values (NaN where a row
/// has none), the failure causes and messages.
pub(crate) fn sample_columns<'py>(
    py: Python<'py>,
    samples: &[Sample],
    plan: &uncertainty::Plan,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let rows: Vec<f64> = samples.iter().map(|s| s.row as f64).collect();
    d.set_item("row", PyArray1::from_vec(py, rows))?;
    // the base sample (Saltelli's A rows): the rows the report's statistics are of
    let base: Vec<bool> = samples
        .iter()
        .map(|s| plan.role(s.row).1 == uncertainty::Role::A)
        .collect();
    d.set_item("base", PyArray1::from_vec(py, base))?;
    for (field, get) in [
        (
            "inputs",
            (|s: &Sample| &s.inputs) as fn(&Sample) -> &std::collections::BTreeMap<String, f64>,
        ),
        ("outputs", |s: &Sample| &s.outputs),
    ] {
        let mut names: Vec<&String> = samples.iter().flat_map(|s| get(s).keys()).collect();
        names.sort();
        names.dedup();
        let cols = PyDict::new(py);
        for n in names {
            let v: Vec<f64> = samples
                .iter()
                .map(|s| get(s).get(n).copied().unwrap_or(f64::NAN))
                .collect();
            cols.set_item(n, PyArray1::from_vec(py, v))?;
        }
        d.set_item(field, cols)?;
    }
    let causes: Vec<Option<String>> = samples
        .iter()
        .map(|s| s.failure.as_ref().map(|f| f.cause.clone()))
        .collect();
    let messages: Vec<Option<String>> = samples
        .iter()
        .map(|s| s.failure.as_ref().map(|f| f.message.clone()))
        .collect();
    d.set_item("failure", causes)?;
    d.set_item("failure_message", messages)?;
    Ok(d)
}

/// An uncertainty run (see the Python wrapper): the report with the samples' columns; or,
/// with `rows = (start, stop)`, those rows' samples as JSON lines (a chunk for another
/// machine); or, with `chunks`, the report of those chunks (every row once).
#[pyfunction]
#[pyo3(signature = (vary, input_correlation=None, percentiles=None, rows=None, chunks=None, plan_only=false, **kwargs))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn _uncertainty<'py>(
    py: Python<'py>,
    vary: &Bound<'py, PyDict>,
    input_correlation: Option<&Bound<'py, PyDict>>,
    percentiles: Option<Vec<f64>>,
    rows: Option<(usize, usize)>,
    chunks: Option<Vec<String>>,
    plan_only: bool,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let case = case_from(Command::Uncertainty, kwargs)?;
    let (vary, pairs) = vary_of(&case, vary, input_correlation)?;
    let percentiles = percentiles.unwrap_or_else(|| uncertainty::DEFAULT_PERCENTILES.to_vec());
    uncertainty::check_percentiles(&percentiles).map_err(param_error)?;
    let solver = default_solver();
    let run = py
        .detach(|| UncertaintyRun::new(&case, &vary, &pairs, solver))
        .map_err(solve_error)?;
    if plan_only {
        let d = PyDict::new(py);
        d.set_item("rows", run.plan().rows())?;
        d.set_item("samples", run.plan().samples())?;
        let names: Vec<String> = run.plan().factors().iter().map(|f| f.name.name()).collect();
        d.set_item("inputs", names)?;
        return Ok(d.into_any());
    }
    if let Some((start, stop)) = rows {
        if start > stop || stop > run.plan().rows() {
            return Err(PyValueError::new_err(format!(
                "rows = ({start}, {stop}): must satisfy 0 <= start <= stop <= {} (the plan's rows)",
                run.plan().rows()
            )));
        }
        let samples = py.detach(|| run.evaluate(start..stop, solver, &|_| {}));
        // a chunk starts with the run's header, so that merging checks the whole case
        let mut text = run.header();
        text.push('\n');
        for s in &samples {
            text.push_str(
                &serde_json::to_string(s).map_err(|e| PyRuntimeError::new_err(e.to_string()))?,
            );
            text.push('\n');
        }
        return Ok(PyString::new(py, &text).into_any());
    }
    let samples: Vec<Sample> = match chunks {
        Some(chunks) => {
            let mut all = Vec::new();
            let mut seen = std::collections::HashSet::new();
            for (i, c) in chunks.iter().enumerate() {
                let bad = |m: String| {
                    PyValueError::new_err(format!("chunks[{i}]: not a chunk of this run: {m}"))
                };
                let (samples, complete) = run
                    .read_samples(c)
                    .map_err(|e| bad(e.render(FrontEnd::Python)))?;
                if complete < c.len() {
                    return Err(bad(
                        "it ends in a cut row (an interrupted computation)".into()
                    ));
                }
                if complete == 0 {
                    return Err(bad(
                        "it is empty (a chunk starts with the run's header)".into()
                    ));
                }
                for s in samples {
                    if !seen.insert(s.row) {
                        return Err(bad(format!("row {} is in an earlier chunk too", s.row)));
                    }
                    all.push(s);
                }
            }
            all
        }
        None => py.detach(|| run.evaluate(0..run.plan().rows(), solver, &|_| {})),
    };
    let r = run.report(&samples, &percentiles).map_err(param_error)?;
    let out = to_python(py, &r)?;
    if let Ok(d) = out.cast::<PyDict>() {
        d.set_item("sample_data", sample_columns(py, &samples, run.plan())?)?;
    }
    Ok(out)
}

/// A calibration (see the Python wrapper): the report of `roughcontact calibrate --format
/// json` from arrays of conditions, measurements and (optionally) their uncertainties.
#[pyfunction]
#[pyo3(signature = (condition, values, measured, data, std, fit, predict, model_error, map_only, walkers, max_steps, seed, surrogate, **kwargs))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn _calibrate<'py>(
    py: Python<'py>,
    condition: &str,
    values: Vec<f64>,
    measured: &str,
    data: Vec<f64>,
    std: Option<Vec<f64>>,
    fit: &Bound<'py, PyDict>,
    predict: Option<Vec<f64>>,
    model_error: Option<String>,
    map_only: bool,
    walkers: Option<usize>,
    max_steps: usize,
    seed: u64,
    surrogate: bool,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    use roughcontact::case::data::{CalibrationData, CalibrationPoint};
    use study::calibrate::{self as cal, CalibrationOptions};
    let case = case_from(Command::Thermal, kwargs)?;
    let names = |list: &[&str]| list.join(", ");
    let param = roughcontact::case::data::CONDITIONS
        .iter()
        .find(|p| p.info().name == condition)
        .copied()
        .ok_or_else(|| {
            let all: Vec<&str> = roughcontact::case::data::CONDITIONS
                .iter()
                .map(|p| p.info().name)
                .collect();
            PyValueError::new_err(format!("condition = {condition:?}: one of {}", names(&all)))
        })?;
    let what = roughcontact::case::data::Measured::ALL
        .iter()
        .find(|m| m.name() == measured)
        .copied()
        .ok_or_else(|| {
            let all: Vec<&str> = roughcontact::case::data::Measured::ALL
                .iter()
                .map(|m| m.name())
                .collect();
            PyValueError::new_err(format!("measured = {measured:?}: one of {}", names(&all)))
        })?;
    if data.len() != values.len() || std.as_ref().is_some_and(|s| s.len() != values.len()) {
        return Err(PyValueError::new_err(format!(
            "values, data and std must have one element per point: {} values, {} data{}",
            values.len(),
            data.len(),
            std.as_ref()
                .map_or(String::new(), |s| format!(", {} std", s.len()))
        )));
    }
    let points = (0..values.len())
        .map(|i| CalibrationPoint {
            condition: values[i],
            measured: data[i],
            std: std.as_ref().map(|s| s[i]),
        })
        .collect();
    let data = CalibrationData::new(param, what, points).map_err(param_error)?;
    let mut fits = Vec::new();
    for (k, v) in fit.iter() {
        let name: String = k
            .extract()
            .map_err(|_| PyTypeError::new_err("fit: keys must be parameter names (str)"))?;
        let prior: String = v.extract().map_err(|_| {
            PyTypeError::new_err(format!(
                "fit[{name:?}]: expected a prior as a string, e.g. \"uniform:1GPa:10GPa\""
            ))
        })?;
        fits.push((name, prior));
    }
    // the library's choice, its message naming the values; the learned error from the
    // shipped data of the case's kind
    let choice = match model_error.as_deref() {
        None => roughcontact::choices::CalibrationError::None,
        Some(text) => text
            .parse::<roughcontact::choices::CalibrationError>()
            .map_err(|e| PyValueError::new_err(format!("model_error: {e}")))?,
    };
    let model_error = py
        .detach(|| study::held_out::model_error_of(choice, &case, &data))
        .map_err(solve_error)?;
    let predict = predict.unwrap_or_default();
    if let Some(x) = predict.iter().find(|x| !(x.is_finite() && **x > 0.0)) {
        return Err(PyValueError::new_err(format!(
            "predict: conditions must be finite and > 0, got {x}"
        )));
    }
    let options = CalibrationOptions {
        model_error,
        mcmc: !map_only,
        walkers,
        max_steps,
        seed,
        predict,
        surrogate,
        ..CalibrationOptions::default()
    };
    let r = py
        .detach(|| {
            cal::calibrate(
                &case,
                &data,
                &fits,
                FrontEnd::Python,
                &options,
                default_solver(),
            )
        })
        .map_err(solve_error)?;
    to_python(py, &r)
}

/// The held-out validation of calibration on a data file (see the Python wrapper): the
/// report of `roughcontact validate calibration --format json`.
#[pyfunction]
#[pyo3(signature = (path, calibrate_on, calibration_points, pooling, bootstrap, seed))]
pub(crate) fn _validate_calibration<'py>(
    py: Python<'py>,
    path: std::path::PathBuf,
    calibrate_on: Option<&str>,
    calibration_points: Option<usize>,
    pooling: Option<&str>,
    bootstrap: Option<usize>,
    seed: Option<u64>,
) -> PyResult<Bound<'py, PyAny>> {
    use roughcontact::case::data::HeldOutData;
    use study::held_out::{self, HeldOutOptions};
    let text = read_file(&path, roughcontact::limits::MAX_DATA_FILE)?;
    let data = HeldOutData::read(&text)
        .map_err(|e| PyValueError::new_err(format!("path: {}: {e}", path.display())))?;
    // the library's defaults for what is not given
    let d = HeldOutOptions::default();
    let options = HeldOutOptions {
        calibrate_on: match calibrate_on {
            Some(t) => t
                .parse()
                .map_err(|e| PyValueError::new_err(format!("calibrate_on: {e}")))?,
            None => d.calibrate_on,
        },
        points: calibration_points.unwrap_or(d.points),
        pooling: match pooling {
            Some(t) => t
                .parse()
                .map_err(|e| PyValueError::new_err(format!("pooling: {e}")))?,
            None => d.pooling,
        },
        bootstrap: bootstrap.unwrap_or(d.bootstrap),
        seed: seed.unwrap_or(d.seed),
    };
    let file = path.display().to_string();
    let r = py
        .detach(|| {
            held_out::validate_calibration(data.rows(), &file, &options, default_solver(), &|| {})
        })
        .map_err(solve_error)?;
    with_summary(py, &r)
}

/// First-order and total Sobol' indices of outputs `y` laid out as SALib lays a Saltelli
/// design out without second order (`A`, `AB_1` .. `AB_d`, `B` per base point).
#[pyfunction]
#[pyo3(signature = (y, inputs, seed=0))]
pub(crate) fn _sobol_indices<'py>(
    py: Python<'py>,
    y: PyReadonlyArray1<'py, f64>,
    inputs: usize,
    seed: u64,
) -> PyResult<Bound<'py, PyDict>> {
    let y = y.as_slice()?;
    let step = inputs + 2;
    if inputs == 0 || y.len() % step != 0 || y.len() < 2 * step {
        return Err(PyValueError::new_err(format!(
            "y: its length {} must be a multiple (at least twice) of inputs + 2 = {step}",
            y.len()
        )));
    }
    let a: Vec<f64> = y.chunks(step).map(|g| g[0]).collect();
    let b: Vec<f64> = y.chunks(step).map(|g| g[step - 1]).collect();
    let ab: Vec<Vec<f64>> = (0..inputs)
        .map(|i| y.chunks(step).map(|g| g[i + 1]).collect())
        .collect();
    let ix = uncertainty::stats::sobol_indices(&a, &b, &ab, seed)
        .ok_or_else(|| PyValueError::new_err("y: constant outputs have no Sobol' indices"))?;
    let d = PyDict::new(py);
    for (name, f) in [
        (
            "S1",
            (|i: &uncertainty::stats::Indices| i.first_order)
                as fn(&uncertainty::stats::Indices) -> f64,
        ),
        ("S1_conf", |i| i.first_order_conf),
        ("ST", |i| i.total),
        ("ST_conf", |i| i.total_conf),
    ] {
        d.set_item(name, PyArray1::from_vec(py, ix.iter().map(f).collect()))?;
    }
    Ok(d)
}
