//! Uncertainty runs of real cases: reproducibility, chunking, failures, the model error,
//! the refusals, and the physical ranges the distributions are truncated to against the
//! rules the case resolution applies.

use roughcontact::case::{CaseSpec, Input, Origin};
use roughcontact::params::{FrontEnd, Key, Param};
use roughcontact::report;
use roughcontact::study;
use roughcontact::study::UncertaintyRun;
use roughcontact::uncertainty::Evaluate;
use roughcontact::{SolveError, Solver};

const TABLE1: &str = r#"
load = "50N"
radius = "25mm"
roughness = "1.41um"
slope = 0.107
modulus = "112.1GPa"
vickers_c1 = "6.27GPa"
vickers_c2 = -0.15
conductivity = "16.6W/mK"
"#;

fn case(extra: &str) -> CaseSpec {
    CaseSpec::from_toml(&format!("{TABLE1}\n{extra}"), "t").unwrap()
}

fn vary(list: &[(&str, &str)]) -> Vec<(Key, String)> {
    list.iter()
        .map(|(k, s)| (Key::parse(k, FrontEnd::Toml).unwrap(), (*s).to_string()))
        .collect()
}

fn standard() -> Vec<(Key, String)> {
    vary(&[
        ("roughness", "10%"),
        ("slope", "normal:0.107:0.015"),
        ("vickers_c1", "uniform:5GPa:7GPa"),
    ])
}

#[test]
fn table1_thermal_band_is_reproducible_and_chunks_agree() {
    let solver = Solver::default();
    let c = case("samples = 256\nseed = 3");
    let r = study::uncertainty(&c, &standard(), &[], &[5.0, 50.0, 95.0], &solver).unwrap();
    assert_eq!(r.samples, 256);
    assert_eq!(r.failed.count, 0);
    let rj = &r.outputs["joint_resistance"];
    assert_eq!(rj.count, 256);
    let p = |k: &str| rj.percentiles[k];
    assert!(p("p05") < p("p50") && p("p50") < p("p95"));
    // the nominal Table 1 thermal answer (117.5 K/W) sits inside the band
    assert!(p("p05") < 117.5 && 117.5 < p("p95"), "{rj:?}");
    assert!(r.outputs.contains_key("mechanics.max_pressure"));
    assert!(!r
        .outputs
        .keys()
        .any(|k| k.contains("convergence") || k.contains("input")));
    // the same seed gives the same report, to the bit
    let again = study::uncertainty(&c, &standard(), &[], &[5.0, 50.0, 95.0], &solver).unwrap();
    assert_eq!(
        serde_json::to_string(&r).unwrap(),
        serde_json::to_string(&again).unwrap()
    );
    // rows evaluated in chunks, in another order, give the same report
    let run = UncertaintyRun::new(&c, &standard(), &[], &solver).unwrap();
    let mut s = run.evaluate(100..256, &solver, &|_| {});
    s.extend(run.evaluate(0..100, &solver, &|_| {}));
    let chunked = run.report(&s, &[5.0, 50.0, 95.0]).unwrap();
    assert_eq!(
        serde_json::to_string(&r).unwrap(),
        serde_json::to_string(&chunked).unwrap()
    );
    // another seed, other samples
    let other = study::uncertainty(
        &case("samples = 256\nseed = 4"),
        &standard(),
        &[],
        &[50.0],
        &solver,
    )
    .unwrap();
    assert!((other.outputs["joint_resistance"].mean - rj.mean).abs() > 0.0);
}

#[test]
fn sensitivity_ranks_the_inputs_of_table1() {
    let solver = Solver::default();
    let c = case("samples = 256\nsensitivity = \"sobol\"\nevaluate = \"solve\"");
    let r = study::uncertainty(&c, &standard(), &[], &[50.0], &solver).unwrap();
    assert_eq!(r.evaluations, 256 * 5);
    let s = r.sensitivity.as_ref().unwrap();
    let p0 = s["max_pressure"].as_ref().unwrap();
    for i in p0.values() {
        assert!(i.total >= -0.05 && i.total <= 1.2, "{i:?}");
    }
    // an output that does not vary has no indices
    assert!(
        s["hertz.contact_radius"].is_none(),
        "{:?}",
        s.keys().collect::<Vec<_>>()
    );
}

#[test]
fn failed_samples_are_counted_by_cause() {
    let solver = Solver::default();
    // loads up to 20 kN: the local-hardness law cannot carry the largest (Table 1's law
    // peaks at A_r/A_a about 0.89), so some samples fail with its cause
    let c = case("samples = 64\nevaluate = \"solve\"");
    let r = study::uncertainty(
        &c,
        &vary(&[("load", "uniform:50N:20kN")]),
        &[],
        &[50.0],
        &solver,
    )
    .unwrap();
    assert!(r.failed.count > 0, "{:?}", r.failed);
    assert_eq!(
        r.failed.count,
        r.failed.causes.iter().map(|c| c.count).sum::<usize>()
    );
    assert!(r
        .failed
        .causes
        .iter()
        .all(|c| !c.example.is_empty() && !c.cause.is_empty()));
    assert_eq!(r.outputs["max_pressure"].count, 64 - r.failed.count);
    assert!(r
        .diagnostics
        .warnings
        .iter()
        .any(|w| w.contains("have no answer")));
}

#[test]
fn model_error_widens_the_band_by_the_validation_scatter() {
    let solver = Solver::default();
    let plain = study::uncertainty(
        &case("samples = 512"),
        &vary(&[("roughness", "1%")]),
        &[],
        &[5.0, 95.0],
        &solver,
    )
    .unwrap();
    let with = study::uncertainty(
        &case("samples = 512\nmodel_error = \"validation\""),
        &vary(&[("roughness", "1%")]),
        &[],
        &[5.0, 95.0],
        &solver,
    )
    .unwrap();
    let me = with.model_error.unwrap();
    assert_eq!(me.points, 205);
    // the full-model variant is 16 % RMS off the measurements (docs/validation.md): the log scatter
    // is of that order
    assert!(me.scatter > 0.10 && me.scatter < 0.25, "{me:?}");
    let sd = |r: &study::UncertaintyReport| {
        let o = &r.outputs["joint_resistance"];
        o.std / o.mean
    };
    // relative spread: about the scatter itself (the 1 % roughness adds little)
    assert!(sd(&plain) < 0.02);
    assert!(
        (sd(&with) - me.scatter).abs() < 0.3 * me.scatter,
        "{} vs {}",
        sd(&with),
        me.scatter
    );
    // the mechanics is not touched by the model error
    assert_eq!(
        plain.outputs["mechanics.max_pressure"].count,
        with.outputs["mechanics.max_pressure"].count
    );
    // in a gas there is no measured model error
    let e = UncertaintyRun::new(
        &case("model_error = \"validation\"\ngas = \"air\"\ngas_pressure = \"1atm\"\ntemperature = \"300K\""),
        &vary(&[("roughness", "1%")]),
        &[],
        &solver,
    )
    .unwrap_err();
    assert!(e.to_string().contains("vacuum"), "{e}");
}

#[test]
fn bad_requests_are_clear_errors() {
    let solver = Solver::default();
    let c = case("");
    let err = |v: &[(&str, &str)], extra: &str| -> String {
        match UncertaintyRun::new(&case(extra), &vary(v), &[], &solver) {
            Err(e) => e.to_string(),
            Ok(_) => panic!("{v:?} accepted"),
        }
    };
    // a distribution entirely outside the physical range
    let e = err(&[("roughness", "uniform:-2um:-1um")], "");
    assert!(
        e.contains("roughness") && e.contains("cannot be truncated"),
        "{e}"
    );
    // a standard deviation <= 0
    assert!(err(&[("slope", "normal:0.1:0")], "").contains("standard deviation"));
    // too few samples
    let e = CaseSpec::from_toml("samples = 8", "t")
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("samples"), "{e}");
    // a relative spread without a value in the case
    assert!(err(&[("body_radius", "10%")], "").contains("relative spread"));
    // an input the case gets wrong: refused before sampling, naming the key
    assert!(err(&[("slope", "10%")], "body_radius = \"-1mm\"").contains("body_radius"));
    // an unknown name lists the valid ones
    let e = study::vary_key("roughnes", Evaluate::Thermal, FrontEnd::Toml)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("these can: load") && e.contains("roughness"),
        "{e}"
    );
    // numerics do not vary
    assert!(study::vary_key("tolerance", Evaluate::Thermal, FrontEnd::Toml).is_err());
    // correlation with sensitivity
    let r = Key::effective(Param::Roughness);
    let m = Key::effective(Param::Slope);
    let e = UncertaintyRun::new(
        &case("sensitivity = \"sobol\""),
        &vary(&[("roughness", "10%"), ("slope", "10%")]),
        &[(r, m, 0.5)],
        &solver,
    )
    .unwrap_err();
    assert!(e.to_string().contains("independent"), "{e}");
    // a correlation of an input that does not vary
    let e = UncertaintyRun::new(&c, &vary(&[("roughness", "10%")]), &[(r, m, 0.5)], &solver)
        .unwrap_err();
    assert!(e.to_string().contains("slope"), "{e}");
    // percentiles
    assert!(study::uncertainty(&c, &vary(&[("roughness", "10%")]), &[], &[0.0], &solver).is_err());
}

/// Every key that can vary has a physical range ([`Param::support`]); a value outside it
/// must be refused by the case resolution with an error naming the key (the two rules
/// agree). Keys the rich case below does not use are listed: their rule is checked only
/// when a case uses them.
#[test]
fn supports_agree_with_the_resolution_rules() {
    let solver = Solver::default();
    let rich = "gas = \"air\"\ngas_pressure = \"1atm\"\ntemperature = \"300K\"\nsolid_molar_mass = \"55.85g/mol\"\nbody_radius = \"12.5mm\"\n\
                [body1]\nemissivity = 0.5\n[body2]\nemissivity = 0.5\n";
    // inputs of other models: the flat-flat joint's pressure, the elastic asperities'
    let unused = ["pressure", "summit_radius", "summit_density"];
    let mut checked = 0;
    for key in roughcontact::params::all_keys() {
        if !study::can_vary(key, Evaluate::Thermal) {
            continue;
        }
        let s = key.param.support().unwrap();
        let outside = if s.lower.is_finite() {
            s.lower - 1.0
        } else {
            s.upper + 1.0
        };
        // the key replaces its alternatives (merged over the case, as flags over a file);
        // a per-body key comes with the other body's value (and the Poisson's ratios with
        // the moduli), the table's examples
        let mut over = CaseSpec::new();
        let mut example = |p: Param| {
            for k in p
                .keys()
                .into_iter()
                .filter(|k| k.body.is_some() == key.body.is_some())
            {
                over.set_input(k, Input::Text(p.info().example), Origin::Program)
                    .unwrap();
            }
        };
        if key.body.is_some() {
            example(key.param);
            if matches!(key.param, Param::Modulus | Param::Poisson) {
                example(Param::Modulus);
                example(Param::Poisson);
            }
        }
        over.set_input(key, Input::Number(outside), Origin::Program)
            .unwrap();
        let c = case(rich).merged_with(&over);
        let result = report::thermal(&c, &solver);
        if unused.contains(&key.name().as_str()) {
            continue;
        }
        match result {
            Err(SolveError::Param(p)) => {
                let named = p.to_string();
                assert!(
                    named.contains(&key.name()) || named.contains(key.param.info().name),
                    "{key} = {outside}: {named}"
                );
                checked += 1;
            }
            other => panic!("{key} = {outside} outside {s} was not refused: {other:?}"),
        }
    }
    // every key that can vary except the three unused above
    assert_eq!(
        checked,
        study::varying_keys(Evaluate::Thermal, FrontEnd::Toml).len() - unused.len()
    );
}

/// The elastic-plastic summits under uncertainty: the yield strength and the summits can
/// vary, every sample answers with the law, and the band holds the nominal answer.
#[test]
fn the_elastoplastic_law_propagates_its_own_inputs() {
    let solver = Solver::default();
    let c = case(
        "samples = 64\nseed = 1\nbody_radius = \"12.5mm\"\nasperity_model = \"elastoplastic\"\n\
         summit_radius = \"20um\"\nsummit_density = \"2000/mm^2\"\nyield_strength = \"1.52GPa\"",
    );
    let varied = vary(&[
        ("yield_strength", "uniform:1GPa:2GPa"),
        ("summit_radius", "10%"),
        ("summit_density", "lognormal:2000/mm^2:400/mm^2"),
    ]);
    let r = study::uncertainty(&c, &varied, &[], &[5.0, 50.0, 95.0], &solver).unwrap();
    assert_eq!(r.failed.count, 0);
    let rj = &r.outputs["joint_resistance"];
    let nominal = match report::thermal(&c, &solver).unwrap() {
        report::ThermalOutcome::One(t) => t.resistance.unwrap().joint_resistance,
        _ => panic!("one model"),
    };
    let p = |k: &str| rj.percentiles[k];
    assert!(
        p("p05") < nominal && nominal < p("p95"),
        "{nominal} in {rj:?}"
    );
    // the regimes are outputs too
    assert!(
        r.outputs.keys().any(|k| k.contains("regimes")),
        "{:?}",
        r.outputs.keys().collect::<Vec<_>>()
    );
}
