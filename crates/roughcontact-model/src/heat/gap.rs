//! Heat conduction across the gas-filled gaps of a joint: the local gap conductance
//! `h_g(Y)` at a mean-plane separation `Y`, and its integrals over the microgap (inside
//! the macrocontact, `r < a_L`) and the macrogap (`a_L < r < b_L`).
//!
//! The local heat flux across a gap of thickness `t` is `k_g dT / (t + M)` from continuum
//! (`M << t`) to free-molecular (`M >> t`) conduction, `M` the gas parameter
//! ([`crate::heat::gas::gas_parameter`]). Over a rough surface the gap thickness is Gaussian
//! about `Y` with the standard deviation `sigma` of the sum surface; the gaps where it would
//! be negative are the microcontacts. Two forms ([`GapConductance`]):
//!
//! * **integral** (default): `h_g = (k_g / sigma) (2 pi)^(-1/2) int_0^inf
//!   exp(-(Y/sigma - u)^2 / 2) / (u + M/sigma) du` (Yovanovich, DeVaal and Hegazy 1982);
//! * **lumped**: `h_g = k_g / (Y + M)` (`Y` clamped at 0).
//!
//! The integral is the default: it is the conductance the Gaussian gap distribution the
//! contact model itself assumes implies (the lumped form replaces the mean of `1/(t + M)` by
//! `1/(mean t + M)`, which Jensen's inequality says is smaller), and it is the one closer to
//! the measurements (`docs/gas-gap.md`). In the free-molecular limit the lumped form tends
//! to `k_g / M` and the integral to `(k_g / M)(1 - A_r/A_a)` (the gaps' share of the area);
//! both tend to `k_g / Y` for `Y >> sigma` in the continuum limit; the integral diverges
//! logarithmically as `M -> 0` where the gap distribution reaches zero thickness (there the
//! continuum has no finite conductance), the lumped form does not.

use std::f64::consts::PI;

use crate::mechanics::micro::unloading::LoadedSpots;
use crate::mechanics::persson::SeparationDistribution;
use crate::mechanics::solver::Solution;

pub use roughcontact_core::choices::GapConductance;

/// The gas in a gap: its conductivity, gas parameter and the form of `h_g`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GapGas {
    /// k_g, W/(m K).
    pub conductivity: f64,
    /// M, m.
    pub gas_parameter: f64,
    /// The local form.
    pub form: GapConductance,
}

impl GapGas {
    /// Local conductance at mean-plane separation `y` (m) over a surface of RMS roughness
    /// `sigma` (m), W/(m^2 K).
    pub fn local(&self, y: f64, sigma: f64) -> f64 {
        let (k, m) = (self.conductivity, self.gas_parameter);
        match self.form {
            GapConductance::Lumped => k / (y.max(0.0) + m),
            GapConductance::Integral if sigma <= 0.0 => k / (y.max(0.0) + m),
            GapConductance::Integral => k / sigma * gaussian_gap_integral(y / sigma, m / sigma),
        }
    }
}

impl GapGas {
    /// Local conductance on unloading (W/(m^2 K)) at mean-plane separation `y` (m) of a
    /// surface element whose spots were formed at the separation `Y_max` of `loaded`, over
    /// a surface of RMS roughness `sigma` (m).
    ///
    /// The loading flattened the heights above `Y_max` to plateaus touching the
    /// counterface (the plastic spots, area fraction `A_max`). Raised by `Delta = Y - Y_max`,
    /// the heights below `Y_max` keep their Gaussian gaps, each wider by `Delta` (the
    /// surface around the spots is not deformed, as on loading); each plateau is the
    /// recovered spot's own Hertz contact, closed over the share `xi` its spot keeps and
    /// open outside it by the Hertz gap of that spot
    /// ([`crate::mechanics::micro::unloading::recovered_gap`]; a spot that has let go, the
    /// sphere lifted off). The integral form is then
    ///
    /// ```text
    /// h_g = (k_g / sigma) G(Y_max / sigma, (M + Delta) / sigma) + k_g A_max J,
    /// J = int_0^1 2 rho drho / (h(rho) + M)   (over the plateau's open part)
    /// ```
    ///
    /// with `G` the Gaussian gap integral ([`gaussian_gap_integral`]: the shift `u -> u +
    /// Delta / sigma` of its variable is the wider gaps) and `J` the plateau's mean of
    /// `1 / (h + M)` ([`plateau_mean`]). At `Delta = 0` it is the loading's `h_g(Y_max)`;
    /// in the free-molecular limit it tends to `(k_g / M)(1 - A_max xi)` (the gaps' share of
    /// the area). The lumped form (and a fill) stays `k_g / (Y + M)` at the mean-plane
    /// separation, as on loading. At or below `Y_max` (the element loaded again): the
    /// loading form, [`Self::local`].
    pub fn unloaded(&self, y: f64, loaded: &LoadedSpots, sigma: f64) -> f64 {
        let rise = y - loaded.separation;
        match self.form {
            GapConductance::Integral if sigma > 0.0 && rise > 0.0 => {
                let (k, m) = (self.conductivity, self.gas_parameter);
                k / sigma * gaussian_gap_integral(loaded.separation / sigma, (m + rise) / sigma)
                    + k * loaded.real_area_ratio * plateau_mean(loaded, rise, m)
            }
            _ => self.local(y, sigma),
        }
    }

    /// The gas gap's conductance over Persson's distribution of interfacial separations
    /// ([`SeparationDistribution`]), W/(m^2 K): the integral form averages
    /// `k_g / (u + M)` over each band's folded Gaussian (`k_g / h` times the Gaussian gap
    /// integral at `m / h` and at `-m / h`, the fold), the contact's share carrying none;
    /// the lumped form is `k_g / (u + M)` at the mean separation `u`, as [`Self::local`].
    pub fn over_separations(&self, d: &SeparationDistribution) -> f64 {
        let (k, m) = (self.conductivity, self.gas_parameter);
        match self.form {
            GapConductance::Lumped => k / (d.separation.max(0.0) + m),
            GapConductance::Integral => d.over_bands(|mean, width| {
                // a band with no unresolved roughness is a gap of one thickness
                if width <= 0.0 {
                    return k / (mean + m);
                }
                k / width
                    * (gaussian_gap_integral(mean / width, m / width)
                        + gaussian_gap_integral(-mean / width, m / width))
            }),
        }
    }
}

/// The mean of `1 / (h + M)` (1/m) over a plateau of `loaded`'s spots raised by `rise`
/// (`Delta`, m), `h` the recovered spot's gap
/// ([`crate::mechanics::micro::unloading::recovered_gap`]), closed where the spot still
/// touches: `int 2 rho drho / (h(rho) + M)` over `rho = r / a_s` in `[0, 1]`. A spot that
/// has let go has it in closed form, `(2 / delta_e) ln(1 + delta_e / (2 (Delta - delta_e +
/// M)))`; a touching one by double-exponential quadrature in `t`, `rho = s + (1 - s) t^2`,
/// which makes the `(rho - s)^(3/2)` opening at the contact's edge smooth. 0 for a spot
/// that keeps all of its interference (and merged spots, which never let go); between
/// `(1 - xi) / (Delta + M)` (the plateau open by `Delta` everywhere) and `(1 - xi) / M`.
pub fn plateau_mean(loaded: &LoadedSpots, rise: f64, gas_parameter: f64) -> f64 {
    let xi = loaded.remaining(loaded.separation + rise);
    let (d, m) = (loaded.recovery, gas_parameter);
    if xi >= 1.0 || !d.is_finite() || d <= 0.0 {
        return 0.0;
    }
    if xi <= 0.0 {
        let lifted = (rise - d).max(0.0) + m;
        if d < 1e-12 * lifted {
            return 1.0 / lifted;
        }
        return 2.0 / d * (0.5 * d / lifted).ln_1p();
    }
    let s = xi.sqrt();
    let open = 1.0 - xi;
    // J lies above open / (rise + m): a tolerance of 1e-10 of that is relative
    let tol = 1e-10 * open / (rise + m);
    quadrature::double_exponential::integrate(
        |t| {
            let rho = s + (1.0 - s) * t * t;
            let h = d * crate::mechanics::micro::unloading::recovered_gap(rho, xi, 0.0);
            2.0 * rho * 2.0 * (1.0 - s) * t / (h + m)
        },
        0.0,
        1.0,
        tol,
    )
    .integral
}

pub use roughcontact_core::choices::GapFill;

/// A continuum material filling the gaps (`gap_fill`): a grease, paste, liquid or molten
/// phase-change material of conductivity `k_f`.
///
/// Its local conductance is the lumped continuum form `h_g = k_f / Y`: the gas's lumped
/// form with the gas parameter `M = 0` (a liquid's or a grease's molecules carry heat with
/// no temperature jump at the walls on the scale of micrometre gaps: nothing replaces `M`).
/// The integral form cannot be used: with `M = 0` it diverges logarithmically (the
/// Gaussian gap distribution reaches zero thickness at the microcontacts, where `1/t` is
/// not integrable), so a filled gap is always lumped at the mean-plane separation. The
/// fill is taken to fill every gap out to the gap's radius, as the gas does.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct Fill {
    /// What it is.
    pub material: GapFill,
    /// Its conductivity k_f, W/(m K).
    #[schemars(extend("x-unit" = "W/(m K)"))]
    pub conductivity: f64,
}

impl Fill {
    /// What the gap conductance needs: `k_f` with `M = 0`, lumped.
    pub fn gap(&self) -> GapGas {
        GapGas {
            conductivity: self.conductivity,
            gas_parameter: 0.0,
            form: GapConductance::Lumped,
        }
    }
}

/// `(2 pi)^(-1/2) int_0^inf exp(-(l - u)^2 / 2) / (u + mu) du` for `mu > 0`.
///
/// Far from zero thickness (`l` > 12, where the Gaussian weight at `u = 0` is below
/// `e^-72`) the integral is taken over `l +- 12`; otherwise over `[0, l + 12]`, with the
/// substitution `u = mu (e^s - 1)` that resolves the `1/(u + mu)` scale near `u = 0` however
/// small `mu` is. Double-exponential quadrature in both cases.
pub fn gaussian_gap_integral(l: f64, mu: f64) -> f64 {
    let phi = |u: f64| (-(l - u) * (l - u) / 2.0).exp() / (2.0 * PI).sqrt();
    // the quadrature's tolerance is absolute and the integral is below 1 / mu: for a
    // rarefied gas (mu > 1) it is taken relative to that, else (at 1e-11 absolute) the
    // rule stopped early, 1.5e-3 off at mu = 2e6, l = 0.61 (25 evaluations)
    let tol = 1e-11 * (1.0 / mu).min(1.0);
    if l > 12.0 {
        return quadrature::double_exponential::integrate(
            |u| phi(u) / (u + mu),
            l - 12.0,
            l + 12.0,
            tol,
        )
        .integral;
    }
    let top = ((l.max(0.0) + 12.0) / mu).ln_1p();
    // u = mu (e^s - 1): du / (u + mu) = ds
    quadrature::double_exponential::integrate(|s| phi(mu * s.exp_m1()), 0.0, top, tol).integral
}

/// Conductances (W/K) of the microgap and the macrogap of a full-model solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GapConductances {
    /// Microgap, `r < a_L`.
    pub microgap: f64,
    /// Macrogap, `a_L < r < b_L`.
    pub macrogap: f64,
}

/// The gap conductances of the full model's solution: `int h_g(Y(r)) 2 pi r dr` over the
/// microgap (`r < a_L`) and the macrogap (`a_L < r < b_L`), with the solver's `Y(r)` on its
/// rings (midpoint rule over each ring, uniform or graded, rings split at `a_L`) and,
/// beyond the solver's domain, `Y(r)` continued by Eq. (8) with the bulk deformation of
/// Eq. (6) evaluated exactly for the solved pressure (the rings' kernel at any `r`), out
/// to `b_L` by double-exponential quadrature.
///
/// An unloaded solution's gaps are those of the surface its loading flattened
/// ([`GapGas::unloaded`]): on its rings each point's loaded spots; beyond them (the
/// unloaded rings cover the shrunk contact only) the loading solution's rings (midpoint
/// rule, with the unloaded `Y` continued to their midpoints), and beyond the loading's
/// domain both separations continued, the loading's last microhardness.
pub fn full_model_gaps(
    s: &Solution,
    modulus: f64,
    rho: f64,
    sigma: f64,
    body_radius: f64,
    gas: &GapGas,
) -> GapConductances {
    let p = &s.profile;
    let a_l = s.macrocontact_radius.min(body_radius);
    let edges = p.ring_edges();
    let outer = edges.last().map_or(0.0, |e| e.1);
    let unloaded = s.unloading.as_ref();
    let (mut micro, mut macro_) = (0.0, 0.0);
    for (i, &(lo, hi)) in (1..).zip(&edges) {
        let y = p.separation[i];
        let g = match unloaded.and_then(|u| u.points.get(i).copied().flatten()) {
            Some(point) => gas.unloaded(y, &point.loaded, sigma),
            None => gas.local(y, sigma),
        };
        let inside = PI * (hi.min(a_l).powi(2) - lo.min(a_l).powi(2));
        let b = body_radius;
        let outside = PI * (hi.clamp(a_l, b).powi(2) - lo.clamp(a_l, b).powi(2));
        micro += g * inside;
        macro_ += g * outside;
    }
    if body_radius > outer {
        let y = continued_separation(s, modulus, rho);
        // in ln r: the gap grows as r^2, so the integrand is smooth on a log scale
        let over = |f: &dyn Fn(f64) -> f64, from: f64, to: f64| {
            quadrature::double_exponential::integrate(
                |t| {
                    let r = t.exp();
                    f(r) * 2.0 * PI * r * r
                },
                from.ln(),
                to.ln(),
                1e-9,
            )
            .integral
        };
        macro_ += match unloaded {
            None => over(&|r| gas.local(y(r), sigma), outer, body_radius),
            Some(u) => {
                // out to the loading's domain, on its rings (midpoint rule: its
                // separations there are its kernel's sums, whose slope is singular at
                // every ring's edge), the unloaded separation continued to their
                // midpoints; beyond it, both continued, by quadrature
                let lp = &u.loaded.profile;
                let c = &u.contact;
                let hardness = lp.microhardness.as_deref().unwrap_or_default();
                // ring j's microhardness, the last ring's beyond them
                let last = hardness.last().copied().unwrap_or(f64::NAN);
                let hardness_at = |j: usize| hardness.get(j).copied().unwrap_or(last);
                let spots = |h: f64, y_max: f64| {
                    let lambda = y_max / (std::f64::consts::SQRT_2 * c.roughness());
                    // (the CMY law's pressure, P = H_mic A_r/A_a)
                    let pressure = h * crate::mechanics::micro::plastic::real_area_ratio(lambda);
                    LoadedSpots::new(y_max, pressure, h, c.roughness(), c.slope(), c.modulus())
                };
                let loaded_edges = lp.ring_edges();
                let mut near = 0.0;
                for (j, &(lo, hi)) in (1..).zip(&loaded_edges) {
                    let (lo, hi) = (lo.max(outer), hi.min(body_radius));
                    if hi > lo {
                        let at = spots(hardness_at(j), lp.separation[j]);
                        near += gas.unloaded(y(lp.r[j]), &at, sigma) * PI * (hi * hi - lo * lo);
                    }
                }
                let loaded_outer = loaded_edges.last().map_or(0.0, |e| e.1);
                let from = loaded_outer.clamp(outer, body_radius);
                let y_max = continued_separation(&u.loaded, c.modulus(), rho);
                let far = if body_radius > from {
                    let f = |r: f64| gas.unloaded(y(r), &spots(last, y_max(r)), sigma);
                    over(&f, from, body_radius)
                } else {
                    0.0
                };
                near + far
            }
        };
    }
    GapConductances {
        microgap: micro,
        macrogap: macro_,
    }
}

/// The gap conductances of the approximate model (W/K). Microgap: `h_g` at the local
/// separation that the CMY relations give at the general profile's pressure (Eq. 17, or
/// Eq. 27 above the critical load), `Y(P(r))` from `separation`, integrated over the
/// macrocontact in `t = 1 - (r/a_L)^2` (`2 pi r dr = pi a_L^2 dt`) by double-exponential
/// quadrature. Macrogap: the undeformed gap from the separation at the macrocontact's
/// edge, `Y(r) = Y_e + (r^2 - a_L^2)/(2 rho)`, with `Y_e` the separation at `P = 0.01 P0`
/// (where the full model puts `a_L`); closed form for the lumped form
/// ([`lumped_macrogap`]), quadrature for the integral form.
pub fn approximate_gaps(
    a: &crate::mechanics::correlations::ApproxSolution,
    separation: impl Fn(f64) -> Option<f64>,
    rho: f64,
    sigma: f64,
    body_radius: f64,
    gas: &GapGas,
) -> GapConductances {
    let a_l = a.macrocontact_radius.min(body_radius);
    // below 1e-12 P0 the separation is that of 1e-12 P0 (its conductance is negligible there)
    let floor = separation(1e-12 * a.max_pressure).unwrap_or(f64::INFINITY);
    let y_at = |p: f64| {
        if p > 1e-12 * a.max_pressure {
            separation(p).unwrap_or(floor)
        } else {
            floor
        }
    };
    // the gap's own scale; a smooth surface with a continuum fill has neither: the body's
    let tolerance_scale = match gas.gas_parameter.max(sigma) {
        s if s > 0.0 => s,
        _ => body_radius,
    };
    let micro = PI
        * a_l
        * a_l
        * quadrature::double_exponential::integrate(
            |t| {
                let r = a_l * (1.0 - t).max(0.0).sqrt();
                gas.local(y_at(a.pressure(r)), sigma)
            },
            0.0,
            1.0,
            1e-10 * gas.conductivity / tolerance_scale,
        )
        .integral;
    let y_edge = y_at(0.01 * a.max_pressure);
    let macro_ = match gas.form {
        GapConductance::Lumped => lumped_macrogap(gas, y_edge, a_l, body_radius, rho),
        GapConductance::Integral => {
            macrogap_by_quadrature(gas, sigma, y_edge, a_l, body_radius, rho)
        }
    };
    GapConductances {
        microgap: micro,
        macrogap: macro_,
    }
}

/// The full model's mean-plane separation at any radius `r` (m): Eq. (8),
/// `Y(r) = w_b(r) - u0 + r^2/(2 rho)`, with the bulk deformation `w_b` of Eq. (6) for the
/// solved ring pressures evaluated exactly at `r` (the same ring kernel the solver uses)
/// and the constant `-u0` taken from the solver's last ring, so that the continuation
/// reproduces the solver's own `Y` on its rings.
pub fn continued_separation(s: &Solution, modulus: f64, rho: f64) -> impl Fn(f64) -> f64 + '_ {
    let p = &s.profile;
    let n = p.r.len() - 1;
    let last = p.r[n];
    let edges = p.ring_edges();
    let bulk = move |r: f64| {
        (1..=n)
            .zip(&edges)
            .map(|(j, &(lo, hi))| {
                p.pressure[j] * crate::mechanics::halfspace::ring_displacement(r, lo, hi)
            })
            .sum::<f64>()
            / modulus
    };
    let c = p.separation[n] - p.bulk_deformation[n] - last * last / (2.0 * rho);
    move |r: f64| c + bulk(r) + r * r / (2.0 * rho)
}

/// The macrogap conductance (W/K) of an undeformed gap `Y(r) = y_edge + (r^2 - a^2)/(2 rho)`
/// from `r = a` to `b` with the lumped form, in closed form:
/// `2 pi rho k_g ln((y_edge + M + (b^2 - a^2)/(2 rho)) / (y_edge + M))` (from
/// `d(r^2/(2 rho)) = r dr / rho`).
pub fn lumped_macrogap(gas: &GapGas, y_edge: f64, a: f64, b: f64, rho: f64) -> f64 {
    if b <= a {
        return 0.0;
    }
    let base = y_edge.max(0.0) + gas.gas_parameter;
    2.0 * PI * rho * gas.conductivity * ((b * b - a * a) / (2.0 * rho * base)).ln_1p()
}

/// The macrogap conductance (W/K) of the same undeformed gap with either form, by
/// quadrature (the check of [`lumped_macrogap`], and the integral form's value).
pub fn macrogap_by_quadrature(
    gas: &GapGas,
    sigma: f64,
    y_edge: f64,
    a: f64,
    b: f64,
    rho: f64,
) -> f64 {
    if b <= a {
        return 0.0;
    }
    // with x = r^2: 2 pi r dr = pi dx; the gap is linear in x
    let (x0, x1) = (a * a, b * b);
    quadrature::double_exponential::integrate(
        |x| PI * gas.local(y_edge + (x - x0) / (2.0 * rho), sigma),
        x0,
        x1,
        1e-10,
    )
    .integral
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn gas(form: GapConductance, m: f64) -> GapGas {
        GapGas {
            conductivity: 0.026,
            gas_parameter: m,
            form,
        }
    }

    #[test]
    fn limits_of_the_local_conductance() {
        let sigma = 1e-6;
        // free molecular, M >> Y, sigma: k/M over the gaps' share of the area, 1 - A_r/A_a
        // = 1 - erfc(Y/(sqrt 2 sigma))/2 for the integral form (Y = 3 sigma: 0.99865)
        let gaps = 1.0 - 0.5 * libm::erfc(3.0 / 2f64.sqrt());
        let g = gas(GapConductance::Integral, 10.0);
        assert_relative_eq!(
            g.local(3e-6, sigma),
            0.026 / 10.0 * gaps,
            max_relative = 1e-6
        );
        let g = gas(GapConductance::Lumped, 10.0);
        assert_relative_eq!(g.local(3e-6, sigma), 0.026 / 10.0, max_relative = 1e-6);
        for form in [GapConductance::Integral, GapConductance::Lumped] {
            // continuum, Y >> sigma: k/Y
            let g = gas(form, 1e-12);
            assert_relative_eq!(g.local(1e-3, sigma), 0.026 / 1e-3, max_relative = 1e-5);
        }
        // the integral form exceeds the lumped one (Jensen), more so for small M
        let (i, l) = (
            gas(GapConductance::Integral, 1e-8),
            gas(GapConductance::Lumped, 1e-8),
        );
        assert!(i.local(3e-6, sigma) > l.local(3e-6, sigma));
        // and diverges like ln(1/M) where the gap reaches zero thickness (Y = 0)
        let h = |m: f64| gas(GapConductance::Integral, m).local(0.0, sigma);
        let slope = (h(1e-12) - h(1e-10)) / (100f64).ln();
        // d h / d ln(1/M) = (k/sigma) phi(0) = (k/sigma) / sqrt(2 pi) for Y = 0
        assert_relative_eq!(
            slope,
            0.026 / sigma / (2.0 * PI).sqrt(),
            max_relative = 1e-3
        );
    }

    /// Loaded spots of Table 1's surface at lambda = 1.5 (A_max 1.7e-2), H_mic 4 GPa.
    fn spots() -> (LoadedSpots, f64) {
        let sigma = 1.41e-6;
        let y = 1.5 * std::f64::consts::SQRT_2 * sigma;
        let a = 0.5 * libm::erfc(1.5);
        (
            LoadedSpots::new(y, 4e9 * a, 4e9, sigma, 0.107, 112.1e9),
            sigma,
        )
    }

    #[test]
    fn unloaded_gaps_have_the_loading_and_free_molecular_limits() {
        let (l, sigma) = spots();
        for m in [1e-8, 3e-7, 1e-5] {
            let g = gas(GapConductance::Integral, m);
            // at (and below) the loaded separation: the loading form, bit for bit
            assert_eq!(
                g.unloaded(l.separation, &l, sigma).to_bits(),
                g.local(l.separation, sigma).to_bits()
            );
            let below = l.separation - 0.1 * sigma;
            assert_eq!(
                g.unloaded(below, &l, sigma).to_bits(),
                g.local(below, sigma).to_bits()
            );
            // continuous as the surface rises off it (1e-9 of the recovery: the change is
            // of that order, times h_g's slope)
            let just = g.unloaded(l.separation + 1e-9 * l.recovery, &l, sigma);
            assert!(
                (just / g.local(l.separation, sigma) - 1.0).abs() < 1e-6,
                "{m}"
            );
        }
        // free molecular (M >> every gap): k/M over the gaps' share of the area, the
        // unloaded spots A_max xi excluded, at every share xi left (1e-5: gap / M)
        let m = 10.0;
        let g = gas(GapConductance::Integral, m);
        for xi in [1.0, 0.7, 0.2, 0.0] {
            let y =
                l.separation + (1.0 - xi) * l.recovery + if xi == 0.0 { 0.5 * sigma } else { 0.0 };
            let share = 1.0 - l.real_area_ratio * l.remaining(y);
            assert_relative_eq!(
                g.unloaded(y, &l, sigma) * m / 0.026,
                share,
                max_relative = 1e-5
            );
        }
        // the lumped form is the loading one's at the unloaded separation
        let lumped = gas(GapConductance::Lumped, 1e-7);
        let y = l.separation + 0.5 * l.recovery;
        assert_eq!(
            lumped.unloaded(y, &l, sigma).to_bits(),
            lumped.local(y, sigma).to_bits()
        );
    }

    #[test]
    fn unloaded_gaps_against_a_direct_integral_over_the_heights() {
        // the heights below Y_max at gap Y - z (a direct quadrature of the Gaussian over
        // z, not the shifted gap integral), plus the plateaus' mean of 1/(h + M) over
        // their open part by a plain midpoint sum in rho of the recovered spot's gap
        let (l, sigma) = spots();
        for (share_left, m) in [(0.6, 3e-7), (0.05, 3e-8), (0.0, 1e-7)] {
            let rise = (1.0 - share_left) * l.recovery
                + if share_left == 0.0 {
                    0.2 * l.recovery
                } else {
                    0.0
                };
            let y = l.separation + rise;
            let xi = l.remaining(y);
            let phi =
                |z: f64| (-(z * z) / (2.0 * sigma * sigma)).exp() / (sigma * (2.0 * PI).sqrt());
            let heights = quadrature::double_exponential::integrate(
                |z| phi(z) * 0.026 / (y - z + m),
                -12.0 * sigma,
                l.separation,
                1e-14,
            )
            .integral;
            let n = 200_000;
            let lift = (rise - l.recovery).max(0.0) / l.recovery;
            let plateau: f64 = (0..n)
                .map(|k| {
                    let rho = (k as f64 + 0.5) / n as f64;
                    let h = l.recovery
                        * crate::mechanics::micro::unloading::recovered_gap(rho, xi, lift);
                    if rho * rho <= xi {
                        0.0
                    } else {
                        2.0 * rho / n as f64 / (h + m)
                    }
                })
                .sum();
            let direct = heights + 0.026 * l.real_area_ratio * plateau;
            let g = gas(GapConductance::Integral, m);
            // the midpoint sum's error at the contact's edge, where the gap opens as
            // (r - a)^(3/2): 1e-5 of the plateaus' share
            assert_relative_eq!(g.unloaded(y, &l, sigma), direct, max_relative = 1e-5);
            // and the plateaus' mean lies between the bounds of a gap of Delta and of 0
            let j = plateau_mean(&l, rise, m);
            assert!(j > (1.0 - xi) / (rise + m) && j < (1.0 - xi) / m, "{j}");
        }
        // a spot that has just let go: the touching spot's quadrature meets the closed form
        let m = 1e-7;
        let touching = plateau_mean(&l, (1.0 - 1e-12) * l.recovery, m);
        let released = plateau_mean(&l, l.recovery, m);
        assert_relative_eq!(touching, released, max_relative = 1e-5);
        // one that keeps all of its interference has no open plateau
        assert_eq!(plateau_mean(&l, 0.0, m).to_bits(), 0.0_f64.to_bits());
    }

    #[test]
    fn the_gap_over_persson_separations_has_the_gas_limits() {
        use crate::mechanics::persson::{SeparationBand, SeparationDistribution};
        // a hand-made distribution: 30 % in contact, three bands
        let d = SeparationDistribution {
            pressure: 1e6,
            contact: 0.3,
            separation: 0.4 * 1e-6 + 0.2 * 2e-6 + 0.1 * 5e-6,
            bands: vec![
                SeparationBand {
                    share: 0.4,
                    mean: 1e-6,
                    width: 1e-6,
                },
                SeparationBand {
                    share: 0.2,
                    mean: 2e-6,
                    width: 0.5e-6,
                },
                SeparationBand {
                    share: 0.1,
                    mean: 5e-6,
                    width: 0.0,
                },
            ],
        };
        // free molecular, M >> u: k/M times the share out of contact, 0.7 (to u/M)
        let h = gas(GapConductance::Integral, 1.0).over_separations(&d);
        assert_relative_eq!(h, 0.026 / 1.0 * 0.7, max_relative = 1e-5);
        // each band is the Gaussian gap integral at +m and at -m (the fold): against a
        // direct quadrature of the folded density over [0, m + 12 h]
        let m = 1e-7;
        let g = gas(GapConductance::Integral, m);
        let folded = |mean: f64, width: f64| {
            let f = |u: f64| {
                let a = (-(u - mean).powi(2) / (2.0 * width * width)).exp();
                let b = (-(u + mean).powi(2) / (2.0 * width * width)).exp();
                (a + b) / (width * (2.0 * PI).sqrt()) * 0.026 / (u + m)
            };
            quadrature::double_exponential::integrate(f, 0.0, mean + 12.0 * width, 1e-12).integral
        };
        let direct =
            0.4 * folded(1e-6, 1e-6) + 0.2 * folded(2e-6, 0.5e-6) + 0.1 * 0.026 / (5e-6 + m);
        assert_relative_eq!(g.over_separations(&d), direct, max_relative = 1e-8);
        // the lumped form is k/(u + M) at the mean separation
        let l = gas(GapConductance::Lumped, m).over_separations(&d);
        assert_relative_eq!(l, 0.026 / (d.separation + m), max_relative = 1e-15);
    }

    #[test]
    fn gaussian_integral_against_direct_quadrature() {
        // a moderate case both ways: direct quadrature on [0, 30]
        for (l, mu) in [
            (0.5f64, 0.3f64),
            (2.0, 0.05),
            (3.0, 1e-4),
            (20.0, 0.1),
            (-1.0, 0.2),
        ] {
            let direct = quadrature::double_exponential::integrate(
                |u| (-(l - u) * (l - u) / 2.0f64).exp() / (2.0 * PI).sqrt() / (u + mu),
                0.0,
                l.max(0.0) + 30.0,
                1e-12,
            )
            .integral;
            assert_relative_eq!(gaussian_gap_integral(l, mu), direct, max_relative = 1e-8);
        }
        // a rarefied gas, mu >> 1: the integral is 1 / mu over the gaps' share to l / mu
        // (the tolerance relative: at 1e-11 absolute the rule stopped 1.5e-3 off here)
        let (l, mu) = (0.6139402206578567, 2.13e6);
        let share = 1.0 - 0.5 * libm::erfc(l / std::f64::consts::SQRT_2);
        assert_relative_eq!(
            gaussian_gap_integral(l, mu) * mu,
            share,
            max_relative = 1e-6
        );
    }

    #[test]
    fn closed_form_macrogap_equals_its_quadrature() {
        let g = gas(GapConductance::Lumped, 5e-8);
        for (y, a, b, rho) in [(2e-6, 0.5e-3, 12.5e-3, 25e-3), (0.0, 1e-3, 2e-3, 1.0)] {
            assert_relative_eq!(
                lumped_macrogap(&g, y, a, b, rho),
                macrogap_by_quadrature(&g, 1e-6, y, a, b, rho),
                max_relative = 1e-9
            );
        }
    }
}
