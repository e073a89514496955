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
