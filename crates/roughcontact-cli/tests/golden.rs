//! Golden outputs (issue "A house that holds its shape"): every command's output on a fixed
//! set of cases (every command, model, asperity law, gas, flat joint, range, error), the
//! figures' CSVs and the server's OpenAPI document, byte for byte against the files in
//! `tests/golden/`. A structural change must leave them all identical; a change of
//! behaviour regenerates them on purpose:
//!
//! ```sh
//! ROUGHCONTACT_BLESS=1 cargo test --release -p roughcontact-cli --test cli -- golden::
//! ```
//!
//! and the diff of `tests/golden/` shows what changed. Runs are single-threaded
//! (`RAYON_NUM_THREADS=1`) so that rows written in completion order come in one order.

use crate::common;

use std::path::{Path, PathBuf};

fn golden_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

fn repo(path: &str) -> String {
    common::repo(path)
}

/// What a run gives: its exit code, stdout and stderr, as one text.
fn run(args: &[String]) -> String {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_roughcontact"))
        .args(args)
        .env("RAYON_NUM_THREADS", "1")
        .env_remove("ROUGHCONTACT_MAX_GRID_POINTS")
        .env_remove("ROUGHCONTACT_MAX_SWEEP_CASES")
        .current_dir(repo("."))
        .output()
        .expect("the binary runs");
    format!(
        "exit {}\n--- stdout\n{}--- stderr\n{}",
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    )
}

/// Compares `text` with the golden file `name` (or writes it when blessing); returns a
/// description of the difference.
fn check(name: &str, text: &str) -> Option<String> {
    let path = golden_dir().join(name);
    if std::env::var_os("ROUGHCONTACT_BLESS").is_some() {
        std::fs::create_dir_all(golden_dir()).unwrap();
        std::fs::write(&path, text).unwrap();
        return None;
    }
    let want = match std::fs::read_to_string(&path) {
        Ok(w) => w,
        Err(_) => return Some(format!("{name}: no golden file (bless to create it)")),
    };
    if want == text {
        return None;
    }
    let line = want
        .lines()
        .zip(text.lines())
        .position(|(a, b)| a != b)
        .unwrap_or(want.lines().count().min(text.lines().count()));
    Some(format!(
        "{name}: differs from line {}:\n  golden: {:?}\n  now:    {:?}",
        line + 1,
        want.lines().nth(line).unwrap_or(""),
        text.lines().nth(line).unwrap_or("")
    ))
}

/// The cases: a name and the arguments (`T1` is the Table 1 case file, `T1T` the thermal
/// one, `U1` the uncertainty one).
fn cases() -> Vec<(&'static str, Vec<String>)> {
    let c: &[(&str, &str)] = &[
        ("hertz", "hertz T1 --format json"),
        ("hertz_table", "hertz T1"),
        ("solve_full", "solve T1 --format json"),
        ("solve_full_table", "solve T1"),
        ("solve_approx", "solve T1 --model approx --format json"),
        ("solve_both", "solve T1 --model both --format json"),
        ("solve_improved", "solve T1 --model approx --correlation improved --hardness 3GPa --format json"),
        ("solve_constant_hardness", "solve T1 --hardness 3GPa --format json"),
        ("solve_uniform_grid", "solve T1 --grid-points 200 --format json"),
        ("solve_elastic", "solve --load 50N --radius 25mm --roughness 1.41um --slope 0.107 --modulus 112.1GPa --asperity-model elastic --summit-radius 20um --summit-density 1e10 --format json"),
        ("solve_elastoplastic", "solve T1 --asperity-model elastoplastic --summit-radius 20um --summit-density 2000/mm^2 --format json"),
        ("solve_elastoplastic_table", "solve T1 --asperity-model elastoplastic --summit-radius 20um --summit-density 2000/mm^2 --yield-strength 1.1GPa"),
        ("solve_elastoplastic_refused", "solve T1 --yield-strength 1.1GPa"),
        ("solve_smooth", "solve --load 50N --radius 25mm --roughness 0 --modulus 112.1GPa --format json"),
        ("solve_hertz_limit", "solve --load 3.873e11 --radius 0.0758 --modulus 2439.46 --roughness 7.97e-14 --hardness 3.30e7 --format json"),
        ("solve_flat", "solve --radius flat --pressure 1MPa --roughness 1.41um --slope 0.107 --modulus 112.1GPa --vickers-c1 6.27GPa --vickers-c2 -0.15 --body-radius 12.5mm --format json"),
        ("solve_finite_body", "solve T1 --model approx --body-radius 1mm --format json"),
        ("solve_materials", "solve --material1 ss304 --material2 ss304 --load 50N --radius 25mm --roughness 1.41um --slope 0.107 --format json"),
        ("compare", "compare T1 --hardness 3GPa --summit-radius 20um --summit-density 1e10 --format json"),
        ("compare_table", "compare T1 --hardness 3GPa --summit-radius 20um --summit-density 1e10"),
        ("thermal_full", "thermal T1T --format json"),
        ("thermal_table", "thermal T1T"),
        ("thermal_elastoplastic", "thermal T1T --asperity-model elastoplastic --summit-radius 20um --summit-density 2000/mm^2 --format json"),
        ("thermal_elastic_table", "thermal --load 50N --radius 25mm --roughness 1.41um --slope 0.107 --modulus 112.1GPa --conductivity 16.6W/mK --body-radius 12.5mm --asperity-model elastic --summit-radius 20um --summit-density 2000/mm^2"),
        ("thermal_approx", "thermal T1T --model approx --format json"),
        ("thermal_both", "thermal T1T --model both --format json"),
        ("thermal_exact", "thermal T1T --conductance-law exact --format json"),
        ("thermal_gas", "thermal T1T --gas nitrogen --gas-pressure 1atm --temperature 300K --accommodation 0.8 --format json"),
        ("thermal_radiation", "thermal T1T --temperature 400K --emissivity1 0.3 --emissivity2 0.3 --format json"),
        ("thermal_flat", "thermal --radius flat --pressure 1MPa --roughness 1.41um --slope 0.107 --modulus 112.1GPa --vickers-c1 6.27GPa --vickers-c2 -0.15 --conductivity 16.6W/mK --body-radius 12.5mm --format json"),
        ("thermal_flat_gas", "thermal --radius flat --pressure 1MPa --roughness 1.41um --slope 0.107 --modulus 112.1GPa --vickers-c1 6.27GPa --vickers-c2 -0.15 --conductivity 16.6W/mK --body-radius 12.5mm --gas helium --gas-pressure 10kPa --temperature 300K --accommodation 0.4"),
        ("thermal_flat_elastoplastic", "thermal --radius flat --pressure 1MPa --roughness 1.41um --slope 0.107 --modulus 112.1GPa --vickers-c1 6.27GPa --vickers-c2 -0.15 --conductivity 16.6W/mK --body-radius 12.5mm --asperity-model elastoplastic --summit-radius 20um --summit-density 2000/mm^2 --gas helium --gas-pressure 10kPa --temperature 300K --accommodation 0.4"),
        ("solve_flat_elastoplastic", "solve --radius flat --pressure 1MPa --roughness 1.41um --slope 0.107 --modulus 112.1GPa --vickers-c1 6.27GPa --vickers-c2 -0.15 --asperity-model elastoplastic --summit-radius 20um --summit-density 2000/mm^2 --format json"),
        ("thermal_load_range", "thermal T1T --load 10N:1kN:log:5"),
        ("thermal_pressure_range", "thermal T1T --gas nitrogen --temperature 300K --accommodation 0.8 --gas-pressure 1Pa:100kPa:log:4"),
        ("sweep_grid", "sweep --alpha 0.1,1,10 --tau 100 --modulus-to-hardness 30"),
        ("sweep_loads_jsonl", "sweep T1 --load 10N:100N:log:3 --format jsonl"),
        ("gas", "gas --gas nitrogen --temperature 300K --gas-pressure 1atm --format json"),
        ("gas_table", "gas --gas helium --temperature 400K"),
        ("materials", "materials --format json"),
        ("materials_table", "materials"),
        ("uncertainty", "uncertainty U1 --samples 32 --format json"),
        ("uncertainty_sobol_table", "uncertainty T1T --vary roughness=10% --vary slope=10% --samples 16 --sensitivity sobol"),
        ("deterministic", "deterministic T1 --hardness 3GPa --slope 0.03 --grid 64 --seeds 2 --format json"),
        ("deterministic_steep", "deterministic T1 --hardness 3GPa --grid 64 --seeds 2"),
        ("deterministic_flat", "deterministic --radius flat --roughness 1um --slope 0.2 --modulus 112.1GPa --hardness 3GPa --conductivity 16.6W/mK --window 64um --grid 64 --seeds 2 --pressure 10MPa:100MPa:log:3 --format json"),
        ("deterministic_flat_table", "deterministic --radius flat --roughness 1um --slope 0.2 --modulus 112.1GPa --hardness 3GPa --conductivity 16.6W/mK --window 64um --grid 64 --seeds 2 --pressure 10MPa:100MPa:log:3"),
        ("validate_thermal_table", "validate thermal data/nonconforming-vacuum-bahrami2004.csv"),
        ("validate_conforming_table", "validate conforming data/conforming-vacuum-hegazy1985.csv"),
        ("validate_conforming_elastoplastic", "validate conforming data/conforming-vacuum-hegazy1985.csv --asperity-model elastoplastic"),
        ("validate_thermal_elastoplastic", "validate thermal data/nonconforming-vacuum-bahrami2004.csv --asperity-model elastoplastic"),
        ("validate_elastic_refused", "validate thermal data/nonconforming-vacuum-bahrami2004.csv --asperity-model elastic"),
        ("validate_gas_table", "validate gas data/gas-gap-conforming-song1989-digitised.csv"),
        ("deterministic_table", "deterministic T1 --hardness 3GPa --slope 0.03 --grid 64 --seeds 2"),
        ("validate_thermal", "validate thermal data/nonconforming-vacuum-bahrami2004.csv --format json"),
        ("validate_conforming", "validate conforming data/conforming-vacuum-hegazy1985.csv --format json"),
        ("validate_gas", "validate gas data/gas-gap-conforming-song1989-digitised.csv --format json"),
        ("error_param", "solve T1 --radius -1mm"),
        ("error_unknown", "solve T1 --lod 50N"),
        ("error_conflict", "solve T1 --hardness 3GPa --vickers-c1 5GPa --format json"),
        ("error_hardness_law", "solve T1 --load 50kN"),
        ("error_missing", "thermal T1"),
        ("error_work_limit", "solve --load 1.3333e18 --radius 1e5 --modulus 1e11 --roughness 1e-6 --slope 0.1 --hardness 1e8 --work-limit 1e7"),
    ];
    c.iter()
        .map(|(name, args)| {
            let args = args
                .split_whitespace()
                .map(|a| match a {
                    // Relative to the repository root (the runs' working directory), so that
                    // an error naming the file does not carry the checkout's location.
                    "T1" => "examples/table1.toml".to_string(),
                    "T1T" => "examples/table1-thermal.toml".to_string(),
                    "U1" => "examples/table1-uncertainty.toml".to_string(),
                    other => other.to_string(),
                })
                .collect();
            (*name, args)
        })
        .collect()
}

#[test]
fn every_command_gives_its_golden_output() {
    let failures: Vec<String> = cases()
        .iter()
        .filter_map(|(name, args)| check(&format!("{name}.txt"), &run(args)))
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_figures_csvs_are_golden() {
    let dir = tempfile::tempdir().unwrap();
    let args: Vec<String> = [
        "figures",
        "--out",
        dir.path().to_str().unwrap(),
        "--only",
        "fig05,fig06,fig12",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let log = run(&args);
    assert!(log.starts_with("exit 0"), "{log}");
    let mut csvs: Vec<PathBuf> = std::fs::read_dir(dir.path())
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "csv"))
        .collect();
    csvs.sort();
    assert!(!csvs.is_empty(), "no CSVs: {log}");
    let failures: Vec<String> = csvs
        .iter()
        .filter_map(|p| {
            let name = format!("figure_{}", p.file_name().unwrap().to_string_lossy());
            check(&name, &std::fs::read_to_string(p).unwrap())
        })
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_openapi_document_and_the_pages_view_are_golden() {
    use std::io::{BufRead, BufReader, Read, Write};
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_roughcontact"))
        .args(["serve", "--port", "0"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let mut line = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut line)
        .unwrap();
    let addr = line
        .split_whitespace()
        .find(|w| w.starts_with("http://"))
        .unwrap()
        .trim_start_matches("http://")
        .trim_end_matches('/')
        .to_string();
    let fetch = |request: String| -> String {
        let mut c = std::net::TcpStream::connect(&addr).unwrap();
        c.write_all(request.as_bytes()).unwrap();
        let mut out = String::new();
        c.read_to_string(&mut out).unwrap();
        out.split_once("\r\n\r\n")
            .map(|x| x.1.to_string())
            .unwrap_or_default()
    };
    let openapi = fetch(
        "GET /api/openapi.json HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\r\n".into(),
    );
    // the page's view of the Table 1 thermal case (its summary is the CLI's tables' data)
    let case = r#"{"load": "50N", "radius": "25mm", "roughness": "1.41um", "slope": 0.107,
        "modulus": "112.1GPa", "vickers_c1": "6.27GPa", "vickers_c2": -0.15,
        "conductivity": "16.6W/mK", "body_radius": "12.5mm"}"#;
    let view = fetch(format!(
        "POST /api/view HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n\
         Content-Type: application/json\r\nContent-Length: {}\r\n\r\n{case}",
        case.len()
    ));
    let _ = child.kill();
    let _ = child.wait();
    let failures: Vec<String> = [("openapi.json", openapi), ("view_table1.json", view)]
        .iter()
        .filter_map(|(name, body)| check(name, body))
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
