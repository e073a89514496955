"""The hostile-input campaign (issue 19) through the Python package: one test per kind of
misbehaviour that reaches Python. Each bad input is a ValueError or TypeError naming the
keyword (never a PanicException, never a silent value), each answer is finite.

Kinds 8, 9, 11, 12, 13, 17 and 18 are the command line's (files, streams, flags) and are
tested in crates/roughcontact-cli/tests/cli_hostile.rs.
"""

import math
import warnings

import numpy as np
import pytest

import roughcontact as rc

TABLE1 = dict(radius="25mm", load="50N", roughness="1.41um", slope=0.107, modulus="112.1GPa",
              vickers_c1="6.27GPa", vickers_c2=-0.15)


def case(**change):
    c = dict(TABLE1)
    c.update(change)
    return c


def refused(exc, match, f, *args, **kwargs):
    """`f` raises `exc` (and nothing that escapes ``except Exception``) matching `match`."""
    try:
        f(*args, **kwargs)
    except BaseException as e:  # noqa: BLE001 - a PanicException is a BaseException
        assert isinstance(e, exc), f"{type(e).__name__}: {e}"
        assert match in str(e), str(e)
        return
    raise AssertionError(f"{f.__name__}{args}{kwargs} was accepted")


def test_kind01_non_ascii_strings_are_value_errors():
    for key, text in [("load", "５０N"), ("radius", "😀"), ("modulus", "112,1GPa"), ("load", "\u200b50N")]:
        refused(ValueError, key, rc.solve, **case(**{key: text}))
    # the micro sign is a unit prefix
    assert rc.solve(**case(roughness="1.41µm")).max_pressure == rc.solve(**TABLE1).max_pressure


def test_kind02_exponent_overflow_is_refused_not_silent():
    refused(ValueError, "load = inf", rc.hertz, load="1e99999999999N", radius="25mm", modulus="112GPa")
    refused(ValueError, "modulus = inf", rc.hertz, load="50N", radius="25mm", modulus="1e2147483647GPa")
    refused(ValueError, "load = 0", rc.hertz, load="1e-99999999999N", radius="25mm", modulus="112GPa")


def test_kind03_overflowing_loads_are_refused_or_not_converged():
    refused(ValueError, "load", rc.solve, **case(load=1.7e308))
    refused(rc.ConvergenceError, "did not converge", rc.solve, **case(load=1e300))


def test_kind04_improved_correlation_refuses_nan():
    refused(ValueError, "load", rc.solve, **case(model="approx", correlation="improved", load=1e-320))
    refused(ValueError, "alpha", rc.improved_max_pressure_ratio, float("nan"), 1.0)
    refused(ValueError, "hardness_to_hertz_pressure", rc.improved_macrocontact_radius_ratio, 1.0, float("nan"))


def test_kind05_merging_microcontacts_finite_and_warned():
    with pytest.warns(rc.RangeWarning, match="A_r/A_a"):
        t = rc.thermal(**case(conductivity="16.6W/mK", conductance_law="exact", vickers_c1=None,
                              vickers_c2=None, hardness="1GPa", load="10kN"))
    for key in ["micro_resistance", "macro_resistance", "joint_resistance", "joint_conductance"]:
        assert math.isfinite(getattr(t, key)), key


def test_kind06_derived_quantities_out_of_range_are_refused():
    refused(ValueError, "a_Hz = 0", rc.hertz, load=1e-320, radius="25mm", modulus="112GPa")
    refused(ValueError, "conductivity", rc.thermal, **case(conductivity=1e-320))


def test_kind07_the_keyword_given_is_named():
    refused(ValueError, "body_radius", rc.solve, **case(model="approx", body_radius=1e-300))
    c = case(modulus=None, modulus1=1e-320, poisson1=0.3, modulus2="100GPa", poisson2=0.3)
    refused(ValueError, "modulus1", rc.solve, **c)


def test_kind10_grids_beyond_the_limit_are_refused():
    refused(ValueError, "grid_points", rc.solve, **case(grid_points=20000))
    refused(ValueError, "grid_points", rc.solve, **case(grid_points=10**400))
    refused(ValueError, "grid_points", rc.solve, **case(grid_points=-1))


def test_kind14_python_types():
    refused(TypeError, "load", rc.solve, **case(load=True))
    refused(TypeError, "grid_points", rc.solve, **case(grid_points=2.5 + 1j))
    refused(TypeError, "load", rc.solve, **case(load=[50.0]))
    # a choice that the model does not use is still checked
    refused(ValueError, "radius_correlation", rc.solve, **case(radius_correlation="eq99", model="full"))
    refused(TypeError, "complex", rc.sweep, alpha=np.array([1 + 1j]), tau=[100.0], modulus_to_hardness=[30.0])
    refused(TypeError, "booleans", rc.sweep, alpha=[True], tau=[100.0], modulus_to_hardness=[30.0])
    refused(TypeError, "alpha", rc.max_pressure_ratio, "abc", 100.0)
    for bad in [-1.0, 0.0, math.inf, math.nan]:
        refused(ValueError, "alpha", rc.max_pressure_ratio, bad, 100.0)
        refused(ValueError, "tau", rc.macrocontact_radius_ratio, 1.0, bad)
        refused(ValueError, "alpha", rc.improved_max_pressure_ratio, bad, 1.0)
    # an element of an array is named by its index
    refused(ValueError, "element 2", rc.max_pressure_ratio, [1.0, 2.0, -3.0], 100.0)
    # unknown keywords are TypeErrors with a suggestion
    refused(TypeError, "load", rc.solve, **case(laod="50N"))


def test_kind15_impossible_areas_are_warned():
    with pytest.warns(rc.RangeWarning, match="A_r/A_a reaches"):
        rc.solve(asperity_model="elastic", load="10MN", radius="10mm", modulus="112GPa", roughness="1.41um",
                 slope=0.107, summit_radius="10um", summit_density=1e10)


def test_kind16_infinity_is_flat():
    a = rc.solve(**case(radius=None, radius1="25mm", radius2="infinity"))
    b = rc.solve(**case(radius=None, radius1="25mm", radius2="flat"))
    c = rc.solve(**case(radius=None, radius1="25mm", radius2=math.inf))
    assert a.max_pressure == b.max_pressure == c.max_pressure


def test_no_warning_on_an_ordinary_case():
    with warnings.catch_warnings():
        warnings.simplefilter("error", rc.RangeWarning)
        rc.solve(**TABLE1)


def test_misaligned_and_strided_arrays_are_accepted():
    # arrays unpickled from a network buffer (a Dask worker's) can be misaligned; a
    # strided view is not contiguous: both are copied, never refused
    buf = bytearray(8 * 10 + 1)
    alpha = np.frombuffer(buf, dtype=np.float64, count=10, offset=1)
    alpha[:] = np.geomspace(0.01, 1, 10)
    assert not alpha.flags.aligned
    strided = np.geomspace(0.01, 1, 20)[::2]
    a = rc.sweep(alpha, 100.0, 50.0)["max_pressure_ratio"]
    b = rc.sweep(np.array(alpha), 100.0, 50.0)["max_pressure_ratio"]
    np.testing.assert_array_equal(a, b)
    assert rc.sweep(strided, 100.0, 50.0)["max_pressure_ratio"].shape == (10,)
    r = rc.solve_batch(load=np.frombuffer(bytearray(8 * 3 + 1), dtype=np.float64, count=3, offset=1) + 50.0,
                       **{k: v for k, v in TABLE1.items() if k != "load"})
    assert np.all(np.isfinite(r["max_pressure"]))


# The second campaign (issue "Nothing it writes replaces what it should not, and every
# request ends"): the findings that reach Python.

def test_numpy_scalars_work_and_bools_do_not():
    a = rc.solve(**case(load=np.float32(50.0), slope=np.float64(0.107)))
    b = rc.solve(**case(load=np.int64(50)))
    c = rc.solve(**TABLE1)
    assert a.max_pressure == pytest.approx(c.max_pressure, rel=1e-6)  # float32's 50.0 is exact
    assert b.max_pressure == c.max_pressure
    refused(TypeError, "load", rc.solve, **case(load=np.bool_(True)))
    refused(TypeError, "load", rc.solve, **case(load=True))
    refused(TypeError, "load", rc.solve, **case(load=np.complex128(50)))
    d = rc.solve(**case(grid_points=np.int64(64)))
    assert d.convergence.grid_points == 64


def test_uncertainty_arguments_are_checked_as_python_types():
    kw = dict(vary={"roughness": "10%"}, samples=16, conductivity="16.6W/mK", **TABLE1)
    refused(TypeError, "percentiles", rc.uncertainty, percentiles="59", **kw)
    refused(TypeError, "percentiles", rc.uncertainty, percentiles=[True], **kw)
    refused(TypeError, "rows", rc.uncertainty, rows=(True, 3), **kw)
    refused(ValueError, "rows", rc.uncertainty, rows=(0, 2**64), **kw)
    r = rc.uncertainty(percentiles=np.array([5.0, 95.0]), rows=(np.int64(0), np.int64(16)), **kw)
    assert isinstance(r, str)


def test_batches_refuse_the_approximate_model_and_warn_of_failures():
    refused(ValueError, "model", rc.solve_batch, load=np.array([10.0, 50.0]), model="approx",
            **{k: v for k, v in TABLE1.items() if k != "load"})
    t1 = {k: v for k, v in TABLE1.items() if k != "load"}
    with pytest.warns(RuntimeWarning, match="of 3 cases of the batch have no answer"):
        r = rc.solve_batch(load=np.array([50.0, 50e3, 100e3]), grid_points=16, **t1)
    assert r["errors"][0] is None and r["errors"][1] is not None
    assert np.isnan(r["max_pressure"][1]) and np.isfinite(r["max_pressure"][0])
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        rc.solve_batch(load=np.array([10.0, 50.0]), **t1)


def test_surface_files_and_arrays_get_the_command_lines_limits(tmp_path):
    import os
    refused(ValueError, "not a regular file", rc.surface, "/dev/zero")
    fifo = tmp_path / "f.csv"
    os.mkfifo(fifo)
    refused(ValueError, "not a regular file", rc.surface, str(fifo))
    big = tmp_path / "big.csv"
    with open(big, "wb") as f:
        f.truncate((64 << 20) + 1)  # sparse: no disk, no time
    refused(ValueError, "larger than", rc.surface, big)
    refused(FileNotFoundError, "", rc.surface, tmp_path / "missing.csv")
    n = (1 << 24) + 1  # zeros are mapped lazily: nothing is touched
    refused(ValueError, "more than", rc.surface, x=np.zeros(n), z=np.zeros(n))


def test_chunks_of_another_case_or_command_are_refused():
    kw = dict(vary={"roughness": "10%"}, samples=16, conductivity="16.6W/mK", **TABLE1)
    chunk = rc.uncertainty(rows=(0, 16), **kw)
    refused(ValueError, "load = 50 N, this run has load = 100 N", rc.uncertainty,
            chunks=[chunk], **{**kw, "load": "100N"})
    refused(ValueError, "conductivity", rc.uncertainty, chunks=[chunk], **{**kw, "conductivity": 20})
    refused(ValueError, "evaluate = thermal", rc.uncertainty, chunks=[chunk], evaluate="solve", **kw)
    assert rc.uncertainty(chunks=[chunk], **kw).samples == 16


def test_near_hertz_cases_end_at_once():
    import time
    t = time.monotonic()
    r = rc.solve(load=5.46e12, radius=1.673e-6, modulus=595425, roughness=1.265e-6, slope=1.54e-5,
                 hardness=3.29e12)
    assert time.monotonic() - t < 10
    assert r.convergence.grid == "hertz_limit"
    assert any(d["code"] == "hertz_limit" for d in r.diagnostics)
