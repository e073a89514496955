//! What the package knows about itself: the parameter table, the materials, the result
//! schemas and the registry's commands.

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::*;
use roughcontact::params::{Command, FrontEnd, Kind};

/// The parameter table for a command (`hertz`, `solve`, `thermal`, `compare`): one dict per
/// key with its spellings (`python`, `cli`, `toml`), `kind` (`quantity: ...`, `curvature`,
/// `count: ...` or `choice`), `help` and `choices` (for the docstrings, the stubs and the
/// tests).
#[pyfunction]
pub(crate) fn _params<'py>(py: Python<'py>, command: &str) -> PyResult<Vec<Bound<'py, PyDict>>> {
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
pub(crate) fn _materials(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    to_python(py, &roughcontact::materials::report())
}

/// The JSON schemas of the registered commands' result types, by name (for the stubs).
#[pyfunction]
pub(crate) fn _schemas() -> PyResult<String> {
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
pub(crate) fn _commands(py: Python<'_>) -> PyResult<Vec<Bound<'_, PyDict>>> {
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
