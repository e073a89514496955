//! The `hertz` and `solve` commands' summaries (full, approximate, both models).

use crate::report::{
    ApproxReport, BothReport, ConformingReport, FullReport, HertzReport, SolveReport,
};
use roughcontact_core::diagnostics::Diagnostics;
use roughcontact_model::mechanics::conforming::HardnessMethod;
use roughcontact_model::mechanics::correlations::{CorrelationSet, RadiusCorrelation, Regime};

use super::sheet::{area, force, length, pressure, significant, Summarise, Summary, Table};

use super::rows::{
    alpha_tau_row, macrocontact_rows, measured_diagnostics, origin_rows, regime_rows,
};

impl Summarise for HertzReport {
    fn summary(&self) -> Summary {
        let c = &self.input.contact;
        let mut t = Table::new("Hertz sphere-flat contact (Bahrami et al. 2004, Eq. 16)");
        t.row("load F", force(self.input.load))
            .row("effective modulus E'", pressure(c.modulus()))
            .row("equivalent radius rho", length(c.radius()));
        if self.alpha.is_some() {
            t.row("roughness sigma", length(c.roughness()));
        }
        origin_rows(&mut t, &self.input.origins);
        t.gap()
            .row("contact radius a_Hz", length(self.hertz.contact_radius))
            .row("max pressure P0_Hz", pressure(self.hertz.max_pressure))
            .row("approach a_Hz^2/rho", length(self.hertz.approach));
        if let Some(a) = self.alpha {
            t.row("alpha (Eq. 22)", significant(a, 5));
        }
        t.row("tau (Eq. 23)", significant(self.tau, 5));
        t.into()
    }
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        let mut own = vec![&self.diagnostics];
        own.extend(measured_diagnostics(&self.input.origins.surfaces));
        own
    }
}

/// The readable summary of a full-model solution.
pub(super) fn full_table(s: &FullReport) -> Table {
    let c = &s.input.contact;
    let mut t = Table::new("Rough sphere-flat contact, full model (Bahrami et al. 2004)");
    t.row("load F", force(s.input.load))
        .row("effective modulus E'", pressure(c.modulus()))
        .row("equivalent radius rho", length(c.radius()))
        .row("roughness sigma", length(c.roughness()))
        .row("slope m", significant(c.slope(), 4));
    origin_rows(&mut t, &s.input.origins);
    alpha_tau_row(&mut t, s.contact.alpha, s.contact.tau).gap();
    macrocontact_rows(
        &mut t,
        &s.contact,
        "max pressure P0",
        "macrocontact radius a_L",
    );
    t.row(
        "approach u0 (Eq. 7)",
        format!("{}   (from the mean plane)", length(s.approach)),
    )
    .row(
        "Hertz P0_Hz, a_Hz",
        format!(
            "{}, {}",
            pressure(s.contact.hertz.max_pressure),
            length(s.contact.hertz.contact_radius)
        ),
    );
    match s.microcontact_count {
        Some(count) => {
            t.row("real contact area", area(s.real_contact_area))
                .row("microcontacts", significant(count, 4));
        }
        // a law of the area alone (Persson's): no spots to count
        None if s.real_contact_area > 0.0 => {
            t.row("real contact area", area(s.real_contact_area));
        }
        None => {}
    }
    if let Some(r) = &s.regimes {
        regime_rows(&mut t, r);
    }
    t.gap().row(
        "load recovered",
        format!(
            "{}   (relative error {:.1e})",
            force(s.load),
            s.convergence.load_error
        ),
    );
    let hertz_limit =
        s.convergence.grid == roughcontact_model::mechanics::solver::GridKind::HertzLimit;
    if hertz_limit {
        t.row(
            "solved",
            format!(
                "as the Hertz limit (no iterations; profile on {} graded rings to {})",
                s.convergence.grid_points,
                length(s.convergence.domain_radius)
            ),
        );
    } else {
        t.row(
            "iterations, residual",
            format!(
                "{} ({} factorisations), {:.1e}   ({} {} rings to {})",
                s.convergence.iterations,
                s.convergence.factorizations,
                s.convergence.residual,
                s.convergence.grid_points,
                s.convergence.grid,
                length(s.convergence.domain_radius)
            ),
        );
    }
    if let Some(e) = s.convergence.error_estimate {
        t.row(
            "estimated error",
            if hertz_limit {
                format!("{e:.1e} in P0 and a_L (bound of the Hertz limit)")
            } else {
                format!("{e:.1e} in P0 and a_L (grid convergence index of the last grids)")
            },
        );
    }
    if let Some(g) = s.greenwood_tripp {
        t.row(
            "asperities",
            format!(
                "{}, alpha = {}, mu = {}",
                crate::case::laws::law(s.asperity_model)
                    .capabilities()
                    .label,
                significant(g.alpha, 5),
                significant(g.mu, 5)
            ),
        );
    }
    t
}

fn regime_name(r: Option<Regime>) -> &'static str {
    match r {
        None | Some(Regime::HalfSpace) => "half-space",
        Some(Regime::BelowCriticalLoad) => "below the critical load (a_L < b_L)",
        Some(Regime::ElasticCompression) => "elastic compression (F >= F_c, a_L = b_L, Eq. 27)",
    }
}

/// The readable summary of the approximate model.
pub(super) fn approx_table(s: &ApproxReport) -> Table {
    let (pcorr, corr) = match (s.correlations, s.radius_correlation) {
        (CorrelationSet::Improved { .. }, _) => ("improved", "improved"),
        (_, RadiusCorrelation::Eq26) => ("Eq. 24", "Eq. 26"),
        (_, RadiusCorrelation::Eq25) => ("Eq. 24", "Eq. 25"),
    };
    let mut t = Table::new(
        "Rough sphere-flat contact, approximate model (Bahrami et al. 2004, Eqs. 17-32)",
    );
    t.row("load F", force(s.load));
    origin_rows(&mut t, &s.input.origins);
    alpha_tau_row(&mut t, s.contact.alpha, s.contact.tau).gap();
    macrocontact_rows(
        &mut t,
        &s.contact,
        &format!("max pressure P0 ({pcorr})"),
        &format!("macrocontact radius a_L ({corr})"),
    );
    t.row(
        "profile exponent gamma (Eq. 19)",
        significant(s.contact.gamma, 5),
    )
    .row("regime", regime_name(s.finite_body.regime));
    if let (Some(b), Some(fc), Some(f29)) = (
        s.body_radius,
        s.finite_body.critical_load,
        s.finite_body.critical_load_eq29,
    ) {
        t.row("body radius b_L", length(b))
            .row(format!("critical load F_c ({corr} reaches b_L)"), force(fc))
            .row(
                "critical load F_c, Eq. 29",
                format!("{}   ({:+.1} %)", force(f29), 100.0 * (f29 / fc - 1.0)),
            );
        if s.uniform_pressure > 0.0 {
            t.row(
                "uniform part (F - F_c)/(pi b_L^2)",
                pressure(s.uniform_pressure),
            );
        }
    }
    if let Some(c) = s.flatness {
        t.row(
            "b_L^2/(sigma rho), delta/sigma (Eqs. 30, 32)",
            format!(
                "{}, {}   ({})",
                significant(c.body_radius_squared_over_sigma_rho, 4),
                significant(c.out_of_flatness_over_roughness, 4),
                if c.flat { "flat" } else { "curved" }
            ),
        );
    }
    t
}

/// Full and approximate model side by side.
fn both_table(b: &BothReport) -> Table {
    let (f, a) = (&b.full, &b.approx);
    let mut t = Table::new("Full model vs approximate model (approx / full - 1)");
    let pct = |x: f64, y: f64| format!("{:+.1} %", 100.0 * (x / y - 1.0));
    t.row(
        "alpha, tau",
        format!(
            "{}, {}",
            significant(f.contact.alpha, 5),
            significant(f.contact.tau, 5)
        ),
    )
    .row("load F", force(f.input.load))
    .gap()
    .row("", "full            approx          difference")
    .row(
        "max pressure P0",
        format!(
            "{:<15} {:<15} {}",
            pressure(f.contact.max_pressure),
            pressure(a.contact.max_pressure),
            pct(a.contact.max_pressure, f.contact.max_pressure)
        ),
    )
    .row(
        "macrocontact radius a_L",
        format!(
            "{:<15} {:<15} {}",
            length(f.contact.macrocontact_radius),
            length(a.contact.macrocontact_radius),
            pct(a.contact.macrocontact_radius, f.contact.macrocontact_radius)
        ),
    )
    .row(
        "P0/P0_Hz",
        format!(
            "{:<15} {:<15}",
            significant(f.contact.max_pressure_ratio, 5),
            significant(a.contact.max_pressure_ratio, 5)
        ),
    )
    .row(
        "a_L/a_Hz",
        format!(
            "{:<15} {:<15}",
            significant(f.contact.macrocontact_radius_ratio, 5),
            significant(a.contact.macrocontact_radius_ratio, 5)
        ),
    );
    t
}

impl Summarise for SolveReport {
    fn summary(&self) -> Summary {
        match self {
            SolveReport::Full(f) => full_table(f),
            SolveReport::Approx(a) => approx_table(a),
            SolveReport::Both(b) => both_table(b),
            SolveReport::Conforming(c) => conforming_table(c),
        }
        .into()
    }
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        let (mut own, surfaces) = match self {
            SolveReport::Full(f) => (vec![&f.diagnostics], &f.input.origins.surfaces),
            SolveReport::Approx(a) => (vec![&a.diagnostics], &a.input.origins.surfaces),
            SolveReport::Both(b) => (
                vec![&b.full.diagnostics, &b.approx.diagnostics],
                &b.full.input.origins.surfaces,
            ),
            SolveReport::Conforming(c) => (vec![&c.diagnostics], &c.input.origins.surfaces),
        };
        own.extend(measured_diagnostics(surfaces));
        own
    }
}

pub(super) fn conforming_table(c: &ConformingReport) -> Table {
    let i = &c.input;
    let s = &c.state;
    let own = crate::case::laws::law(c.asperity_model);
    let summits = own.capabilities().has_flat_summits;
    let mut t = if summits {
        Table::new(format!(
            "Flat-flat rough joint, {} summits (Greenwood-Williamson)",
            own.capabilities().label
        ))
    } else {
        Table::new("Flat-flat rough joint, conforming model (CMY, Bahrami et al. 2004, Eq. 2)")
    };
    t.row("nominal pressure P", pressure(i.pressure));
    if let (Some(a), Some(f)) = (i.area, i.load) {
        t.row(
            "apparent area A_a, load F",
            format!("{}, {}", area(a), force(f)),
        );
    }
    t.row("roughness sigma", length(i.surface.roughness))
        .row("slope m", significant(i.surface.slope, 4));
    origin_rows(&mut t, &i.origins);
    t.gap();
    if summits {
        t.row(
            "mean pressure on the spots",
            format!("{}   (P A_a/A_r)", pressure(s.microhardness)),
        );
    } else {
        t.row(
            "microhardness H_mic",
            format!(
                "{}   ({})",
                pressure(s.microhardness),
                match c.hardness_method {
                    HardnessMethod::Implicit =>
                        "Vickers law with the microcontact size, Eqs. 3, 10, 11",
                    HardnessMethod::Explicit => "Song and Yovanovich's explicit form",
                }
            ),
        );
    }
    t.row(
        "separation Y (lambda)",
        format!("{}   ({})", length(s.separation), significant(s.lambda, 5)),
    )
    .row("real area ratio A_r/A_a", significant(s.real_area_ratio, 5))
    .row(
        "microcontacts n_s, a_s",
        format!(
            "{} /mm^2, {}",
            significant(s.microcontact_density * 1e-6, 5),
            s.microcontact_radius
                .map_or("unbounded (merged)".to_string(), length)
        ),
    );
    if let Some(r) = &c.regimes {
        regime_rows(&mut t, r);
    }
    if let (Some(g), Some(d)) = (c.plasticity_index, c.deformation) {
        t.row(
            "plasticity index H/(E' m)",
            format!("{}   ({d:?})", significant(g, 4)),
        );
    }
    t
}
