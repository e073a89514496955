"""rc.calibrate: the sampler against emcee (a test-only reference from PyPI) on the same
posterior, the MAP-only answer, and bad input raising ValueError/TypeError. emcee is
installed by scripts/test.sh (the package needs only numpy)."""

import math
import os
import pathlib

import numpy as np
import pytest

import roughcontact as rc

TABLE1 = dict(
    radius="25mm",
    roughness="1.41um",
    slope=0.107,
    modulus="112.1GPa",
    vickers_c1="6.27GPa",
    vickers_c2=-0.15,
    conductivity="16.6W/mK",
    body_radius="12.5mm",
    model="approx",
)
LOADS = np.array([10.0, 20.0, 50.0, 100.0, 200.0, 500.0])
C1 = 6.27e9
PRIOR_C1 = (2e9, 12e9)
PRIOR_SCATTER = (0.005, 1.0)


def joint_resistance(c1, load):
    return rc.thermal(**{**TABLE1, "vickers_c1": float(c1), "load": float(load)}).joint_resistance


def synthetic(seed=3, rel=0.08):
    rng = np.random.default_rng(seed)
    r = np.array([joint_resistance(C1, f) for f in LOADS])
    return r * np.exp(rel * rng.standard_normal(len(LOADS)))


def test_the_sampler_agrees_with_emcee_on_the_same_posterior():
    emcee = pytest.importorskip("emcee")
    data = synthetic()
    ours = rc.calibrate(
        TABLE1,
        condition="load",
        values=LOADS,
        measured="joint_resistance",
        data=data,
        fit={"vickers_c1": "uniform:2GPa:12GPa"},
        seed=1,
    )
    assert ours.sampler["converged"]
    # the same posterior for emcee: uniform priors on c1 and the scatter (the scatter's
    # default prior), the error normal in ln R with variance scatter^2; the model on a
    # fine grid of ln c1 (linear interpolation in ln R: its error, about 1e-7, is far
    # below the Monte Carlo error)
    grid = np.exp(np.linspace(math.log(PRIOR_C1[0]), math.log(PRIOR_C1[1]), 801))
    table = np.log([[joint_resistance(c, f) for f in LOADS] for c in grid])
    ln_data = np.log(data)

    def log_prob(theta):
        c1, s = theta[:, 0], theta[:, 1]
        inside = (c1 >= PRIOR_C1[0]) & (c1 <= PRIOR_C1[1]) & (s >= PRIOR_SCATTER[0]) & (s <= PRIOR_SCATTER[1])
        c1 = np.clip(c1, *PRIOR_C1)
        s = np.clip(s, *PRIOR_SCATTER)
        ln_model = np.stack(
            [np.interp(np.log(c1), np.log(grid), table[:, j]) for j in range(len(LOADS))], axis=1
        )
        r = ln_data[None, :] - ln_model
        ll = (-0.5 * r**2 / s[:, None] ** 2 - np.log(s)[:, None] - 0.5 * math.log(2 * math.pi)).sum(axis=1)
        return np.where(inside, ll, -np.inf)

    walkers = 32
    rng = np.random.default_rng(0)
    start = np.column_stack([rng.uniform(5e9, 8e9, walkers), rng.uniform(0.05, 0.2, walkers)])
    sampler = emcee.EnsembleSampler(walkers, 2, log_prob, vectorize=True)
    sampler.random_state = np.random.RandomState(0).get_state()
    sampler.run_mcmc(start, 6000)
    tau = sampler.get_autocorr_time(discard=1000)
    chain = sampler.get_chain(discard=1000, flat=True)
    ess_emcee = chain.shape[0] / tau
    for i, item in enumerate(ours.inputs):
        mine = item["posterior"]
        ess_ours = ours.sampler["effective_samples"][i]
        x = chain[:, i]
        ref_mean, ref_sd = x.mean(), x.std()
        # Monte Carlo errors: of a mean sd / sqrt(ESS); of an sd sqrt(mu4 - sd^4) / (2 sd
        # sqrt(ESS)) (the delta method on the variance: the scatter's posterior has a long
        # right tail, so its fourth moment, not a Gaussian's 3 sd^4, sets it); both
        # samplers' added; 4 of them is the bound
        mu4 = ((x - ref_mean) ** 4).mean()
        se_mean = ref_sd * math.sqrt(1 / ess_ours + 1 / ess_emcee[i])
        se_sd = math.sqrt(mu4 - ref_sd**4) / (2 * ref_sd) * math.sqrt(1 / ess_ours + 1 / ess_emcee[i])
        print(item["key"], mine["mean"], ref_mean, se_mean, mine["std"], ref_sd, se_sd, ess_ours, ess_emcee[i])
        assert abs(mine["mean"] - ref_mean) < 4 * se_mean, (item["key"], mine, ref_mean, se_mean)
        assert abs(mine["std"] - ref_sd) < 4 * se_sd, (item["key"], mine, ref_sd, se_sd)


def test_the_map_only_answer_and_its_bands():
    data = synthetic(seed=5, rel=0.05)
    r = rc.calibrate(
        TABLE1,
        condition="load",
        values=LOADS,
        measured="joint_resistance",
        data=data,
        std=0.05 * data,
        fit={"vickers_c1": "uniform:2GPa:12GPa"},
        predict=[30.0, 300.0],
        map_only=True,
    )
    c1 = r.inputs[0]
    assert c1["key"] == "vickers_c1" and c1["unit"] == "Pa"
    assert abs(c1["map"] - C1) < 3 * c1["laplace_std"]
    assert r.sampler is None
    assert len(r.prediction) == 2
    for b in r.prediction:
        assert b["p05"] < b["p50"] < b["p95"]


@pytest.mark.parametrize(
    "change, error, words",
    [
        (dict(values=[10.0, 10.0, 50.0]), ValueError, "increase strictly"),
        (dict(data=[1.0, -1.0, 2.0]), ValueError, "data"),
        (dict(data=[1.0, float("nan"), 2.0]), ValueError, "data"),
        (dict(data=[1.0, 2.0]), ValueError, "one element per point"),
        (dict(condition="weight"), ValueError, "condition"),
        (dict(measured="temperature_drop"), ValueError, "measured"),
        (dict(fit={"vickers_c1": 5e9}), TypeError, "prior as a string"),
        (dict(fit={"nonsense": "uniform:1:2"}), ValueError, "fit: cannot read \"nonsense\""),
        (dict(fit={"vickers_c1": "uniform:-5GPa:-1GPa"}), ValueError, "vickers_c1"),
        (dict(fit="vickers_c1"), TypeError, "fit"),
        (dict(model_error="guess"), ValueError, "model_error"),
        (dict(seed=-1), ValueError, "seed"),
        # issue 39: not an OverflowError naming nothing
        (dict(seed=2**64), ValueError, "seed = 18446744073709551616"),
        (dict(walkers=2**64, map_only=False), ValueError, "walkers"),
        (dict(walkers=0, map_only=False), ValueError, "walkers"),
        (dict(max_steps=10**12, map_only=False), ValueError, "max_steps"),
        (dict(values=[[10.0, 20.0, 50.0]]), ValueError, "1-D"),
    ],
)
def test_bad_calibrations_raise_naming_the_fault(change, error, words):
    args = dict(
        condition="load",
        values=[10.0, 20.0, 50.0],
        measured="joint_resistance",
        data=[300.0, 200.0, 126.0],
        std=[15.0, 10.0, 6.0],
        fit={"vickers_c1": "uniform:2GPa:12GPa"},
        map_only=True,
    )
    args.update(change)
    if "data" in change and "std" not in change:
        args["std"] = None
    with pytest.raises(error, match=words):
        rc.calibrate(TABLE1, **args)


DATA = pathlib.Path(__file__).resolve().parents[3] / "data"


def test_validate_calibration_is_the_command_line_s():
    import json
    import subprocess
    path = DATA / "conforming-vacuum-hegazy1985.csv"
    r = rc.validate_calibration(path)
    assert r.calibrate_on == "spread" and r.calibration_points == 3 and r.pooling == "none"
    assert r.overall["points"] == 180
    assert r.verdict["earns_its_place"] is True
    assert "Held-out calibration" in repr(r)
    binary = os.environ.get("ROUGHCONTACT_BIN")
    if binary:
        cli = json.loads(subprocess.run([binary, "validate", "calibration", str(path), "--format", "json"],
                                        check=True, capture_output=True, text=True).stdout)
        cli.pop("schema_version")
        from test_roughcontact import same
        same(r.to_dict(), cli, "validate_calibration")
    other = rc.validate_calibration(path, calibrate_on="lowest", calibration_points=2, pooling="material",
                                    bootstrap=100, seed=3)
    assert other.overall["points"] == 189 and other.bootstrap["draws"] == 100


@pytest.mark.parametrize(
    "change, error, words",
    [
        (dict(calibrate_on="middle"), ValueError, "calibrate_on"),
        (dict(pooling=1), TypeError, "pooling"),
        (dict(calibration_points=1), ValueError, "calibration_points"),
        (dict(calibration_points=2.5), TypeError, "calibration_points"),
        (dict(seed=2**64), ValueError, "seed"),
        (dict(bootstrap=-1), ValueError, "bootstrap"),
        (dict(bootstrap=0), ValueError, "bootstrap = 0: must be from 100"),
    ],
)
def test_bad_validations_raise_naming_the_fault(change, error, words):
    with pytest.raises(error, match=words):
        rc.validate_calibration(DATA / "conforming-vacuum-hegazy1985.csv", **change)


def test_a_missing_or_foreign_file_is_named(tmp_path):
    with pytest.raises(OSError):
        rc.validate_calibration(DATA / "no-such-file.csv")
    other = tmp_path / "other.csv"
    other.write_text("a,b\n1,2\n")
    with pytest.raises(ValueError, match="neither a sphere-flat file"):
        rc.validate_calibration(other)
    # a flat-flat file without the columns a calibration needs: the line and column
    with pytest.raises(ValueError, match="column c1_GPa: missing column"):
        rc.validate_calibration(DATA / "gas-gap-conforming-song1989-digitised.csv")
    with pytest.raises(TypeError, match="path"):
        rc.validate_calibration(3)


def test_three_measurements_with_the_learned_error():
    flat = dict(radius="flat", pressure="1MPa", roughness="3.43um", slope=0.19, vickers_c1="6.3GPa",
                vickers_c2=-0.26, conductivity="76W/mK")
    r = rc.calibrate(flat, condition="pressure", values=[0.5e6, 2e6, 8e6], measured="contact_conductance",
                     data=[2200.0, 7600.0, 26000.0], fit={"vickers_c1": "uniform:2GPa:12GPa"},
                     model_error="learned", map_only=True, predict=[1e6, 4e6])
    assert len(r.inputs) == 1 and r.inputs[0]["key"] == "vickers_c1"
    assert "hegazy" in r.learned_error["data"]
    assert all(isinstance(b["calibration_helps"], bool) for b in r.prediction)
    # a fitted scatter on three points has no Laplace answer
    with pytest.raises(ValueError, match="map_only with a fitted scatter"):
        rc.calibrate(flat, condition="pressure", values=[0.5e6, 2e6, 8e6], measured="contact_conductance",
                     data=[2200.0, 7600.0, 26000.0], fit={"vickers_c1": "uniform:2GPa:12GPa"}, map_only=True)
