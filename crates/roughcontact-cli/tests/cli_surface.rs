//! `roughcontact surface`: a trace file in, sigma and m out; bad traces exit with code 2.

use crate::common;

use common::bin;

fn sine_csv(n: usize, header: &str) -> String {
    // 0.25 um spacing (in mm), a 1 um sine of 50 um wavelength (in um)
    let mut s = format!("{header}\n");
    for i in 0..n {
        let x = i as f64 * 0.25e-3;
        s.push_str(&format!(
            "{x},{}\n",
            (2.0 * std::f64::consts::PI * x / 0.05).sin()
        ));
    }
    s
}

#[test]
fn a_trace_gives_the_parameter_keys_of_a_case() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("t.csv");
    std::fs::write(&path, sine_csv(4001, "x [mm],z [um]")).unwrap();
    let out = bin()
        .args(["surface", path.to_str().unwrap(), "--format", "json"])
        .assert()
        .success();
    let v: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    // the parameter table's own keys, so the output can feed a case
    for key in [
        "roughness",
        "slope",
        "ra",
        "skewness",
        "kurtosis",
        "sampling_interval",
        "points",
        "warnings",
    ] {
        assert!(!v[key].is_null(), "{key}");
    }
    let rq = v["roughness"].as_f64().unwrap();
    assert!((rq / (1e-6 / 2f64.sqrt()) - 1.0).abs() < 2e-3, "{rq}");
    // units by flags instead of the header: the same answer
    let bare = dir.path().join("b.csv");
    std::fs::write(&bare, sine_csv(4001, "x,z")).unwrap();
    let out = bin()
        .args([
            "surface",
            bare.to_str().unwrap(),
            "--x-unit",
            "1mm",
            "--z-unit",
            "1um",
            "--format",
            "json",
        ])
        .assert()
        .success();
    let w: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
    assert_eq!(v["roughness"], w["roughness"]);
    // a readable table
    let out = bin()
        .args(["surface", path.to_str().unwrap()])
        .assert()
        .success();
    let text = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    assert!(
        text.contains("roughness Rq (sigma)") && text.contains("RMS slope"),
        "{text}"
    );
}

#[test]
fn bad_traces_and_options_exit_with_code_2() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("t.csv");
    std::fs::write(&path, sine_csv(4001, "x [mm],z [um]")).unwrap();
    let short = dir.path().join("s.csv");
    std::fs::write(&short, sine_csv(100, "x [mm],z [um]")).unwrap();
    let nan = dir.path().join("n.csv");
    std::fs::write(
        &nan,
        sine_csv(400, "x [mm],z [um]").replacen("\n0.001,", "\n0.001,nan\n0.00099,", 1),
    )
    .unwrap();
    for (file, extra, needle) in [
        (&short, vec![], "at least 256"),
        (&path, vec!["--cutoff", "1mm"], "--cutoff = "),
        (&path, vec!["--cutoff", "-1mm"], "cutoff"),
        (&path, vec!["--form", "spline"], "form"),
        (&path, vec!["--form-degree", "11"], "--form-degree"),
        (&path, vec!["--x-unit", "1um"], "--x-unit"),
    ] {
        let mut args = vec!["surface", file.to_str().unwrap()];
        args.extend(extra);
        let out = bin().args(&args).assert().code(2);
        let e = String::from_utf8_lossy(&out.get_output().stderr).to_string();
        assert!(
            e.contains(needle) && !e.contains("panicked"),
            "{args:?}: {e}"
        );
    }
    let out = bin()
        .args(["surface", nan.to_str().unwrap()])
        .assert()
        .code(2);
    let e = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(
        e.contains("finite") || e.contains("not a number") || e.contains("increase"),
        "{e}"
    );
}

#[test]
fn measured_surfaces_feed_any_command_and_say_where_they_came_from() {
    let dir = tempfile::tempdir().unwrap();
    let t1 = dir.path().join("t1.csv");
    std::fs::write(&t1, sine_csv(4001, "x [mm],z [um]")).unwrap();
    let t2 = dir.path().join("t2.csv");
    std::fs::write(&t2, sine_csv(2001, "x [mm],z [um]")).unwrap();
    let surface = |p: &std::path::Path| -> serde_json::Value {
        let out = bin()
            .args(["surface", p.to_str().unwrap(), "--format", "json"])
            .assert()
            .success();
        serde_json::from_slice(&out.get_output().stdout).unwrap()
    };
    let (s1, s2) = (surface(&t1), surface(&t2));
    let f = |v: &serde_json::Value, k: &str| v[k].as_f64().unwrap();
    // a case file naming the traces relative to itself
    let case = dir.path().join("case.toml");
    std::fs::write(
        &case,
        "load = \"50N\"\nradius = \"25mm\"\nmodulus = \"112.1GPa\"\nvickers_c1 = \"6.27GPa\"\n\
         vickers_c2 = -0.15\nconductivity = 16.6\nbody_radius = \"12.5mm\"\n\
         [body1]\nsurface = \"t1.csv\"\n[body2]\nsurface = \"t2.csv\"\n",
    )
    .unwrap();
    for command in ["hertz", "solve", "thermal"] {
        let out = bin()
            .args([command, case.to_str().unwrap(), "--format", "json"])
            .assert()
            .success();
        let v: serde_json::Value = serde_json::from_slice(&out.get_output().stdout).unwrap();
        let input = if command == "thermal" {
            &v["mechanics"]["input"]
        } else {
            &v["input"]
        };
        // Eq. 1 of the two traces' values, each as `surface` gives it
        let sigma = f(&s1, "roughness").hypot(f(&s2, "roughness"));
        let m = f(&s1, "slope").hypot(f(&s2, "slope"));
        assert!(
            (f(input, "roughness") / sigma - 1.0).abs() < 1e-12,
            "{command}"
        );
        if command != "hertz" {
            assert!((f(input, "slope") / m - 1.0).abs() < 1e-12, "{command}");
        }
        let surfaces = input["surfaces"].as_array().expect("the origins");
        assert_eq!(surfaces.len(), 2);
        assert_eq!(surfaces[0]["file"], "t1.csv");
        assert_eq!(surfaces[1]["body"], 2);
        assert_eq!(surfaces[0]["trace"]["points"], 4001);
    }
    // the same by flags, with the table naming the files
    let out = bin()
        .args([
            "solve",
            "--load",
            "50N",
            "--radius",
            "25mm",
            "--modulus",
            "112.1GPa",
            "--hardness",
            "3GPa",
            "--surface1",
            t1.to_str().unwrap(),
            "--surface2",
            t2.to_str().unwrap(),
        ])
        .assert()
        .success();
    let table = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    assert!(
        table.contains("body 1 measured (trace)") && table.contains("t2.csv"),
        "{table}"
    );
    // a surface beside a roughness: a conflict (2); a missing file: an I/O error (1)
    let out = bin()
        .args(["solve", case.to_str().unwrap(), "--roughness1", "1um"])
        .assert()
        .code(2);
    let e = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(
        e.contains("--surface1") && e.contains("--roughness1"),
        "{e}"
    );
    let out = bin()
        .args([
            "solve",
            case.to_str().unwrap(),
            "--surface2",
            "/no/such/trace.csv",
        ])
        .assert()
        .code(1);
    let e = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(e.contains("/no/such/trace.csv"), "{e}");
    // a bad trace: the key and the line
    let bad = dir.path().join("bad.csv");
    std::fs::write(&bad, "x [mm],z [um]\n0,1\n1,nan\n").unwrap();
    let out = bin()
        .args([
            "solve",
            case.to_str().unwrap(),
            "--surface2",
            bad.to_str().unwrap(),
        ])
        .assert()
        .code(2);
    let e = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(e.contains("--surface2") && !e.contains("panicked"), "{e}");
}

/// `persson` on Table 1's sum surface with a 1 mm roll-off.
const PERSSON: [&str; 11] = [
    "persson",
    "--roughness",
    "1.41um",
    "--slope",
    "0.107",
    "--modulus",
    "112.1GPa",
    "--conductivity",
    "16.6W/mK",
    "--rolloff",
    "1mm",
];

#[test]
fn persson_runs_a_pressure_range_and_plots_it() {
    let dir = tempfile::tempdir().unwrap();
    let plot = dir.path().join("p.svg");
    let mut args: Vec<&str> = PERSSON.to_vec();
    args.extend(["--pressure", "0.1MPa:100MPa:log:7"]);
    args.extend(["--plot", plot.to_str().unwrap()]);
    let v = common::json(&args);
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 7);
    assert!((rows[0]["pressure"].as_f64().unwrap() / 1e5 - 1.0).abs() < 1e-12);
    // Barber's analogy row by row: h_c = k_s K / E*
    for r in rows {
        let (k, h) = (
            r["stiffness"].as_f64().unwrap(),
            r["contact_conductance"].as_f64().unwrap(),
        );
        assert!(common::rel(h, 16.6 * k / 112.1e9) < 1e-14);
    }
    assert!(std::fs::read_to_string(&plot).unwrap().contains("A/A0"));
    // the readable summary carries the units
    let mut args: Vec<&str> = PERSSON.to_vec();
    args.extend(["--format", "table", "--pressure", "1MPa"]);
    let out = bin().args(&args).assert().success();
    let text = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    for unit in ["[MPa]", "[um]", "[Pa/m]", "W/(m^2 K)", "GPa"] {
        assert!(text.contains(unit), "{unit}: {text}");
    }
}

#[test]
fn persson_reads_a_spectrum_file_and_gives_the_uncorrected_closed_form() {
    // C = C0 (q/q0)^-3.6 (Hurst 0.8) from 1 mm to 1 um; M_2 in closed form
    let (q0, q1, c0, hurst) = (
        2.0 * std::f64::consts::PI / 1e-3,
        2.0 * std::f64::consts::PI / 1e-6,
        1e-20,
        0.8,
    );
    let mut s = String::from("q [rad/m],C [m^4]\n");
    for i in 0..=300 {
        let q = q0 * (q1 / q0).powf(i as f64 / 300.0);
        s.push_str(&format!(
            "{q:e},{:e}\n",
            c0 * (q / q0).powf(-2.0 * (1.0 + hurst))
        ));
    }
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("psd.csv");
    std::fs::write(&path, s).unwrap();
    let v = common::json(&[
        "persson",
        "--spectrum",
        path.to_str().unwrap(),
        "--modulus",
        "100GPa",
        "--correction",
        "persson",
        "--pressure",
        "1MPa",
    ]);
    let e = 2.0 - 2.0 * hurst;
    let m2 =
        2.0 * std::f64::consts::PI * c0 * q0.powf(2.0 + 2.0 * hurst) * (q1.powf(e) - q0.powf(e))
            / e;
    let area = v["rows"][0]["area_fraction"].as_f64().unwrap();
    let x = std::f64::consts::SQRT_2 * 1e6 / (100e9 * m2.sqrt());
    // erf of a small argument by its series to x^7 (x is ~1e-3 here: exact to 1e-15)
    let erf = 2.0 / std::f64::consts::PI.sqrt()
        * (x - x.powi(3) / 3.0 + x.powi(5) / 10.0 - x.powi(7) / 42.0);
    assert!(common::rel(area, erf) < 1e-9, "{area} {erf}");
    assert_eq!(v["spectrum"]["source"], "samples");
    // a negative value in the file is refused naming the sample; so is a line of text
    std::fs::write(&path, "q,C\n1e3,1e-20\n1e4,-1e-22\n").unwrap();
    common::refused_with(
        &[
            "persson",
            "--spectrum",
            path.to_str().unwrap(),
            "--modulus",
            "100GPa",
            "--pressure",
            "1MPa",
        ],
        2,
        "not negative",
    );
    std::fs::write(&path, "q,C\n1e3,1e-20\nfoo,bar\n").unwrap();
    common::refused_with(
        &[
            "persson",
            "--spectrum",
            path.to_str().unwrap(),
            "--modulus",
            "100GPa",
            "--pressure",
            "1MPa",
        ],
        2,
        "line 3",
    );
}

#[test]
fn persson_refuses_bad_input_naming_it() {
    let with = |extra: &[&str], needle: &str| {
        let mut args: Vec<&str> = PERSSON.to_vec();
        args.extend(extra);
        common::refused_with(&args, 2, needle);
    };
    with(&["--pressure", "1MPa", "--hurst", "1"], "hurst");
    with(&["--pressure", "1MPa", "--gamma", "0"], "gamma");
    with(
        &["--pressure", "1MPa", "--long-cutoff", "0.1mm"],
        "long-cutoff",
    );
    with(
        &["--pressure", "1MPa", "--short-cutoff", "1um"],
        "short-cutoff",
    );
    with(&["--pressure", "-1MPa:1MPa:lin:3"], "pressure");
    with(&[], "pressure");
    // a load, a radius or a hardness is not Persson's: no such flag
    with(&["--pressure", "1MPa", "--load", "50N"], "--load");
    let dir = tempfile::tempdir().unwrap();
    let map = dir.path().join("m.csv");
    std::fs::write(&map, "0 1e-6\n2e-6 0\n").unwrap();
    common::refused_with(
        &[
            "persson",
            "--height-map",
            map.to_str().unwrap(),
            "--modulus",
            "1GPa",
            "--pressure",
            "1MPa",
        ],
        2,
        "--pixel",
    );
}

/// A 128 x 128 height map in um: a realised self-affine surface (Hurst 0.8, sigma
/// 0.5 um, roll-off 16 um, the library's generator) with a tilt, as a profilometer would
/// give it.
fn map_text() -> String {
    use roughcontact::bem::surface::{generate, spectrum_for, SpectrumSpec};
    let (n, d) = (128, 1e-6);
    let spec = SpectrumSpec {
        roughness: 0.5e-6,
        slope: 0.15,
        hurst: 0.8,
        rolloff: Some(16e-6),
    };
    let q = spectrum_for(&spec, n, d).unwrap();
    let z = generate(&spec, q, n, d, &roughcontact::bem::fft2::Fft2::new(n), 5).heights;
    let mut s = String::new();
    for i in 0..n {
        let row: Vec<String> = (0..n)
            .map(|j| format!("{}", z[i * n + j] * 1e6 + 0.002 * j as f64))
            .collect();
        s.push_str(&row.join(" "));
        s.push('\n');
    }
    s
}

#[test]
fn a_height_maps_spectrum_is_reported_written_plotted_and_read_back_by_persson() {
    let dir = tempfile::tempdir().unwrap();
    let (map, psd, plot) = (
        dir.path().join("m.csv"),
        dir.path().join("psd.csv"),
        dir.path().join("psd.svg"),
    );
    std::fs::write(&map, map_text()).unwrap();
    let (m, p, g) = (
        map.to_str().unwrap(),
        psd.to_str().unwrap(),
        plot.to_str().unwrap(),
    );
    let v = common::json(&[
        "surface", m, "--pixel", "1um", "--z-unit", "1um", "--psd", p, "--plot", g,
    ]);
    let s = &v["spectrum"];
    // the periodogram keeps the map's power (Hann window, normalised by its mean square):
    // its h_rms within 5 % of the plane-levelled Sq (+1.4 % here: the window weights the
    // map's middle, the rings beyond N/2 are left out; with the roll-off at the window's
    // size instead, the first rings' power is under-counted, 15 % low: docs/persson.md)
    let (h, sq) = (
        s["height_rms"].as_f64().unwrap(),
        v["roughness"].as_f64().unwrap(),
    );
    assert!(common::rel(h, sq) < 0.05, "{h} {sq}");
    assert_eq!(s["samples"].as_u64().unwrap(), 64);
    assert!(std::fs::read_to_string(&plot).unwrap().contains("C(q)"));
    // the file is what persson --spectrum reads: the same rows as from the map itself
    let args = ["--modulus", "10GPa", "--pressure", "1MPa:30MPa:log:4"];
    let mut a = vec!["persson", "--spectrum", p];
    a.extend(args);
    let from_file = common::json(&a);
    let mut b = vec![
        "persson",
        "--height-map",
        m,
        "--pixel",
        "1um",
        "--z-unit",
        "1um",
    ];
    b.extend(args);
    let from_map = common::json(&b);
    assert_eq!(from_file["rows"], from_map["rows"]);
}

#[test]
fn a_traces_spectrum_is_the_isotropic_surfaces_and_persson_reads_it() {
    // a self-affine profile: 2048 points of 0.5 um, sines of power-law amplitude
    // (Hurst 0.8 above a 64 um roll-off) with phases from a fixed LCG
    let (n, dx) = (2048usize, 0.5e-6);
    let length = n as f64 * dx;
    let mut state = 12345u64;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut z = vec![0.0; n];
    for k in 1..n / 4 {
        let q = 2.0 * std::f64::consts::PI * k as f64 / length;
        let qr = 2.0 * std::f64::consts::PI / 64e-6;
        let amp = if q < qr { 1.0 } else { (q / qr).powf(-1.3) };
        let phase = 2.0 * std::f64::consts::PI * next();
        for (i, v) in z.iter_mut().enumerate() {
            *v += amp * (q * i as f64 * dx + phase).sin();
        }
    }
    let mut s = String::from("x [um],z [um]\n");
    for (i, v) in z.iter().enumerate() {
        s.push_str(&format!("{},{}\n", i as f64 * 0.5, v * 0.05));
    }
    let dir = tempfile::tempdir().unwrap();
    let (trace, psd) = (dir.path().join("t.csv"), dir.path().join("psd.csv"));
    std::fs::write(&trace, s).unwrap();
    let (t, p) = (trace.to_str().unwrap(), psd.to_str().unwrap());
    let v = common::json(&["surface", t, "--psd", p]);
    // the 2-D spectrum's M_0 is the profile's variance (the inversion keeps it: the
    // profile's spectrum is the 2-D one integrated across); within the window's and the
    // bins' 10 % here
    let (h, rq) = (
        v["spectrum"]["height_rms"].as_f64().unwrap(),
        v["roughness"].as_f64().unwrap(),
    );
    assert!(common::rel(h, rq) < 0.1, "{h} {rq}");
    assert!(v["spectrum"]["hurst_fit"]["hurst"].as_f64().is_some());
    assert!(v["profile_psd"]["q"].as_array().unwrap().len() > 10);
    let r = common::json(&[
        "persson",
        "--spectrum",
        p,
        "--modulus",
        "100GPa",
        "--pressure",
        "10MPa",
    ]);
    assert!(r["rows"][0]["area_fraction"].as_f64().unwrap() > 0.0);
}
