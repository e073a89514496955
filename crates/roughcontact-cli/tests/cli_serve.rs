//! `roughcontact serve` through a real server on a loopback port: every endpoint, the
//! Table 1 case byte for byte equal to the CLI's JSON, each kind of bad input as a 400
//! naming its parameter, oversize bodies as 413, a load the model cannot carry as 422, a
//! timeout as 503, and the server still answering afterwards.

use crate::common;
use common::{bin, table1};

use std::io::{BufRead, BufReader};
use std::process::{Child, Stdio};

use serde_json::{json, Value};

/// A server on a free loopback port, killed when dropped.
struct Server {
    child: Child,
    url: String,
    agent: ureq::Agent,
}

impl Server {
    fn start(extra: &[&str]) -> Self {
        let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_roughcontact"))
            .args(["serve", "--port", "0"])
            .args(extra)
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("server starts");
        let mut line = String::new();
        BufReader::new(child.stdout.take().expect("stdout"))
            .read_line(&mut line)
            .expect("the server prints its URL");
        let url = line
            .split_whitespace()
            .find(|w| w.starts_with("http://127.0.0.1:"))
            .unwrap_or_else(|| panic!("no URL in {line:?}"))
            .trim_end_matches('/')
            .to_string();
        let agent = ureq::Agent::config_builder()
            .http_status_as_error(false)
            .build()
            .into();
        Self { child, url, agent }
    }

    /// `(status, content type, body)` of a POST of `body`.
    fn post(&self, path: &str, body: &[u8]) -> (u16, String, String) {
        let mut r = self
            .agent
            .post(format!("{}{path}", self.url))
            .header("content-type", "application/json")
            .send(body)
            .expect("the server answers");
        let ct = r
            .headers()
            .get("content-type")
            .and_then(|v| v.to_str().ok())
            .unwrap_or("")
            .to_string();
        (
            r.status().as_u16(),
            ct,
            r.body_mut().read_to_string().expect("body"),
        )
    }

    fn post_json(&self, path: &str, body: &Value) -> (u16, Value) {
        let (status, ct, text) = self.post(path, body.to_string().as_bytes());
        assert_eq!(ct, "application/json", "{path}: {text}");
        (status, serde_json::from_str(&text).expect("JSON"))
    }

    fn get(&self, path: &str) -> (u16, String) {
        let mut r = self
            .agent
            .get(format!("{}{path}", self.url))
            .call()
            .expect("the server answers");
        (
            r.status().as_u16(),
            r.body_mut().read_to_string().expect("body"),
        )
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// The Table 1 case as the API takes it (the TOML keys, values as in the case file).
fn table1_case() -> Value {
    let text = std::fs::read_to_string(table1()).unwrap();
    let table: toml::Table = text.parse().unwrap();
    serde_json::to_value(table).unwrap()
}

fn cli_json(args: &[&str]) -> String {
    let out = bin()
        .args(args)
        .args(["--format", "json"])
        .assert()
        .success();
    String::from_utf8(out.get_output().stdout.clone()).unwrap()
}

/// The CLI's JSON as a result embedded in the page's view: without the document's
/// `schema_version` (the view carries it once, at its top).
fn embedded(cli: &str) -> Value {
    let mut v: Value = serde_json::from_str(cli).unwrap();
    let version = v.as_object_mut().unwrap().remove("schema_version");
    assert_eq!(version, Some(json!(roughcontact::schema::SCHEMA_VERSION)));
    v
}

/// The page takes the elastic-plastic summits: the view's summary has the regimes' rows
/// and its result is the CLI's; the form offers the law and the yield strength.
#[test]
fn the_page_answers_with_elastic_plastic_summits() {
    let s = Server::start(&[]);
    let mut case = table1_case();
    case["conductivity"] = json!("16.6W/mK");
    case["body_radius"] = json!("12.5mm");
    case["asperity_model"] = json!("elastoplastic");
    case["summit_radius"] = json!("20um");
    case["summit_density"] = json!("2000/mm^2");
    let (status, view) = s.post_json("/api/view", &case);
    assert_eq!(status, 200, "{view}");
    let rows: Vec<&Value> = view["summary"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|sec| sec["rows"].as_array().unwrap())
        .collect();
    assert!(
        rows.iter().any(|r| r[0] == "load by regime"),
        "no regimes in {rows:?}"
    );
    let cli = cli_json(&[
        "thermal",
        &table1(),
        "--conductivity",
        "16.6W/mK",
        "--body-radius",
        "12.5mm",
        "--asperity-model",
        "elastoplastic",
        "--summit-radius",
        "20um",
        "--summit-density",
        "2000/mm^2",
    ]);
    assert_eq!(view["result"], embedded(&cli));
    let (status, page) = s.get("/");
    assert_eq!(status, 200);
    for needle in ["kogut_etsion", "elastoplastic", "yield_strength"] {
        assert!(page.contains(needle), "the form has no {needle}");
    }
}

#[test]
fn every_endpoint_answers_table1_exactly_as_the_cli() {
    let s = Server::start(&[]);
    let case = table1_case();
    let (status, ct, solve) = s.post("/api/solve", case.to_string().as_bytes());
    assert_eq!((status, ct.as_str()), (200, "application/json"));
    assert_eq!(solve, cli_json(&["solve", &table1()]), "solve");
    let (status, _, hertz) = s.post("/api/hertz", case.to_string().as_bytes());
    assert_eq!(status, 200);
    assert_eq!(hertz, cli_json(&["hertz", &table1()]), "hertz");
    let mut thermal_case = case.clone();
    thermal_case["conductivity"] = json!("16.6W/mK");
    thermal_case["body_radius"] = json!("12.5mm");
    let table1 = table1();
    let thermal_flags = [
        "thermal",
        table1.as_str(),
        "--conductivity",
        "16.6W/mK",
        "--body-radius",
        "12.5mm",
    ];
    // each case posted to the thermal endpoint is answered as the CLI answers the same case
    // through its flags
    let answers_as_the_cli = |case: &Value, flags: &[&str], what: &str| {
        let (status, _, text) = s.post("/api/thermal", case.to_string().as_bytes());
        assert_eq!(status, 200, "{what}: {text}");
        assert_eq!(text, cli_json(flags), "{what}");
    };
    answers_as_the_cli(&thermal_case, &thermal_flags, "thermal");
    // a filled gap: the web API's keys are the table's
    let mut filled = thermal_case.clone();
    filled["gap_fill"] = json!("grease");
    filled["fill_conductivity"] = json!("0.2W/mK");
    let fill_flags = ["--gap-fill", "grease", "--fill-conductivity", "0.2W/mK"];
    answers_as_the_cli(
        &filled,
        &[&thermal_flags[..], &fill_flags].concat(),
        "a fill",
    );
    // a coated body: per-body keys of the table
    let coated = json!({"load": 50, "radius": 0.025, "roughness": "1.41um", "slope": 0.107,
        "modulus": "112.1GPa", "vickers_c1": "6.27GPa", "vickers_c2": -0.15, "body_radius": "12.5mm",
        "body1": {"conductivity": "16.6W/mK", "coating_thickness": "5um", "coating_conductivity": "420W/mK"},
        "body2": {"conductivity": "16.6W/mK"}});
    let coated_flags = [
        "thermal",
        table1.as_str(),
        "--conductivity1",
        "16.6W/mK",
        "--conductivity2",
        "16.6W/mK",
        "--body-radius",
        "12.5mm",
        "--coating-thickness1",
        "5um",
        "--coating-conductivity1",
        "420W/mK",
    ];
    answers_as_the_cli(&coated, &coated_flags, "a coating");
    // a coated body unloaded
    let mut coated_unloaded = coated.clone();
    coated_unloaded["unload_from"] = json!("500N");
    answers_as_the_cli(
        &coated_unloaded,
        &[&coated_flags[..], &["--unload-from", "500N"]].concat(),
        "a coating unloaded",
    );
    // unloaded from 500 N, and the view's chart with both branches
    let mut unloaded = thermal_case.clone();
    unloaded["unload_from"] = json!("500N");
    let unload_flags = ["--unload-from", "500N"];
    answers_as_the_cli(
        &unloaded,
        &[&thermal_flags[..], &unload_flags].concat(),
        "unloaded",
    );
    // unloaded in a gas and with a fill: the gaps of the flattened surface
    let mut in_gas = unloaded.clone();
    in_gas["gas"] = json!("nitrogen");
    in_gas["gas_pressure"] = json!("1atm");
    in_gas["temperature"] = json!("300K");
    in_gas["accommodation"] = json!(0.8);
    let gas_flags = common::gas_at_1atm("nitrogen");
    answers_as_the_cli(
        &in_gas,
        &[&thermal_flags[..], &unload_flags, &gas_flags].concat(),
        "unloaded in a gas",
    );
    let mut filled_unloaded = filled.clone();
    filled_unloaded["unload_from"] = json!("500N");
    answers_as_the_cli(
        &filled_unloaded,
        &[&thermal_flags[..], &fill_flags, &unload_flags].concat(),
        "a fill unloaded",
    );
    let (status, view) = s.post_json("/api/view", &unloaded);
    assert_eq!(status, 200, "{view}");
    assert!(
        view["resistance_svg"]
            .as_str()
            .unwrap()
            .contains("unloaded from 500 N"),
        "the view's chart shows the unloading branch"
    );
    unloaded["unload_from"] = json!("40N");
    let (status, refused) = s.post_json("/api/thermal", &unloaded);
    assert_eq!(status, 400, "{refused}");
    assert_eq!(refused["error"]["parameter"], "unload_from", "{refused}");
    // per-body values nested or flat, numbers as numbers: the same case
    let nested = json!({"load": 50, "radius": 0.025, "roughness": "1.41um", "slope": 0.107,
        "vickers_c1": "6.27GPa", "vickers_c2": -0.15,
        "body1": {"modulus": "112.1GPa", "poisson": 0}, "body2": {"modulus": "1e30", "poisson": 0}});
    let flat = json!({"load": 50, "radius": 0.025, "roughness": "1.41um", "slope": 0.107,
        "vickers_c1": "6.27GPa", "vickers_c2": -0.15,
        "body1.modulus": "112.1GPa", "body1.poisson": 0, "body2.modulus": "1e30", "body2.poisson": 0});
    let (a, va) = s.post_json("/api/solve", &nested);
    let (b, vb) = s.post_json("/api/solve", &flat);
    assert_eq!((a, b), (200, 200), "{va}");
    assert_eq!(va, vb);
    // the page's view: the CLI's summary rows, both figures, the downloads
    let (status, view) = s.post_json("/api/view", &thermal_case);
    assert_eq!(status, 200);
    assert_eq!(
        view.as_object().unwrap().keys().next().map(String::as_str),
        Some("schema_version"),
        "every answer of the API begins with its schema version"
    );
    let rows: Vec<&Value> = view["summary"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|sec| sec["rows"].as_array().unwrap())
        .collect();
    let p0 = rows
        .iter()
        .find(|r| r[0] == "max pressure P0")
        .expect("P0 row");
    assert!(p0[1].as_str().unwrap().starts_with("314.32 MPa"), "{p0}");
    assert!(view["pressure_svg"].as_str().unwrap().starts_with("<svg"));
    assert!(view["resistance_svg"].as_str().unwrap().starts_with("<svg"));
    assert_eq!(
        view["result"],
        embedded(&cli_json(&thermal_flags)),
        "the view's result is the CLI's JSON"
    );
    assert!(view["profile_csv"].as_str().unwrap().starts_with("r [m],"));
    // the view without thermal inputs: mechanics, and why there is no resistance
    let (status, view) = s.post_json("/api/view", &case);
    assert_eq!(status, 200);
    assert_eq!(view["thermal_error"]["parameter"], "conductivity");
    assert!(view["resistance_svg"].is_null());
    // the page and the document
    let (status, page) = s.get("/");
    assert_eq!(status, 200);
    // every key but files and the options of reading them (the server reads no files)
    for key in roughcontact::params::Command::Thermal.keys() {
        use roughcontact::params::{Group, Kind};
        let info = key.param.info();
        if info.kind == Kind::File || matches!(info.group, Group::Surface | Group::Heights) {
            continue;
        }
        let name = key.spelled(roughcontact::params::FrontEnd::Toml);
        assert!(
            page.contains(&format!("name=\"{name}\"")),
            "the form lacks {name}"
        );
    }
    let (status, doc) = s.get("/api/openapi.json");
    assert_eq!(status, 200);
    let doc: Value = serde_json::from_str(&doc).unwrap();
    assert_eq!(doc["openapi"], "3.1.0");
    for path in [
        "/api/hertz",
        "/api/solve",
        "/api/thermal",
        "/api/persson",
        "/api/view",
    ] {
        assert!(doc["paths"][path]["post"].is_object(), "{path}");
    }
    let (status, _) = s.get("/api/nothing");
    assert_eq!(status, 404);
}

#[test]
fn persson_is_served_as_the_cli_answers_it_and_a_file_is_refused() {
    let s = Server::start(&[]);
    let case = json!({"roughness": "1.41um", "slope": 0.107, "modulus": "112.1GPa",
        "conductivity": "16.6W/mK", "rolloff": "1mm", "hurst": 0.8, "pressure": "1MPa"});
    let args = [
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
        "--hurst",
        "0.8",
        "--pressure",
        "1MPa",
    ];
    let (status, _, text) = s.post("/api/persson", case.to_string().as_bytes());
    assert_eq!(status, 200, "{text}");
    assert_eq!(text, cli_json(&args));
    // with a gas the distribution of separations is about 50 times the work: more than the
    // light lane's, answered on the heavy one, the same as the CLI's
    let mut gas = case.clone();
    gas["gas"] = json!("air");
    gas["gas_pressure"] = json!("1atm");
    gas["temperature"] = json!("300K");
    gas["accommodation"] = json!(0.8);
    let (status, _, text) = s.post("/api/persson", gas.to_string().as_bytes());
    assert_eq!(status, 200, "{text}");
    let mut with_gas = args.to_vec();
    with_gas.extend(common::gas_at_1atm("air"));
    assert_eq!(text, cli_json(&with_gas));
    // the server reads no spectrum file
    let mut file = case.clone();
    file["spectrum"] = json!("/etc/passwd");
    let (status, body) = s.post_json("/api/persson", &file);
    assert_eq!(status, 400, "{body}");
    // more work than the server's limit: refused, not computed
    let small = Server::start(&["--max-work", "1e7"]);
    let (status, body) = small.post_json("/api/persson", &gas);
    assert_eq!(status, 422, "{body}");
    assert_eq!(body["error"]["code"], "work_limit", "{body}");
}

/// Posts `case` to solve and expects a 400 naming `parameter`, its message containing
/// `needle`.
fn refused(s: &Server, case: &Value, parameter: Option<&str>, needle: &str) {
    let (status, body) = s.post_json("/api/solve", case);
    assert_eq!(status, 400, "{case}: {body}");
    let e = &body["error"];
    assert_eq!(e["parameter"].as_str(), parameter, "{case}: {body}");
    let message = e["message"].as_str().unwrap();
    assert!(message.contains(needle), "{message:?} lacks {needle:?}");
    assert!(!message.contains("panicked") && !message.contains("RUST_BACKTRACE"));
}

#[test]
fn each_kind_of_bad_input_is_a_400_naming_the_parameter() {
    let s = Server::start(&[]);
    let with = |key: &str, value: Value| {
        let mut c = table1_case();
        c[key] = value;
        c
    };
    refused(
        &s,
        &with("radius", json!("-25mm")),
        Some("radius"),
        "must be finite and > 0",
    );
    refused(
        &s,
        &with("radius", json!("25 parsecs")),
        Some("radius"),
        "unknown unit",
    );
    refused(&s, &with("radius", json!([1, 2])), Some("radius"), "array");
    refused(&s, &with("radius", json!(true)), Some("radius"), "boolean");
    refused(&s, &with("slope", json!(-1.0)), Some("slope"), "must be");
    refused(
        &s,
        &with("lod", json!("50N")),
        Some("lod"),
        "did you mean load",
    );
    refused(&s, &with("model", json!("best")), Some("model"), "full");
    refused(
        &s,
        &with("grid_points", json!(5000)),
        Some("grid_points"),
        "at most 1600",
    );
    refused(
        &s,
        &with("grid_points", json!(3.5)),
        Some("grid_points"),
        "integer",
    );
    // a measured surface is a file: refused, the server reads none
    let mut c = table1_case();
    c["body1"] = json!({"surface": "/etc/passwd"});
    refused(&s, &c, Some("body1.surface"), "reads no files");
    let mut c = table1_case();
    c.as_object_mut().unwrap().remove("load");
    refused(&s, &c, Some("load"), "missing");
    let conflict = with("body1", json!({"modulus": "200GPa"}));
    let (status, body) = s.post_json("/api/solve", &conflict);
    assert_eq!(status, 400);
    let names: Vec<&str> = body["error"]["parameters"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(Value::as_str)
        .collect();
    assert!(
        names.contains(&"modulus") && names.contains(&"body1.modulus"),
        "{body}"
    );
    // bodies that are no case at all
    for bad in [&b"[1, 2]"[..], b"{\"radius\": nul", b"", b"\xff\xfe"] {
        let (status, _, text) = s.post("/api/solve", bad);
        let body: Value = serde_json::from_str(&text).expect("a JSON error");
        assert_eq!(status, 400, "{bad:?}: {text}");
        assert_eq!(body["error"]["kind"], "body", "{bad:?}: {text}");
        assert!(body["error"]["parameter"].is_null());
    }
}

#[test]
fn oversize_bodies_are_413_and_the_unanswerable_422() {
    let s = Server::start(&[]);
    let huge = format!("{{\"title\": \"{}\"}}", "x".repeat(100_000));
    let (status, _, text) = s.post("/api/solve", huge.as_bytes());
    assert_eq!(status, 413, "{text}");
    let body: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(body["error"]["kind"], "body");
    assert!(body["error"]["message"].as_str().unwrap().contains("65536"));
    // Table 1 at 50 kN: beyond the peak of the Vickers law (the CLI exits with 3)
    let mut c = table1_case();
    c["load"] = json!("50kN");
    let (status, body) = s.post_json("/api/solve", &c);
    assert_eq!(status, 422, "{body}");
    assert_eq!(body["error"]["kind"], "convergence");
    assert_eq!(body["error"]["code"], "hardness_law_exceeded");
}

#[test]
fn a_computation_past_the_timeout_is_a_503_and_the_server_goes_on() {
    // one worker, 50 ms: 1600 uniform rings take several hundred ms (a dense LU of
    // 1600^2), far beyond
    let s = Server::start(&["--timeout", "0.05", "--workers", "1"]);
    // (the solve runs on the heavy lane; the cancellation stops it at its next
    // iteration, see a_timed_out_request_frees_its_worker)
    let mut slow = table1_case();
    slow["grid_points"] = json!(1600);
    let (status, body) = s.post_json("/api/solve", &slow);
    assert_eq!(status, 503, "{body}");
    assert_eq!(body["error"]["kind"], "timeout");
    // the worker is freed when the slow solve ends; then the server answers again
    let mut ok = false;
    for _ in 0..100 {
        std::thread::sleep(std::time::Duration::from_millis(100));
        let (status, _) = s.post_json("/api/hertz", &table1_case());
        if status == 200 {
            ok = true;
            break;
        }
        assert_eq!(status, 503);
    }
    assert!(ok, "the server never recovered");
}

#[test]
fn binding_beyond_loopback_needs_a_flag() {
    let out = bin()
        .args(["serve", "--bind", "0.0.0.0", "--port", "0"])
        .assert()
        .code(2);
    let e = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(e.contains("--allow-remote"), "{e}");
    bin().args(["serve", "--timeout", "0"]).assert().code(2);
    bin()
        .args(["serve", "--max-grid-points", "5"])
        .assert()
        .code(2);
    // a worker count beyond any machine is refused, not a panic of the pool
    let out = bin()
        .args(["serve", "--port", "0", "--workers", "18446744073709551615"])
        .assert()
        .code(2);
    let e = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(
        e.contains("--workers") && !e.contains("internal error"),
        "{e}"
    );
}

/// Sends `raw` on a new connection and returns what the server answers (until it closes
/// the connection or `wait` passes).
fn raw(s: &Server, raw: &[u8], wait: std::time::Duration) -> String {
    use std::io::{Read, Write};
    let addr = s.url.trim_start_matches("http://");
    let mut c = std::net::TcpStream::connect(addr).unwrap();
    c.set_read_timeout(Some(wait)).unwrap();
    c.write_all(raw).unwrap();
    let mut out = Vec::new();
    let _ = c.read_to_end(&mut out);
    String::from_utf8_lossy(&out).into_owned()
}

fn post_raw(s: &Server, host: &str, extra: &str, body: &str) -> String {
    let request = format!(
        "POST /api/hertz HTTP/1.1\r\nHost: {host}\r\nConnection: close\r\n{extra}\
         Content-Length: {}\r\n\r\n{body}",
        body.len()
    );
    raw(s, request.as_bytes(), std::time::Duration::from_secs(10))
}

#[test]
fn only_the_servers_own_names_and_origins_are_answered() {
    let s = Server::start(&[]);
    let port = s.url.rsplit(':').next().unwrap().to_string();
    let body = table1_case().to_string();
    let json = "Content-Type: application/json\r\n";
    for host in ["127.0.0.1", "localhost", "LOCALHOST", "[::1]"] {
        let out = post_raw(&s, &format!("{host}:{port}"), json, &body);
        assert!(out.starts_with("HTTP/1.1 200"), "{host}: {out}");
    }
    // DNS rebinding: a page of evil.example resolving its name to 127.0.0.1
    let out = post_raw(&s, &format!("evil.example:{port}"), json, &body);
    assert!(out.starts_with("HTTP/1.1 403"), "{out}");
    assert!(out.contains("\"kind\": \"forbidden\""), "{out}");
    let out = raw(
        &s,
        b"GET / HTTP/1.1\r\nHost: evil.example\r\nConnection: close\r\n\r\n",
        std::time::Duration::from_secs(10),
    );
    assert!(out.starts_with("HTTP/1.1 403"), "{out}");
    // a POST from another origin; the server's own origin and none (scripts) are fine
    let host = format!("127.0.0.1:{port}");
    let out = post_raw(
        &s,
        &host,
        &format!("{json}Origin: https://evil.example\r\n"),
        &body,
    );
    assert!(out.starts_with("HTTP/1.1 403"), "{out}");
    let out = post_raw(&s, &host, &format!("{json}Origin: null\r\n"), &body);
    assert!(out.starts_with("HTTP/1.1 403"), "{out}");
    let out = post_raw(
        &s,
        &host,
        &format!("{json}Origin: http://{host}\r\n"),
        &body,
    );
    assert!(out.starts_with("HTTP/1.1 200"), "{out}");
    // bodies a page can send cross-origin without a preflight are refused
    for ct in [
        "text/plain",
        "application/x-www-form-urlencoded",
        "multipart/form-data",
    ] {
        let out = post_raw(&s, &host, &format!("Content-Type: {ct}\r\n"), &body);
        assert!(out.starts_with("HTTP/1.1 415"), "{ct}: {out}");
    }
    let out = post_raw(&s, &host, "", &body);
    assert!(out.starts_with("HTTP/1.1 415"), "{out}");
    let out = post_raw(
        &s,
        &host,
        "Content-Type: application/json; charset=utf-8\r\n",
        &body,
    );
    assert!(out.starts_with("HTTP/1.1 200"), "{out}");
    // --allow-host adds a name
    let s = Server::start(&["--allow-host", "calc.lab"]);
    let port = s.url.rsplit(':').next().unwrap().to_string();
    let out = post_raw(&s, &format!("calc.lab:{port}"), json, &body);
    assert!(out.starts_with("HTTP/1.1 200"), "{out}");
}

#[test]
fn malformed_values_name_their_key_and_every_error_is_json() {
    let s = Server::start(&[]);
    let base = table1_case().to_string();
    let with = |key: &str, value: &str| -> String {
        let inner = base.trim_start_matches('{').trim_end_matches('}');
        format!(
            "{{\"{key}\": {value}, {}}}",
            inner.replacen(&format!("\"{key}\":"), "\"_was\":", 1)
        )
    };
    let _ = with;
    for (key, value) in [
        ("load", "[50]"),
        ("load", "null"),
        ("slope", "{\"x\": 1}"),
        ("load", "1e309"),
        ("grid_points", "9223372036854775808"),
        ("grid_points", "18446744073709551615"),
        ("radius", "-1e309"),
    ] {
        let mut case: serde_json::Map<String, Value> = serde_json::from_str(&base).unwrap();
        case.remove(key);
        let mut text = serde_json::to_string(&case).unwrap();
        text.pop();
        text.push_str(&format!(", \"{key}\": {value}}}"));
        let (status, ct, answer) = s.post("/api/solve", text.as_bytes());
        assert_eq!(ct, "application/json");
        assert_eq!(status, 400, "{key} = {value}: {answer}");
        let body: Value = serde_json::from_str(&answer).unwrap();
        assert_eq!(body["error"]["parameter"], key, "{key} = {value}: {answer}");
    }
    // a method the path does not take: 405 with the JSON error
    let (status, text) = s.get("/api/solve");
    assert_eq!(status, 405, "{text}");
    let body: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(body["error"]["kind"], "method");
}

#[test]
fn slow_and_idle_connections_are_closed() {
    let s = Server::start(&[]);
    let port = s.url.rsplit(':').next().unwrap().to_string();
    // headers that never end: closed after the header timeout (5 s), not held for minutes
    let t = std::time::Instant::now();
    let partial = format!("POST /api/hertz HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nX-Slow: ");
    let _ = raw(&s, partial.as_bytes(), std::time::Duration::from_secs(30));
    let held = t.elapsed();
    assert!(
        held < std::time::Duration::from_secs(15),
        "a partial request was held {held:?}"
    );
    // a body that never arrives: 408 after the body timeout (10 s)
    let t = std::time::Instant::now();
    let partial = format!(
        "POST /api/hertz HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nContent-Type: application/json\r\n\
         Content-Length: 100\r\n\r\n{{\"load\""
    );
    let out = raw(&s, partial.as_bytes(), std::time::Duration::from_secs(30));
    assert!(out.starts_with("HTTP/1.1 408"), "{out}");
    assert!(t.elapsed() < std::time::Duration::from_secs(20));
    // an idle kept-alive connection: closed after the header timeout
    let t = std::time::Instant::now();
    let _ = raw(&s, b"", std::time::Duration::from_secs(30));
    assert!(t.elapsed() < std::time::Duration::from_secs(15));
    // the server still answers
    let (status, _) = s.post_json("/api/hertz", &table1_case());
    assert_eq!(status, 200);
}

#[test]
fn a_timed_out_request_frees_its_worker() {
    // one heavy worker; the page's view of a case near the Hertz limit with a
    // hardness-limited law (alpha = 1e-9, E'/H_mic = 1000) on 1600 uniform rings takes
    // seconds (eleven solves of 13 factorisations each), far beyond the 0.5 s timeout
    let s = Server::start(&["--timeout", "0.5", "--workers", "1"]);
    let slow = json!({
        "load": 1.3333e18, "radius": 1e5, "modulus": 1e11, "roughness": 1e-6,
        "slope": 0.1, "hardness": 1e8, "conductivity": 20, "grid_points": 1600
    });
    let t = std::time::Instant::now();
    let (status, body) = s.post_json("/api/view", &slow);
    assert_eq!(
        status,
        503,
        "{}",
        &body.to_string()[..200.min(body.to_string().len())]
    );
    assert!(t.elapsed() < std::time::Duration::from_secs(3));
    // cancelled at its next iteration (a 1600-ring factorisation is the longest step,
    // a few hundred ms): the heavy lane's worker takes the next expensive request, which
    // would otherwise wait for the view's seconds and time out
    std::thread::sleep(std::time::Duration::from_millis(600));
    let mut quick = table1_case();
    quick["grid_points"] = json!(401);
    let (status, body) = s.post_json("/api/solve", &quick);
    assert_eq!(status, 200, "{body}");
    // a request beyond the server's work limit: 400 naming work_limit
    let mut greedy = table1_case();
    greedy["work_limit"] = json!(1e14);
    let (status, body) = s.post_json("/api/solve", &greedy);
    assert_eq!(status, 400, "{body}");
    assert_eq!(body["error"]["parameter"], "work_limit");
}

/// The page with Persson's law: the sphere's view has the law's curve over the local
/// pressures it sees (P0/1000 to P0), the persson command's own numbers; a flat case under
/// the law is the persson command's answer at its pressure, with the curve around it.
#[test]
fn the_page_draws_persson_on_the_cases_spectrum() {
    let s = Server::start(&[]);
    let mut case = table1_case();
    for k in ["vickers_c1", "vickers_c2"] {
        case.as_object_mut().unwrap().remove(k);
    }
    case["asperity_model"] = json!("persson");
    case["rolloff"] = json!("1mm");
    let (status, view) = s.post_json("/api/view", &case);
    assert_eq!(status, 200, "{view}");
    assert!(
        view["spectrum_svg"].as_str().unwrap().starts_with("<svg"),
        "{view}"
    );
    assert!(view["pressure_svg"].as_str().unwrap().starts_with("<svg"));
    // without the law: no spectrum figure
    let (status, plain) = s.post_json("/api/view", &table1_case());
    assert_eq!(status, 200);
    assert!(plain["spectrum_svg"].is_null());
    // a flat joint under the law: the persson command's JSON at its pressure
    let flat = json!({"radius": "flat", "pressure": "10MPa", "roughness": "1.41um",
        "slope": 0.107, "modulus": "112.1GPa", "rolloff": "1mm", "asperity_model": "persson",
        "conductivity": "16.6W/mK"});
    let (status, view) = s.post_json("/api/view", &flat);
    assert_eq!(status, 200, "{view}");
    assert!(view["spectrum_svg"].as_str().unwrap().starts_with("<svg"));
    assert!(view["pressure_svg"].is_null() && view["profile_csv"].is_null());
    let cli = cli_json(&[
        "persson",
        "--pressure",
        "10MPa",
        "--roughness",
        "1.41um",
        "--slope",
        "0.107",
        "--modulus",
        "112.1GPa",
        "--rolloff",
        "1mm",
        "--conductivity",
        "16.6W/mK",
    ]);
    assert_eq!(view["result"], embedded(&cli));
    let (_, page) = s.get("/");
    assert!(page.contains("spectrum-figure"));
}
