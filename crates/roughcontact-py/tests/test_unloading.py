"""A joint loaded to unload_from and unloaded to its load from Python: the same result as
the command line, the loading result when unloaded from its own load, both branches of a
load range, and bad unloading refused with ValueError naming the keyword."""

import numpy as np
import pytest

import roughcontact as rc
from test_roughcontact import TABLE1, cli, same

THERMAL = dict(TABLE1, conductivity="16.6W/mK", body_radius="12.5mm")


def test_an_unloaded_joint_is_the_cli_s():
    r = rc.thermal(**THERMAL, unload_from="500N")
    args = ["thermal"]
    for k, v in THERMAL.items():
        args += ["--" + k.replace("_", "-"), str(v)]
    same(r.to_dict(), cli(*args, "--unload-from", "500N"), "thermal")
    assert r.unload_from == 500.0
    # the spots formed at ten times the load conduct better than the first loading's
    assert r.micro_resistance < 0.3 * rc.thermal(**THERMAL).micro_resistance


def test_an_unloaded_joint_in_a_gas_is_the_cli_s():
    gas = dict(gas="nitrogen", gas_pressure="1atm", accommodation=0.8, temperature="300K")
    r = rc.thermal(**THERMAL, **gas, unload_from="500N")
    args = ["thermal"]
    for k, v in {**THERMAL, **gas}.items():
        args += ["--" + k.replace("_", "-"), str(v)]
    same(r.to_dict(), cli(*args, "--unload-from", "500N"), "thermal")
    # the contacts are the vacuum unloading's; the gas conducts in parallel
    vacuum = rc.thermal(**THERMAL, unload_from="500N")
    assert r.micro_resistance == vacuum.micro_resistance
    assert r.joint_resistance < 0.3 * vacuum.joint_resistance


def test_unloaded_from_its_own_load_it_is_the_loading_result():
    assert rc.thermal(**THERMAL, unload_from="50N").joint_resistance == rc.thermal(**THERMAL).joint_resistance


def test_a_load_range_gives_both_branches():
    case = {k: v for k, v in THERMAL.items() if k != "load"}
    t = rc.thermal_range(over="load", values=[10.0, 100.0, 1000.0], **case, unload_from="1kN")
    # the loading branch (unload_from NaN), then the unloading one
    unloading = np.isfinite(t["unload_from"])
    assert list(unloading) == [False] * 3 + [True] * 3
    assert list(t["load"][unloading]) == [10.0, 100.0, 1000.0]
    rj = t["joint_resistance"]
    # the branches meet at the largest load, exactly
    assert rj[2] == rj[5]
    assert (t["micro_resistance"][3:5] < t["micro_resistance"][0:2]).all()


@pytest.mark.parametrize("kwargs, words", [
    (dict(unload_from="40N"), "unload_from = 40: is below the load"),
    (dict(unload_from=-1), "unload_from = -1"),
    (dict(unload_from="500N", model="approx"), "is not available with unload_from"),
])
def test_bad_unloading_raises_value_error_naming_the_keyword(kwargs, words):
    with pytest.raises(ValueError) as e:
        rc.thermal(**THERMAL, **kwargs)
    assert words in str(e.value)


def test_an_unloading_of_the_wrong_kind_is_a_type_or_value_error():
    with pytest.raises((ValueError, TypeError)) as e:
        rc.thermal(**THERMAL, unload_from=[500])
    assert "unload_from" in str(e.value)
