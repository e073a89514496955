//! The materials library: its schema (every entry complete, every value in its physical
//! range, every citation in docs/references.md), its agreement with the data sets its
//! values come from, and the 205-point validation run from material names.

use roughcontact::case::data::{read_thermal_data, THERMAL_DATA};
use roughcontact::case::{CaseSpec, Input, Origin};
use roughcontact::materials::{self, Conductivity};
use roughcontact::params::{Body, Key, Param};
use roughcontact::study::validation;
use roughcontact::{ParamError, Solver};

const REFERENCES: &str = include_str!("../../../docs/references.md");
const HEGAZY: &str = include_str!("../../../data/conforming-vacuum-hegazy1985.csv");

#[test]
fn every_entry_is_complete_in_range_and_cited() {
    let lib = materials::library();
    assert_eq!(
        lib.len(),
        materials::LIBRARY.matches("[[entry]]").count(),
        "the compiled-in file parses whole"
    );
    let mut names = Vec::new();
    for m in lib {
        let all: Vec<&str> = std::iter::once(m.name.as_str())
            .chain(m.aliases.iter().map(String::as_str))
            .collect();
        for n in all {
            assert_eq!(n, n.to_ascii_lowercase(), "{n}: names are lowercase");
            assert!(!names.contains(&n.to_string()), "{n} twice");
            names.push(n.to_string());
        }
        assert!(
            m.name == m.alloy || m.name.starts_with(&format!("{}/", m.alloy)),
            "{}: a specimen is alloy/label",
            m.name
        );
        assert!(
            lib.iter().any(|d| d.name == m.alloy),
            "{}: its alloy has a default",
            m.name
        );
        assert!(
            m.aliases.is_empty() || m.is_default(),
            "{}: aliases name defaults",
            m.name
        );
        assert!(!m.title.is_empty() && !m.tests.is_empty(), "{}", m.name);
        assert!((1e9..=1e12).contains(&m.pair_modulus), "{}: E'", m.name);
        assert!(m.poisson > 0.0 && m.poisson <= 0.5, "{}: nu", m.name);
        assert!((0.05e9..=20e9).contains(&m.vickers_c1), "{}: c1", m.name);
        assert!(m.vickers_c2 > -1.0 && m.vickers_c2 <= 0.0, "{}: c2", m.name);
        let ks: Vec<f64> = match &m.conductivity {
            Conductivity::Constant(k) => vec![*k],
            Conductivity::Table(rows) => {
                assert!(!rows.is_empty(), "{}", m.name);
                assert!(
                    rows.windows(2).all(|w| w[1][0] > w[0][0]) && rows[0][0] > 0.0,
                    "{}: temperatures positive and increasing",
                    m.name
                );
                rows.iter().map(|r| r[1]).collect()
            }
        };
        assert!(
            ks.iter().all(|k| (0.1..=2000.0).contains(k)),
            "{}: k",
            m.name
        );
        for source in [
            &m.sources.pair_modulus,
            &m.sources.poisson,
            &m.sources.conductivity,
            &m.sources.vickers,
        ] {
            assert!(
                REFERENCES.contains(&format!("**[{source}]**")),
                "{}: citation [{source}] is not in docs/references.md",
                m.name
            );
        }
    }
}

/// Equal to floating-point rounding (a decimal of the data file times 1e9 against the
/// same decimal written in Pa): 1e-12 relative.
fn same(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-12 * a.abs().max(b.abs()).max(1e-300)
}

fn hegazy_rows() -> Vec<Vec<String>> {
    HEGAZY
        .lines()
        .skip(1)
        .filter(|l| !l.trim().is_empty())
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect()
}

#[test]
fn every_entry_has_the_values_of_the_data_set_rows_it_names() {
    let rows = read_thermal_data(THERMAL_DATA).unwrap();
    let hegazy = hegazy_rows();
    for m in materials::library() {
        for test in &m.tests {
            let sphere: Vec<_> = rows.iter().filter(|r| &r.test == test).collect();
            if !sphere.is_empty() {
                for r in sphere {
                    let num = |k: &str| r.text[k].parse::<f64>().unwrap();
                    assert!(same(num("E_eff_GPa") * 1e9, m.pair_modulus), "{test}");
                    assert!(same(num("c1_GPa") * 1e9, m.vickers_c1), "{test}");
                    assert!(same(num("c2"), m.vickers_c2), "{test}");
                    let k = m.conductivity_at(None).value;
                    assert!(same(num("k_s_W_mK"), k), "{test}");
                }
                continue;
            }
            // Hegazy's flat-flat specimens: the case-id prefix; k at the row's temperature
            let flat: Vec<_> = hegazy
                .iter()
                .filter(|r| r[0].starts_with(test.as_str()))
                .collect();
            assert!(!flat.is_empty(), "{}: no data row {test}", m.name);
            for r in flat {
                let num = |i: usize| r[i].parse::<f64>().unwrap();
                // columns: case_id,a,b,sigma,m,P,T,gas,gas_p,h,k_s,c1,c2,E'
                assert!(same(num(13) * 1e9, m.pair_modulus), "{test}");
                assert!(same(num(11) * 1e9, m.vickers_c1), "{test}");
                assert!(same(num(12), m.vickers_c2), "{test}");
                let k = m.conductivity_at(Some(num(6))).value;
                // the table holds the mean of the specimens tested at one temperature
                // (Ni 200 at 388.15 K: 76.0, 75.7, 75.8): within 0.3 %
                assert!(
                    (k / num(10) - 1.0).abs() < 3e-3,
                    "{test}: {k} vs {}",
                    num(10)
                );
            }
        }
    }
}

#[test]
fn the_205_point_validation_from_material_names_gives_the_same_statistics() {
    let rows = read_thermal_data(THERMAL_DATA).unwrap();
    let by_name = |test: &str| {
        materials::library()
            .iter()
            .find(|m| m.tests.iter().any(|t| t == test))
    };
    // the rows whose specimens the library holds (both bodies one material; not Fisher's
    // nickel on carbon steel, nor Burde's steel of unnamed grade)
    let named: Vec<_> = rows
        .iter()
        .filter(|r| by_name(&r.test).is_some())
        .cloned()
        .collect();
    assert_eq!(named.len(), 205 - 28 - 26);
    let mut from_names = named.clone();
    for row in &mut from_names {
        let m = by_name(&row.test).unwrap();
        for p in [
            Param::Modulus,
            Param::VickersC1,
            Param::VickersC2,
            Param::Conductivity,
        ] {
            row.case.remove(p);
        }
        for b in Body::BOTH {
            set_material(&mut row.case, b, &m.name, Origin::Program).unwrap();
        }
        row.case.apply_materials().unwrap();
    }
    // E' = E / (2 (1 - nu^2)) and k_s = 2 k k / (k + k) are recovered to rounding. On a
    // fixed grid (the solution continuous in the inputs) every point and the statistics
    // agree to 1e-9
    let on_fixed_grid = |rows: &[roughcontact::case::data::ThermalDataRow]| {
        let mut rows = rows.to_vec();
        for row in &mut rows {
            row.case.set(Key::from(Param::GridPoints), 100.0).unwrap();
        }
        rows
    };
    let solver = Solver::default();
    let (fixed_named, fixed_names) = (on_fixed_grid(&named), on_fixed_grid(&from_names));
    let a = validation::validate_thermal(
        &fixed_named,
        "values",
        &solver,
        roughcontact::micro::AsperityModel::Plastic,
        &|| (),
    )
    .unwrap();
    let b = validation::validate_thermal(
        &fixed_names,
        "names",
        &solver,
        roughcontact::micro::AsperityModel::Plastic,
        &|| (),
    )
    .unwrap();
    let close = |x: f64, y: f64, tol: f64| (x - y).abs() <= tol * x.abs().max(1e-12);
    for (x, y) in a.points.iter().zip(&b.points) {
        assert!(close(x.compact, y.compact, 1e-9), "{}", x.case_id);
        assert!(
            close(x.full.unwrap(), y.full.unwrap(), 1e-9),
            "{} {:?} {:?}",
            x.case_id,
            x.full,
            y.full
        );
    }
    let stats = |a: &validation::ThermalValidation, b: &validation::ThermalValidation, tol| {
        for (x, y) in [
            (&a.overall.compact, &b.overall.compact),
            (&a.overall.full, &b.overall.full),
        ] {
            assert!(close(x.rms_relative_error, y.rms_relative_error, tol));
            assert!(close(x.mean_relative_error, y.mean_relative_error, tol));
        }
    };
    stats(&a, &b, 1e-9);
    // At the default accuracy target the grid adapts to the case, and a rounding-level
    // difference can pick another grid (placement and refinement are decisions): each
    // answer is then within the target (1e-4 on P0 and a_L) of the converged one, so the
    // points agree to a few times that (R_L follows a_L, R_s the pressure: 1e-3 allows a
    // factor 5 on each of two answers) and the statistics as closely.
    let a = validation::validate_thermal(
        &named,
        "values",
        &solver,
        roughcontact::micro::AsperityModel::Plastic,
        &|| (),
    )
    .unwrap();
    let b = validation::validate_thermal(
        &from_names,
        "names",
        &solver,
        roughcontact::micro::AsperityModel::Plastic,
        &|| (),
    )
    .unwrap();
    for (x, y) in a.points.iter().zip(&b.points) {
        assert!(
            close(x.full.unwrap(), y.full.unwrap(), 1e-3),
            "{}",
            x.case_id
        );
    }
    stats(&a, &b, 1e-3);
}

/// Names body `b`'s material, as a front end does.
fn set_material(c: &mut CaseSpec, b: Body, name: &str, origin: Origin) -> Result<(), ParamError> {
    c.set_input(Key::body(Param::Material, b), Input::Text(name), origin)
}

#[test]
fn given_values_win_and_the_softer_body_gives_the_hardness() {
    let mut c = CaseSpec::default();
    for (b, name) in [(Body::One, "SS304"), (Body::Two, "al2024")] {
        set_material(&mut c, b, name, Origin::Flag).unwrap();
    }
    c.set(Key::body(Param::Conductivity, Body::One), 20.0)
        .unwrap();
    c.set(Param::Temperature, 405.0).unwrap();
    c.apply_materials().unwrap();
    let al = materials::find("al2024").unwrap();
    let ss = materials::find("ss304").unwrap();
    // the aluminium is softer: its c1, c2
    assert_eq!(c.number(Param::VickersC1), Some(al.vickers_c1));
    assert_eq!(c.body_number(Param::Conductivity, Body::One), Some(20.0));
    assert_eq!(c.body_number(Param::Modulus, Body::One), Some(ss.modulus()));
    let v = c.library_values();
    assert!(v[0].values.iter().all(|x| x.key != "body1.conductivity"));
    assert!(v[1].values.iter().any(|x| x.key == "vickers_c1"));
    // an effective modulus given: no per-body moduli from the library
    let mut c = CaseSpec::default();
    set_material(&mut c, Body::One, "ni200", Origin::Flag).unwrap();
    c.set(Param::Modulus, 100e9).unwrap();
    c.set(Param::Temperature, 390.65).unwrap();
    c.apply_materials().unwrap();
    assert!(!c.contains(Key::body(Param::Modulus, Body::One)));
    // k interpolated in the table: halfway between 388.15 K and 393.15 K
    let k = c.body_number(Param::Conductivity, Body::One).unwrap();
    assert!(
        (k - 0.5 * (75.833_333_333_333_3 + 75.3)).abs() < 1e-9,
        "{k}"
    );
    // unknown names: the close matches
    let e = set_material(&mut CaseSpec::default(), Body::Two, "ss3O4", Origin::Flag).unwrap_err();
    assert!(e.to_string().contains("did you mean ss304"), "{e}");
}

#[test]
fn a_new_temperature_refreshes_the_library_conductivity_only() {
    let mut c = CaseSpec::default();
    set_material(&mut c, Body::One, "ni200", Origin::Flag).unwrap();
    set_material(&mut c, Body::Two, "ss304", Origin::Flag).unwrap();
    c.set(Key::body(Param::Conductivity, Body::Two), 20.0)
        .unwrap();
    c.set(Param::Temperature, 383.15).unwrap();
    c.apply_materials().unwrap();
    assert_eq!(c.body_number(Param::Conductivity, Body::One), Some(75.9));
    c.set(Param::Temperature, 393.15).unwrap();
    c.refresh_library_conductivities().unwrap();
    assert_eq!(c.body_number(Param::Conductivity, Body::One), Some(75.3));
    assert_eq!(c.body_number(Param::Conductivity, Body::Two), Some(20.0));
    assert_eq!(c.library_values()[0].conductivity_temperature, Some(393.15));
}

#[test]
fn a_property_of_the_wrong_kind_in_a_materials_file_is_a_clear_error() {
    let good = materials::LIBRARY;
    assert!(materials::parse(good).is_ok());
    let e = materials::parse(&good.replacen("poisson = 0.3", "poisson = \"0.3\"", 1)).unwrap_err();
    assert!(e.contains("poisson") && e.contains("line"), "{e}");
    let e = materials::parse(&good.replacen("vickers_c2 = -0.26", "", 1)).unwrap_err();
    assert!(e.contains("vickers_c2"), "{e}");
    let e = materials::parse(&good.replacen("poisson = 0.3", "poisson = 0.3\nhardness = 1", 1))
        .unwrap_err();
    assert!(e.contains("hardness"), "{e}");
}

#[test]
fn a_temperature_that_breaks_its_rule_is_refused_by_name() {
    for t in [f64::NAN, -5.0, 0.0, f64::INFINITY] {
        let mut c = CaseSpec::default();
        set_material(&mut c, Body::One, "ni200", Origin::Flag).unwrap();
        c.set(Param::Temperature, t).unwrap();
        let e = c.apply_materials().unwrap_err();
        assert_eq!(
            e.param().map(|n| n.name()),
            Some("temperature".to_string()),
            "{t}"
        );
    }
}
