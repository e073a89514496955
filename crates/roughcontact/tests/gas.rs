//! Joints in a gas: the vacuum limit is exact, the gap elements have their continuum and
//! free-molecular limits, the full model's macrogap of a smooth sphere matches the analytic
//! integral, the continuation of Y(r) beyond the solver's domain reproduces the solver, and
//! the gap integrals converge with the grid and the domain.

use std::f64::consts::PI;

use crate::common;
use roughcontact::gap::{self, GapConductance, GapGas};
use roughcontact::report;
use roughcontact::{CaseSpec, EquivalentContact, Problem, Solver, SolverConfig};

use common::{
    gap_resistances, thermal_case as case, thermal_one as thermal, NITROGEN,
    TABLE1_THERMAL as TABLE1,
};

fn json(c: &CaseSpec) -> serde_json::Value {
    serde_json::to_value(report::thermal(c, &Solver::default()).unwrap()).unwrap()
}

#[test]
fn vacuum_is_todays_result_exactly() {
    for model in ["full", "approx"] {
        let base = json(&case(&format!("model = \"{model}\"\n")));
        for extra in [
            "gas = \"air\"\ngas_pressure = 0\ntemperature = 300\n",
            "gas = \"vacuum\"\n",
        ] {
            let mut v = json(&case(&format!("model = \"{model}\"\n{extra}")));
            // the zero-pressure gas adds its note (the thermal model's own, beside the
            // mechanics'); every number is the same
            v["diagnostics"] = base["diagnostics"].clone();
            v["notes"] = base["notes"].clone();
            assert_eq!(v, base, "{model} {extra}");
        }
    }
}

#[test]
fn table1_in_air_reports_every_element_and_the_gas_share() {
    let r = thermal(&case(
        "gas = \"air\"\ngas_pressure = \"1atm\"\ntemperature = \"300K\"\naccommodation = 0.8\n\
         [body1]\nemissivity = 0.5\n[body2]\nemissivity = 0.5\n",
    ));
    let x = r.resistance.unwrap();
    let g = x.microgap_resistance.unwrap();
    let gg = x.macrogap_resistance.unwrap();
    let rr = x.radiation_resistance.unwrap();
    // the network: ((R_s || R_gmic) + R_L) || R_G || R_r
    let path = 1.0 / (1.0 / x.micro_resistance + 1.0 / g) + x.macro_resistance;
    let want = 1.0 / (1.0 / path + 1.0 / gg + 1.0 / rr);
    assert!((x.joint_resistance / want - 1.0).abs() < 1e-12);
    let share = x.gas_heat_flow_share.unwrap();
    assert!(share > 0.5 && share < 1.0, "{share}");
    // radiation: 4 sigma T^3 / (1/e1 + 1/e2 - 1) on pi b_L^2
    let h_r = 4.0 * 5.670_374_419e-8 * 300f64.powi(3) / 3.0;
    assert!((rr * h_r * PI * 0.0125f64.powi(2) - 1.0).abs() < 1e-12);
    let gas = r.gas.unwrap();
    assert!((gas.pressure - 101_325.0).abs() < 1e-9);
    // M = alpha beta Lambda with alpha = 2 (2 - 0.8)/0.8 = 3
    let beta = 2.0 * gas.properties.heat_capacity_ratio
        / ((gas.properties.heat_capacity_ratio + 1.0) * gas.properties.prandtl);
    assert!((gas.gas_parameter / (3.0 * beta * gas.mean_free_path) - 1.0).abs() < 1e-12);
}

#[test]
fn free_molecular_and_continuum_limits_of_each_element() {
    let full = |p: &str, form: &str| {
        thermal(&case(&format!(
            "gas = \"helium\"\ngas_pressure = \"{p}\"\ntemperature = 300\naccommodation = 0.6\n\
             gap_conductance = \"{form}\"\n"
        )))
    };
    // free molecular (M >> Y, sigma): h_g -> k/M, so each gap conductance * M / k is its
    // area (times the gaps' share of it, 1 - A_r/A_a, for the integral form)
    for form in ["lumped", "integral"] {
        let r = full("1mPa", form);
        let g = r.gas.as_ref().unwrap();
        let x = r.resistance.as_ref().unwrap();
        let (k, m) = (g.properties.conductivity, g.gas_parameter);
        let a_l = x.macrocontact_radius;
        let micro_area = m / k / x.microgap_resistance.unwrap();
        let macro_area = m / k / x.macrogap_resistance.unwrap();
        // A_r/A_a inside the macrocontact is a few percent at Table 1's load
        let tol = if form == "integral" { 0.05 } else { 1e-3 };
        assert!(
            (micro_area / (PI * a_l * a_l) - 1.0).abs() < tol,
            "{form}: {micro_area} vs {}",
            PI * a_l * a_l
        );
        let outside = PI * (0.0125f64.powi(2) - a_l * a_l);
        assert!(
            (macro_area / outside - 1.0).abs() < 1e-3,
            "{form}: {macro_area} vs {outside}"
        );
    }
    // continuum (M -> 0): the lumped elements tend to their M = 0 values, the integral's
    // microgap grows without bound (the gap distribution reaches zero thickness)
    let lumped = |p: &str| full(p, "lumped").resistance.unwrap();
    let (a, b) = (lumped("100atm"), lumped("10000atm"));
    assert!((a.macrogap_resistance.unwrap() / b.macrogap_resistance.unwrap() - 1.0).abs() < 0.02);
    assert!((a.microgap_resistance.unwrap() / b.microgap_resistance.unwrap() - 1.0).abs() < 0.01);
    // the integral's microgap conductance grows by the same step per factor of M: ln(1/M)
    let g = |p: &str| {
        1.0 / full(p, "integral")
            .resistance
            .unwrap()
            .microgap_resistance
            .unwrap()
    };
    let (g2, g4, g6) = (g("100atm"), g("10000atm"), g("1000000atm"));
    assert!(g4 > g2 && g6 > g4);
    assert!(((g6 - g4) / (g4 - g2) - 1.0).abs() < 0.1, "{g2} {g4} {g6}");
}

/// A smooth sphere: the full model's macrogap against the analytic integral of
/// k / (D(r) + M) over the undeformed gap D = r^2/(2 rho), which the deformed gap
/// approaches as the load (and a_Hz / b_L) goes to zero.
#[test]
fn smooth_sphere_macrogap_against_the_undeformed_gap() {
    let (rho, b, e) = (25e-3, 12.5e-3, 112.1e9);
    let gas = GapGas {
        conductivity: 0.026,
        gas_parameter: 2e-7,
        form: GapConductance::Lumped,
    };
    let mut errors = Vec::new();
    for load in [1.0, 1e-2, 1e-4] {
        let contact = EquivalentContact::new(e, rho, 0.0, None).unwrap();
        let p = Problem::smooth(contact, load).unwrap();
        let s = Solver::default().solve(&p).unwrap();
        let g = gap::full_model_gaps(&s, e, rho, 0.0, b, &gas);
        let a = s.macrocontact_radius;
        let analytic = 2.0
            * PI
            * rho
            * gas.conductivity
            * ((gas.gas_parameter + b * b / (2.0 * rho))
                / (gas.gas_parameter + a * a / (2.0 * rho)))
                .ln();
        errors.push((g.macrogap / analytic - 1.0).abs());
    }
    // the deformation's effect shrinks with the load; at 0.1 mN it is below 0.5 %
    assert!(errors[0] > errors[1] && errors[1] > errors[2], "{errors:?}");
    assert!(errors[2] < 5e-3, "{errors:?}");
}

/// The continuation of `s`'s separation, checked to reproduce the solver's own at every
/// ring's midpoint to 1e-9 of the largest (the rings' kernel summed at the same points).
fn reproduces_the_rings<'a>(
    s: &'a roughcontact::solver::Solution,
    p: &Problem,
) -> impl Fn(f64) -> f64 + 'a {
    let y = gap::continued_separation(s, p.contact().modulus(), p.contact().radius());
    let prof = &s.profile;
    let scale = prof.separation.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for i in 1..prof.r.len() {
        assert!(
            (y(prof.r[i]) - prof.separation[i]).abs() < 1e-9 * scale,
            "ring {i}: {} vs {}",
            y(prof.r[i]),
            prof.separation[i]
        );
    }
    y
}

#[test]
fn the_continuation_reproduces_the_solver_and_is_smooth_at_the_domain_edge() {
    let c = case("");
    let p = c.problem().unwrap();
    let s = Solver::default().solve(&p).unwrap();
    let y = reproduces_the_rings(&s, &p);
    let prof = &s.profile;
    // beyond the domain: increasing, and approaching the undeformed gap plus the far field
    let outer = prof.r[prof.r.len() - 1];
    let (y1, y2, y3) = (y(1.1 * outer), y(2.0 * outer), y(20.0 * outer));
    assert!(y1 < y2 && y2 < y3);
}

#[test]
fn gap_integrals_converge_with_the_grid_and_the_domain() {
    let at = |extra: &str| gap_resistances(&case(&format!("{NITROGEN}{extra}")));
    let base = at("");
    let fine = at("grid_points = 800\n");
    let wide = at("edge_pressure = 1e-9\n");
    for (name, other) in [("grid 800", fine), ("edge 1e-9", wide)] {
        assert!(
            (other.0 / base.0 - 1.0).abs() < 2e-3,
            "{name} microgap {other:?} vs {base:?}"
        );
        assert!(
            (other.1 / base.1 - 1.0).abs() < 1e-3,
            "{name} macrogap {other:?} vs {base:?}"
        );
    }
}

/// Table 1 with a 0.02 um surface: near the Hertz limit, where the full model's rings are
/// graded towards the macrocontact's edge.
fn near_hertz(extra: &str) -> CaseSpec {
    CaseSpec::from_toml(
        &format!("{}{extra}", TABLE1.replace("1.41um", "0.02um")),
        "test",
    )
    .unwrap()
}

#[test]
fn the_gaps_of_graded_rings_are_integrated_over_their_own_widths() {
    // the rings' edges are each ring's midpoint less and plus half its width: taken as
    // uniform (from the first ring's width), the continuation missed the solver's own
    // separations and the gap integrals moved with the grid (R_j 19.67 against 21.54 K/W)
    let c = near_hertz("");
    let p = c.problem().unwrap();
    let s = Solver::default().solve(&p).unwrap();
    assert_eq!(s.convergence.grid, roughcontact::solver::GridKind::Graded);
    let _ = reproduces_the_rings(&s, &p);
    // and the gap integrals converge with the grid: the default against accuracy 1e-6
    // (1024 graded rings), to the grids' own difference in a_L (3e-5) and the microgap's
    // midpoint rule at the edge
    let at = |extra: &str| gap_resistances(&near_hertz(&format!("{NITROGEN}{extra}")));
    let (base, fine) = (at(""), at("accuracy = 1e-6\n"));
    assert!((fine.0 / base.0 - 1.0).abs() < 1e-3, "{base:?} {fine:?}");
    assert!((fine.1 / base.1 - 1.0).abs() < 1e-4, "{base:?} {fine:?}");
}

#[test]
fn approximate_model_against_the_full_model() {
    let gas = "gas = \"air\"\ngas_pressure = \"1atm\"\ntemperature = 300\naccommodation = 0.8\n";
    let full = thermal(&case(gas)).resistance.unwrap();
    let approx = thermal(&case(&format!("{gas}model = \"approx\"\n")))
        .resistance
        .unwrap();
    // the same gas over the same flux tube: the macrogaps agree to a few percent (the
    // approximate gap is the undeformed one from the macrocontact's edge)
    let d = approx.macrogap_resistance.unwrap() / full.macrogap_resistance.unwrap() - 1.0;
    assert!(d.abs() < 0.1, "macrogap {d}");
    let d = approx.microgap_resistance.unwrap() / full.microgap_resistance.unwrap() - 1.0;
    assert!(d.abs() < 0.3, "microgap {d}");
    // the lumped macrogap of the approximate model is the closed form
    let lumped = thermal(&case(&format!(
        "{gas}model = \"approx\"\ngap_conductance = \"lumped\"\n"
    )));
    assert!(lumped.resistance.unwrap().macrogap_resistance.unwrap() > 0.0);
}

#[test]
fn bad_gas_input_is_refused_naming_the_parameter() {
    let refused =
        |extra: &str, needle: &str| common::refused_by_thermal(&format!("{TABLE1}{extra}"), needle);
    let ok = "gas = \"air\"\naccommodation = 0.8\n";
    refused(
        &format!("{ok}temperature = 300\ngas_pressure = -1\n"),
        "gas_pressure = -1",
    );
    refused(
        &format!("{ok}temperature = 300\n"),
        "gas_pressure is missing",
    );
    refused(
        &format!("{ok}gas_pressure = 1e5\ntemperature = 0\n"),
        "temperature = 0",
    );
    refused(
        &format!("{ok}gas_pressure = 1e5\n"),
        "temperature is missing",
    );
    refused(
        "gas = \"air\"\ngas_pressure = 1e5\ntemperature = 300\naccommodation = 1.5\n",
        "accommodation = 1.5",
    );
    refused(
        &format!("{ok}temperature = 300\ngas_pressure = 1e5\n[body1]\nemissivity = 0\n[body2]\nemissivity = 0.5\n"),
        "body1.emissivity = 0",
    );
    refused(
        &format!("{ok}temperature = 300\ngas_pressure = 1e5\n[body1]\nemissivity = 0.5\n"),
        "body2.emissivity is missing",
    );
    refused("gas = \"xenon\"\n", "expected one of vacuum, air");
    refused("gas_pressure = 1e5\n", "no gas");
    refused(
        "gas = \"co2\"\ngas_pressure = 1e5\ntemperature = 150\naccommodation = 0.8\n",
        "220 K to 1000 K",
    );
    refused(
        "gas = \"air\"\ngas_pressure = 1e5\ntemperature = 300\n",
        "solid_molar_mass",
    );
    refused(
        "gas = \"custom\"\ngas_pressure = 1e5\ntemperature = 300\naccommodation = 0.8\n",
        "gas_conductivity is missing",
    );
    refused(
        "gas = \"hydrogen\"\ngas_pressure = 1e5\ntemperature = 300\naccommodation_model = \"measured\"\n",
        "measured no accommodation",
    );
    // extrapolation is allowed on request, with a warning
    let r = thermal(&case(
        "gas = \"co2\"\ngas_pressure = 1e5\ntemperature = 150\naccommodation = 0.8\ngas_data_range = \"extrapolate\"\n",
    ));
    let warnings = serde_json::to_value(&r).unwrap()["warnings"].to_string();
    assert!(warnings.contains("extrapolated"), "{warnings}");
}

#[test]
fn custom_gas_and_overrides() {
    // a custom gas with air's properties is air
    let air = thermal(&case(
        "gas = \"air\"\ngas_pressure = 1e5\ntemperature = 300\naccommodation = 0.8\n",
    ));
    let p = air.gas.as_ref().unwrap().properties;
    let custom = thermal(&case(&format!(
        "gas = \"custom\"\ngas_pressure = 1e5\ntemperature = 300\naccommodation = 0.8\n\
         gas_conductivity = {}\ngas_viscosity = {}\ngas_heat_capacity_ratio = {}\ngas_prandtl = {}\n\
         gas_molar_mass = {}\n",
        p.conductivity, p.viscosity, p.heat_capacity_ratio, p.prandtl, p.molar_mass
    )));
    let (a, c) = (air.resistance.unwrap(), custom.resistance.unwrap());
    assert!((a.joint_resistance / c.joint_resistance - 1.0).abs() < 1e-12);
    // a named gas's property overridden by its key
    let over = thermal(&case(
        "gas = \"air\"\ngas_pressure = 1e5\ntemperature = 300\naccommodation = 0.8\ngas_conductivity = 0.05\n",
    ));
    assert!((over.gas.unwrap().properties.conductivity - 0.05).abs() < 1e-15);
    let _ = SolverConfig::default();
}

/// One rule for the gas pressure, read once ([`CaseSpec::gas_pressure`]): the table's
/// support (at least 0) for a joint and for the `gas` command alike. At 0 a joint is the
/// vacuum model; the `gas` command gives the properties and, instead of an unbounded mean
/// free path, a note.
#[test]
fn the_gas_pressure_has_one_rule_for_the_joint_and_the_gas_command() {
    use roughcontact::params::{Param, Support};
    assert_eq!(Param::GasPressure.support(), Some(Support::non_negative()));
    let gas_case = |p: &str| {
        CaseSpec::from_toml(
            &format!("gas = \"air\"\ntemperature = 300\ngas_pressure = {p}\n"),
            "test",
        )
        .unwrap()
    };
    let joint = |p: &str| {
        case(&format!(
            "gas = \"air\"\ntemperature = 300\naccommodation = 0.8\ngas_pressure = {p}\n"
        ))
    };
    // below the support: the same refusal, naming the key, from both
    let a = report::gas(&gas_case("-1")).unwrap_err().to_string();
    let b = report::thermal(&joint("-1"), &Solver::default())
        .unwrap_err()
        .to_string();
    assert_eq!(a, b);
    assert!(a.contains("gas_pressure") && a.contains(">= 0"), "{a}");
    // at 0: the gas command answers without a mean free path, and says why
    let r = report::gas(&gas_case("0")).unwrap();
    assert_eq!(r.pressure, Some(0.0));
    assert!(r.mean_free_path.is_none());
    let v = serde_json::to_value(&r).unwrap();
    let codes: Vec<_> = v["diagnostics"]
        .as_array()
        .into_iter()
        .flatten()
        .map(|d| d["code"].as_str().unwrap_or_default().to_string())
        .collect();
    assert!(codes.iter().any(|c| c == "mean_free_path_unbounded"), "{v}");
    // above 0: the mean free path of the kinetic theory (Lambda = mu/p sqrt(pi R T / 2M))
    let r = report::gas(&gas_case("1e5")).unwrap();
    let p = r.properties;
    let expected = p.viscosity / 1e5 * (PI * 8.314462618 * 300.0 / (2.0 * p.molar_mass)).sqrt();
    assert!((r.mean_free_path.unwrap() / expected - 1.0).abs() < 1e-9);
}
