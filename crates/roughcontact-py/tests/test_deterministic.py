"""rc.deterministic: the same object as the CLI's JSON; bad input raises ValueError."""

import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import roughcontact as rc

REPO = pathlib.Path(__file__).resolve().parents[3]
BIN = pathlib.Path(os.environ.get("ROUGHCONTACT_BIN", REPO / "target" / "release" / "roughcontact"))
CASE = dict(load="50N", radius="25mm", roughness="1.41um", slope=0.107, modulus="112.1GPa",
            hardness="3GPa", grid=256, window="2mm", seeds=4)


def test_equals_the_cli_json():
    r = rc.deterministic(**CASE).to_dict()
    args = [str(BIN), "deterministic", "--format", "json"]
    for k, v in CASE.items():
        args += [f"--{k.replace('_', '-')}", str(v)]
    cli = json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)
    assert r["macrocontact_radius"] == cli["macrocontact_radius"]
    assert r["max_pressure"] == cli["max_pressure"]
    np.testing.assert_array_equal(r["profile"]["pressure"], cli["profile"]["pressure"])
    assert r["surface"]["gradient"]["mean"] == pytest.approx(np.sqrt(2) * r["surface"]["slope"]["mean"], rel=1e-9)


def test_bad_input():
    with pytest.raises(ValueError, match="window"):
        rc.deterministic(**{**CASE, "window": "0.3mm"})
    with pytest.raises(ValueError, match="too steep"):
        rc.deterministic(**{**CASE, "grid": 64})
    with pytest.raises(ValueError, match="constant hardness"):
        c = {k: v for k, v in CASE.items() if k != "hardness"}
        rc.deterministic(vickers_c1="6.27GPa", vickers_c2=-0.15, **c)
    with pytest.raises(TypeError):
        rc.deterministic(**CASE, gird=256)


def test_a_height_map_array_and_file():
    # a 128 x 128 map of crossed sines (m) on 8 um pixels: deterministic() reads it
    i, j = np.meshgrid(np.arange(128), np.arange(128), indexing="ij")
    z = 1e-6 * (np.sin(j * 8 / 40.0) + np.cos(i * 8 / 55.0))
    r = rc.deterministic(height_map=z, pixel="8um", load="0.05N", radius="25mm", modulus="112.1GPa",
                         hardness="3GPa")
    assert r.surface.source == "height_map" and r.grid == 128 and r.seeds == 1
    with pytest.raises(ValueError, match="row 3, column 4"):
        bad = z.copy()
        bad[2, 3] = np.nan
        rc.deterministic(height_map=bad, pixel="8um", load="0.05N", radius="25mm", modulus="112.1GPa",
                         hardness="3GPa")
    with pytest.raises(ValueError, match="2-D"):
        rc.deterministic(height_map=z.ravel(), pixel="8um", load="0.05N", radius="25mm",
                         modulus="112.1GPa", hardness="3GPa")


FLAT = dict(radius="flat", roughness="1um", slope=0.2, modulus="112.1GPa", hardness="3GPa",
            conductivity="16.6W/mK", window="64um", grid=64, seeds=2)


def test_the_flat_contact_is_the_clis_and_has_a_frame_and_a_plot():
    r = rc.deterministic(pressures=np.array([1e7, 1e8]), **FLAT)
    args = [str(BIN), "deterministic", "--format", "json", "--pressure", "10MPa:100MPa:log:2"]
    for k, v in FLAT.items():
        args += [f"--{k}", str(v)]
    cli = json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)
    mine = r.to_dict()
    assert [row["pressure"] for row in mine["rows"]] == [row["pressure"] for row in cli["rows"]]
    for a, b in zip(mine["rows"], cli["rows"]):
        assert a["area_fraction"] == b["area_fraction"] and a["stiffness"] == b["stiffness"]
        assert a["persson"] == b["persson"] and a["model"] == b["model"]
    assert r.geometry == "flat" and len(r.rows) == 2
    frame = r.to_pandas()
    assert list(frame["pressure"]) == [row["pressure"] for row in cli["rows"]]
    for column in ("area_fraction", "area_fraction_std_error", "persson.area_fraction", "model.stiffness",
                   "spots_conductance", "analogy_conductance"):
        assert column in frame.columns, column
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    ax = r.plot()
    assert ax.get_xscale() == "log" and len(ax.lines) >= 4


def test_the_flat_contact_refuses_bad_pressures():
    with pytest.raises(ValueError, match="pressure"):
        rc.deterministic(pressures=[-1e6], **FLAT)
    with pytest.raises(ValueError, match="pressures"):
        rc.deterministic(pressures=np.ones((2, 2)), **FLAT)
    with pytest.raises(ValueError, match="hardness"):
        rc.deterministic(pressures=[5e9], **FLAT)
    with pytest.raises(ValueError, match="1 to 100"):
        rc.deterministic(pressures=np.full(101, 1e6), **FLAT)
