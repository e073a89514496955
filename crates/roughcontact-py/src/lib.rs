//! Python bindings of `roughcontact`: keyword arguments in, result objects out. No physics
//! here: every computation is a call into the library.

use std::sync::OnceLock;
use std::time::Instant;

use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::create_exception;
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString};

use roughcontact::case::{self, Asperities, CaseSpec};
use roughcontact::correlations::{self, improved, ApproxSolution, RadiusCorrelation};
use roughcontact::solver::{Solution, Solver, SolverConfig};
use roughcontact::sweep::{self, DimensionlessCase};
use roughcontact::thermal::{self as thermal_model, ConductanceLaw, ThermalResistance};
use roughcontact::{nondim, HertzContact, ParamError, SolveError};

create_exception!(
    _roughcontact,
    ConvergenceError,
    PyRuntimeError,
    "The solver did not converge, or the model cannot carry the load (the message says which, with iterations and residual)."
);

fn value_error(e: ParamError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

fn solve_error(e: SolveError) -> PyErr {
    match e {
        SolveError::Param(p) => value_error(p),
        other => ConvergenceError::new_err(other.to_string()),
    }
}

/// Python keyword -> case key: `modulus1` -> `body1.modulus`, others as they are.
fn case_key(name: &str) -> Option<String> {
    if let Some(field) = name.strip_suffix(['1', '2']) {
        if [
            "modulus",
            "poisson",
            "radius",
            "roughness",
            "slope",
            "conductivity",
        ]
        .contains(&field)
        {
            return Some(format!("body{}.{field}", &name[name.len() - 1..]));
        }
    }
    case::quantity_of(name).map(|_| name.to_string())
}

/// Reads the case keywords of `kwargs` (floats in SI, or strings with units).
fn spec_from(kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<CaseSpec> {
    let mut spec = CaseSpec::default();
    let Some(kwargs) = kwargs else {
        return Ok(spec);
    };
    for (k, v) in kwargs.iter() {
        let name: String = k.extract()?;
        let key = case_key(&name).ok_or_else(|| {
            PyTypeError::new_err(format!(
                "unexpected keyword argument '{name}'; case parameters: {}",
                case::KEYS
                    .iter()
                    .map(|(k, _)| k.replace("body1.", "").replace("body2.", ""))
                    .collect::<std::collections::BTreeSet<_>>()
                    .into_iter()
                    .collect::<Vec<_>>()
                    .join(", ")
            ))
        })?;
        if v.is_none() {
            continue;
        }
        let value = if let Ok(s) = v.cast::<PyString>() {
            case::parse_value(&key, &s.to_cow()?)
                .map_err(|e| PyValueError::new_err(format!("{name}: {e}")))?
        } else {
            v.extract::<f64>().map_err(|_| {
                PyTypeError::new_err(format!(
                    "{name}: expected a number (SI) or a string with a unit"
                ))
            })?
        };
        spec.set(&key, value).map_err(value_error)?;
    }
    Ok(spec)
}

fn default_solver() -> &'static Solver {
    static SOLVER: OnceLock<Solver> = OnceLock::new();
    SOLVER.get_or_init(Solver::default)
}

fn solver_with(
    grid_points: Option<usize>,
    max_iterations: Option<usize>,
    tolerance: Option<f64>,
) -> PyResult<Option<Solver>> {
    if grid_points.is_none() && max_iterations.is_none() && tolerance.is_none() {
        return Ok(None);
    }
    let mut c = SolverConfig::default();
    if let Some(n) = grid_points {
        c = c.grid_points(n).map_err(value_error)?;
    }
    if let Some(n) = max_iterations {
        c = c.max_iterations(n).map_err(value_error)?;
    }
    if let Some(t) = tolerance {
        c = c.tolerance(t).map_err(value_error)?;
    }
    Ok(Some(Solver::new(c)))
}

fn array<'py>(py: Python<'py>, v: Vec<f64>) -> Py<PyArray1<f64>> {
    // The Vec is moved into the array: no copy, no per-element loop.
    PyArray1::from_vec(py, v).unbind()
}

/// Hertz contact: `contact_radius` (m), `max_pressure` (Pa), `approach` (m).
#[pyclass(frozen, get_all, module = "roughcontact")]
#[derive(Clone)]
pub struct Hertz {
    contact_radius: f64,
    max_pressure: f64,
    approach: f64,
}

#[pymethods]
impl Hertz {
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("contact_radius", self.contact_radius)?;
        d.set_item("max_pressure", self.max_pressure)?;
        d.set_item("approach", self.approach)?;
        Ok(d)
    }
    fn __repr__(&self) -> String {
        format!(
            "Hertz(contact_radius={:e} m, max_pressure={:e} Pa, approach={:e} m)",
            self.contact_radius, self.max_pressure, self.approach
        )
    }
}

impl From<HertzContact> for Hertz {
    fn from(h: HertzContact) -> Self {
        Self {
            contact_radius: h.contact_radius,
            max_pressure: h.max_pressure,
            approach: h.approach,
        }
    }
}

/// Radial profiles (numpy float64 arrays of equal length, SI units).
#[pyclass(frozen, get_all, module = "roughcontact")]
pub struct Profile {
    r: Py<PyArray1<f64>>,
    pressure: Py<PyArray1<f64>>,
    separation: Option<Py<PyArray1<f64>>>,
    bulk_deformation: Option<Py<PyArray1<f64>>>,
    microcontact_radius: Option<Py<PyArray1<f64>>>,
    microcontact_density: Option<Py<PyArray1<f64>>>,
    microhardness: Option<Py<PyArray1<f64>>>,
    real_area_ratio: Option<Py<PyArray1<f64>>>,
}

#[pymethods]
impl Profile {
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("r", self.r.bind(py))?;
        d.set_item("pressure", self.pressure.bind(py))?;
        for (k, v) in [
            ("separation", &self.separation),
            ("bulk_deformation", &self.bulk_deformation),
            ("microcontact_radius", &self.microcontact_radius),
            ("microcontact_density", &self.microcontact_density),
            ("microhardness", &self.microhardness),
            ("real_area_ratio", &self.real_area_ratio),
        ] {
            if let Some(a) = v {
                d.set_item(k, a.bind(py))?;
            }
        }
        Ok(d)
    }
}

/// Result of `solve`: attribute names as the CLI's JSON keys.
#[pyclass(frozen, get_all, module = "roughcontact", name = "Result")]
pub struct Result_ {
    model: String,
    asperity_model: Option<String>,
    max_pressure: f64,
    macrocontact_radius: f64,
    approach: Option<f64>,
    load: f64,
    alpha: f64,
    tau: f64,
    hertz: Py<Hertz>,
    max_pressure_ratio: f64,
    macrocontact_radius_ratio: f64,
    real_contact_area: Option<f64>,
    microcontact_count: Option<f64>,
    iterations: Option<usize>,
    residual: Option<f64>,
    load_error: Option<f64>,
    gamma: Option<f64>,
    critical_load: Option<f64>,
    critical_load_eq29: Option<f64>,
    regime: Option<String>,
    greenwood_tripp_mu: Option<f64>,
    notes: Vec<String>,
    warnings: Vec<String>,
    profile: Py<Profile>,
}

const SCALARS: [&str; 19] = [
    "max_pressure",
    "macrocontact_radius",
    "approach",
    "load",
    "alpha",
    "tau",
    "max_pressure_ratio",
    "macrocontact_radius_ratio",
    "real_contact_area",
    "microcontact_count",
    "iterations",
    "residual",
    "load_error",
    "gamma",
    "critical_load",
    "critical_load_eq29",
    "regime",
    "greenwood_tripp_mu",
    "model",
];

#[pymethods]
impl Result_ {
    /// The result as a dict (keys as the CLI's JSON; profiles as numpy arrays).
    fn to_dict<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyDict>> {
        let py = slf.py();
        let d = PyDict::new(py);
        for k in SCALARS {
            d.set_item(k, slf.getattr(k)?)?;
        }
        let me = slf.get();
        d.set_item("asperity_model", me.asperity_model.clone())?;
        d.set_item("hertz", me.hertz.bind(py).get().to_dict(py)?)?;
        d.set_item("notes", PyList::new(py, &me.notes)?)?;
        d.set_item("warnings", PyList::new(py, &me.warnings)?)?;
        d.set_item("profile", me.profile.bind(py).get().to_dict(py)?)?;
        Ok(d)
    }
    fn __repr__(&self) -> String {
        format!(
            "Result(model={}, max_pressure={:e} Pa, macrocontact_radius={:e} m, alpha={:.4}, tau={:.4})",
            self.model, self.max_pressure, self.macrocontact_radius, self.alpha, self.tau
        )
    }
}

fn full_result(
    py: Python<'_>,
    s: Solution,
    asperity: &str,
    mu: Option<f64>,
    warnings: Vec<String>,
) -> PyResult<Result_> {
    let p = s.profile;
    let profile = Profile {
        r: array(py, p.r),
        pressure: array(py, p.pressure),
        separation: Some(array(py, p.separation)),
        bulk_deformation: Some(array(py, p.bulk_deformation)),
        microcontact_radius: Some(array(py, p.microcontact_radius)),
        microcontact_density: Some(array(py, p.microcontact_density)),
        microhardness: Some(array(py, p.microhardness)),
        real_area_ratio: Some(array(py, p.real_area_ratio)),
    };
    Ok(Result_ {
        model: "full".into(),
        asperity_model: Some(asperity.into()),
        max_pressure: s.max_pressure,
        macrocontact_radius: s.macrocontact_radius,
        approach: Some(s.approach),
        load: s.load,
        alpha: s.alpha,
        tau: s.tau,
        hertz: Py::new(py, Hertz::from(s.hertz))?,
        max_pressure_ratio: s.max_pressure_ratio,
        macrocontact_radius_ratio: s.macrocontact_radius_ratio,
        real_contact_area: Some(s.real_contact_area),
        microcontact_count: s.microcontact_count,
        iterations: Some(s.convergence.iterations),
        residual: Some(s.convergence.residual),
        load_error: Some(s.convergence.load_error),
        gamma: None,
        critical_load: None,
        critical_load_eq29: None,
        regime: None,
        greenwood_tripp_mu: mu,
        notes: s.notes,
        warnings,
        profile: Py::new(py, profile)?,
    })
}

fn approx_result(py: Python<'_>, s: ApproxSolution, load: f64) -> PyResult<Result_> {
    let regime = match s.regime {
        correlations::Regime::HalfSpace => "half_space",
        correlations::Regime::BelowCriticalLoad => "below_critical_load",
        correlations::Regime::ElasticCompression => "elastic_compression",
    };
    let profile = Profile {
        r: array(py, s.profile.r),
        pressure: array(py, s.profile.pressure),
        separation: None,
        bulk_deformation: None,
        microcontact_radius: None,
        microcontact_density: None,
        microhardness: None,
        real_area_ratio: None,
    };
    Ok(Result_ {
        model: "approx".into(),
        asperity_model: None,
        max_pressure: s.max_pressure,
        macrocontact_radius: s.macrocontact_radius,
        approach: None,
        load,
        alpha: s.alpha,
        tau: s.tau,
        hertz: Py::new(py, Hertz::from(s.hertz))?,
        max_pressure_ratio: s.max_pressure_ratio,
        macrocontact_radius_ratio: s.macrocontact_radius_ratio,
        real_contact_area: None,
        microcontact_count: None,
        iterations: None,
        residual: None,
        load_error: None,
        gamma: Some(s.gamma),
        critical_load: s.critical_load,
        critical_load_eq29: s.critical_load_eq29,
        regime: Some(regime.into()),
        greenwood_tripp_mu: None,
        notes: Vec::new(),
        warnings: s.warnings,
        profile: Py::new(py, profile)?,
    })
}

fn asperities(name: &str) -> PyResult<Asperities> {
    match name {
        "plastic" => Ok(Asperities::Plastic),
        "elastic" => Ok(Asperities::Elastic),
        other => Err(PyValueError::new_err(format!(
            "asperity_model = {other:?}: must be 'plastic' or 'elastic'"
        ))),
    }
}

fn radius_correlation_of(name: &str) -> PyResult<RadiusCorrelation> {
    match name {
        "eq26" => Ok(RadiusCorrelation::Eq26),
        "eq25" => Ok(RadiusCorrelation::Eq25),
        other => Err(PyValueError::new_err(format!(
            "radius_correlation = {other:?}: must be 'eq26' or 'eq25'"
        ))),
    }
}

fn improved_flag(name: &str) -> PyResult<bool> {
    match name {
        "paper" => Ok(false),
        "improved" => Ok(true),
        other => Err(PyValueError::new_err(format!(
            "correlation = {other:?}: must be 'paper' or 'improved'"
        ))),
    }
}

/// Smooth (Hertz) contact, Eq. (16) of the paper.
///
/// Returns ``(hertz, alpha, tau)``: ``hertz.contact_radius`` (m), ``hertz.max_pressure``
/// (Pa), ``hertz.approach`` (m); ``alpha`` (Eq. 22, ``None`` without a roughness) and
/// ``tau`` (Eq. 23).
#[pyfunction]
#[pyo3(signature = (**kwargs))]
fn hertz(kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<(Hertz, Option<f64>, f64)> {
    let spec = spec_from(kwargs)?;
    let contact = spec.contact(false).map_err(value_error)?;
    spec.microhardness().map_err(value_error)?;
    let h = HertzContact::new(
        contact.modulus(),
        contact.radius(),
        spec.load().map_err(value_error)?,
    )
    .map_err(value_error)?;
    let alpha = spec.roughness_given().then(|| {
        nondim::roughness_parameter(contact.roughness(), contact.radius(), h.contact_radius)
    });
    Ok((
        h.into(),
        alpha,
        nondim::geometric_parameter(contact.radius(), h.contact_radius),
    ))
}

/// Solve one rough sphere-flat case.
///
/// ``model``: ``"full"`` (the numerical model, Eqs. 6-15) or ``"approx"`` (correlations,
/// Eqs. 17-32). ``asperity_model``: ``"plastic"`` (the paper's; needs the microhardness)
/// or ``"elastic"`` (Greenwood-Tripp; needs ``summit_radius`` and ``summit_density``).
/// ``radius_correlation`` ``"eq26"`` or ``"eq25"`` and ``correlation`` ``"paper"`` or
/// ``"improved"`` select the approximate model's correlations; ``grid_points``,
/// ``max_iterations``, ``tolerance`` the full model's numerics. The case parameters are
/// keywords (floats in SI or strings with units, see the package docstring).
///
/// Returns a :class:`Result` with attributes named as the CLI's JSON keys:
/// ``max_pressure`` (Pa), ``macrocontact_radius`` (m), ``approach`` (m, full model),
/// ``load`` (N, integrated), ``alpha``, ``tau``, ``hertz``, ``real_contact_area`` (m^2),
/// ``microcontact_count``, ``iterations``, ``residual``, ``notes``, ``warnings`` and
/// ``profile`` (numpy float64 arrays ``r`` (m), ``pressure`` (Pa), ``separation`` (m),
/// ``bulk_deformation`` (m), ``microcontact_radius`` (m), ``microcontact_density``
/// (1/m^2), ``microhardness`` (Pa), ``real_area_ratio``); ``to_dict()`` gives all of it.
/// Releases the GIL while solving. Raises ``ValueError`` for invalid input and
/// ``ConvergenceError`` when the solver does not converge.
#[pyfunction]
#[pyo3(signature = (model = "full", asperity_model = "plastic", radius_correlation = "eq26", correlation = "paper", grid_points = None, max_iterations = None, tolerance = None, **kwargs))]
#[allow(clippy::too_many_arguments)]
fn solve(
    py: Python<'_>,
    model: &str,
    asperity_model: &str,
    radius_correlation: &str,
    correlation: &str,
    grid_points: Option<usize>,
    max_iterations: Option<usize>,
    tolerance: Option<f64>,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<Result_> {
    let spec = spec_from(kwargs)?;
    match model {
        "full" => {
            let problem = spec
                .problem(asperities(asperity_model)?)
                .map_err(value_error)?;
            let own = solver_with(grid_points, max_iterations, tolerance)?;
            let solver = own.as_ref().unwrap_or_else(|| default_solver());
            let s = py.detach(|| solver.solve(&problem)).map_err(solve_error)?;
            let mut warnings = Vec::new();
            if let Some(b) = spec.body_radius().map_err(value_error)? {
                if s.macrocontact_radius > b {
                    warnings.push("the macrocontact radius exceeds the body radius: the half-space model is outside its range; use model='approx' (Eq. 27)".to_string());
                }
            }
            full_result(
                py,
                s,
                asperity_model,
                problem.greenwood_tripp_mu(),
                warnings,
            )
        }
        "approx" => {
            if asperities(asperity_model)? == Asperities::Elastic {
                return Err(PyValueError::new_err(
                    "the approximate model's correlations are for plastic asperities",
                ));
            }
            let options = spec
                .approx_options(
                    radius_correlation_of(radius_correlation)?,
                    improved_flag(correlation)?,
                )
                .map_err(value_error)?;
            let s = spec.approximate(&options).map_err(value_error)?;
            approx_result(py, s, spec.load().map_err(value_error)?)
        }
        other => Err(PyValueError::new_err(format!(
            "model = {other:?}: must be 'full' or 'approx'"
        ))),
    }
}

/// Solve time of the library alone (s), for the binding-overhead benchmark.
#[pyfunction]
#[pyo3(signature = (**kwargs))]
fn _solve_seconds(py: Python<'_>, kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<f64> {
    let spec = spec_from(kwargs)?;
    let problem = spec.problem(Asperities::Plastic).map_err(value_error)?;
    let t = Instant::now();
    py.detach(|| default_solver().solve(&problem))
        .map_err(solve_error)?;
    Ok(t.elapsed().as_secs_f64())
}

/// Thermal joint resistance: `(micro, macro, joint)` resistances (K/W) and details.
#[pyclass(frozen, get_all, module = "roughcontact")]
pub struct Thermal {
    micro_resistance: f64,
    macro_resistance: f64,
    joint_resistance: f64,
    conductivity: f64,
    macrocontact_radius: f64,
    body_radius: Option<f64>,
    conductance_area: f64,
    joint_conductance: f64,
    micro_conductance: f64,
    macro_conductance: f64,
    model: String,
    mechanics: Py<Result_>,
}

#[pymethods]
impl Thermal {
    fn to_dict<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(slf.py());
        for k in [
            "micro_resistance",
            "macro_resistance",
            "joint_resistance",
            "conductivity",
            "macrocontact_radius",
            "body_radius",
            "conductance_area",
            "joint_conductance",
            "micro_conductance",
            "macro_conductance",
            "model",
        ] {
            d.set_item(k, slf.getattr(k)?)?;
        }
        d.set_item(
            "mechanics",
            Result_::to_dict(slf.get().mechanics.bind(slf.py()))?,
        )?;
        Ok(d)
    }
}

fn thermal_of(
    py: Python<'_>,
    r: ThermalResistance,
    model: &str,
    mechanics: Result_,
) -> PyResult<Thermal> {
    Ok(Thermal {
        micro_resistance: r.micro_resistance,
        macro_resistance: r.macro_resistance,
        joint_resistance: r.joint_resistance,
        conductivity: r.conductivity,
        macrocontact_radius: r.macrocontact_radius,
        body_radius: r.body_radius,
        conductance_area: r.conductance_area,
        joint_conductance: r.joint_conductance,
        micro_conductance: r.micro_conductance,
        macro_conductance: r.macro_conductance,
        model: model.into(),
        mechanics: Py::new(py, mechanics)?,
    })
}

/// Thermal joint resistance in a vacuum, R_j = R_s + R_L (K/W).
///
/// Needs ``conductivity`` (k_s, W/(m K)) or ``conductivity1`` and ``conductivity2``;
/// ``body_radius`` is the flux-tube radius b_L (m). ``model="approx"`` is the thesis'
/// compact model; ``"full"`` integrates the CMY conductance (``conductance_law``
/// ``"correlation"`` or ``"exact"``) over the full model's profiles. Returns a
/// :class:`Thermal` (``micro_resistance``, ``macro_resistance``, ``joint_resistance``,
/// conductances in W/(m^2 K) on ``conductance_area`` (m^2), and ``mechanics``).
#[pyfunction]
#[pyo3(signature = (model = "full", conductance_law = "correlation", radius_correlation = "eq26", correlation = "paper", **kwargs))]
fn thermal(
    py: Python<'_>,
    model: &str,
    conductance_law: &str,
    radius_correlation: &str,
    correlation: &str,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<Thermal> {
    let spec = spec_from(kwargs)?;
    let k_s = spec.effective_conductivity().map_err(value_error)?;
    let b = spec.body_radius().map_err(value_error)?;
    let contact = spec.contact(true).map_err(value_error)?;
    let load = spec.load().map_err(value_error)?;
    let hardness = spec.required_microhardness().map_err(value_error)?;
    match model {
        "approx" => {
            let options = spec
                .approx_options(
                    radius_correlation_of(radius_correlation)?,
                    improved_flag(correlation)?,
                )
                .map_err(value_error)?;
            let a = spec.approximate(&options).map_err(value_error)?;
            let r = thermal_model::compact_from(&a, &contact, load, &hardness, k_s)
                .map_err(value_error)?;
            let mech = approx_result(py, a, load)?;
            thermal_of(py, r, "approx", mech)
        }
        "full" => {
            let law = match conductance_law {
                "correlation" => ConductanceLaw::Correlation,
                "exact" => ConductanceLaw::Exact,
                other => {
                    return Err(PyValueError::new_err(format!(
                        "conductance_law = {other:?}: must be 'correlation' or 'exact'"
                    )))
                }
            };
            let problem = spec.problem(Asperities::Plastic).map_err(value_error)?;
            let s = py
                .detach(|| default_solver().solve(&problem))
                .map_err(solve_error)?;
            let r = thermal_model::full(&s, &contact, k_s, b, law).map_err(value_error)?;
            thermal_of(
                py,
                r,
                "full",
                full_result(py, s, "plastic", None, Vec::new())?,
            )
        }
        other => Err(PyValueError::new_err(format!(
            "model = {other:?}: must be 'full' or 'approx'"
        ))),
    }
}

/// Full-model sweep over flat arrays of (alpha, tau, E'/H_mic), in parallel without the GIL.
/// Returns a dict of numpy arrays (NaN where a case failed) and the list of error messages.
#[pyfunction]
fn _sweep<'py>(
    py: Python<'py>,
    alpha: PyReadonlyArray1<'py, f64>,
    tau: PyReadonlyArray1<'py, f64>,
    modulus_to_hardness: PyReadonlyArray1<'py, f64>,
) -> PyResult<(Bound<'py, PyDict>, Vec<Option<String>>)> {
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
        .map_err(value_error)?;
    let results = py.detach(|| sweep::run_collect(default_solver(), &problems));
    let n = results.len();
    let mut cols: Vec<(&str, Vec<f64>)> = [
        "max_pressure_ratio",
        "macrocontact_radius_ratio",
        "gamma",
        "iterations",
        "eq24_max_pressure_ratio",
        "eq26_macrocontact_radius_ratio",
        "eq25_macrocontact_radius_ratio",
        "improved_max_pressure_ratio",
        "improved_macrocontact_radius_ratio",
        "hardness_to_hertz_pressure",
    ]
    .iter()
    .map(|k| (*k, Vec::with_capacity(n)))
    .collect();
    let mut errors = Vec::with_capacity(n);
    for r in &results {
        let values = match r {
            Ok(r) => {
                errors.push(None);
                [
                    r.max_pressure_ratio,
                    r.macrocontact_radius_ratio,
                    r.gamma,
                    r.iterations as f64,
                    r.eq24_max_pressure_ratio,
                    r.eq26_macrocontact_radius_ratio,
                    r.eq25_macrocontact_radius_ratio,
                    r.improved_max_pressure_ratio,
                    r.improved_macrocontact_radius_ratio,
                    r.hardness_to_hertz_pressure,
                ]
            }
            Err(e) => {
                errors.push(Some(e.to_string()));
                [f64::NAN; 10]
            }
        };
        for (c, v) in cols.iter_mut().zip(values) {
            c.1.push(v);
        }
    }
    let d = PyDict::new(py);
    for (k, v) in cols {
        d.set_item(k, PyArray1::from_vec(py, v))?;
    }
    Ok((d, errors))
}

/// Element-wise correlation over flat arrays: `which` names the function.
#[pyfunction]
fn _correlation<'py>(
    py: Python<'py>,
    which: &str,
    x: PyReadonlyArray1<'py, f64>,
    y: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let (x, y) = (x.as_slice()?, y.as_slice()?);
    if x.len() != y.len() {
        return Err(PyValueError::new_err("arguments must have the same length"));
    }
    let f: fn(f64, f64) -> f64 = match which {
        "eq24" => correlations::max_pressure_ratio,
        "eq26" => correlations::macrocontact_radius_ratio,
        "eq25" => |a, t| RadiusCorrelation::Eq25.radius_ratio(a, t),
        "improved_p" => improved::max_pressure_ratio,
        "improved_a" => improved::macrocontact_radius_ratio,
        other => {
            return Err(PyValueError::new_err(format!(
                "unknown correlation {other:?}"
            )))
        }
    };
    let out: Vec<f64> = py.detach(|| x.iter().zip(y).map(|(a, b)| f(*a, *b)).collect());
    Ok(PyArray1::from_vec(py, out))
}

/// The compiled part of the `roughcontact` package.
#[pymodule]
fn _roughcontact(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Hertz>()?;
    m.add_class::<Profile>()?;
    m.add_class::<Result_>()?;
    m.add_class::<Thermal>()?;
    m.add("ConvergenceError", m.py().get_type::<ConvergenceError>())?;
    m.add_function(wrap_pyfunction!(hertz, m)?)?;
    m.add_function(wrap_pyfunction!(solve, m)?)?;
    m.add_function(wrap_pyfunction!(thermal, m)?)?;
    m.add_function(wrap_pyfunction!(_solve_seconds, m)?)?;
    m.add_function(wrap_pyfunction!(_sweep, m)?)?;
    m.add_function(wrap_pyfunction!(_correlation, m)?)?;
    Ok(())
}
