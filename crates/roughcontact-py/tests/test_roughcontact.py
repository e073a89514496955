"""The Python package against the CLI, its arrays, its errors and its vectorised calls."""

import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import roughcontact as rc

REPO = pathlib.Path(__file__).resolve().parents[3]
BIN = pathlib.Path(os.environ.get("ROUGHCONTACT_BIN", REPO / "target" / "release" / "roughcontact"))

TABLE1 = dict(radius="25mm", load="50N", roughness="1.41um", slope=0.107, modulus="112.1GPa",
              vickers_c1="6.27GPa", vickers_c2=-0.15)


def cli(*args):
    assert BIN.exists(), f"build the binary first (cargo build --release): {BIN}"
    out = subprocess.run([str(BIN), *args, "--format", "json"], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def close(a, b, tol=1e-12):
    return abs(a - b) <= tol * max(abs(a), abs(b), 1e-300)


def test_table1_equals_the_cli_json():
    r = rc.solve(**TABLE1)
    j = cli("solve", str(REPO / "examples" / "table1.toml"))
    for key in ["max_pressure", "macrocontact_radius", "approach", "alpha", "tau", "load",
                "real_contact_area", "microcontact_count", "max_pressure_ratio", "macrocontact_radius_ratio",
                "residual", "load_error"]:
        assert close(getattr(r, key), j[key]), key
    assert r.iterations == j["iterations"]
    for key in ["contact_radius", "max_pressure", "approach"]:
        assert close(getattr(r.hertz, key), j["hertz"][key]), key
    for key in ["r", "pressure", "separation", "bulk_deformation", "microcontact_radius",
                "microcontact_density", "microhardness", "real_area_ratio"]:
        np.testing.assert_allclose(getattr(r.profile, key), np.array(j["profile"][key], dtype=float), rtol=1e-12, err_msg=key)
    # SI floats and unit strings are the same thing
    r2 = rc.solve(radius=0.025, load=50.0, roughness=1.41e-6, slope=0.107, modulus=112.1e9, vickers_c1=6.27e9, vickers_c2=-0.15)
    assert r2.max_pressure == r.max_pressure


def test_approx_and_thermal_equal_the_cli():
    a = rc.solve(model="approx", body_radius="12.5mm", **TABLE1)
    j = cli("solve", str(REPO / "examples" / "table1.toml"), "--model", "approx", "--body-radius", "12.5mm")
    for key in ["max_pressure", "macrocontact_radius", "gamma", "critical_load", "critical_load_eq29"]:
        assert close(getattr(a, key), j[key]), key
    assert a.regime == j["regime"] and a.approach is None
    for model in ["full", "approx"]:
        t = rc.thermal(model=model, conductivity="16.6W/mK", body_radius="12.5mm", **TABLE1)
        jt = cli("thermal", str(REPO / "examples" / "table1.toml"), "--conductivity", "16.6", "--body-radius", "12.5mm", "--model", model)
        for key in ["micro_resistance", "macro_resistance", "joint_resistance", "joint_conductance"]:
            assert close(getattr(t, key), jt[key]), (model, key)


def test_arrays_are_float64_of_the_right_length_and_dicts_complete():
    r = rc.solve(**TABLE1)
    n = len(r.profile.r)
    assert n > 100
    for key, arr in r.profile.to_dict().items():
        assert isinstance(arr, np.ndarray) and arr.dtype == np.float64 and arr.shape == (n,), key
    d = r.to_dict()
    for key in ["max_pressure", "macrocontact_radius", "approach", "alpha", "tau", "hertz", "profile", "iterations", "residual"]:
        assert key in d
    assert d["hertz"]["max_pressure"] == r.hertz.max_pressure
    h, alpha, tau = rc.hertz(radius="25mm", load="50N", modulus="112.1GPa")
    assert alpha is None and abs(h.contact_radius / 0.2030e-3 - 1) < 2.5e-4 and abs(tau / 123.16 - 1) < 5e-5


def test_elastic_model():
    r = rc.solve(asperity_model="elastic", radius="10mm", load="50N", roughness="1um", modulus="112GPa",
                 summit_radius="20um", summit_density="2000/mm^2")
    assert r.asperity_model == "elastic" and abs(r.greenwood_tripp_mu / 3.373096 - 1) < 1e-5
    assert np.isnan(r.profile.microhardness).all()


@pytest.mark.parametrize("kwargs, needle", [
    (dict(TABLE1, radius=-1.0), "radius = -1"),
    (dict(TABLE1, load=0.0), "load = 0"),
    (dict(TABLE1, roughness="1.41furlong"), "unknown unit"),
    (dict(TABLE1, load="5mm"), "unit of a length"),
    (dict(TABLE1, hardness="3GPa"), "hardness given twice"),
    ({k: v for k, v in TABLE1.items() if k != "vickers_c2"}, "vickers_c2 is missing"),
    ({k: v for k, v in TABLE1.items() if k not in ("vickers_c1", "vickers_c2")}, "hardness is missing"),
    (dict(TABLE1, modulus1="200GPa", poisson1=0.3), "modulus given both"),
    (dict(TABLE1, vickers_c2=0.5), "vickers_c2 = 0.5"),
    (dict(TABLE1, body_radius=-1e-3), "body_radius"),
    (dict(TABLE1, summit_radius="20um"), "belong to the elastic model"),
])
def test_invalid_input_raises_value_error(kwargs, needle):
    with pytest.raises(ValueError, match=None) as e:
        rc.solve(**kwargs)
    assert needle in str(e.value), str(e.value)


def test_other_errors():
    with pytest.raises(TypeError, match="unexpected keyword"):
        rc.solve(radious="25mm", **{k: v for k, v in TABLE1.items() if k != "radius"})
    with pytest.raises(ValueError, match="model"):
        rc.solve(model="magic", **TABLE1)
    with pytest.raises(ValueError, match="asperity_model"):
        rc.solve(asperity_model="viscous", **TABLE1)
    with pytest.raises(ValueError, match="grid_points"):
        rc.solve(grid_points=2, **TABLE1)
    with pytest.raises(ValueError, match="conductivity is missing"):
        rc.thermal(**TABLE1)
    # Non-convergence is a ConvergenceError, a RuntimeError, never numbers.
    assert issubclass(rc.ConvergenceError, RuntimeError)
    with pytest.raises(rc.ConvergenceError, match="did not converge"):
        rc.solve(max_iterations=1, radius="25mm", load="50N", roughness="0.01um", modulus="112GPa", hardness="3GPa")
    with pytest.raises(rc.ConvergenceError, match="cannot carry this load"):
        rc.solve(radius="1mm", load="1e6N", modulus="112.1GPa", roughness="1um", slope=0.1, vickers_c1="1GPa", vickers_c2=-0.3)
    with pytest.raises(ValueError):
        rc.sweep([-1.0], 100, 30)


def test_vectorised_calls_equal_loops_of_scalar_calls():
    alpha = np.array([0.05, 0.5, 5.0, 50.0])
    tau = np.array([[100.0], [5000.0]])
    out = rc.sweep(alpha, tau, 30.0)
    assert out["max_pressure_ratio"].shape == (2, 4) and out["max_pressure_ratio"].dtype == np.float64
    assert all(e is None for e in out["errors"])
    for i in range(2):
        for j in range(4):
            one = rc.sweep(alpha[j], tau[i, 0], 30.0)
            assert one["max_pressure_ratio"] == out["max_pressure_ratio"][i, j]
            assert one["macrocontact_radius_ratio"] == out["macrocontact_radius_ratio"][i, j]
    p = rc.max_pressure_ratio(alpha, tau)
    assert p.shape == (2, 4)
    for i in range(2):
        for j in range(4):
            assert p[i, j] == rc.max_pressure_ratio(float(alpha[j]), float(tau[i, 0]))
    assert isinstance(rc.max_pressure_ratio(0.8556, 123.16), float)
    assert abs(rc.max_pressure_ratio(0.855556, 123.164) - 0.55038) < 1e-5
    a26 = rc.macrocontact_radius_ratio(alpha, 123.0)
    a25 = rc.macrocontact_radius_ratio(alpha, 123.0, correlation="eq25")
    assert a26.shape == a25.shape == (4,) and not np.allclose(a25, a26)
    ip = rc.improved_max_pressure_ratio(alpha, 10.0)
    assert ((ip > 0) & (ip <= 1.0)).all()
    # the improved correlation agrees with the full model (README: under 5 %)
    eta = out["hardness_to_hertz_pressure"]
    assert np.allclose(rc.improved_max_pressure_ratio(alpha, eta), out["max_pressure_ratio"], rtol=0.05)
