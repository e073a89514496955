//! Between Python and the library: keywords into a case (through the parameter table),
//! results into dicts with their summary, the library's errors as Python exceptions.

use std::sync::OnceLock;

use numpy::PyArray1;
use pyo3::create_exception;
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString};
use serde::Serialize;

use roughcontact::case::{CaseSpec, Input, Origin};
use roughcontact::params::{Command, FrontEnd, Key, Kind};
use roughcontact::summary::{Section, Summarise};
use roughcontact::{ParamError, SolveError, Solver};

create_exception!(
    _roughcontact,
    ConvergenceError,
    PyRuntimeError,
    "The solver did not converge, or the model cannot carry the load (the message says which, with iterations and residual)."
);

/// A library parameter error as a Python exception: `TypeError` for a value of the wrong
/// type or an unknown keyword, `ValueError` otherwise.
pub(crate) fn param_error(e: ParamError) -> PyErr {
    let message = e.render(FrontEnd::Python);
    match e {
        ParamError::Unknown { .. } => PyTypeError::new_err(message),
        _ => PyValueError::new_err(message),
    }
}

pub(crate) fn solve_error(e: SolveError) -> PyErr {
    match e {
        SolveError::Param(p) => param_error(p),
        other => ConvergenceError::new_err(other.render(FrontEnd::Python)),
    }
}

/// Reads one Python value for `key`.
pub(crate) fn input_of<'a>(
    key: Key,
    v: &'a Bound<'_, PyAny>,
    text: &'a mut String,
) -> PyResult<Input<'a>> {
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
pub(crate) fn case_from(
    command: Command,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<CaseSpec> {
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

pub(crate) fn default_solver() -> &'static Solver {
    static SOLVER: OnceLock<Solver> = OnceLock::new();
    SOLVER.get_or_init(Solver::default)
}

/// Numeric columns, each row's error (none where solved) and the warnings of the whole.
pub(crate) type Columns<'py> = (Bound<'py, PyDict>, Vec<Option<String>>, Vec<String>);

/// A serialised value as Python objects: objects as dicts, arrays of numbers (null, which
/// is how JSON writes NaN, as NaN)
/// as numpy float64 arrays built in one piece, other arrays as lists.
pub(crate) fn value_to_python<'py>(
    py: Python<'py>,
    v: &serde_json::Value,
) -> PyResult<Bound<'py, PyAny>> {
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

pub(crate) fn to_python<'py, T: Serialize>(
    py: Python<'py>,
    value: &T,
) -> PyResult<Bound<'py, PyAny>> {
    let v = serde_json::to_value(value).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    value_to_python(py, &v)
}

/// A result with its summary, as the Python wrapper takes it: `(the result as a dict, the
/// summary's text, its sections as data)`; a section is `{"title", "rows": [(label,
/// value)]}` (a table), `{"header", "rows": [[cells]]}` (a column table) or `{"text"}`.
pub(crate) fn with_summary<'py, R: Serialize + Summarise>(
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
pub(crate) fn command<'py, R: Serialize + Send + Summarise>(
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

/// The text of the file `path` (the `path` argument) as the CLI reads it: a regular file (a
/// FIFO or a device is refused, not read) of at most `limit` bytes. Errors name the
/// argument and the path: a file that is not text or too large is a ValueError, a
/// missing one a FileNotFoundError, others an OSError.
pub(crate) fn read_file(path: &std::path::Path, limit: u64) -> PyResult<String> {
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
