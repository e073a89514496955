"""The Python package against the CLI, its arrays, its errors and its vectorised calls."""

import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import roughcontact as rc
from roughcontact import _roughcontact

REPO = pathlib.Path(__file__).resolve().parents[3]
BIN = pathlib.Path(os.environ.get("ROUGHCONTACT_BIN", REPO / "target" / "release" / "roughcontact"))

TABLE1 = dict(radius="25mm", load="50N", roughness="1.41um", slope=0.107, modulus="112.1GPa",
              vickers_c1="6.27GPa", vickers_c2=-0.15)


def unversioned(document):
    """The CLI's JSON document without its schema_version (the first key), which a Python
    result does not repeat: the rest is the result's to_dict()."""
    keys = list(document)
    # 3: roughcontact_core::SCHEMA_VERSION (raised when the validations' statistics took
    # one shape and the thermal result its own notes)
    assert keys[0] == "schema_version" and document["schema_version"] == 3, keys[:2]
    return {k: v for k, v in document.items() if k != "schema_version"}


def cli(*args):
    assert BIN.exists(), f"build the binary first (cargo build --release): {BIN}"
    out = subprocess.run([str(BIN), *args, "--format", "json"], check=True, capture_output=True, text=True)
    return unversioned(json.loads(out.stdout))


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
    assert n == r.convergence.grid_points + 1 and n > 50  # rings to the accuracy target, plus r = 0
    for key, arr in r.profile.to_dict().items():
        assert isinstance(arr, np.ndarray) and arr.dtype == np.float64 and arr.shape == (n,), key
    d = r.to_dict()
    for key in ["max_pressure", "macrocontact_radius", "approach", "alpha", "tau", "hertz", "profile", "iterations", "residual"]:
        assert key in d
    assert d["hertz"]["max_pressure"] == r.hertz.max_pressure
    h = rc.hertz(radius="25mm", load="50N", modulus="112.1GPa")
    assert h.alpha is None and abs(h.hertz.contact_radius / 0.2030e-3 - 1) < 2.5e-4 and abs(h.tau / 123.16 - 1) < 5e-5


def test_elastic_model():
    r = rc.solve(asperity_model="elastic", radius="10mm", load="50N", roughness="1um", modulus="112GPa",
                 summit_radius="20um", summit_density="2000/mm^2")
    assert r.asperity_model == "elastic" and abs(r.greenwood_tripp.mu / 3.373096 - 1) < 1e-5
    # elastic summits have no microhardness: the profile says so (None), not with NaN
    assert r.profile.microhardness is None and r.profile.microcontact_radius is not None


@pytest.mark.parametrize("law", ["elastoplastic", "kogut_etsion"])
def test_elastic_plastic_summits_are_the_clis(law):
    kw = dict(TABLE1, asperity_model=law, summit_radius="20um", summit_density="2000/mm^2")
    r = rc.solve(**kw)
    d = cli("solve", "--radius", "25mm", "--load", "50N", "--roughness", "1.41um", "--slope", "0.107",
            "--modulus", "112.1GPa", "--vickers-c1", "6.27GPa", "--vickers-c2", "-0.15",
            "--asperity-model", law, "--summit-radius", "20um", "--summit-density", "2000/mm^2")
    assert r.asperity_model == law and r.max_pressure == d["max_pressure"]
    shares = r.regimes.load
    assert abs(shares.elastic + shares.elastic_plastic + shares.fully_plastic - 1) < 1e-12
    # a flat joint with these summits: its regimes and the spots' conductance
    t = rc.thermal(radius="flat", pressure="1MPa", roughness="1.41um", slope=0.107, modulus="112.1GPa",
                   vickers_c1="6.27GPa", vickers_c2=-0.15, conductivity="16.6W/mK", asperity_model=law,
                   summit_radius="20um", summit_density="2000/mm^2")
    assert t.mechanics.regimes is not None and t.contact_conductance > 0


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
    with pytest.raises(TypeError, match="expected a force"):
        rc.solve(**dict(TABLE1, load=True))
    with pytest.raises(TypeError, match="expected a length"):
        rc.solve(**dict(TABLE1, radius=1 + 2j))
    with pytest.raises(TypeError, match="unexpected keyword argument 'conductivity'"):
        rc.solve(conductivity=16.6, **TABLE1)  # a thermal parameter
    with pytest.raises(ValueError, match="grid_points = inf"):
        rc.solve(grid_points=10**400, **TABLE1)
    with pytest.raises(ValueError, match="correlation"):
        rc.macrocontact_radius_ratio(1.0, 100.0, correlation="eq99")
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


# --- One vocabulary: Python and the CLI say the same thing -----------------------------

CASES = {
    "solve full": ("solve", dict(TABLE1), []),
    "solve approx": ("solve", dict(TABLE1, model="approx", body_radius="12.5mm"), ["--model", "approx", "--body-radius", "12.5mm"]),
    "solve both": ("solve", dict(TABLE1, model="both"), ["--model", "both"]),
    "solve elastic": ("solve", dict(asperity_model="elastic", radius="10mm", load="50N", roughness="1um", modulus="112GPa",
                                    summit_radius="20um", summit_density="2000/mm^2"), None),
    "thermal full": ("thermal", dict(TABLE1, conductivity="16.6W/mK", body_radius="12.5mm"), ["--conductivity", "16.6", "--body-radius", "12.5mm"]),
    "thermal approx": ("thermal", dict(TABLE1, conductivity="16.6W/mK", body_radius="12.5mm", model="approx"),
                       ["--conductivity", "16.6", "--body-radius", "12.5mm", "--model", "approx"]),
    "hertz": ("hertz", dict(TABLE1), []),
    "solve flat": ("solve", dict(radius="flat", pressure="1MPa", roughness="1.41um", slope=0.107, modulus="112.1GPa",
                                 vickers_c1="6.27GPa", vickers_c2=-0.15), None),
    "thermal flat": ("thermal", dict(pressure="1MPa", body_radius="12.5mm", roughness="1.41um", slope=0.107,
                                     vickers_c1="6.27GPa", vickers_c2=-0.15, conductivity="16.6W/mK"), None),
}


def cli_args(command, kwargs, extra):
    if extra is not None:
        return [command, str(REPO / "examples" / "table1.toml"), *extra]
    args = [command]
    for k, v in kwargs.items():
        args += ["--" + k.replace("_", "-"), str(v)]
    return args


def same(a, b, path):
    """Keys equal at every level, numbers equal to 1e-12 (NaN in Python is null in JSON)."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and set(a) == set(b), (path, sorted(set(a) ^ set(b)))
        for k in a:
            same(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, np.ndarray):
        b = np.array([np.nan if x is None else x for x in b], dtype=float)
        np.testing.assert_allclose(a, b, rtol=1e-12, equal_nan=True, err_msg=path)
    elif isinstance(a, list):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            same(x, y, f"{path}[{i}]")
    elif isinstance(a, float) and not np.isfinite(a):
        assert b is None, path
    elif isinstance(a, (int, float)) and not isinstance(a, bool):
        assert close(a, b), (path, a, b)
    else:
        assert a == b, (path, a, b)


@pytest.mark.parametrize("name", list(CASES))
def test_to_dict_has_the_cli_json_keys_and_values(name):
    command, kwargs, extra = CASES[name]
    py = getattr(rc, command)(**kwargs).to_dict()
    same(py, cli(*cli_args(command, kwargs, extra)), name)


def messages_from_all_front_ends(command, key_py, flag, toml_key, text, tmp_path):
    """The error for `text` given to one key through Python, a CLI flag and a TOML file."""
    try:
        getattr(rc, command)(**{key_py: text})
        raise AssertionError(f"{key_py}={text!r} accepted")
    except (ValueError, TypeError) as e:
        py = str(e)
    out = subprocess.run([str(BIN), command, flag, text], capture_output=True, text=True)
    assert out.returncode == 2, (flag, out.stderr)
    cli_message = out.stderr.strip().removeprefix("error: ")
    case = tmp_path / "case.toml"
    if "." in toml_key:
        body, field = toml_key.split(".")
        case.write_text(f'[{body}]\n{field} = "{text}"\n')
    else:
        case.write_text(f'{toml_key} = "{text}"\n')
    out = subprocess.run([str(BIN), command, str(case)], capture_output=True, text=True)
    assert out.returncode == 2, (toml_key, out.stderr)
    toml_message = out.stderr.strip().removeprefix("error: ").removeprefix(f"{case}: ")
    return py, cli_message, toml_message


def test_every_key_is_a_flag_a_toml_key_and_a_keyword_with_the_same_message(tmp_path):
    """Every key of the parameter table, through each front end, refused with the same
    message apart from the key's spelling."""
    seen = 0
    for command in ["hertz", "solve", "thermal", "compare"]:
        for p in _roughcontact._params(command):
            if p["kind"] == "file":
                continue  # any text is a path: a missing file is an I/O error (tested apart)
            key_py, flag, toml_key = p["python"], p["cli"], p["toml"]
            py, cli_message, toml_message = messages_from_all_front_ends(
                command, key_py, flag, toml_key, "zzz", tmp_path)
            assert py.startswith(f"{key_py}: cannot read \"zzz\""), py
            assert cli_message == py.replace(key_py, flag, 1), (cli_message, py)
            assert toml_message == py.replace(key_py, toml_key, 1), (toml_message, py)
            seen += 1
    assert seen >= 4 * 25


def test_rule_messages_agree_across_front_ends(tmp_path):
    # A rule broken by a value (not its text): the same statement, the key spelled per
    # front end; the CLI names the flag the value came from.
    full = dict(TABLE1)
    for key_py, flag, toml_key, value in [("vickers_c2", "--vickers-c2", "vickers_c2", "0.2"),
                                          ("load", "--load", "load", "-5N")]:
        with pytest.raises(ValueError) as e:
            rc.solve(**dict(full, **{key_py: value}))
        out = subprocess.run([str(BIN), "solve", str(REPO / "examples" / "table1.toml"), flag, value],
                             capture_output=True, text=True)
        assert out.returncode == 2
        assert out.stderr.strip() == f"error: {flag}: {e.value}", out.stderr


def test_stubs_are_generated_from_the_library():
    import importlib.util
    spec = importlib.util.spec_from_file_location("stubgen", pathlib.Path(__file__).parents[1] / "stubgen.py")
    stubgen = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(stubgen)
    committed = (pathlib.Path(rc.__file__).parent / "__init__.pyi").read_text()
    assert committed == stubgen.generate(), "stubs out of date: run crates/roughcontact-py/stubgen.py"
    # Every top-level key of a Table 1 result is an attribute of its stub class.
    classes, _ = stubgen.classes(__import__("json").loads(_roughcontact._schemas()))
    assert set(rc.solve(**TABLE1).to_dict()) == {a for a, _, _ in classes["FullReport"]}


def test_flat_joints():
    t = rc.thermal(radius="flat", load="50N", body_radius="12.5mm", roughness="1.41um", slope=0.107,
                   vickers_c1="6.27GPa", vickers_c2=-0.15, conductivity=16.6)
    assert t.mechanics.geometry == "flat" and t.macro_resistance == 0.0
    assert abs(t.micro_resistance * t.contact_conductance * np.pi * 0.0125 ** 2 - 1) < 1e-12
    with pytest.raises(ValueError, match="body_radius"):
        rc.thermal(radius="flat", load="50N", roughness="1.41um", slope=0.107, hardness="3GPa", conductivity=16.6)


# --- Batches: one call, many cases (issue: ten times faster) ----------------------------

TABLE1_BASE = dict(radius="25mm", roughness="1.41um", slope=0.107, modulus="112.1GPa",
                   vickers_c1="6.27GPa", vickers_c2=-0.15)


def test_solve_batch_equals_single_solves_to_the_accuracy_target():
    loads = np.linspace(30.0, 80.0, 40)
    out = rc.solve_batch(load=loads, **TABLE1_BASE)
    assert out["max_pressure"].shape == (40,)
    assert all(e is None for e in out["errors"])
    for i in (0, 17, 39):
        s = rc.solve(load=loads[i], **TABLE1_BASE)
        # each within the default accuracy (1e-4) of the converged answer, so within 2e-4
        # of each other (the batch warm-starts from neighbours, the single solve is cold)
        assert abs(out["max_pressure"][i] / s.max_pressure - 1) < 2e-4
        assert abs(out["macrocontact_radius"][i] / s.macrocontact_radius - 1) < 2e-4
        assert out["error_estimate"][i] <= 1e-4
    assert np.allclose(out["load"], loads, rtol=1e-8)


def test_solve_batch_broadcasts_and_reports_failures_per_case():
    out = rc.solve_batch(load=np.array([[40.0], [50.0]]),
                         roughness=np.array([1.2e-6, 1.41e-6, 1.6e-6]),
                         **{k: v for k, v in TABLE1_BASE.items() if k != "roughness"})
    assert out["max_pressure"].shape == (2, 3)
    assert np.all(np.diff(out["max_pressure"], axis=1) < 0)  # rougher: lower P0
    bad = rc.solve_batch(load=np.array([50.0, 1e12]), **TABLE1_BASE)
    assert bad["errors"][0] is None and bad["errors"][1]
    assert np.isnan(bad["max_pressure"][1]) and np.isfinite(bad["max_pressure"][0])


def test_solve_batch_refuses_bad_input_naming_the_element():
    with pytest.raises(ValueError, match=r"load.*element 1"):
        rc.solve_batch(load=np.array([50.0, -1.0]), **TABLE1_BASE)
    with pytest.raises(TypeError, match="model"):
        rc.solve_batch(model=np.array([1.0]), load=50.0, **TABLE1_BASE)
    with pytest.raises(TypeError):
        rc.solve_batch(load=np.array([50.0]), nonsense=1.0, **TABLE1_BASE)


# --- Surfaces from measured traces ----------------------------------------------------

def _sine_trace(n=4001, dx=0.25e-6, amplitude=1e-6, wavelength=50e-6):
    x = np.arange(n) * dx
    return x, amplitude * np.sin(2 * np.pi * x / wavelength)


def test_surface_from_arrays_and_from_a_file_equal_the_cli(tmp_path):
    x, z = _sine_trace()
    r = rc.surface(x=x, z=z)
    # a sine over 20 periods: Rq = A / sqrt 2, Delta q = A k / sqrt 2 (to the line fit)
    assert abs(r.roughness / (1e-6 / np.sqrt(2)) - 1) < 2e-3
    assert abs(r.slope / (1e-6 * 2 * np.pi / 50e-6 / np.sqrt(2)) - 1) < 2e-3
    path = tmp_path / "t.csv"
    path.write_text("x [mm],z [um]\n" + "".join(f"{float(a) * 1e3!r},{float(b) * 1e6!r}\n" for a, b in zip(x, z)))
    f = rc.surface(str(path))
    assert abs(f.roughness / r.roughness - 1) < 1e-9
    out = subprocess.run([BIN, "surface", str(path), "--format", "json"], capture_output=True, text=True, check=True)
    cli = unversioned(json.loads(out.stdout))
    assert cli.keys() == f.to_dict().keys()
    assert abs(cli["slope"] / f.slope - 1) < 1e-12
    g = rc.surface(str(path), form="polynomial", form_degree=3, cutoff="0.25mm")
    assert g.form == "polynomial" and g.form_degree == 3 and g.cutoff == 0.25e-3


def test_measured_surfaces_feed_solve_and_thermal_as_on_the_command_line(tmp_path):
    x, z = _sine_trace()
    path = tmp_path / "t.csv"
    path.write_text("x [mm],z [um]\n" + "".join(f"{float(a) * 1e3!r},{float(b) * 1e6!r}\n" for a, b in zip(x, z)))
    one = rc.surface(str(path))
    case = dict(load="50N", radius="25mm", modulus="112.1GPa", vickers_c1="6.27GPa", vickers_c2=-0.15)
    # str or pathlib.Path; Eq. 1 of the two bodies' values
    r = rc.solve(surface1=path, surface2=str(path), **case)
    assert abs(r.input["roughness"] / (np.sqrt(2) * one.roughness) - 1) < 1e-12
    assert abs(r.input["slope"] / (np.sqrt(2) * one.slope) - 1) < 1e-12
    assert [s["file"] for s in r.input["surfaces"]] == [str(path), str(path)]
    out = subprocess.run(
        [BIN, "solve", "--surface1", str(path), "--surface2", str(path), "--load", "50N", "--radius", "25mm",
         "--modulus", "112.1GPa", "--vickers-c1", "6.27GPa", "--vickers-c2", "-0.15", "--format", "json"],
        capture_output=True, text=True, check=True)
    assert json.loads(out.stdout)["max_pressure"] == r.max_pressure
    t = rc.thermal(surface1=path, roughness2=0, slope2=0, conductivity=16.6, body_radius="12.5mm", **case)
    assert abs(t.mechanics.input["roughness"] / one.roughness - 1) < 1e-12
    with pytest.raises(ValueError, match="surface1"):
        rc.solve(surface1=path, roughness1="1um", surface2=path, **case)
    with pytest.raises(FileNotFoundError):
        rc.solve(surface1=tmp_path / "none.csv", surface2=path, **case)
    with pytest.raises(ValueError, match="expected a file's path"):
        rc.solve(surface1=3, surface2=path, **case)


def test_surface_refuses_bad_traces():
    x, z = _sine_trace(n=100)
    with pytest.raises(ValueError, match="at least 256"):
        rc.surface(x=x, z=z)
    x, z = _sine_trace()
    with pytest.raises(ValueError, match="three cutoffs"):
        rc.surface(x=x, z=z, cutoff="1mm")
    with pytest.raises(ValueError, match="form_degree"):
        rc.surface(x=x, z=z, form="polynomial", form_degree=0)
    with pytest.raises(TypeError):
        rc.surface(x=x)


def test_materials_by_name_as_on_the_command_line():
    lib = rc.materials()
    names = [m["name"] for m in lib.materials]
    assert "ss304" in names and "ni200" in names and "Ti-6Al-4V" in lib.not_yet
    case = dict(radius1="25mm", roughness="1.41um", slope=0.107, load="50N", body_radius="12.5mm")
    t = rc.thermal(material1="ss304", material2="ni200", temperature="390K", **case)
    used = t.mechanics.input["materials"]
    assert [u["material"] for u in used] == ["ss304", "ni200"]
    out = subprocess.run([BIN, "thermal", "--material1", "ss304", "--material2", "ni200", "--temperature", "390K",
                          "--radius1", "25mm", "--roughness", "1.41um", "--slope", "0.107", "--load", "50N",
                          "--body-radius", "12.5mm", "--format", "json"], capture_output=True, text=True, check=True)
    assert json.loads(out.stdout)["joint_resistance"] == t.joint_resistance
    with pytest.raises(ValueError, match="did you mean ss304"):
        rc.solve(material1="ss3o4", radius="1mm")


def _golden_stdout(name):
    """The stdout of a golden CLI output (crates/roughcontact-cli/tests/golden)."""
    text = (REPO / "crates" / "roughcontact-cli" / "tests" / "golden" / name).read_text()
    return text.split("--- stdout\n", 1)[1].split("--- stderr\n", 1)[0]


@pytest.mark.parametrize("function, golden, case", [
    (rc.solve, "solve_full_table.txt", {}),
    (rc.hertz, "hertz_table.txt", {}),
    (rc.thermal, "thermal_table.txt", {"conductivity": "16.6W/mK", "body_radius": "12.5mm"}),
])
def test_repr_is_the_librarys_summary_as_the_cli_prints_it(function, golden, case):
    """Python's repr renders the same summary the CLI prints (the golden files hold the
    CLI's text); summary() gives its sections as data, with units in the values."""
    want = _golden_stdout(golden)
    r = function(**TABLE1, **case)
    assert repr(r) + "\n" == want
    sections = r.summary()
    assert sections and sections[0]["title"] == want.splitlines()[0]
    labels = dict(sections[0]["rows"])
    assert labels["load F"] == "50 N"
    # a nested part of a result has no summary of its own
    nested = [r[k] for k in r.keys() if isinstance(r[k], rc.Result)]
    assert nested and all(n.summary() == [] for n in nested)
