//! The readable summaries of the library's results (the `table` format).

use crate::report::{
    ApproxReport, BothReport, CompareReport, ConformingReport, FullReport, HertzReport,
    Macrocontact, Mechanics, Model, SolveReport, ThermalOutcome, ThermalReport,
};
use crate::study::validation::{ConformingValidation, Errors, ThermalValidation};
use roughcontact_core::diagnostics::Diagnostics;
use roughcontact_core::message::Message;
use roughcontact_core::params::{Body, Key, Name, Param};
use roughcontact_model::conforming::HardnessMethod;
use roughcontact_model::correlations::{CorrelationSet, RadiusCorrelation, Regime};

use super::{
    area, force, length, pressure, significant, Columns, Section, Summarise, Summary, Table,
};

/// Where inputs came from: measured surfaces and library values, one row per body each.
fn origin_rows(t: &mut Table, origins: &crate::report::InputOrigins) {
    measured_rows(t, &origins.surfaces);
    library_rows(t, &origins.materials);
}

/// The row of the dimensionless groups.
fn alpha_tau_row(t: &mut Table, alpha: f64, tau: f64) -> &mut Table {
    t.row(
        "alpha, tau (Eqs. 22, 23)",
        format!("{}, {}", significant(alpha, 5), significant(tau, 5)),
    )
}

/// One row per body whose roughness and slope were measured from a file.
fn measured_rows(t: &mut Table, surfaces: &[crate::case::MeasuredSurface]) {
    for m in surfaces {
        let what = if m.height_map.is_some() {
            "height map"
        } else {
            "trace"
        };
        t.row(
            format!("body {} measured ({what})", m.body),
            format!(
                "{}: sigma {}, m {}",
                m.file,
                length(m.roughness),
                significant(m.slope, 4)
            ),
        );
    }
}

/// One row per body whose values came from the materials library: the entry, the keys it
/// gave and their sources, the alloy's spread of c1 when the entry is the alloy default.
fn library_rows(t: &mut Table, materials: &[crate::case::LibraryValues]) {
    for m in materials {
        let mut sources: Vec<&str> = Vec::new();
        for v in &m.values {
            if !sources.contains(&v.source.as_str()) {
                sources.push(&v.source);
            }
        }
        let keys: Vec<String> = m
            .values
            .iter()
            .map(|v| {
                let name = v.key.rsplit('.').next().unwrap_or(&v.key).to_string();
                let conductivity = roughcontact_core::Param::Conductivity.info().name;
                match (name.as_str(), m.conductivity_temperature) {
                    (n, Some(temp)) if n == conductivity => format!(
                        "conductivity {} W/(m K) at {} K",
                        significant(v.value, 4),
                        significant(temp, 5)
                    ),
                    _ => name,
                }
            })
            .collect();
        let mut text = format!(
            "{}: {} [{}]",
            m.material,
            keys.join(", "),
            sources.join("; ")
        );
        let (lo, hi) = (m.alloy_c1_range[0], m.alloy_c1_range[1]);
        if m.alloy_default && hi > lo {
            text.push_str(&format!(
                "; the alloy default: its specimens' c1 vary from {} to {}",
                pressure(lo),
                pressure(hi)
            ));
        }
        if let Some([a, b]) = m.conductivity_outside {
            text.push_str(&format!(
                "; the temperature is outside the conductivity data ({} to {} K): the end value",
                significant(a, 5),
                significant(b, 5)
            ));
        }
        t.row(format!("body {} from the library", m.body), text);
    }
}

/// The diagnostics of the measured surfaces' traces and maps (coarse sampling, heights
/// far from Gaussian, anisotropy), shown with the result's own.
fn measured_diagnostics(surfaces: &[crate::case::MeasuredSurface]) -> Vec<&Diagnostics> {
    surfaces
        .iter()
        .flat_map(|m| {
            m.trace
                .iter()
                .map(|t| &t.diagnostics)
                .chain(m.height_map.iter().map(|h| &h.diagnostics))
        })
        .collect()
}

impl Summarise for roughcontact_model::trace::SurfaceReport {
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        vec![&self.diagnostics]
    }
    fn summary(&self) -> Summary {
        let um = |v: f64| format!("{} um", significant(v * 1e6, 4));
        let mut t = Table::new(format!(
            "Surface parameters of a trace ({} points, {} evaluated)",
            self.points, self.evaluated_points
        ));
        t.row(
            "roughness Rq (sigma)",
            format!(
                "{} +- {}",
                um(self.roughness),
                um(self.roughness_standard_error)
            ),
        )
        .row(
            "RMS slope Delta q (m)",
            format!(
                "{} +- {}   (Lambert's Eq. 20 at this Rq: {})",
                significant(self.slope, 4),
                significant(self.slope_standard_error, 2),
                significant(self.lambert_slope, 3)
            ),
        )
        .row("Ra", um(self.ra))
        .row(
            "skewness, kurtosis",
            format!(
                "{}, {}",
                significant(self.skewness, 3),
                significant(self.kurtosis, 3)
            ),
        )
        .row(
            "RMS curvature, bandwidth",
            format!(
                "{} 1/mm, alpha = {}",
                significant(self.curvature * 1e-3, 4),
                significant(self.bandwidth, 4)
            ),
        )
        .row(
            "summits (McCool)",
            format!(
                "radius {}, density {}/mm^2, height sd {}",
                um(self.summit_radius),
                significant(self.summit_density * 1e-6, 4),
                self.summit_roughness.map_or("-".to_string(), um)
            ),
        )
        .row("sampling interval", um(self.sampling_interval))
        .row(
            "correlation length",
            self.correlation_length
                .map_or("beyond a quarter of the trace".to_string(), um),
        )
        .row(
            "form removed, cutoff",
            format!(
                "{}{}, {}",
                roughcontact_core::params::Choice::name(self.form),
                self.form_degree
                    .map(|d| format!(" of degree {d}"))
                    .unwrap_or_default(),
                self.cutoff.map_or("no filter".to_string(), |c| format!(
                    "{} mm (ISO 16610-21 Gaussian)",
                    significant(c * 1e3, 4)
                ))
            ),
        );
        t.into()
    }
}

impl Summarise for roughcontact_model::heightmap::MapReport {
    fn summary(&self) -> Summary {
        let mut t = Table::new(format!(
            "Height map: {} x {} pixels of {} (plane removed; ISO 25178)",
            self.rows,
            self.columns,
            length(self.pixel)
        ));
        t.row("Sq (roughness sigma)", length(self.roughness))
            .row("Sa", length(self.ra))
            .row("profile slope m (the model's)", significant(self.slope, 4))
            .row("Sdq (RMS gradient)", significant(self.gradient, 4))
            .row("Sdq / m", significant(self.gradient_to_slope, 4))
            .row(
                "slopes along rows / columns",
                format!(
                    "{} / {}",
                    significant(self.slope_x, 4),
                    significant(self.slope_y, 4)
                ),
            )
            .row(
                "Ssk, Sku",
                format!(
                    "{}, {}",
                    significant(self.skewness, 3),
                    significant(self.kurtosis, 3)
                ),
            );
        t.into()
    }
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        vec![&self.diagnostics]
    }
}

impl Summarise for crate::report::GasReport {
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        vec![&self.diagnostics]
    }
    fn summary(&self) -> Summary {
        let p = &self.properties;
        let mut t = Table::new(format!(
            "Gas properties: {} at {} K",
            roughcontact_core::params::Choice::name(self.gas),
            significant(self.temperature, 6)
        ));
        t.row(
            "conductivity k_g",
            format!("{} W/(m K)", significant(p.conductivity, 5)),
        )
        .row(
            "viscosity mu",
            format!("{} uPa s", significant(p.viscosity * 1e6, 5)),
        )
        .row(
            "gamma, Pr",
            format!(
                "{}, {}",
                significant(p.heat_capacity_ratio, 5),
                significant(p.prandtl, 4)
            ),
        )
        .row(
            "molar mass",
            format!("{} g/mol", significant(p.molar_mass * 1e3, 6)),
        )
        .row("beta = 2 gamma/((gamma + 1) Pr)", significant(self.beta, 5));
        if let (Some(pr), Some(l)) = (self.pressure, self.mean_free_path) {
            t.row(
                "mean free path at",
                format!("{}: {}", pressure(pr), length(l)),
            );
        }
        if let Some([lo, hi]) = self.valid_range {
            t.row("data valid", format!("{lo} K to {hi} K"));
        }
        t.into()
    }
}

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

/// The rows of P0 and a_L with their Hertz ratios (`p_label`, `a_label` name them).
fn macrocontact_rows(t: &mut Table, c: &Macrocontact, p_label: &str, a_label: &str) {
    t.row(
        p_label,
        format!(
            "{}   (P0/P0_Hz = {})",
            pressure(c.max_pressure),
            significant(c.max_pressure_ratio, 5)
        ),
    )
    .row(
        a_label,
        format!(
            "{}   (a_L/a_Hz = {})",
            length(c.macrocontact_radius),
            significant(c.macrocontact_radius_ratio, 5)
        ),
    );
}

/// The readable summary of a full-model solution.
pub fn full_table(s: &FullReport) -> Table {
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
    if let Some(count) = s.microcontact_count {
        t.row("real contact area", area(s.real_contact_area))
            .row("microcontacts", significant(count, 4));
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
    let hertz_limit = s.convergence.grid == roughcontact_model::solver::GridKind::HertzLimit;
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
                crate::case::laws::law(s.asperity_model).label(),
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
pub fn approx_table(s: &ApproxReport) -> Table {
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

fn resistance_table(r: &ThermalReport) -> Table {
    let title = match (&r.mechanics, r.model) {
        (Mechanics::Conforming(c), _)
            if crate::case::laws::law(c.asperity_model).has_flat_summits() =>
        {
            "Thermal contact resistance ({}), flat-flat joint (the law's summits)"
        }
        (Mechanics::Conforming(_), _) => "Thermal contact resistance ({}), flat-flat joint (CMY)",
        (_, Model::Approx) => {
            "Thermal joint resistance ({}), compact model (Bahrami et al. 2004, Part 2)"
        }
        _ => "Thermal joint resistance ({}), R_s from the full model's profiles",
    };
    let surroundings = match (&r.gas, &r.radiation) {
        (Some(g), Some(_)) => format!(
            "{}, radiation",
            roughcontact_core::params::Choice::name(g.gas)
        ),
        (Some(g), None) => roughcontact_core::params::Choice::name(g.gas).to_string(),
        (None, Some(_)) => "vacuum, radiation".to_string(),
        (None, None) => "vacuum".to_string(),
    };
    let mut t = Table::new(format!("\n{}", title.replace("{}", &surroundings)));
    if let Some(g) = &r.gas {
        t.row(
            "gas, pressure, temperature",
            format!(
                "{}, {}, {} K",
                roughcontact_core::params::Choice::name(g.gas),
                pressure(g.pressure),
                significant(g.temperature, 5)
            ),
        )
        .row(
            "k_g, mean free path",
            format!(
                "{} W/(m K), {}",
                significant(g.properties.conductivity, 4),
                length(g.mean_free_path)
            ),
        )
        .row(
            "accommodation, gas parameter M",
            format!(
                "{:.3}, {:.3} ({}), {}",
                g.accommodation[0],
                g.accommodation[1],
                roughcontact_core::params::Choice::name(g.accommodation_source[0]),
                length(g.gas_parameter)
            ),
        );
    }
    if let Some(h) = r.gap_conductance {
        t.row(
            "gap conductance h_g",
            format!("{} W/(m^2 K)", significant(h, 5)),
        );
    }
    if let Some(h) = r.radiation_conductance {
        t.row(
            "radiation conductance h_r",
            format!("{} W/(m^2 K)", significant(h, 5)),
        );
    }
    if let Some(h) = r.contact_conductance {
        t.row(
            "contact conductance h_c",
            format!("{} W/(m^2 K)", significant(h, 5)),
        );
    }
    if let Some(h) = r.elastic_contact_conductance {
        t.row(
            "  elastic (Mikic), plastic (CMY)",
            format!(
                "{}, {} W/(m^2 K)",
                significant(h, 5),
                significant(r.plastic_contact_conductance.unwrap_or(f64::NAN), 5)
            ),
        );
    }
    let Some(x) = &r.resistance else {
        t.row("resistances", "need the apparent area (body radius b_L)");
        return t;
    };
    t.row(
        "conductivity k_s",
        format!("{} W/(m K)", significant(x.conductivity, 5)),
    );
    if let Some(h) = x.effective_microhardness {
        t.row("effective microhardness H*", pressure(h));
    }
    t.row(
        "microcontact resistance R_s",
        format!("{} K/W", significant(x.micro_resistance, 5)),
    )
    .row(
        "macrocontact resistance R_L",
        format!("{} K/W", significant(x.macro_resistance, 5)),
    );
    for (label, value) in [
        ("microgap resistance R_g,mic", x.microgap_resistance),
        ("macrogap resistance R_G", x.macrogap_resistance),
        ("radiation resistance R_r", x.radiation_resistance),
    ] {
        if let Some(v) = value {
            t.row(label, format!("{} K/W", significant(v, 5)));
        }
    }
    if let Some(share) = x.gas_heat_flow_share {
        t.row(
            "heat flow through the gas",
            format!("{:.1} %", 100.0 * share),
        );
    }
    t.row(
        "joint resistance R_j",
        format!("{} K/W", significant(x.joint_resistance, 5)),
    )
    .row(
        "joint conductance h_j",
        format!(
            "{} W/(m^2 K)   (on A = {})",
            significant(x.joint_conductance, 5),
            area(x.conductance_area)
        ),
    );
    t
}

/// The readable summary of a flat-flat joint.
/// The rows of the microcontacts' and the load's shares by regime.
fn regime_rows(t: &mut Table, r: &roughcontact_model::micro::Regimes) {
    let shares = |x: &roughcontact_model::micro::RegimeShares| {
        format!(
            "elastic {:.1} %, elastic-plastic {:.1} %, fully plastic {:.1} %",
            100.0 * x.elastic,
            100.0 * x.elastic_plastic,
            100.0 * x.fully_plastic
        )
    };
    t.row("microcontacts by regime", shares(&r.contacts))
        .row("load by regime", shares(&r.load));
}

pub fn conforming_table(c: &ConformingReport) -> Table {
    let i = &c.input;
    let s = &c.state;
    let own = crate::case::laws::law(c.asperity_model);
    let summits = own.has_flat_summits();
    let mut t = if summits {
        Table::new(format!(
            "Flat-flat rough joint, {} summits (Greenwood-Williamson)",
            own.label()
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

fn thermal_tables(r: &ThermalReport) -> [Table; 2] {
    let mechanics = match &r.mechanics {
        Mechanics::Full(f) => full_table(f),
        Mechanics::Approx(a) => approx_table(a),
        Mechanics::Conforming(c) => conforming_table(c),
    };
    [mechanics, resistance_table(r)]
}

/// The table of the two thermal models' differences (`model = both`).
fn thermal_difference_table(b: &crate::report::ThermalBoth) -> Table {
    let mut t = Table::new("\nCompact model vs full-model variant (approx / full - 1)");
    t.row(
        "joint resistance R_j",
        format!("{:+.1} %", 100.0 * b.relative_difference.joint_resistance),
    )
    .row(
        "microcontact resistance R_s",
        format!("{:+.1} %", 100.0 * b.relative_difference.micro_resistance),
    );
    t
}

fn thermal_diagnostics(r: &ThermalReport) -> &Diagnostics {
    match &r.mechanics {
        Mechanics::Full(f) => &f.diagnostics,
        Mechanics::Approx(a) => &a.diagnostics,
        Mechanics::Conforming(c) => &c.diagnostics,
    }
}

impl Summarise for ThermalOutcome {
    fn summary(&self) -> Summary {
        match self {
            ThermalOutcome::One(r) => Summary::of(thermal_tables(r).map(Section::Table)),
            ThermalOutcome::Both(b) => Summary::of(
                thermal_tables(&b.full)
                    .map(Section::Table)
                    .into_iter()
                    .chain([Section::text("\n")])
                    .chain(thermal_tables(&b.approx).map(Section::Table))
                    .chain([Section::Table(thermal_difference_table(b))]),
            ),
        }
    }
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        let first = match self {
            ThermalOutcome::One(r) => r,
            ThermalOutcome::Both(b) => &b.full,
        };
        let surfaces = match &first.mechanics {
            Mechanics::Full(f) => &f.input.origins.surfaces,
            Mechanics::Approx(a) => &a.input.origins.surfaces,
            Mechanics::Conforming(c) => &c.input.origins.surfaces,
        };
        let mut own = match self {
            ThermalOutcome::One(r) => vec![thermal_diagnostics(r)],
            ThermalOutcome::Both(b) => {
                vec![thermal_diagnostics(&b.full), thermal_diagnostics(&b.approx)]
            }
        };
        own.extend(measured_diagnostics(surfaces));
        own
    }
}

impl Summarise for CompareReport {
    fn summary(&self) -> Summary {
        let (p, e, ep, hz) = (
            &self.plastic,
            &self.elastic,
            &self.elastoplastic,
            &self.hertz,
        );
        let mut t = Table::new(
            "Plastic (Bahrami et al. 2004) vs elastic-plastic (Jackson-Green 2005) vs elastic (Greenwood-Tripp 1967) asperities vs Hertz",
        );
        t.row(
            "alpha, tau",
            format!(
                "{}, {}",
                significant(p.contact.alpha, 5),
                significant(p.contact.tau, 5)
            ),
        );
        if let Some(g) = self.greenwood_tripp {
            t.row("Greenwood-Tripp mu", significant(g.mu, 5));
        }
        let four =
            |a: String, b: String, c: String, d: String| format!("{a:<15} {b:<15} {c:<15} {d:<15}");
        t.gap()
            .row(
                "",
                format!(
                    "{} {}",
                    four(
                        "Hertz".into(),
                        "plastic".into(),
                        "el.-plastic".into(),
                        "elastic".into()
                    ),
                    "elastic/plastic - 1"
                ),
            )
            .row(
                "max pressure P0",
                format!(
                    "{} {:+.1} %",
                    four(
                        pressure(hz.max_pressure),
                        pressure(p.contact.max_pressure),
                        pressure(ep.contact.max_pressure),
                        pressure(e.contact.max_pressure)
                    ),
                    100.0 * self.relative_difference.max_pressure
                ),
            )
            .row(
                "macrocontact radius a_L",
                format!(
                    "{} {:+.1} %",
                    four(
                        length(hz.contact_radius),
                        length(p.contact.macrocontact_radius),
                        length(ep.contact.macrocontact_radius),
                        length(e.contact.macrocontact_radius)
                    ),
                    100.0 * self.relative_difference.macrocontact_radius
                ),
            )
            .row(
                "approach u0",
                four(
                    length(hz.approach),
                    length(p.approach),
                    length(ep.approach),
                    length(e.approach),
                )
                .trim_end()
                .to_string(),
            )
            .row(
                "real contact area",
                four(
                    area(std::f64::consts::PI * hz.contact_radius.powi(2)),
                    area(p.real_contact_area),
                    area(ep.real_contact_area),
                    area(e.real_contact_area),
                )
                .trim_end()
                .to_string(),
            );
        t.into()
    }
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        // the models' notes and warnings (one that several give is printed once)
        vec![
            &self.plastic.diagnostics,
            &self.elastoplastic.diagnostics,
            &self.elastic.diagnostics,
        ]
    }
}

/// What a validation's `law` columns are: the law and the rule its summits come by.
fn validation_law(model: roughcontact_model::micro::AsperityModel, what: &str) -> Section {
    Section::text(format!(
        "law = {what}{} summits: beta, eta from sigma and m (eta beta sigma = {}, McCool), S_y = H*/2.8, nu = 0.3 (an assumption: the data have no m4)\n\n",
        crate::case::laws::law(model).label(),
        roughcontact_model::surface::SUMMIT_PRODUCT
    ))
}

impl Summarise for ThermalValidation {
    fn summary(&self) -> Summary {
        let mut sections = vec![Section::text(format!(
            "Thermal joint resistance vs measurements ({} points, {})\n\
             relative error = model / measured - 1; compact = thesis model (Eq. 26, compact R_s); full = full mechanics, R_s integrated (CMY correlation)\n\n",
            self.overall.compact.points, self.data
        ))];
        let pct = |x: f64| format!("{:.1} %", 100.0 * x);
        let with_law = self.overall.law.is_some();
        if with_law {
            sections.push(validation_law(self.asperity_model, "full mechanics with "));
        }
        let mut heads = vec![
            "programme",
            "points",
            "compact RMS",
            "compact mean",
            "full RMS",
            "full mean",
        ];
        let mut widths = vec![22, 6, 14, 14, 14, 14];
        if with_law {
            heads.extend(["law points", "law RMS", "law mean"]);
            widths.extend([10, 14, 14]);
        }
        let mut c = Columns::new(&heads, &widths);
        for g in self.programmes.iter().chain([&self.overall]) {
            let mut cells = vec![
                g.programme.clone(),
                g.compact.points.to_string(),
                pct(g.compact.rms_relative_error),
                pct(g.compact.mean_relative_error),
                pct(g.full.rms_relative_error),
                pct(g.full.mean_relative_error),
            ];
            if let Some(l) = &g.law {
                cells.extend([
                    l.points.to_string(),
                    pct(l.rms_relative_error),
                    pct(l.mean_relative_error),
                ]);
            }
            c.row(cells);
        }
        sections.push(c.into());
        let failed: Vec<_> = self
            .points
            .iter()
            .filter(|p| with_law && p.law.is_none())
            .collect();
        if !failed.is_empty() {
            let mut text = format!(
                "\n  the law's full model not solved for {} points:\n",
                failed.len()
            );
            for p in failed {
                text.push_str(&format!(
                    "    {}: {}\n",
                    p.case_id,
                    p.law_error.as_deref().unwrap_or("")
                ));
            }
            sections.push(Section::text(text));
        }
        let failed: Vec<_> = self.points.iter().filter(|p| p.full.is_none()).collect();
        if !failed.is_empty() {
            let mut text = format!("\n  full model not solved for {} points:\n", failed.len());
            for p in failed {
                text.push_str(&format!(
                    "    {}: {}\n",
                    p.case_id,
                    p.full_error.as_deref().unwrap_or("")
                ));
            }
            sections.push(Section::text(text));
        }
        let mut t = Table::new("\nCompact model vs the thesis' own model columns (RMS relative difference; the columns are\nrounded to about two decimals, and every row agrees within that rounding, see the tests)");
        let a = &self.thesis_agreement;
        t.row("R_s", pct(a.micro_resistance.rms_relative_error))
            .row("R_L", pct(a.macro_resistance.rms_relative_error))
            .row("R_j", pct(a.joint_resistance.rms_relative_error));
        sections.push(t.into());
        Summary::of(sections)
    }
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        Vec::new()
    }
}

impl Summarise for ConformingValidation {
    fn summary(&self) -> Summary {
        let head = Section::text(format!(
            "Contact conductance of flat-flat joints vs measurements ({} points, {})\n\
             relative error = model / measured - 1; CMY correlation; implicit = Vickers law solved with the microcontact size (Eqs. 3, 10, 11), explicit = Song and Yovanovich\n\n",
            self.overall.points, self.data
        ));
        let pct = |x: f64| format!("{:.1} %", 100.0 * x);
        let mut sections = vec![head];
        if self.law.is_some() {
            sections.push(validation_law(self.asperity_model, ""));
        }
        let mut heads = vec![
            "specimen",
            "points",
            "implicit RMS",
            "implicit mean",
            "explicit RMS",
            "explicit mean",
        ];
        let mut widths = vec![14, 6, 14, 14, 14, 14];
        if self.law.is_some() {
            heads.extend(["law RMS", "law mean"]);
            widths.extend([14, 14]);
        }
        let mut c = Columns::new(&heads, &widths);
        let mut line = |name: &str, a: &Errors, b: &Errors, l: Option<&Errors>| {
            let mut cells = vec![
                name.to_string(),
                a.points.to_string(),
                pct(a.rms),
                pct(a.mean),
                pct(b.rms),
                pct(b.mean),
            ];
            if let Some(l) = l {
                cells.extend([pct(l.rms), pct(l.mean)]);
            }
            c.row(cells);
        };
        for (a, b) in self.specimens.iter().zip(&self.explicit.specimens) {
            let l = self
                .law
                .as_ref()
                .and_then(|v| v.specimens.iter().find(|s| s.specimen == a.specimen))
                .map(|s| &s.errors);
            line(&a.specimen, &a.errors, &b.errors, l);
        }
        line(
            "all",
            &self.overall,
            &self.explicit.overall,
            self.law.as_ref().map(|v| &v.overall),
        );
        sections.push(c.into());
        Summary::of(sections)
    }
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        Vec::new()
    }
}

impl Summarise for crate::study::validation::GasValidation {
    fn summary(&self) -> Summary {
        let head = Section::text(format!(
            "Joints in a gas vs measurements ({} points, {})\n\
             model h_j = measured vacuum h_c + h_g(Y) at the conforming model's separation; geometric mean of model / measured; accommodation: Song and Yovanovich's measured values\n\n",
            self.overall.points, self.data
        ));
        let mut c = Columns::new(&["group", "points", "lumped", "integral"], &[30, 6, 10, 10]);
        for g in self
            .gases
            .iter()
            .chain(&self.regimes)
            .chain(std::iter::once(&self.overall))
        {
            c.row(vec![
                g.group.clone(),
                g.points.to_string(),
                format!("{:.3}", g.lumped),
                format!("{:.3}", g.integral),
            ]);
        }
        Summary::of([head, c.into()])
    }
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        Vec::new()
    }
}

impl Summarise for roughcontact_model::materials::MaterialsReport {
    fn summary(&self) -> Summary {
        use roughcontact_model::materials::Conductivity;
        let heading = Message::text("Materials library (")
            .n(Key::body(Param::Material, Body::One))
            .t(", ")
            .n(Key::body(Param::Material, Body::Two))
            .t("): E from E' with nu; k, c1, c2 as measured\n");
        let mut t = Table::untitled();
        for m in &self.materials {
            let e = &m.entry;
            let k = match &e.conductivity {
                Conductivity::Constant(k) => format!("k {} W/(m K)", significant(*k, 4)),
                Conductivity::Table(rows) => format!(
                    "k {}-{} W/(m K) over {}-{} K",
                    significant(rows.iter().map(|r| r[1]).fold(f64::INFINITY, f64::min), 4),
                    significant(
                        rows.iter().map(|r| r[1]).fold(f64::NEG_INFINITY, f64::max),
                        4
                    ),
                    significant(rows[0][0], 5),
                    significant(rows[rows.len() - 1][0], 5)
                ),
            };
            t.row(
                if m.alloy_default {
                    e.name.clone()
                } else {
                    format!("  {}", e.name)
                },
                format!(
                    "E {}, nu {}, {k}, c1 {}, c2 {}   [{}]",
                    pressure(m.modulus),
                    significant(e.poisson, 3),
                    pressure(e.vickers_c1),
                    significant(e.vickers_c2, 3),
                    e.sources.vickers
                ),
            );
        }
        t.gap()
            .row("not yet (no sourced values)", self.not_yet.join(", "));
        Summary::of([Section::text(heading), t.into()])
    }
    fn diagnostics(&self) -> Vec<&Diagnostics> {
        Vec::new()
    }
}

fn estimate(e: &crate::study::Estimate, f: fn(f64) -> String) -> String {
    match e.std_error {
        Some(s) => format!("{} +- {}", f(e.mean), f(s)),
        None => f(e.mean),
    }
}

impl Summarise for crate::study::DeterministicReport {
    fn summary(&self) -> Summary {
        let mut t = Table::new(format!(
            "Rough sphere on realised surfaces: {} seeds, {}^2 pixels of {} (window {})",
            self.seeds,
            self.grid,
            length(self.pixel),
            length(self.window)
        ));
        t.row(
            "surface slope m (realised)",
            estimate(&self.surface.slope, |x| significant(x, 4)),
        )
        .row(
            "areal gradient (sqrt 2 m)",
            estimate(&self.surface.gradient, |x| significant(x, 4)),
        )
        .row(
            "surface",
            match (
                self.surface.hurst,
                self.surface.rolloff,
                self.surface.cutoff,
            ) {
                (Some(h), Some(r), Some(c)) => format!(
                    "generated: Hurst {h}, roll-off {}, cutoff {}",
                    length(r),
                    length(c)
                ),
                _ => "the height map given".to_string(),
            },
        )
        .gap()
        .row(
            "P0 (mean over r < a_Hz/4)",
            format!(
                "{}   full model {}   ratio {}",
                estimate(&self.max_pressure, pressure),
                pressure(self.full_model.max_pressure),
                significant(self.max_pressure_ratio, 4)
            ),
        )
        .row(
            "a_L (1 % of P0)",
            format!(
                "{}   full model {}   ratio {}",
                estimate(&self.macrocontact_radius, length),
                length(self.full_model.macrocontact_radius),
                significant(self.macrocontact_radius_ratio, 4)
            ),
        )
        .row(
            "a_L / a_Hz",
            format!(
                "{}   full model {}",
                significant(self.macrocontact_radius.mean / self.hertz.contact_radius, 4),
                significant(
                    self.full_model.macrocontact_radius / self.hertz.contact_radius,
                    4
                )
            ),
        )
        .row(
            "A_r H / F",
            format!(
                "{}   full model {}",
                estimate(&self.real_area_hardness_to_load, |x| significant(x, 4)),
                significant(self.full_model.real_area_hardness_to_load, 4)
            ),
        )
        .row(
            "contact pixels at the hardness",
            estimate(&self.plastic_fraction, |x| significant(x, 3)),
        );
        t.into()
    }

    fn diagnostics(&self) -> Vec<&roughcontact_core::diagnostics::Diagnostics> {
        vec![&self.diagnostics]
    }
}

/// The summary of an uncertainty run, with the sensitivity indices of `result` (the
/// output a person asked for; all of them are in the JSON).
pub fn uncertainty(r: &crate::study::UncertaintyReport, result: &str) -> Summary {
    {
        let mut t = Table::new(format!(
            "Uncertainty of {} ({} {} samples, seed {}, {} evaluations)",
            r.evaluate, r.samples, r.sampling, r.seed, r.evaluations
        ));
        for i in &r.inputs {
            let d = &i.distribution;
            let unit =
                roughcontact_core::Key::parse(&i.name, roughcontact_core::params::FrontEnd::Toml)
                    .and_then(|k| k.si_unit())
                    .map_or(String::new(), |u| format!(" {u}"));
            let mut text = format!("{:?}", d.shape).to_lowercase();
            for (name, v) in [
                ("mean", d.mean),
                ("std", d.std),
                ("lower", d.lower),
                ("mode", d.mode),
                ("upper", d.upper),
            ] {
                if let Some(v) = v {
                    text.push_str(&format!(" {name} {}{unit}", significant(v, 5)));
                }
            }
            if i.truncated_mass > 1e-6 {
                text.push_str(&format!(" (truncated to {})", i.support));
            }
            t.row(format!("input {}", i.name), text);
        }
        t.gap();
        let main: Vec<&String> = r
            .outputs
            .keys()
            .filter(|k| !k.contains('.') || k.as_str() == result)
            .collect();
        for k in main {
            let o = &r.outputs[k];
            let unit = r.units.get(k).map_or(String::new(), |u| format!(" {u}"));
            let p: Vec<String> = o
                .percentiles
                .iter()
                .map(|(n, v)| format!("{n} {}{unit}", significant(*v, 5)))
                .collect();
            t.row(
                k.clone(),
                format!(
                    "{}{unit} +- {}{unit} ({})",
                    significant(o.mean, 5),
                    significant(o.std, 3),
                    p.join(", ")
                ),
            );
        }
        t.gap();
        t.row("failed samples", r.failed.count.to_string());
        if let Some(Some(ix)) = r
            .sensitivity
            .as_ref()
            .map(|s| s.get(result).cloned().flatten())
        {
            t.gap();
            let mut rows: Vec<_> = ix.iter().collect();
            rows.sort_by(|a, b| b.1.total.total_cmp(&a.1.total));
            for (name, i) in rows {
                t.row(
                    format!("{} <- {name}", result),
                    format!(
                        "first order {:.3} +- {:.3}, total {:.3} +- {:.3}",
                        i.first_order, i.first_order_conf, i.total, i.total_conf
                    ),
                );
            }
        }
        Summary::of([
            t.into(),
            Section::text(
                Message::text("(all results: ")
                    .n(Name::Other("format"))
                    .t(" json)\n"),
            ),
        ])
    }
}

/// The summary of the correlations' refit to `source`'s solved cases.
pub fn fit(r: &roughcontact_model::fit::FitReport, source: &str) -> Summary {
    {
        use std::fmt::Write as _;
        let path = source;
        let mut out = String::new();
        let pct = |x: f64| format!("{:.2} %", 100.0 * x);
        let _ = writeln!(out, "Fits to {} solved cases of {}", r.points, path);
        let _ = writeln!(out, "relative errors (value / full model - 1): RMS, max\n");
        let pm = |f: &roughcontact_model::fit::FormFit, name: &str| {
            format!(
                "{name} = {} +- {}",
                significant(f.coefficients[name], 5),
                significant(f.uncertainties[name], 2)
            )
        };
        for (title, f, names) in [
            ("Eq. (24)  P0' = 1/(1 + c alpha tau^d)", &r.eq24, ["c", "d"]),
            (
                "Eq. (26)  a_L' = c0 sqrt(alpha + c0^-2 tau^2e) / tau^e",
                &r.eq26,
                ["c0", "e"],
            ),
        ] {
            let _ = writeln!(out, "{title}");
            let _ = writeln!(out, "  refitted: {}, {}", pm(f, names[0]), pm(f, names[1]));
            let _ = writeln!(
                out,
                "            RMS {}, max {}",
                pct(f.rms_relative_error),
                pct(f.max_relative_error)
            );
            let _ = writeln!(
                out,
                "  paper's:  RMS {}, max {}\n",
                pct(f.paper.rms_relative_error),
                pct(f.paper.max_relative_error)
            );
        }
        let (ip, ia) = (
            &r.improved.max_pressure_ratio,
            &r.improved.macrocontact_radius_ratio,
        );
        let _ = writeln!(
            out,
            "Improved correlation in (alpha, H_mic/P0_Hz) ({} coefficients each)",
            ip.coefficients.len()
        );
        for (name, f) in [("P0': ", ip), ("a_L':", ia)] {
            let _ = writeln!(
                out,
                "  {name} refitted RMS {}, max {};  builtin RMS {}, max {}",
                pct(f.rms_relative_error),
                pct(f.max_relative_error),
                pct(f.builtin.rms_relative_error),
                pct(f.builtin.max_relative_error)
            );
        }
        Summary::of([Section::text(out)])
    }
}
