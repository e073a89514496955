"""persson: Persson's theory from Python on the case's self-affine model, numpy spectra
and height maps; the same rows as the CLI's; bad input refused naming it."""

import json
import math
import os
import pathlib
import subprocess

import numpy as np
import pytest

import roughcontact as rc

REPO = pathlib.Path(__file__).resolve().parents[3]
BIN = pathlib.Path(os.environ.get("ROUGHCONTACT_BIN", REPO / "target" / "release" / "roughcontact"))
CASE = dict(roughness="1.41um", slope=0.107, modulus="112.1GPa", conductivity="16.6W/mK",
            rolloff="1mm", hurst=0.8)
PRESSURES = np.logspace(5, 8, 7)


def test_the_self_affine_case_its_frame_plot_and_the_clis_rows():
    r = rc.persson(pressures=PRESSURES, **CASE)
    assert r.command == "persson" and r.correction == "yang_persson" and r.gamma == 0.45
    assert abs(r.spectrum.height_rms / 1.41e-6 - 1) < 1e-12
    assert abs(r.spectrum.slope / 0.107 - 1) < 1e-9
    frame = r.to_pandas()
    assert list(frame.columns) == ["pressure", "area_fraction", "separation", "stiffness",
                                   "elastic_energy", "contact_conductance", "gap_conductance",
                                   "joint_conductance"]
    assert np.all(np.diff(frame["area_fraction"]) > 0) and np.all(np.diff(frame["separation"]) < 0)
    # Barber's analogy, and a vacuum's joint is the spots'
    k_over_e = 16.6 / 112.1e9
    assert np.allclose(frame["contact_conductance"], k_over_e * frame["stiffness"], rtol=1e-14)
    assert np.array_equal(frame["joint_conductance"], frame["contact_conductance"])
    assert frame["gap_conductance"].isna().all()
    import matplotlib
    matplotlib.use("Agg")
    ax = r.plot()
    assert len(ax.get_lines()) == 3
    # the CLI's JSON at the same pressures (its range grammar) has the same rows
    out = subprocess.run([str(BIN), "persson", "--format", "json", "--pressure", "0.1MPa:100MPa:log:7",
                          "--roughness", "1.41um", "--slope", "0.107", "--modulus", "112.1GPa",
                          "--conductivity", "16.6W/mK", "--rolloff", "1mm", "--hurst", "0.8"],
                         check=True, capture_output=True, text=True).stdout
    cli = json.loads(out)
    for a, b in zip(cli["rows"], r.rows):
        for key in ("pressure", "area_fraction", "separation", "stiffness", "joint_conductance"):
            assert a[key] == pytest.approx(b[key], rel=1e-12), key


def test_a_gas_in_the_gaps_is_the_clis_distribution_of_separations():
    gas = dict(gas="air", gas_pressure="1atm", temperature="300K", accommodation=0.8)
    r = rc.persson(pressures=PRESSURES, **CASE, **gas)
    frame = r.to_pandas()
    assert (frame["gap_conductance"] > 0).all()
    # the joint is the spots', the gap's and nothing else without emissivities
    assert np.allclose(frame["joint_conductance"], frame["contact_conductance"] + frame["gap_conductance"],
                       rtol=1e-15)
    out = subprocess.run([str(BIN), "persson", "--format", "json", "--pressure", "0.1MPa:100MPa:log:7",
                          "--roughness", "1.41um", "--slope", "0.107", "--modulus", "112.1GPa",
                          "--conductivity", "16.6W/mK", "--rolloff", "1mm", "--hurst", "0.8",
                          "--gas", "air", "--gas-pressure", "1atm", "--temperature", "300K",
                          "--accommodation", "0.8"],
                         check=True, capture_output=True, text=True).stdout
    for a, b in zip(json.loads(out)["rows"], r.rows):
        assert a["gap_conductance"] == pytest.approx(b["gap_conductance"], rel=1e-12)


def power_law(q0, q1, hurst, c0, n=400):
    q = np.geomspace(q0, q1, n)
    return q, c0 * (q / q0) ** (-2 * (1 + hurst))


def test_a_numpy_spectrum_gives_the_closed_form_area_of_the_uncorrected_theory():
    q0, q1, hurst, c0 = 2 * np.pi / 1e-3, 2 * np.pi / 1e-6, 0.7, 1e-20
    q, c = power_law(q0, q1, hurst, c0)
    r = rc.persson(pressures=PRESSURES, q=q, c=c, modulus="100GPa", correction="persson")
    assert r.spectrum.source == "samples" and r.spectrum.samples == q.size
    # M_2 = 2 pi \int q^3 C dq of the power law, in closed form (independent of the library)
    e = 2 - 2 * hurst
    m2 = 2 * np.pi * c0 * q0 ** (2 + 2 * hurst) * (q1 ** e - q0 ** e) / e
    assert r.spectrum.gradient_rms == pytest.approx(math.sqrt(m2), rel=1e-12)
    for row in r.rows:
        exact = math.erf(math.sqrt(2) * row["pressure"] / (100e9 * math.sqrt(m2)))
        assert row["area_fraction"] == pytest.approx(exact, rel=1e-9)
    # no conductivity, no conductances
    assert all(row["contact_conductance"] is None for row in r.rows)


def test_height_maps_give_their_spectra_and_two_the_sum_surface():
    rng = np.random.default_rng(3)
    a, b = rng.normal(0, 0.5e-6, (64, 64)), rng.normal(0, 0.3e-6, (64, 64))
    one = rc.persson(pressures=PRESSURES, height_map=a, pixel="1um", modulus="100GPa")
    two = rc.persson(pressures=PRESSURES, height_map=a, height_map2=b, pixel="1um", modulus="100GPa")
    assert one.spectrum.source == "height_map" and two.spectrum.source == "height_maps"
    assert one.spectrum.hurst_fit is not None
    assert all(t["area_fraction"] < o["area_fraction"] for t, o in zip(two.rows, one.rows))


def test_bad_input_is_refused_naming_it():
    with pytest.raises(ValueError, match="hurst"):
        rc.persson(pressures=PRESSURES, **dict(CASE, hurst=1.0))
    with pytest.raises(ValueError, match="rolloff"):
        rc.persson(pressures=PRESSURES, **{k: v for k, v in CASE.items() if k != "rolloff"})
    with pytest.raises(ValueError, match="gamma"):
        rc.persson(pressures=PRESSURES, gamma=1.5, **CASE)
    with pytest.raises(ValueError, match="pressure"):
        rc.persson(pressures=[1e5, -1.0], **CASE)
    with pytest.raises(ValueError, match="pressure"):
        rc.persson(**CASE)
    q, c = power_law(1e3, 1e6, 0.8, 1e-20)
    c[5] = np.nan
    with pytest.raises(ValueError, match="PSD|value"):
        rc.persson(pressures=PRESSURES, q=q, c=c, modulus="100GPa")
    c[5] = -1.0
    with pytest.raises(ValueError, match="negative"):
        rc.persson(pressures=PRESSURES, q=q, c=c, modulus="100GPa")
    with pytest.raises(ValueError, match="q and c"):
        rc.persson(pressures=PRESSURES, q=q, modulus="100GPa")
    with pytest.raises(ValueError, match="pixel"):
        rc.persson(pressures=PRESSURES, height_map=np.zeros((8, 8)) + 1e-6, modulus="100GPa")
    with pytest.raises(ValueError, match="2-D"):
        rc.persson(pressures=PRESSURES, height_map=np.zeros((2, 2, 2)), pixel="1um", modulus="100GPa")
    with pytest.raises(TypeError, match="pressures"):
        rc.persson(pressures=np.array([1e5 + 1j]), **CASE)
    with pytest.raises(ValueError, match="hurst"):
        rc.persson(pressures=PRESSURES, height_map=np.random.default_rng(0).normal(size=(32, 32)),
                   pixel="1um", modulus="100GPa", hurst=0.5)


def test_a_height_maps_surface_report_has_its_spectrum_for_persson(tmp_path):
    rng = np.random.default_rng(4)
    z = rng.normal(0, 0.4, (64, 64))
    path = tmp_path / "map.csv"
    np.savetxt(path, z)
    s = rc.surface(str(path), pixel="1um", z_unit="1um")
    assert s.spectrum.samples == 32 and len(s.psd.q) == 32
    # white noise: the rings up to N/2 hold the disc's share pi/4 of the flat spectrum's
    # power (the square's corners are left out), within 5 %
    assert s.spectrum.height_rms == pytest.approx(s.roughness * math.sqrt(math.pi / 4), rel=0.05)
    a = rc.persson(pressures=PRESSURES, q=np.array(s.psd.q), c=np.array(s.psd.c), modulus="100GPa")
    b = rc.persson(pressures=PRESSURES, height_map=z * 1e-6, pixel="1um", modulus="100GPa")
    assert a.rows == b.rows


def test_the_sphere_under_persson_law_from_python():
    case = dict(load="50N", radius="25mm", roughness="1.41um", slope=0.107, modulus="112.1GPa",
                rolloff="1mm", asperity_model="persson")
    s = rc.solve(**case)
    assert s.asperity_model == "persson" and s.microcontact_count is None
    assert 0 < s.max_pressure_ratio < 1 < s.macrocontact_radius_ratio
    t = rc.thermal(conductivity="16.6W/mK", **case)
    assert t.joint_resistance > t.micro_resistance > 0
    with pytest.raises(ValueError, match="hardness"):
        rc.solve(hardness="3GPa", **case)


def test_a_traces_surface_report_has_the_isotropic_surfaces_spectrum():
    rng = np.random.default_rng(7)
    x = np.arange(1024) * 0.5e-6
    # a random walk, high-passed by the line form: a rough profile (H 0.5)
    z = np.cumsum(rng.normal(0, 2e-8, x.size))
    s = rc.surface(x=x, z=z)
    assert len(s.psd.q) == s.spectrum.samples == len(s.profile_psd.q)
    assert all(c >= 0 for c in s.psd.c)
    assert s.spectrum.hurst_fit is not None
    r = rc.persson(pressures=PRESSURES[:4], q=np.array(s.psd.q), c=np.array(s.psd.c), modulus="100GPa")
    assert all(0 < row["area_fraction"] < 1 for row in r.rows)
    # past full contact the stiffness is infinite: refused, naming the pressure
    with pytest.raises(ValueError, match="full contact"):
        rc.persson(pressures=[1e12], q=np.array(s.psd.q), c=np.array(s.psd.c), modulus="100GPa")
