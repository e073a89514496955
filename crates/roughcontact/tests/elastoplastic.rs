//! The elastic-plastic (Jackson-Green) law in the full solver and through the case: the
//! elastic limit, the order of the laws between the elastic and the hardness-limited
//! answer, force balance, grid convergence, the yield strength from the microhardness,
//! and the refusals.

use roughcontact::micro::elastoplastic::HARDNESS_OVER_YIELD;
use roughcontact::micro::AsperityModel;
use roughcontact::report::{self, SolveReport};
use roughcontact::solver::{Problem, Solution, Solver, SolverConfig};
use roughcontact::{CaseSpec, EquivalentContact, Param};

/// Table 1's contact with summits of 20 um at 2000/mm^2 (the elastic example of docs/guide/greenwood-tripp.md).
fn contact() -> EquivalentContact {
    roughcontact::reference::table1::contact()
}
const BETA: f64 = 20e-6;
const ETA: f64 = 2e9;

fn solve(p: &Problem) -> Solution {
    Solver::default().solve(p).unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a / b - 1.0).abs()
}

#[test]
fn a_yield_strength_far_above_the_pressures_gives_the_elastic_law() {
    let elastic = solve(&Problem::elastic(contact(), 50.0, BETA, ETA).unwrap());
    // S_y = 50 GPa: omega_c = 18 sigma, so no summit within ten sigma of the mean plane yields
    let ep = solve(&Problem::elastoplastic(contact(), 50.0, BETA, ETA, 0.3, 50e9).unwrap());
    // the two laws agree to 1e-9 (the law's tests); the solver's answers to its default
    // accuracy (1e-4) and closer, since the iterations are the same
    assert!(rel(ep.max_pressure, elastic.max_pressure) < 1e-6);
    assert!(rel(ep.macrocontact_radius, elastic.macrocontact_radius) < 1e-6);
    assert!(rel(ep.real_contact_area, elastic.real_contact_area) < 1e-6);
    let r = ep.regimes.unwrap();
    assert!(r.contacts.elastic > 1.0 - 1e-9 && r.load.elastic > 1.0 - 1e-9);
}

#[test]
fn softer_summits_spread_the_contact_monotonically_and_balance_the_load() {
    let mut last: Option<Solution> = None;
    for s_y in [50e9, 5e9, 1.5e9, 0.5e9, 0.2e9] {
        let s = solve(&Problem::elastoplastic(contact(), 50.0, BETA, ETA, 0.3, s_y).unwrap());
        assert!(rel(s.load, 50.0) < 1e-8, "force balance at S_y {s_y}");
        let r = s.regimes.unwrap();
        let sum = r.contacts.elastic + r.contacts.elastic_plastic + r.contacts.fully_plastic;
        assert!((sum - 1.0).abs() < 1e-12);
        if let Some(l) = &last {
            // a lower yield strength: more compliant summits, a lower and wider pressure
            assert!(s.max_pressure < l.max_pressure, "P0 at S_y {s_y}");
            assert!(
                s.macrocontact_radius > l.macrocontact_radius,
                "a_L at S_y {s_y}"
            );
            assert!(
                s.real_contact_area > l.real_contact_area,
                "A_r at S_y {s_y}"
            );
            let lr = l.regimes.unwrap();
            assert!(r.contacts.elastic <= lr.contacts.elastic);
        }
        last = Some(s);
    }
    // at 0.2 GPa (S_y/E' = 1.8e-3) nearly all the load is carried by fully plastic spots
    assert!(last.unwrap().regimes.unwrap().load.fully_plastic > 0.9);
}

#[test]
fn the_full_model_converges_on_its_grids_with_this_law() {
    // from nearly elastic to hardness-limited: the default accuracy against a solve
    // to 1e-7 (the error estimate the solver reports is the test's tolerance: 1e-4)
    for s_y in [5e9, 1.5e9, 0.3e9] {
        let p = Problem::elastoplastic(contact(), 50.0, BETA, ETA, 0.3, s_y).unwrap();
        let coarse = solve(&p);
        let fine = Solver::new(SolverConfig::default().accuracy(1e-7).unwrap())
            .solve(&p)
            .unwrap();
        for (a, b) in [
            (coarse.max_pressure, fine.max_pressure),
            (coarse.macrocontact_radius, fine.macrocontact_radius),
        ] {
            assert!(rel(a, b) < 1e-4, "S_y {s_y}: {a} vs {b}");
        }
    }
}

fn table1(extra: &[(Param, f64)], model: AsperityModel) -> CaseSpec {
    let mut c = CaseSpec::from_toml(
        &std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../examples/table1.toml"
        ))
        .unwrap(),
        "table1.toml",
    )
    .unwrap();
    c.set_choice(Param::AsperityModel, model).unwrap();
    for &(p, v) in extra {
        c.set(p, v).unwrap();
    }
    c
}

#[test]
fn the_yield_strength_comes_from_the_microhardness_when_not_given() {
    let summits = [(Param::SummitRadius, BETA), (Param::SummitDensity, ETA)];
    let from_hardness = table1(&summits, AsperityModel::Elastoplastic);
    // H* = c1 (sigma/m / 1 um)^c2, the compact model's effective microhardness
    let h_star = 6.27e9 * ((1.41e-6 / 1e-6) / 0.107f64).powf(-0.15);
    let mut given = table1(&summits, AsperityModel::Elastoplastic);
    given.remove(Param::VickersC1);
    given.remove(Param::VickersC2);
    given
        .set(Param::YieldStrength, h_star / HARDNESS_OVER_YIELD)
        .unwrap();
    let solver = Solver::default();
    let (a, b) = match (
        report::solve(&from_hardness, &solver).unwrap(),
        report::solve(&given, &solver).unwrap(),
    ) {
        (SolveReport::Full(a), SolveReport::Full(b)) => (a, b),
        _ => panic!("the full model"),
    };
    assert!(rel(a.contact.max_pressure, b.contact.max_pressure) < 1e-9);
    assert!(a.regimes.is_some());
}

#[test]
fn each_law_refuses_the_inputs_it_does_not_take() {
    let solver = Solver::default();
    // a yield strength under the plastic or the elastic law
    for model in [AsperityModel::Plastic, AsperityModel::Elastic] {
        let c = table1(
            &[
                (Param::YieldStrength, 1e9),
                (Param::SummitRadius, BETA),
                (Param::SummitDensity, ETA),
            ],
            model,
        );
        let e = report::solve(&c, &solver).unwrap_err().to_string();
        assert!(
            e.contains("yield_strength") || e.contains("summit_radius"),
            "{e}"
        );
    }
    // the elastoplastic law without summits names them; without any strength, S_y
    let c = table1(&[], AsperityModel::Elastoplastic);
    let e = report::solve(&c, &solver).unwrap_err().to_string();
    assert!(e.contains("summit_radius"), "{e}");
    let mut c = table1(
        &[(Param::SummitRadius, BETA), (Param::SummitDensity, ETA)],
        AsperityModel::Elastoplastic,
    );
    c.remove(Param::VickersC1);
    c.remove(Param::VickersC2);
    let e = report::solve(&c, &solver).unwrap_err().to_string();
    assert!(e.contains("yield_strength"), "{e}");
    // a negative yield strength is named
    let c = table1(
        &[
            (Param::SummitRadius, BETA),
            (Param::SummitDensity, ETA),
            (Param::YieldStrength, -1.0),
        ],
        AsperityModel::Elastoplastic,
    );
    let e = report::solve(&c, &solver).unwrap_err().to_string();
    assert!(e.contains("yield_strength"), "{e}");
}

fn joint_resistance(case: &CaseSpec) -> (f64, f64) {
    match report::thermal(case, &Solver::default()).unwrap() {
        report::ThermalOutcome::One(r) => {
            let x = r.resistance.unwrap();
            (x.micro_resistance, x.joint_resistance)
        }
        _ => panic!("one model"),
    }
}

#[test]
fn the_thermal_network_takes_the_summits_own_spots() {
    let summits = [
        (Param::SummitRadius, BETA),
        (Param::SummitDensity, ETA),
        (Param::Conductivity, 16.6),
        (Param::BodyRadius, 12.5e-3),
    ];
    let mut elastic = table1(&summits, AsperityModel::Elastic);
    elastic.remove(Param::VickersC1);
    elastic.remove(Param::VickersC2);
    let mut stiff = table1(&summits, AsperityModel::Elastoplastic);
    stiff.set(Param::YieldStrength, 50e9).unwrap();
    let (rs_e, rj_e) = joint_resistance(&elastic);
    let (rs_s, rj_s) = joint_resistance(&stiff);
    // an infinite yield strength: the elastic answer (to the solver's iterations, 1e-6)
    assert!(
        rel(rs_s, rs_e) < 1e-6 && rel(rj_s, rj_e) < 1e-6,
        "{rs_s} vs {rs_e}"
    );
    // softer summits: more real area, a lower R_s; plastic CMY microcontacts lower still
    // at Table 1 (the descriptions differ: the order, not a value, is the check)
    let plastic = table1(&summits[2..], AsperityModel::Plastic);
    let ep = table1(&summits, AsperityModel::Elastoplastic);
    let (rs_ep, _) = joint_resistance(&ep);
    let (rs_p, _) = joint_resistance(&plastic);
    assert!(rs_ep < rs_e, "{rs_ep} vs {rs_e}");
    println!("R_s at Table 1: elastic {rs_e:.4}, elastoplastic {rs_ep:.4}, plastic {rs_p:.4} K/W");
}

/// A flat-flat joint of Table 1's surface (sigma 1.41 um, m 0.107, E' 112.1 GPa) with the
/// summits, `k_s` 16.6 W/mK, at nominal pressure `p`.
fn flat(p: f64, model: AsperityModel, extra: &[(Param, f64)]) -> CaseSpec {
    let mut c = CaseSpec::default();
    c.set(Param::Radius, f64::INFINITY).unwrap();
    for (k, v) in [
        (Param::Pressure, p),
        (Param::Roughness, 1.41e-6),
        (Param::Slope, 0.107),
        (Param::Modulus, 112.1e9),
        (Param::Conductivity, 16.6),
    ]
    .into_iter()
    .chain(extra.iter().copied())
    {
        c.set(k, v).unwrap();
    }
    c.set_choice(Param::AsperityModel, model).unwrap();
    c
}

/// The contact conductance of a flat joint and its plastic (CMY) and elastic (Mikic)
/// conductances beside it, W/m^2K; the load's share on fully plastic spots.
fn flat_conductances(c: &CaseSpec) -> (f64, f64, f64, f64) {
    match report::thermal(c, &Solver::default()).unwrap() {
        report::ThermalOutcome::One(r) => {
            let plastic_share = match &r.mechanics {
                report::Mechanics::Conforming(m) => m.regimes.unwrap().load.fully_plastic,
                _ => panic!("the conforming model"),
            };
            (
                r.contact_conductance.unwrap(),
                r.plastic_contact_conductance.unwrap(),
                r.elastic_contact_conductance.unwrap(),
                plastic_share,
            )
        }
        _ => panic!("one model"),
    }
}

#[test]
fn a_flat_joint_of_these_summits_tends_to_mikic_when_stiff_and_to_cmy_when_soft() {
    let summits = [(Param::SummitRadius, BETA), (Param::SummitDensity, ETA)];
    for p in [1e5, 1e6, 1e7] {
        // S_y = 1000 GPa: every spot elastic; the GW spots' conductance against Mikic's
        // correlation (a different description of the surface: measured 7-15 % lower
        // here, within the tens of per cent the note expects; 20 % is the bound)
        let stiff = [
            summits[0],
            summits[1],
            (Param::YieldStrength, 1e12),
            (Param::Hardness, 1e9),
        ];
        let (h, _, mikic, _) = flat_conductances(&flat(p, AsperityModel::Elastoplastic, &stiff));
        assert!(
            rel(h, mikic) < 0.2,
            "elastic at {p} Pa: {h} vs Mikic {mikic}"
        );
        // a constant hardness of 1 GPa, S_y = H/2.8: almost every spot fully plastic; the
        // spots' conductance against CMY's at the same hardness (measured within 1.5 % at
        // P/H <= 1e-3, 10 % at 1e-2, where GW's real area grows faster than CMY's)
        let soft = [summits[0], summits[1], (Param::Hardness, 1e9)];
        let (h, cmy, _, share) = flat_conductances(&flat(p, AsperityModel::Elastoplastic, &soft));
        assert!(share > 0.95, "fully plastic share at {p} Pa: {share}");
        let bound = if p <= 1e6 { 0.03 } else { 0.15 };
        assert!(rel(h, cmy) < bound, "plastic at {p} Pa: {h} vs CMY {cmy}");
    }
}

#[test]
fn a_flat_joint_of_these_summits_carries_the_nominal_pressure() {
    use roughcontact::micro::MicrocontactLaw as _;
    let law = roughcontact::micro::elastoplastic::ElastoplasticLaw::new(
        1.41e-6, BETA, ETA, 112.1e9, 0.3, 1.5e9,
    )
    .unwrap();
    for p in [1e3, 1e5, 1e7, 1e8] {
        let j = roughcontact::conforming::summit_joint(&law, 1.41e-6, p, Param::Pressure).unwrap();
        // the bisection's floor, 1e-13 of the separation, moves P by far less than 1e-9
        assert!(rel(law.pressure(j.state.separation).0, p) < 1e-9, "{p}");
        assert!(rel(j.state.microhardness * j.state.real_area_ratio, p) < 1e-12);
    }
    // a pressure no summit can carry is named
    let e = roughcontact::conforming::summit_joint(&law, 1.41e-6, 1e30, Param::Pressure)
        .unwrap_err()
        .to_string();
    assert!(e.contains("pressure"), "{e}");
    // issue 39: a yield strength far below the pressure gave A_r/A_a = 2.1e7 without a
    // word; now refused, naming the pressure and the area it would need
    for (p, law_name) in [(1e6, "Jackson-Green"), (1e10, "Jackson-Green")] {
        let soft = roughcontact::micro::elastoplastic::ElastoplasticLaw::new(
            1.41e-6, 20e-6, 2e9, 112.1e9, 0.3, 1e3,
        )
        .unwrap();
        let e = roughcontact::conforming::summit_joint(&soft, 1.41e-6, p, Param::Pressure)
            .unwrap_err()
            .to_string();
        assert!(e.contains("A_r/A_a would be"), "{law_name} at {p}: {e}");
    }
    // and where the microcontacts merge a flat joint's report warns (measured: A_r/A_a
    // 0.976 at 2.6 GPa on these summits with S_y = 1.5 GPa; 0.889 at 2.4 GPa, no warning)
    for (p, warned) in [(2.4e9, false), (2.6e9, true)] {
        let c = CaseSpec::from_toml(
            &format!(
                "radius = \"flat\"\npressure = {p}\nroughness = \"1.41um\"\nslope = 0.107\n\
                 modulus = \"112.1GPa\"\nvickers_c1 = \"6.27GPa\"\nvickers_c2 = -0.15\n\
                 asperity_model = \"elastoplastic\"\nsummit_radius = \"20um\"\n\
                 summit_density = \"2000/mm^2\"\nyield_strength = \"1.5GPa\"\n"
            ),
            "merge",
        )
        .unwrap();
        let r = roughcontact::report::solve(&c, &Solver::default()).unwrap();
        let v = serde_json::to_value(&r).unwrap();
        let ratio = v["real_area_ratio"].as_f64().unwrap();
        assert!(ratio < 1.0, "{ratio}");
        let codes: Vec<&str> = v["diagnostics"]
            .as_array()
            .unwrap()
            .iter()
            .map(|d| d["code"].as_str().unwrap())
            .collect();
        assert_eq!(
            codes.contains(&"real_area_ratio"),
            warned,
            "{p}: {ratio} {codes:?}"
        );
    }
    // the case resolves the same joint: its separation is the law's root
    let c = flat(
        1e6,
        AsperityModel::Elastoplastic,
        &[
            (Param::SummitRadius, BETA),
            (Param::SummitDensity, ETA),
            (Param::YieldStrength, 1.5e9),
            (Param::Hardness, 4e9),
        ],
    );
    match report::solve(&c, &Solver::default()).unwrap() {
        SolveReport::Conforming(r) => {
            assert!(rel(law.pressure(r.state.separation).0, 1e6) < 1e-9);
            assert_eq!(r.asperity_model, AsperityModel::Elastoplastic);
        }
        _ => panic!("the conforming model"),
    }
}

#[test]
fn the_validations_run_the_law_beside_cmy_with_summits_from_sigma_and_m() {
    use roughcontact::study::validation;
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/conforming-vacuum-hegazy1985.csv"
    ))
    .unwrap();
    let rows = roughcontact::case::data::read_conforming_data(&text).unwrap();
    let v = validation::validate_conforming(
        &rows,
        "hegazy",
        &Solver::default(),
        AsperityModel::Elastoplastic,
        &|| {},
    )
    .unwrap();
    // every row answered by the law, and the CMY columns are those of a plastic run
    let law = v.law.as_ref().unwrap();
    assert_eq!(law.overall.points, rows.len());
    let plastic = validation::validate_conforming(
        &rows,
        "hegazy",
        &Solver::default(),
        AsperityModel::Plastic,
        &|| {},
    )
    .unwrap();
    assert!(plastic.law.is_none());
    assert_eq!(plastic.overall, v.overall);
    // the first row's law column is the thermal command's answer on the row with the
    // summits of the stated rule
    let mut case = rows[0].case().unwrap();
    let (beta, eta) = roughcontact::surface::summits_from_roughness(
        case.flat_surface().unwrap().roughness,
        case.flat_surface().unwrap().slope,
    );
    case.set(Param::SummitRadius, beta).unwrap();
    case.set(Param::SummitDensity, eta).unwrap();
    case.set_choice(Param::AsperityModel, AsperityModel::Elastoplastic)
        .unwrap();
    let h = match report::thermal(&case, &Solver::default()).unwrap() {
        report::ThermalOutcome::One(r) => r.contact_conductance.unwrap(),
        _ => panic!("one model"),
    };
    assert_eq!(Some(h), v.points[0].law);
    // the elastic law is refused, named
    let e = validation::check_validation_law(AsperityModel::Elastic)
        .unwrap_err()
        .to_string();
    assert!(e.contains("asperity_model"), "{e}");
}

#[test]
fn kogut_etsions_fit_is_one_more_value_with_the_same_limits() {
    use roughcontact::micro::elastoplastic::Fit;
    let elastic = solve(&Problem::elastic(contact(), 50.0, BETA, ETA).unwrap());
    let stiff = solve(
        &Problem::elastoplastic_fit(Fit::KogutEtsion, contact(), 50.0, BETA, ETA, 0.3, 50e9)
            .unwrap(),
    );
    // S_y = 50 GPa: no summit yields, the elastic law's answer (as Jackson and Green's)
    assert!(rel(stiff.max_pressure, elastic.max_pressure) < 1e-6);
    assert!(rel(stiff.macrocontact_radius, elastic.macrocontact_radius) < 1e-6);
    for s_y in [5e9, 1.5e9, 0.3e9] {
        let ke = solve(
            &Problem::elastoplastic_fit(Fit::KogutEtsion, contact(), 50.0, BETA, ETA, 0.3, s_y)
                .unwrap(),
        );
        let jg = solve(&Problem::elastoplastic(contact(), 50.0, BETA, ETA, 0.3, s_y).unwrap());
        assert!(rel(ke.load, 50.0) < 1e-8, "force balance at {s_y}");
        // two fits of finite elements of the same problem: a_L within 5 % of each other
        // (measured 0.9 % at Table 1's 1.5 GPa)
        assert!(
            rel(ke.macrocontact_radius, jg.macrocontact_radius) < 0.05,
            "{s_y}: {} vs {}",
            ke.macrocontact_radius,
            jg.macrocontact_radius
        );
        assert!(ke.regimes.is_some());
    }
    // through the case: the choice's value, its label, and the jump-free derivative lets
    // the solver converge to the default accuracy
    let c = table1(
        &[(Param::SummitRadius, BETA), (Param::SummitDensity, ETA)],
        AsperityModel::KogutEtsion,
    );
    match report::solve(&c, &Solver::default()).unwrap() {
        SolveReport::Full(r) => {
            assert_eq!(r.asperity_model, AsperityModel::KogutEtsion);
            assert!(r.regimes.is_some());
        }
        _ => panic!("the full model"),
    }
}

/// Tabor's ratio is defined once, in the model crate's elastic-plastic law; the texts of
/// the vocabulary crate below it (the yield strength's help, the note of a yield strength
/// from the microhardness), which cannot name the constant, say its value.
#[test]
fn the_texts_say_the_one_hardness_to_yield_ratio() {
    use roughcontact::diagnostics::Diagnostic;
    use roughcontact::params::FrontEnd;
    let help = Param::YieldStrength.info().help;
    assert!(
        help.contains(&format!("S_y = H/{HARDNESS_OVER_YIELD} ")),
        "{help}"
    );
    let note = Diagnostic::YieldFromHardness {
        yield_strength: 1e9,
        hardness: HARDNESS_OVER_YIELD * 1e9,
    }
    .message()
    .render(FrontEnd::Toml);
    assert!(
        note.contains(&format!("S_y = H*/{HARDNESS_OVER_YIELD} = 1.0000 GPa")),
        "{note}"
    );
}
