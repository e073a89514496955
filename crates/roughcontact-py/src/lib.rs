//! Python bindings of `roughcontact`: keyword arguments in, the library's results out.
//!
//! No physics and no vocabulary here: keywords are read through the library's parameter
//! table (`roughcontact::params`, Python spelling: `vickers_c1`, `modulus1`), results are
//! the library's result types converted by serde (pythonize) into dicts, errors are the
//! library's typed errors phrased for Python.

use roughcontact::correlations::RadiusRatio as _;
use std::sync::OnceLock;
use std::time::Instant;

use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::create_exception;
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString};
use serde::Serialize;

use roughcontact::case::{CaseSpec, Input, Origin};
use roughcontact::correlations::{self, improved, RadiusCorrelation};
use roughcontact::params::{Command, FrontEnd, Key, Kind};
use roughcontact::report;
use roughcontact::study;
use roughcontact::study::UncertaintyRun;
use roughcontact::summary::{Section, Summarise};
use roughcontact::sweep::{self, DimensionlessCase, Record};
use roughcontact::uncertainty::{self, Evaluate, Sample};
use roughcontact::{ParamError, SolveError, Solver};

create_exception!(
    _roughcontact,
    ConvergenceError,
    PyRuntimeError,
    "The solver did not converge, or the model cannot carry the load (the message says which, with iterations and residual)."
);

/// A library parameter error as a Python exception: `TypeError` for a value of the wrong
/// type or an unknown keyword, `ValueError` otherwise.
fn param_error(e: ParamError) -> PyErr {
    let message = e.render(FrontEnd::Python);
    match e {
        ParamError::Unknown { .. } => PyTypeError::new_err(message),
        _ => PyValueError::new_err(message),
    }
}

fn solve_error(e: SolveError) -> PyErr {
    match e {
        SolveError::Param(p) => param_error(p),
        other => ConvergenceError::new_err(other.render(FrontEnd::Python)),
    }
}

/// Reads one Python value for `key`.
fn input_of<'a>(key: Key, v: &'a Bound<'_, PyAny>, text: &'a mut String) -> PyResult<Input<'a>> {
    let type_error = |got: &str| {
        PyTypeError::new_err(format!(
            "{}: expected {}, got {got}",
            key.spelled(FrontEnd::Python),
            roughcontact::case::expected(key.param.info().kind)
        ))
    };
    if v.is_instance_of::<PyBool>() {
        return Err(type_error("bool"));
    }
    if let Ok(s) = v.cast::<PyString>() {
        *text = s.to_cow()?.into_owned();
        return Ok(Input::Text(text));
    }
    // a file's path may be any os.PathLike (pathlib.Path)
    if key.param.info().kind == Kind::File && v.hasattr("__fspath__")? {
        let path = v.call_method0("__fspath__")?;
        if let Ok(s) = path.cast::<PyString>() {
            *text = s.to_cow()?.into_owned();
            return Ok(Input::Text(text));
        }
    }
    if v.is_instance_of::<PyInt>() {
        return Ok(match v.extract::<i64>() {
            Ok(i) => Input::Integer(i),
            // Beyond i64: its float value (which the rules then judge, e.g. inf).
            Err(_) => Input::Number(v.extract::<f64>().unwrap_or(f64::INFINITY)),
        });
    }
    if v.is_instance_of::<PyFloat>() {
        return Ok(Input::Number(v.extract::<f64>()?));
    }
    // numpy scalars (float32, int64, ...) and any other numbers.Real: integers by their
    // __index__, reals by float(); complex numbers (numbers.Complex only) and numpy bools
    // are refused
    let numbers = v.py().import("numbers")?;
    let np_bool = v
        .py()
        .import("numpy")
        .and_then(|np| np.getattr("bool_"))
        .ok();
    let is_np_bool = match &np_bool {
        Some(t) => v.is_instance(t)?,
        None => false,
    };
    if !is_np_bool && v.is_instance(&numbers.getattr("Integral")?)? {
        let i = v.call_method0("__index__")?;
        return Ok(match i.extract::<i64>() {
            Ok(i) => Input::Integer(i),
            Err(_) => Input::Number(i.extract::<f64>().unwrap_or(f64::INFINITY)),
        });
    }
    if !is_np_bool && v.is_instance(&numbers.getattr("Real")?)? {
        if let Ok(f) = v.extract::<f64>() {
            return Ok(Input::Number(f));
        }
    }
    let type_name = v.get_type().name()?.to_string();
    Err(type_error(&type_name))
}

/// The case of `command` from Python keywords (floats in SI, or strings with units).
fn case_from(command: Command, kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<CaseSpec> {
    let mut spec = CaseSpec::default();
    let Some(kwargs) = kwargs else {
        return Ok(spec);
    };
    for (k, v) in kwargs.iter() {
        let name: String = k.extract()?;
        let key = match Key::parse(&name, FrontEnd::Python) {
            Some(key) if command.takes(key) => key,
            _ => {
                let e = roughcontact::case::unknown(&name, FrontEnd::Python);
                let mut message = format!("unexpected keyword argument '{name}'");
                if let ParamError::Unknown { suggestions, .. } = &e {
                    let close: Vec<String> = suggestions
                        .iter()
                        .filter(|k| command.takes(**k))
                        .map(|k| k.spelled(FrontEnd::Python))
                        .collect();
                    if !close.is_empty() {
                        message.push_str(&format!("; did you mean {}?", close.join(" or ")));
                    }
                }
                return Err(PyTypeError::new_err(message));
            }
        };
        if v.is_none() {
            continue;
        }
        let mut text = String::new();
        let input = input_of(key, &v, &mut text)?;
        spec.set_input(key, input, Origin::Keyword)
            .map_err(param_error)?;
    }
    // materials from the library, measured surfaces (surface1="trace.csv"): a file that
    // cannot be read is an OSError
    let mut io_error = None;
    let measured = spec.complete(&mut |path, _| {
        let limit = roughcontact::limits::MAX_TRACE_FILE;
        roughcontact::limits::read_input(std::path::Path::new(path), limit).map_err(|e| {
            let why = e.to_string();
            io_error = Some(PyErr::from(e));
            why
        })
    });
    match (measured, io_error) {
        (Ok(()), _) => Ok(spec),
        (Err(_), Some(e)) => Err(e),
        (Err(e), None) => Err(param_error(e)),
    }
}

fn default_solver() -> &'static Solver {
    static SOLVER: OnceLock<Solver> = OnceLock::new();
    SOLVER.get_or_init(Solver::default)
}

/// Numeric columns, each row's error (none where solved) and the warnings of the whole.
type Columns<'py> = (Bound<'py, PyDict>, Vec<Option<String>>, Vec<String>);

/// A serialised value as Python objects: objects as dicts, arrays of numbers (null, which
/// is how JSON writes NaN, as NaN)
/// as numpy float64 arrays built in one piece, other arrays as lists.
fn value_to_python<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    use serde_json::Value;
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => pyo3::types::PyBool::new(py, *b).to_owned().into_any(),
        Value::Number(n) => match (n.as_u64(), n.as_i64()) {
            (Some(u), _) if !n.is_f64() => u.into_pyobject(py)?.into_any(),
            (_, Some(i)) if !n.is_f64() => i.into_pyobject(py)?.into_any(),
            _ => n.as_f64().unwrap_or(f64::NAN).into_pyobject(py)?.into_any(),
        },
        Value::String(s) => PyString::new(py, s).into_any(),
        Value::Array(items) => {
            // Only numeric arrays hold nulls (NaN), so an all-null array is numeric too.
            let numeric = !items.is_empty() && items.iter().all(|x| x.is_number() || x.is_null());
            if numeric {
                let values: Vec<f64> = items
                    .iter()
                    .map(|x| x.as_f64().unwrap_or(f64::NAN))
                    .collect();
                PyArray1::from_vec(py, values).into_any()
            } else {
                let list = pyo3::types::PyList::empty(py);
                for x in items {
                    list.append(value_to_python(py, x)?)?;
                }
                list.into_any()
            }
        }
        Value::Object(map) => {
            let d = PyDict::new(py);
            for (k, x) in map {
                d.set_item(k, value_to_python(py, x)?)?;
            }
            d.into_any()
        }
    })
}

fn to_python<'py, T: Serialize>(py: Python<'py>, value: &T) -> PyResult<Bound<'py, PyAny>> {
    let v = serde_json::to_value(value).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    value_to_python(py, &v)
}

/// A result with its summary, as the Python wrapper takes it: `(the result as a dict, the
/// summary's text, its sections as data)`; a section is `{"title", "rows": [(label,
/// value)]}` (a table), `{"header", "rows": [[cells]]}` (a column table) or `{"text"}`.
fn with_summary<'py, R: Serialize + Summarise>(
    py: Python<'py>,
    r: &R,
) -> PyResult<Bound<'py, PyAny>> {
    let data = to_python(py, r)?;
    let summary = r.summary();
    let sections = PyList::empty(py);
    for s in &summary.sections {
        let d = PyDict::new(py);
        match s {
            Section::Table(t) => {
                d.set_item("title", t.heading())?;
                d.set_item("rows", t.shown_rows())?;
            }
            Section::Columns(c) => {
                d.set_item("header", c.header.clone())?;
                d.set_item("rows", c.rows.clone())?;
            }
            Section::Text(t) => d.set_item("text", t.render(FrontEnd::Python).trim())?,
        }
        sections.append(d)?;
    }
    Ok((data, summary.render(FrontEnd::Python), sections)
        .into_pyobject(py)?
        .into_any())
}

/// Runs a command of the library on the case of `kwargs` (without the GIL) and converts
/// its result to Python, with its summary ([`with_summary`]).
fn command<'py, R: Serialize + Send + Summarise>(
    py: Python<'py>,
    command: Command,
    kwargs: Option<&Bound<'py, PyDict>>,
    run: impl FnOnce(&CaseSpec, &Solver) -> Result<R, SolveError> + Send,
) -> PyResult<Bound<'py, PyAny>> {
    let case = case_from(command, kwargs)?;
    let r = py
        .detach(|| run(&case, default_solver()))
        .map_err(solve_error)?;
    with_summary(py, &r)
}

/// Smooth (Hertz) contact, Eq. (16): the `hertz` command's result as a dict.
#[pyfunction]
#[pyo3(signature = (**kwargs))]
fn _hertz<'py>(
    py: Python<'py>,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    command(py, Command::Hertz, kwargs, |c, _| report::hertz(c))
}

/// A gas's properties: the `gas` command's result.
#[pyfunction]
#[pyo3(signature = (**kwargs))]
fn _gas<'py>(py: Python<'py>, kwargs: Option<&Bound<'py, PyDict>>) -> PyResult<Bound<'py, PyAny>> {
    command(py, Command::Gas, kwargs, |c, _| report::gas(c))
}

/// One rough case (full, approximate or both models): the `solve` command's result.
#[pyfunction]
#[pyo3(signature = (**kwargs))]
fn _solve<'py>(
    py: Python<'py>,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    command(py, Command::Solve, kwargs, report::solve)
}

/// Thermal joint resistance: the `thermal` command's result.
#[pyfunction]
#[pyo3(signature = (**kwargs))]
fn _thermal<'py>(
    py: Python<'py>,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    command(py, Command::Thermal, kwargs, report::thermal)
}

/// The thermal model over a range of `over` (`load` or `gas_pressure`): one row per value,
/// as `roughcontact thermal --load A:B:log:N` writes them (a failed solve is a row with
/// its error).
#[pyfunction]
#[pyo3(signature = (over, values, **kwargs))]
fn _thermal_range<'py>(
    py: Python<'py>,
    over: &str,
    values: Vec<f64>,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let ranges = report::THERMAL_RANGES;
    let key = match Key::parse(over, FrontEnd::Python) {
        Some(k) if ranges.contains(&k.param) => k,
        _ => {
            let names: Vec<String> = ranges
                .iter()
                .map(|p| format!("{:?}", Key::effective(*p).spelled(FrontEnd::Python)))
                .collect();
            return Err(PyValueError::new_err(format!(
                "over = {over:?}: a thermal range is over {}",
                names.join(" or ")
            )));
        }
    };
    if kwargs.is_some_and(|k| k.contains(over).unwrap_or(false)) {
        return Err(PyTypeError::new_err(format!(
            "{over}: given by values (over = {over:?}), not as a keyword too"
        )));
    }
    if values.is_empty() {
        return Err(PyValueError::new_err("values: give at least one value"));
    }
    // the CLI's range limit: no more values than a sweep may have cases
    if values.len() as u64 > roughcontact::limits::max_sweep_cases() {
        return Err(PyValueError::new_err(format!(
            "values: {} values, more than {}",
            values.len(),
            roughcontact::limits::sweep_limit_text()
        )));
    }
    let case = case_from(Command::Thermal, kwargs)?;
    let rows = py
        .detach(|| report::thermal_range(&case, key.param, &values, default_solver()))
        .map_err(solve_error)?;
    to_python(py, &rows)
}

/// Plastic vs elastic asperities vs Hertz: the `compare` command's result.
#[pyfunction]
#[pyo3(signature = (**kwargs))]
fn _compare<'py>(
    py: Python<'py>,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    command(py, Command::Compare, kwargs, report::compare)
}

/// Seconds the library takes for one `solve` of the case (for the overhead benchmark).
#[pyfunction]
#[pyo3(signature = (**kwargs))]
fn _solve_seconds(py: Python<'_>, kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<f64> {
    let case = case_from(Command::Solve, kwargs)?;
    let t = Instant::now();
    py.detach(|| report::solve(&case, default_solver()))
        .map_err(solve_error)?;
    Ok(t.elapsed().as_secs_f64())
}

/// The rough sphere on realised surfaces (boundary elements) beside the full model: the
/// `deterministic` command's result; with `height_map` (a 2-D array of heights, m, on
/// `pixel`) that surface instead.
#[pyfunction]
#[pyo3(signature = (height_map=None, **kwargs))]
fn _deterministic<'py>(
    py: Python<'py>,
    height_map: Option<numpy::PyReadonlyArray2<'py, f64>>,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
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
    command(py, Command::Deterministic, kwargs, |c, s| {
        study::deterministic_with(c, map.as_ref(), s)
    })
}

/// Full-model sweep over flat arrays of (alpha, tau, E'/H_mic), in parallel without the GIL.
/// Returns a dict of numpy arrays (one per numeric field of a sweep record; NaN where a case
/// failed), the list of error messages and the warnings of the whole.
#[pyfunction]
fn _sweep<'py>(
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
fn _solve_batch<'py>(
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
fn vary_of(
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
fn sample_columns<'py>(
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
fn _uncertainty<'py>(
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
#[pyo3(signature = (condition, values, measured, data, std, fit, predict, model_error, map_only, walkers, max_steps, seed, **kwargs))]
#[allow(clippy::too_many_arguments)]
fn _calibrate<'py>(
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

/// The text of the file `path` (the `path` argument) as the CLI reads it: a regular file (a
/// FIFO or a device is refused, not read) of at most `limit` bytes. Errors name the
/// argument and the path: a file that is not text or too large is a ValueError, a
/// missing one a FileNotFoundError, others an OSError.
fn read_file(path: &std::path::Path, limit: u64) -> PyResult<String> {
    use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyPermissionError};
    roughcontact::limits::read_input(path, limit).map_err(|e| {
        let message = format!("path: {}: {e}", path.display());
        match e.kind() {
            std::io::ErrorKind::InvalidInput | std::io::ErrorKind::InvalidData => {
                PyValueError::new_err(message)
            }
            std::io::ErrorKind::NotFound => PyFileNotFoundError::new_err(message),
            std::io::ErrorKind::PermissionDenied => PyPermissionError::new_err(message),
            _ => PyOSError::new_err(message),
        }
    })
}

/// The held-out validation of calibration on a data file (see the Python wrapper): the
/// report of `roughcontact validate calibration --format json`.
#[pyfunction]
#[pyo3(signature = (path, calibrate_on, calibration_points, pooling, bootstrap, seed))]
fn _validate_calibration<'py>(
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
fn _sobol_indices<'py>(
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

/// Surface parameters of a measured trace: `text` (CSV) or positions and heights (m).
#[pyfunction]
#[pyo3(signature = (path=None, x=None, z=None, **kwargs))]
fn _surface<'py>(
    py: Python<'py>,
    path: Option<std::path::PathBuf>,
    x: Option<PyReadonlyArray1<'py, f64>>,
    z: Option<PyReadonlyArray1<'py, f64>>,
    kwargs: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let case = case_from(Command::Surface, kwargs)?;
    // the CLI's checks: a regular file (a FIFO or a device is refused, not read) of at
    // most the trace limit; a missing file is an OSError
    let text = match &path {
        Some(p) => Some(read_file(p, roughcontact::limits::MAX_TRACE_FILE)?),
        None => None,
    };
    let to_py = |e: Result<ParamError, roughcontact::trace::TraceError>| match e {
        Ok(p) => param_error(p),
        Err(t) => PyValueError::new_err(t.render(FrontEnd::Python)),
    };
    if let (Some(t), None, None) = (&text, &x, &z) {
        // a pixel size: the file is a height map
        if case.contains(roughcontact::Param::Pixel) {
            let r = py.detach(|| report::surface_map(&case, t)).map_err(to_py)?;
            return to_python(py, &r);
        }
    }
    let r = match (text, x, z) {
        (Some(t), None, None) => py.detach(|| report::surface(&case, &t)).map_err(to_py)?,
        (None, Some(x), Some(z)) => {
            // the arrays are a trace in metres: a file's options would be ignored, so say so
            for p in [
                roughcontact::Param::Pixel,
                roughcontact::Param::XUnit,
                roughcontact::Param::ZUnit,
            ] {
                if case.contains(p) {
                    return Err(PyValueError::new_err(format!(
                        "{}: an option of a file (a height map's pixel, a trace file's units); \
                         x and z are a trace in metres: drop it, or give the file",
                        Key::effective(p).spelled(FrontEnd::Python)
                    )));
                }
            }
            // before anything is copied
            let limit = roughcontact::limits::MAX_TRACE_POINTS;
            if x.len()? > limit || z.len()? > limit {
                return Err(PyValueError::new_err(format!(
                    "x and z: {} and {} points, more than the {limit} a trace may have",
                    x.len()?,
                    z.len()?
                )));
            }
            let trace =
                roughcontact::trace::Trace::new(x.as_slice()?.to_vec(), z.as_slice()?.to_vec())
                    .map_err(|e| PyValueError::new_err(e.to_string()))?;
            py.detach(|| report::surface_of(&case, &trace))
                .map_err(to_py)?
        }
        _ => {
            return Err(PyTypeError::new_err(
                "give a trace file (path) or both x and z (arrays, m)",
            ))
        }
    };
    to_python(py, &r)
}

fn elementwise<'py>(
    py: Python<'py>,
    (x, y): (PyReadonlyArray1<'py, f64>, PyReadonlyArray1<'py, f64>),
    names: [&'static str; 2],
    f: impl Fn(f64, f64) -> f64 + Send + Sync,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (x, y) = (x.as_slice()?, y.as_slice()?);
    if x.len() != y.len() {
        return Err(PyValueError::new_err("arguments must have the same length"));
    }
    let at = |i: usize| {
        if x.len() > 1 {
            format!(" (element {i})")
        } else {
            String::new()
        }
    };
    // the correlations' domain: every group finite and > 0 (the element is named), and a
    // normal number (a subnormal 1e-320 has lost its precision: no group is that small)
    for (values, name) in [(x, names[0]), (y, names[1])] {
        if let Some(i) = values.iter().position(|v| !(v.is_finite() && *v > 0.0)) {
            let e = roughcontact::check::positive(name, values[i]).unwrap_err();
            return Err(PyValueError::new_err(format!("{e}{}", at(i))));
        }
        if let Some(i) = values.iter().position(|v| !v.is_normal()) {
            return Err(PyValueError::new_err(format!(
                "{name} = {:e}: must be a normal number (at least {:e}){}",
                values[i],
                f64::MIN_POSITIVE,
                at(i)
            )));
        }
    }
    let out: Vec<f64> = py.detach(|| x.iter().zip(y).map(|(a, b)| f(*a, *b)).collect());
    // an answer that is not a finite number is refused with its inputs, not returned
    if let Some(i) = out.iter().position(|v| !v.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "{} = {:e}, {} = {:e}: the correlation has no finite answer there (it came out \
             {}){}",
            names[0],
            x[i],
            names[1],
            y[i],
            out[i],
            at(i)
        )));
    }
    Ok(PyArray1::from_vec(py, out))
}

/// Eq. (24) element-wise.
#[pyfunction]
fn _max_pressure_ratio<'py>(
    py: Python<'py>,
    alpha: PyReadonlyArray1<'py, f64>,
    tau: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    elementwise(
        py,
        (alpha, tau),
        ["alpha", "tau"],
        correlations::max_pressure_ratio,
    )
}

/// a_L' by the named correlation (`eq26` or `eq25`) element-wise.
#[pyfunction]
fn _macrocontact_radius_ratio<'py>(
    py: Python<'py>,
    correlation: &str,
    alpha: PyReadonlyArray1<'py, f64>,
    tau: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let c: RadiusCorrelation = correlation.parse().map_err(|e: String| {
        PyValueError::new_err(format!("correlation: cannot read {correlation:?}: {e}"))
    })?;
    elementwise(py, (alpha, tau), ["alpha", "tau"], move |a, t| {
        c.radius_ratio(a, t)
    })
}

/// The improved correlation's P0' element-wise.
#[pyfunction]
fn _improved_max_pressure_ratio<'py>(
    py: Python<'py>,
    alpha: PyReadonlyArray1<'py, f64>,
    eta: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    elementwise(
        py,
        (alpha, eta),
        ["alpha", "hardness_to_hertz_pressure"],
        improved::max_pressure_ratio,
    )
}

/// The improved correlation's a_L' element-wise.
#[pyfunction]
fn _improved_macrocontact_radius_ratio<'py>(
    py: Python<'py>,
    alpha: PyReadonlyArray1<'py, f64>,
    eta: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    elementwise(
        py,
        (alpha, eta),
        ["alpha", "hardness_to_hertz_pressure"],
        improved::macrocontact_radius_ratio,
    )
}

/// The parameter table for a command (`hertz`, `solve`, `thermal`, `compare`): one dict per
/// key with its spellings (`python`, `cli`, `toml`), `kind` (`quantity: ...`, `curvature`,
/// `count: ...` or `choice`), `help` and `choices` (for the docstrings, the stubs and the
/// tests).
#[pyfunction]
fn _params<'py>(py: Python<'py>, command: &str) -> PyResult<Vec<Bound<'py, PyDict>>> {
    let command: Command = command
        .parse()
        .map_err(|e: String| PyValueError::new_err(format!("command: {e}")))?;
    command
        .keys()
        .into_iter()
        .map(|k| {
            let (kind, choices) = match k.param.info().kind {
                Kind::Quantity(q) => (format!("quantity: {}", q.name()), Vec::new()),
                Kind::Curvature => ("curvature".to_string(), Vec::new()),
                Kind::Count { min, max } => (format!("count: {min} to {max}"), Vec::new()),
                Kind::File => ("file".to_string(), Vec::new()),
                Kind::Material => (
                    "material".to_string(),
                    roughcontact::materials::library()
                        .iter()
                        .map(|m| m.name.clone())
                        .collect(),
                ),
                Kind::Choice(c) => (
                    "choice".to_string(),
                    c.values.iter().map(|v| v.name.to_string()).collect(),
                ),
            };
            let d = PyDict::new(py);
            d.set_item("python", k.spelled(FrontEnd::Python))?;
            d.set_item("cli", k.spelled(FrontEnd::Cli))?;
            d.set_item("toml", k.spelled(FrontEnd::Toml))?;
            d.set_item("kind", kind)?;
            d.set_item("help", k.help())?;
            d.set_item("choices", choices)?;
            Ok(d)
        })
        .collect()
}

/// The materials library: the `materials` command's result.
#[pyfunction]
fn _materials(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    to_python(py, &roughcontact::materials::report())
}

/// The JSON schemas of the registered commands' result types, by name (for the stubs).
#[pyfunction]
fn _schemas() -> PyResult<String> {
    let mut schemas = serde_json::Map::new();
    for o in roughcontact::registry::outputs() {
        let schema = serde_json::to_value((o.plain)())
            .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
        schemas.insert(o.type_name.to_string(), schema);
    }
    serde_json::to_string(&schemas).map_err(|e| PyRuntimeError::new_err(e.to_string()))
}

/// The registered commands (`roughcontact::registry`): one dict each with its `name`,
/// `help`, the Python functions that run it (`python`), its web path (`web`, or None) and
/// its result types (`outputs`). The package's tests hold its functions to it.
#[pyfunction]
fn _commands(py: Python<'_>) -> PyResult<Vec<Bound<'_, PyDict>>> {
    roughcontact::registry::COMMANDS
        .iter()
        .map(|e| {
            let d = PyDict::new(py);
            d.set_item("name", e.name)?;
            d.set_item("help", (e.help)().render(FrontEnd::Python))?;
            d.set_item("python", e.python.to_vec())?;
            d.set_item("web", e.web)?;
            d.set_item("cli_only", e.cli_only)?;
            let outputs: Vec<&str> = e.outputs.iter().map(|o| o.type_name).collect();
            d.set_item("outputs", outputs)?;
            Ok(d)
        })
        .collect()
}

/// The compiled part of the `roughcontact` package.
#[pymodule]
fn _roughcontact(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("ConvergenceError", m.py().get_type::<ConvergenceError>())?;
    m.add_function(wrap_pyfunction!(_hertz, m)?)?;
    m.add_function(wrap_pyfunction!(_calibrate, m)?)?;
    m.add_function(wrap_pyfunction!(_validate_calibration, m)?)?;
    m.add_function(wrap_pyfunction!(_gas, m)?)?;
    m.add_function(wrap_pyfunction!(_materials, m)?)?;
    m.add_function(wrap_pyfunction!(_solve, m)?)?;
    m.add_function(wrap_pyfunction!(_thermal, m)?)?;
    m.add_function(wrap_pyfunction!(_thermal_range, m)?)?;
    m.add_function(wrap_pyfunction!(_compare, m)?)?;
    m.add_function(wrap_pyfunction!(_solve_seconds, m)?)?;
    m.add_function(wrap_pyfunction!(_sweep, m)?)?;
    m.add_function(wrap_pyfunction!(_solve_batch, m)?)?;
    m.add_function(wrap_pyfunction!(_surface, m)?)?;
    m.add_function(wrap_pyfunction!(_uncertainty, m)?)?;
    m.add_function(wrap_pyfunction!(_deterministic, m)?)?;
    m.add_function(wrap_pyfunction!(_sobol_indices, m)?)?;
    m.add_function(wrap_pyfunction!(_max_pressure_ratio, m)?)?;
    m.add_function(wrap_pyfunction!(_macrocontact_radius_ratio, m)?)?;
    m.add_function(wrap_pyfunction!(_improved_max_pressure_ratio, m)?)?;
    m.add_function(wrap_pyfunction!(_improved_macrocontact_radius_ratio, m)?)?;
    m.add_function(wrap_pyfunction!(_params, m)?)?;
    m.add_function(wrap_pyfunction!(_schemas, m)?)?;
    m.add_function(wrap_pyfunction!(_commands, m)?)?;
    Ok(())
}
