"""rc.uncertainty and rc.sobol_indices against SALib (a test-only reference from PyPI), on
the Ishigami function and on the Table 1 thermal case; chunks on a Dask local cluster
equal to one call; bad input raises ValueError/TypeError. SALib and dask[distributed] are
installed by scripts/test.sh (test-only references; the package needs only numpy)."""

import math

import numpy as np
import pytest

import roughcontact as rc

TABLE1 = dict(
    load="50N",
    radius="25mm",
    roughness="1.41um",
    slope=0.107,
    modulus="112.1GPa",
    vickers_c1="6.27GPa",
    vickers_c2=-0.15,
    conductivity="16.6W/mK",
)
VARY = {"roughness": "10%", "slope": "normal:0.107:0.015", "vickers_c1": "uniform:5GPa:7GPa"}


def ishigami(x, a=7.0, b=0.1):
    return np.sin(x[:, 0]) + a * np.sin(x[:, 1]) ** 2 + b * x[:, 2] ** 4 * np.sin(x[:, 0])


def ishigami_indices(a=7.0, b=0.1):
    """Analytic first-order and total indices (Ishigami and Homma 1990)."""
    v1 = 0.5 * (1 + b * math.pi**4 / 5) ** 2
    v2 = a**2 / 8
    v13 = b**2 * math.pi**8 * (1 / 18 - 1 / 50)
    v = v1 + v2 + v13
    return np.array([v1 / v, v2 / v, 0.0]), np.array([(v1 + v13) / v, v2 / v, v13 / v])


def test_ishigami_indices_equal_salib_and_the_analytic_values():
    import SALib.analyze.sobol as salib_analyze
    import SALib.sample.sobol as salib_sample

    problem = {"num_vars": 3, "names": ["x1", "x2", "x3"], "bounds": [[-math.pi, math.pi]] * 3}
    x = salib_sample.sample(problem, 2048, calc_second_order=False, seed=1)
    y = ishigami(x)
    ours = rc.sobol_indices(y, 3)
    theirs = salib_analyze.analyze(problem, y, calc_second_order=False, seed=1)
    # the same estimators on the same outputs: equal to rounding
    np.testing.assert_allclose(ours["S1"], theirs["S1"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(ours["ST"], theirs["ST"], rtol=0, atol=1e-12)
    # bootstrap intervals from other resamples: the same size within a factor 2
    for k in ["S1_conf", "ST_conf"]:
        ratio = ours[k] / theirs[k]
        assert np.all((ratio > 0.5) & (ratio < 2.0)), (k, ours[k], theirs[k])
    first, total = ishigami_indices()
    assert np.all(np.abs(ours["S1"] - first) < ours["S1_conf"]), (ours["S1"], first)
    assert np.all(np.abs(ours["ST"] - total) < ours["ST_conf"]), (ours["ST"], total)


def test_table1_indices_equal_salib_on_the_same_outputs():
    import SALib.analyze.sobol as salib_analyze

    r = rc.uncertainty(vary=VARY, samples=256, sensitivity="sobol", **TABLE1)
    data = r.sample_data
    order = np.argsort(data.row)
    y = data.outputs.joint_resistance[order]
    assert y.size == 256 * 5 and np.all(np.isfinite(y))
    names = list(VARY)
    problem = {"num_vars": 3, "names": names, "bounds": [[0, 1]] * 3}
    theirs = salib_analyze.analyze(problem, y, calc_second_order=False, seed=0)
    ours = r.sensitivity.joint_resistance
    for i, name in enumerate(names):
        assert abs(ours[name].first_order - theirs["S1"][i]) < 1e-12, name
        assert abs(ours[name].total - theirs["ST"][i]) < 1e-12, name
    # the slope and the hardness dominate R_j, the roughness hardly matters
    assert ours["roughness"].total < 0.1 < ours["vickers_c1"].total < ours["slope"].total


def test_statistics_are_reproducible_and_bracket_the_nominal_answer():
    r = rc.uncertainty(vary=VARY, samples=512, seed=5, **TABLE1)
    again = rc.uncertainty(TABLE1, vary=VARY, samples=512, seed=5)
    assert r.to_dict()["outputs"] == again.to_dict()["outputs"]
    rj = r.outputs.joint_resistance
    nominal = rc.thermal(**TABLE1).joint_resistance
    assert rj.p05 < nominal < rj.p95
    values = r.sample_data.outputs.joint_resistance
    assert rj.mean == pytest.approx(values.mean(), rel=1e-12)
    assert rj.std == pytest.approx(values.std(ddof=1), rel=1e-12)
    assert rj.p50 == pytest.approx(np.percentile(values, 50), rel=1e-12)
    assert r.failed.count == 0


def test_chunks_on_a_dask_cluster_equal_one_call():
    import dask.distributed as distributed

    kwargs = dict(vary=VARY, samples=128, sensitivity="sobol", seed=2, **TABLE1)
    whole = rc.uncertainty(**kwargs)
    rows = rc.uncertainty_plan(**kwargs)["rows"]
    edges = np.linspace(0, rows, 5).astype(int)
    alpha = np.geomspace(0.01, 10, 40)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            futures = [
                client.submit(rc.uncertainty, rows=(int(a), int(b)), pure=False, **kwargs)
                for a, b in zip(edges[:-1], edges[1:])
            ]
            chunks = client.gather(futures)
            # a sweep split the same way
            parts = client.gather(
                [client.submit(rc.sweep, a, 100.0, 50.0, pure=False) for a in np.array_split(alpha, 4)]
            )
    combined = rc.uncertainty(chunks=chunks[::-1], **kwargs)
    a, b = whole.to_dict(), combined.to_dict()
    for k in ["outputs", "sensitivity", "failed", "inputs"]:
        assert a[k] == b[k], k
    one = rc.sweep(alpha, 100.0, 50.0)
    np.testing.assert_array_equal(
        np.concatenate([p["max_pressure_ratio"] for p in parts]), one["max_pressure_ratio"]
    )


def test_failed_samples_are_counted_not_dropped():
    case = dict(TABLE1)
    r = rc.uncertainty(vary={"load": "uniform:50N:20kN"}, samples=64, evaluate="solve", **case)
    assert r.failed.count > 0
    assert sum(c["count"] for c in r.failed.causes) == r.failed.count
    assert r.outputs.max_pressure.count == 64 - r.failed.count
    failed = np.array([f is not None for f in r.sample_data.failure])
    assert failed.sum() == r.failed.count
    assert np.all(np.isnan(r.sample_data.outputs.max_pressure[failed]))


def test_bad_input():
    with pytest.raises(TypeError, match="these can"):
        rc.uncertainty(vary={"roughnes": "10%"}, **TABLE1)
    with pytest.raises(TypeError, match="distribution as a string"):
        rc.uncertainty(vary={"roughness": 0.1}, **TABLE1)
    with pytest.raises(ValueError, match="standard deviation"):
        rc.uncertainty(vary={"slope": "normal:0.1:0"}, **TABLE1)
    with pytest.raises(ValueError, match="cannot be truncated"):
        rc.uncertainty(vary={"roughness": "uniform:-2um:-1um"}, **TABLE1)
    with pytest.raises(ValueError, match="samples"):
        rc.uncertainty(vary={"roughness": "10%"}, samples=8, **TABLE1)
    with pytest.raises(ValueError, match="percentiles"):
        rc.uncertainty(vary={"roughness": "10%"}, percentiles=[101], **TABLE1)
    with pytest.raises(ValueError, match="rows"):
        rc.uncertainty(vary={"roughness": "10%"}, samples=16, rows=(0, 10**6), **TABLE1)
    with pytest.raises(ValueError, match="independent"):
        rc.uncertainty(vary={"roughness": "10%", "slope": "10%"}, input_correlation={"roughness,slope": 0.5},
                       sensitivity="sobol", **TABLE1)
    with pytest.raises(TypeError):
        rc.uncertainty(vary=["roughness"], **TABLE1)
    chunk = rc.uncertainty(vary={"roughness": "10%"}, samples=16, rows=(0, 16), **TABLE1)
    with pytest.raises(ValueError, match="not a chunk of this run.*seed = 0, this run has seed = 1"):
        rc.uncertainty(vary={"roughness": "10%"}, samples=16, seed=1, chunks=[chunk], **TABLE1)
    # the whole case is checked, not only the varied inputs: another load, another command
    other = dict(TABLE1, load="100N")
    with pytest.raises(ValueError, match="load = 50 N, this run has load = 100 N"):
        rc.uncertainty(vary={"roughness": "10%"}, samples=16, chunks=[chunk], **other)
    with pytest.raises(ValueError, match="evaluate = thermal, this run has evaluate = solve"):
        rc.uncertainty(vary={"roughness": "10%"}, samples=16, chunks=[chunk], evaluate="solve", **TABLE1)
    with pytest.raises(ValueError, match="earlier chunk"):
        rc.uncertainty(vary={"roughness": "10%"}, samples=16, chunks=[chunk, chunk], **TABLE1)
    with pytest.raises(ValueError, match="cut row"):
        rc.uncertainty(vary={"roughness": "10%"}, samples=16, chunks=[chunk[:-20]], **TABLE1)
    with pytest.raises(ValueError, match="missing"):
        rc.uncertainty(vary={"roughness": "10%"}, samples=16, chunks=[chunk[: chunk.index("\n") + 1]], **TABLE1)


def test_the_models_correlation_keyword_is_free():
    # correlation= is the approximate model's choice; input correlations are input_correlation=
    r = rc.uncertainty(vary={"roughness": "10%", "slope": "10%"}, input_correlation={("roughness", "slope"): 0.5},
                       samples=16, model="approx", correlation="improved", **TABLE1)
    assert r.correlations[0]["value"] == 0.5
