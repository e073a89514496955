//! Every figure renders to valid SVG and PNG of sensible size, with its CSV beside it.

use crate::common;
use common::{bin, repo};

/// Width and height from a PNG's IHDR chunk, after checking the signature.
fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR");
    let w = u32::from_be_bytes(bytes[16..20].try_into().unwrap());
    let h = u32::from_be_bytes(bytes[20..24].try_into().unwrap());
    (w, h)
}

fn check_svg(text: &str) {
    assert!(
        text.contains("<svg") && text.trim_end().ends_with("</svg>"),
        "not an SVG"
    );
    assert!(
        text.contains("<text"),
        "an SVG figure without text (labels)"
    );
}

#[test]
fn every_figure_renders_with_its_data() {
    let dir = tempfile::tempdir().unwrap();
    let out = bin()
        .args([
            "figures",
            "--out",
            dir.path().to_str().unwrap(),
            "--data",
            &repo("data/nonconforming-vacuum-bahrami2004.csv"),
        ])
        .assert()
        .success();
    let listed = String::from_utf8_lossy(&out.get_output().stdout)
        .lines()
        .count();
    let expected = [
        ("fig05-pressure", "r (mm)", "P (MPa)"),
        ("fig06-microcontact-radius", "r (mm)", "a_s (um)"),
        ("fig07-microcontact-density", "r (mm)", "n_s (1/mm^2)"),
        ("fig08-microhardness", "r (mm)", "H_mic (GPa)"),
        ("fig09-roughness", "r (mm)", "P (MPa)"),
        ("fig10-dimensionless-profiles", "xi = r / a_L", "P / P0"),
        ("fig11-hardness-effect", "alpha", "P0 / P0_Hz"),
        ("fig12-max-pressure", "alpha", "P0 / P0_Hz"),
        ("fig13-macrocontact-radius", "alpha", "a_L / a_Hz"),
        ("fig16-critical-load", "r (mm)", "P (MPa)"),
        ("greenwood-tripp", "r (mm)", "P (MPa)"),
        (
            "thermal-validation",
            "measured R_j (K/W)",
            "model R_j (K/W)",
        ),
        ("flat-limit", "rho (m)", "R_j (K/W)"),
        (
            "conforming-validation",
            "measured h_c (W/m^2K)",
            "model h_c (W/m^2K)",
        ),
        ("gas-pressure", "gas pressure (Pa)", "h_j (W/(m^2 K))"),
    ];
    assert_eq!(listed, 3 * expected.len());
    for (name, x, y) in expected {
        let png = std::fs::read(dir.path().join(format!("{name}.png"))).unwrap();
        assert_eq!(png_size(&png), (900, 620), "{name}");
        assert!(png.len() > 20_000, "{name}: PNG of {} bytes", png.len());
        let svg = std::fs::read_to_string(dir.path().join(format!("{name}.svg"))).unwrap();
        check_svg(&svg);
        assert!(svg.len() > 5_000, "{name}");
        let csv = std::fs::read_to_string(dir.path().join(format!("{name}.csv"))).unwrap();
        let mut lines = csv.lines();
        assert_eq!(lines.next().unwrap(), format!("series,{x},{y}"), "{name}");
        let rows: Vec<&str> = lines.collect();
        assert!(rows.len() > 20, "{name}: {} rows", rows.len());
        for row in rows.iter().take(50) {
            let fields: Vec<&str> = row.rsplitn(3, ',').collect();
            assert_eq!(fields.len(), 3, "{name}: {row}");
            fields[0].parse::<f64>().unwrap();
            fields[1].parse::<f64>().unwrap();
        }
    }
}

#[test]
fn only_and_list_and_solve_plot() {
    let dir = tempfile::tempdir().unwrap();
    bin()
        .args([
            "figures",
            "--out",
            dir.path().to_str().unwrap(),
            "--only",
            "fig05,fig12",
        ])
        .assert()
        .success();
    let names: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names.len(), 6, "{names:?}");
    let out = bin()
        .args(["figures", "--out", "/tmp/unused", "--list"])
        .assert()
        .success();
    assert!(String::from_utf8_lossy(&out.get_output().stdout).contains("fig16-critical-load"));
    bin()
        .args([
            "figures",
            "--out",
            dir.path().to_str().unwrap(),
            "--only",
            "fig99",
        ])
        .assert()
        .code(2);
    // a refused run leaves no directory behind (issue 39)
    let fresh = dir.path().join("not-made");
    let out = bin()
        .args([
            "figures",
            "--out",
            fresh.to_str().unwrap(),
            "--only",
            "bogus",
        ])
        .assert()
        .code(2);
    let err = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(err.contains("--only: unknown figure \"bogus\""), "{err}");
    assert!(!fresh.exists());
    for (model, file) in [("full", "p.png"), ("approx", "a.svg"), ("both", "b.png")] {
        let path = dir.path().join(file);
        bin()
            .args([
                "solve",
                &repo("examples/table1.toml"),
                "--model",
                model,
                "--plot",
                path.to_str().unwrap(),
            ])
            .assert()
            .success();
        let bytes = std::fs::read(&path).unwrap();
        if file.ends_with(".png") {
            assert_eq!(png_size(&bytes), (900, 620));
        } else {
            check_svg(&String::from_utf8_lossy(&bytes));
        }
    }
    bin()
        .args(["solve", &repo("examples/table1.toml"), "--plot", "x.pdf"])
        .assert()
        .code(2);
}
