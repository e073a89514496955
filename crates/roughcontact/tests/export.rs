//! Conductance tables for FE codes (`report::conductance_table`): every row is the thermal
//! model's own answer, linear interpolation between rows is within the stated tolerance of
//! the model at pressures the table was not built on, the CalculiX card and the CSV read
//! back to the rows, and bad input is refused naming it.

use roughcontact::params::Param;
use roughcontact::report::{self, ConductanceTable, ThermalOutcome};
use roughcontact::{CaseSpec, Solver};

/// Table 1's material pair (SS 304, the paper's sigma, m, Vickers coefficients and k_s) as
/// a flat-flat joint: no radius, no load.
fn joint(extra: &str) -> CaseSpec {
    CaseSpec::from_toml(
        &format!(
            "roughness = \"1.41um\"\nslope = 0.107\nmodulus = \"112.1GPa\"\n\
             vickers_c1 = \"6.27GPa\"\nvickers_c2 = -0.15\nconductivity = \"16.6W/mK\"\n{extra}"
        ),
        "test",
    )
    .unwrap()
}

/// The thermal model's h_j = h_c + h_g + h_r at pressure `p`, computed here through the
/// `thermal` command independently of the table.
fn model(case: &CaseSpec, p: f64) -> (f64, f64) {
    let mut c = case.clone();
    c.set(Param::Pressure, p).unwrap();
    let ThermalOutcome::One(r) = report::thermal(&c, &Solver::default()).unwrap() else {
        panic!("one model")
    };
    let h_c = r.contact_conductance.unwrap();
    let h_j = h_c + r.gap_conductance.unwrap_or(0.0) + r.radiation_conductance.unwrap_or(0.0);
    (h_j, h_c)
}

/// Linear interpolation of the table at `p` (inside its range).
fn interpolate(t: &ConductanceTable, p: f64) -> (f64, f64) {
    let i = t
        .rows
        .partition_point(|r| r.pressure <= p)
        .clamp(1, t.rows.len() - 1);
    let (a, b) = (&t.rows[i - 1], &t.rows[i]);
    let s = (p - a.pressure) / (b.pressure - a.pressure);
    (
        a.joint_conductance + s * (b.joint_conductance - a.joint_conductance),
        a.contact_conductance + s * (b.contact_conductance - a.contact_conductance),
    )
}

/// Pressures the table was not built on: log-uniform over the range, from a fixed
/// sequence (a Weyl sequence of the golden ratio, so the test is the same every run).
fn off_grid(from: f64, to: f64, n: usize) -> Vec<f64> {
    let g = 0.618_033_988_749_894_9;
    (1..=n)
        .map(|k| from * (to / from).powf((k as f64 * g).fract()))
        .collect()
}

fn check_interpolation(case: &CaseSpec, t: &ConductanceTable, from: f64, to: f64) {
    // the rows are the model's answers
    for r in &t.rows {
        let (h_j, h_c) = model(case, r.pressure);
        assert!((r.joint_conductance / h_j - 1.0).abs() < 1e-12, "{r:?}");
        assert!((r.contact_conductance / h_c - 1.0).abs() < 1e-12, "{r:?}");
    }
    // the asked pressures exactly, bit for bit
    assert_eq!(t.rows.first().unwrap().pressure.to_bits(), from.to_bits());
    assert_eq!(t.rows.last().unwrap().pressure.to_bits(), to.to_bits());
    // monotone
    for w in t.rows.windows(2) {
        assert!(w[1].pressure > w[0].pressure);
        assert!(w[1].joint_conductance > w[0].joint_conductance);
    }
    // within the tolerance at 300 pressures it was not built on (the table's own check is
    // on 7 points an interval; these are others)
    let mut worst = 0.0f64;
    for p in off_grid(from, to, 300) {
        let (h_j, h_c) = model(case, p);
        let (i_j, i_c) = interpolate(t, p);
        worst = worst
            .max((i_j / h_j - 1.0).abs())
            .max((i_c / h_c - 1.0).abs());
    }
    println!(
        "{} rows; largest interpolation error off the grid {worst:.2e} (tolerance {}, the table's own check {:.2e})",
        t.rows.len(),
        t.tolerance,
        t.max_interpolation_error
    );
    assert!(worst <= t.tolerance, "{worst} > {}", t.tolerance);
    assert!(t.max_interpolation_error <= t.tolerance);
}

#[test]
fn table1_pair_in_a_vacuum_over_0_1_to_100_mpa_interpolates_within_its_tolerance() {
    let case = joint("");
    let t = report::conductance_table(&case, 1e5, 1e8, report::DEFAULT_TOLERANCE).unwrap();
    assert!(t
        .rows
        .iter()
        .all(|r| r.gap_conductance.is_none() && r.radiation_conductance.is_none()));
    check_interpolation(&case, &t, 1e5, 1e8);
    // a tighter tolerance takes more rows and holds too
    let tight = report::conductance_table(&case, 1e5, 1e8, 1e-3).unwrap();
    assert!(tight.rows.len() > t.rows.len());
    check_interpolation(&case, &tight, 1e5, 1e8);
}

#[test]
fn table1_pair_in_air_has_the_gap_and_the_radiation_in_the_joint_conductance() {
    let case = joint(
        "gas = \"air\"\ngas_pressure = \"1atm\"\ntemperature = \"300K\"\naccommodation = 0.8\n\
         [body1]\nemissivity = 0.3\n[body2]\nemissivity = 0.3\n",
    );
    let t = report::conductance_table(&case, 1e5, 1e8, report::DEFAULT_TOLERANCE).unwrap();
    assert_eq!(t.temperature, Some(300.0));
    for r in &t.rows {
        let h =
            r.contact_conductance + r.gap_conductance.unwrap() + r.radiation_conductance.unwrap();
        assert!((r.joint_conductance / h - 1.0).abs() < 1e-15);
    }
    check_interpolation(&case, &t, 1e5, 1e8);
    // the CalculiX card carries the temperature as its third column
    let card = report::calculix(&t);
    let data: Vec<&str> = card
        .lines()
        .skip_while(|l| *l != "*GAP CONDUCTANCE")
        .skip(1)
        .collect();
    assert!(data.iter().all(|l| l.split(',').count() == 3), "{card}");
}

/// The card read the way CalculiX reads `*GAP CONDUCTANCE` (its manual; ccx's reader takes
/// each field of a data line as a Fortran F20.0): lines starting `**` are comments, the
/// keyword line, then data lines `conductance, contact pressure[, temperature]`.
#[test]
fn the_calculix_card_and_the_csv_read_back_to_the_rows() {
    let case = joint("");
    let t = report::conductance_table(&case, 1e5, 1e8, report::DEFAULT_TOLERANCE).unwrap();
    let card = report::calculix(&t);
    let mut lines = card.lines().filter(|l| !l.starts_with("**"));
    assert_eq!(lines.next(), Some("*GAP CONDUCTANCE"));
    let data: Vec<(f64, f64)> = lines
        .map(|l| {
            let fields: Vec<&str> = l.split(',').map(str::trim).collect();
            assert_eq!(fields.len(), 2, "{l}");
            assert!(
                fields.iter().all(|f| f.len() <= 20),
                "a field wider than F20.0: {l}"
            );
            (fields[0].parse().unwrap(), fields[1].parse().unwrap())
        })
        .collect();
    assert_eq!(data.len(), t.rows.len());
    for ((h, p), r) in data.iter().zip(&t.rows) {
        // ten significant digits written
        assert!(
            (h / r.joint_conductance - 1.0).abs() < 1e-9 && (p / r.pressure - 1.0).abs() < 1e-9
        );
    }
    let csv = report::csv(&t);
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("pressure [Pa],joint_conductance [W/(m^2 K)],contact_conductance [W/(m^2 K)]")
    );
    for (l, r) in lines.zip(&t.rows) {
        let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
        assert_eq!(v, [r.pressure, r.joint_conductance, r.contact_conductance]);
    }
}

#[test]
fn bad_input_is_refused_naming_it() {
    let case = joint("");
    let refused = |c: &CaseSpec, from: f64, to: f64, tol: f64, what: &str| {
        let e = report::conductance_table(c, from, to, tol)
            .unwrap_err()
            .to_string();
        assert!(e.contains(what), "{what}: {e}");
    };
    // the table's variable given in the case
    refused(
        &joint("load = \"50N\"\nbody_radius = \"12.5mm\"\n"),
        1e5,
        1e8,
        0.005,
        "load",
    );
    refused(&joint("pressure = \"1MPa\"\n"), 1e5, 1e8, 0.005, "pressure");
    // a range that crosses zero, is empty or reversed, or spans more than six decades
    refused(&case, -1e5, 1e8, 0.005, "positive pressure");
    refused(&case, 0.0, 1e8, 0.005, "positive pressure");
    refused(&case, 1e8, 1e5, 0.005, "larger one");
    refused(&case, 1e5, f64::INFINITY, 0.005, "larger one");
    refused(&case, 1.0, 1e8, 0.005, "decades");
    // a tolerance outside its range
    refused(&case, 1e5, 1e8, 0.0, "tolerance");
    refused(&case, 1e5, 1e8, 0.5, "tolerance");
    refused(&case, 1e5, 1e8, f64::NAN, "tolerance");
    // a curved contact
    refused(&joint("radius = \"25mm\"\n"), 1e5, 1e8, 0.005, "flat-flat");
    // a pressure above the microhardness: the model's own refusal, naming the pressure
    refused(&case, 1e8, 1e11, 0.005, "pressure");
}
