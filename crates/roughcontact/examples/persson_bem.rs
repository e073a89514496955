//! Persson's theory against the project's boundary elements on the same surfaces (issue
//! "Persson's theory on the whole spectrum"): self-affine periodic surfaces at Hurst 0.3,
//! 0.5 and 0.8 and magnifications q_s/q_r of 16 and 64 (the short cutoff at 4 pixels, the
//! window 512 pixels, h'_rms 0.1), realised over seeds; each pressed by a flat on the
//! periodic elastic half-space (Polonsky and Keer) at p/E* = 1e-4, 1e-3, 1e-2 (and 1.2
//! times each, for the stiffness), and Persson's three forms on each realisation's own
//! periodogram. Prints a Markdown table: the means over the seeds and Persson's error;
//! then the spots' conductance of each contact mask (the isothermal-spot solve) against
//! Barber's analogy `k_s K / E*`, Persson's and Mikic's elastic correlation.
//!
//!     cargo run --release -p roughcontact --example persson_bem [-- N SEEDS]
//!
//! With `curve` first (`-- curve [N SEEDS]`): one surface family (Hurst 0.8, q_s/q_r 16)
//! over 10 pressures from p/E* = 1e-4 to 3e-2, as CSV on stdout: the boundary elements'
//! A/A0, u/h_rms and spots' conductance, Yang and Persson's and the uncorrected theory's
//! A/A0 and u/h_rms, Yang and Persson's k_s K / E*, Mikic's elastic correlation on the
//! realisation's sigma and m (the Greenwood-Williamson family's route); the means over the
//! seeds (`scripts/persson_figure.py` draws docs/figures/persson-routes.svg from it).
//!
//! With `sphere` first (`-- sphere [N SEEDS]`): the rough sphere, the `deterministic`
//! command's boundary elements on realised self-affine surfaces, elastic (the hardness
//! 1e13 Pa, beyond every contact pressure), against the full model with Persson's law and
//! with Greenwood and Williamson's elastic summits (McCool's from the realised spectrum)
//! on the same case: P0 (the central disk's mean), a_L and the real area, Markdown.
//!
//! With `converge` first (`-- converge [SEEDS [LARGEST]]`): the grid's convergence, one
//! surface family (Hurst 0.8, q_s/q_r 16) on the same 256 um window at 256^2 pixels (the
//! short cutoff at 4 pixels), 512^2 (8 pixels) and, with LARGEST 1024, 1024^2 (16
//! pixels): the boundary elements' A/A0, u/h_rms and
//! K h_rms / E* at p/E* 1e-4, 1e-3, 1e-2 on each, and Yang and Persson's on each
//! realisation's periodogram.

use rayon::prelude::*;
use roughcontact_model::bem::elastic::HalfSpace;
use roughcontact_model::bem::flat::{flat_contact_fields, flat_contact_masks, mask_stiffness};
use roughcontact_model::bem::surface::{generate, SpectrumSpec, Wavenumbers};
use roughcontact_model::fft2::Fft2;
use roughcontact_model::heat::gap::{GapConductance, GapGas};
use roughcontact_model::mechanics::conforming::mikic_elastic_conductance;
use roughcontact_model::mechanics::persson::{Correction, PerssonTheory};
use roughcontact_model::surfaces::heightmap::HeightMap;
use roughcontact_model::surfaces::spectrum::{Level, SelfAffine, Spectrum, Window};
use std::f64::consts::PI;

const E: f64 = 1e9;

/// The solids' conductivity k_s for the spots' conductance, W/(m K).
const K_S: f64 = 16.6;

/// One realisation: the boundary elements' rows, each form's rows, its h_rms, its
/// profile slope m = h'_rms / sqrt 2, and the spots' conductance of each row's contact
/// mask (W/(m^2 K)).
type Run = (
    Vec<roughcontact_model::bem::flat::FlatPoint>,
    Vec<Vec<roughcontact_model::mechanics::persson::PerssonPoint>>,
    f64,
    f64,
    Vec<f64>,
);
const LEVELS: [f64; 3] = [1e-4, 1e-3, 1e-2];
const FORMS: [(Correction, &str); 3] = [
    (Correction::Persson2001, "Persson 2001"),
    (Correction::YangPersson2008, "Yang-Persson 2008"),
    (Correction::WangMuser2017, "Wang-Müser 2017"),
];

/// A surface family on `n^2` pixels of `d`: Hurst `hurst`, the short cutoff `qs`, the
/// roll-off `qs / magnification`, the long cutoff the window's, h'_rms 0.1.
fn family(
    n: usize,
    d: f64,
    hurst: f64,
    qs: f64,
    magnification: f64,
) -> (SpectrumSpec, Wavenumbers) {
    let qr = qs / magnification;
    let model = SelfAffine {
        hurst,
        long_cutoff: 2.0 * PI / (n as f64 * d),
        rolloff: qr,
        short_cutoff: qs,
        level: Level::GradientRms(0.1),
    };
    let spec = SpectrumSpec {
        roughness: model.moment(0).sqrt(),
        slope: 0.1 / 2f64.sqrt(),
        hurst,
        rolloff: Some(2.0 * PI / qr),
    };
    (
        spec,
        Wavenumbers {
            rolloff: qr,
            cutoff: qs,
        },
    )
}

fn main() {
    let curve_mode = std::env::args().nth(1).as_deref() == Some("curve");
    let args: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    if std::env::args().nth(1).as_deref() == Some("sphere") {
        sphere(
            args.first().copied().unwrap_or(512),
            args.get(1).copied().unwrap_or(4) as u64,
        );
        return;
    }
    if std::env::args().nth(1).as_deref() == Some("gas") {
        gas(
            args.first().copied().unwrap_or(512),
            args.get(1).copied().unwrap_or(8) as u64,
        );
        return;
    }
    if std::env::args().nth(1).as_deref() == Some("converge") {
        converge(
            args.first().copied().unwrap_or(8) as u64,
            args.get(1).copied().unwrap_or(512),
        );
        return;
    }
    if curve_mode {
        curve(
            args.first().copied().unwrap_or(512),
            args.get(1).copied().unwrap_or(8) as u64,
        );
        return;
    }
    let n = args.first().copied().unwrap_or(512);
    let seeds = args.get(1).copied().unwrap_or(8) as u64;
    let d = 1e-6;
    let qs = 2.0 * PI / (4.0 * d);
    let fft = Fft2::new(n);
    let hs = HalfSpace::periodic(n, d, E);
    let thermal = HalfSpace::periodic(n, d, K_S);
    let mut conductance_rows = Vec::new();
    let started = std::time::Instant::now();
    println!("| H | q_s/q_r | p/E* | BEM A/A0 | BEM u/h_rms | BEM K h_rms/E* | form | A/A0 error | u error | K error |");
    println!("|---|---|---|---|---|---|---|---|---|---|");
    let mut worst = [[0.0f64; 3]; 3];
    for hurst in [0.3, 0.5, 0.8] {
        for magnification in [16.0, 64.0] {
            let (spec, q) = family(n, d, hurst, qs, magnification);
            let pressures: Vec<f64> = LEVELS.iter().flat_map(|l| [l * E, 1.2 * l * E]).collect();
            // per seed: (BEM rows, each form's rows, h_rms of the realisation)
            let runs: Vec<Run> = (0..seeds)
                .into_par_iter()
                .map(|seed| {
                    let surface = generate(&spec, q, n, d, &fft, 1000 + seed);
                    let solved = flat_contact_masks(&hs, &surface.heights, &pressures).unwrap();
                    // the spots' conductance of every solve's contact mask: the
                    // isothermal-spot solve on the same operator
                    let spots: Vec<f64> = solved
                        .iter()
                        .map(|(_, mask)| mask_stiffness(&thermal, mask).unwrap())
                        .collect();
                    let bem: Vec<_> = solved.into_iter().map(|(p, _)| p).collect();
                    let map = HeightMap::new(n, n, surface.heights.clone(), d).unwrap();
                    let psd = Spectrum::from_map(&map, Window::None).unwrap();
                    let theory: Vec<_> = FORMS
                        .iter()
                        .map(|(c, _)| {
                            PerssonTheory::new(&psd, E, *c, None)
                                .unwrap()
                                .curve(&pressures)
                                .unwrap()
                        })
                        .collect();
                    (
                        bem,
                        theory,
                        psd.height_rms(),
                        psd.gradient_rms() / 2f64.sqrt(),
                        spots,
                    )
                })
                .collect();
            let s = seeds as f64;
            for (li, level) in LEVELS.iter().enumerate() {
                let (i, j) = (2 * li, 2 * li + 1);
                let mean = |f: &dyn Fn(&Run) -> f64| runs.iter().map(f).sum::<f64>() / s;
                let h_rms = mean(&|r| r.2);
                let a = mean(&|r| r.0[i].area_fraction);
                let u = mean(&|r| r.0[i].mean_gap);
                // the stiffness between p and 1.2 p, at their geometric mean
                let k = mean(&|r| {
                    (r.0[j].pressure - r.0[i].pressure) / (r.0[i].mean_gap - r.0[j].mean_gap)
                });
                // the spots' conductance (the geometric mean of p's and 1.2 p's, where
                // the secants are) against the stiffness analogy (k_s K / E*, K the
                // boundary elements' secant), Yang and Persson's k_s K / E* and Mikic's
                // elastic correlation on the realisation's sigma and m (at 1.1 p)
                let spots = mean(&|r| (r.4[i] * r.4[j]).sqrt());
                let analogy = K_S * k / E;
                let persson = K_S / E
                    * mean(&|r| {
                        (r.1[1][j].pressure - r.1[1][i].pressure)
                            / (r.1[1][i].separation - r.1[1][j].separation)
                    });
                let mikic = mean(&|r| mikic_elastic_conductance(K_S, r.2, r.3, 1.1 * level * E, E));
                conductance_rows.push(format!(
                    "| {hurst} | {magnification} | {level:.0e} | {spots:.4e} | {:+.1} % | {:+.1} % | {:+.1} % |",
                    100.0 * (analogy / spots - 1.0),
                    100.0 * (persson / spots - 1.0),
                    100.0 * (mikic / spots - 1.0)
                ));
                for (fi, (_, name)) in FORMS.iter().enumerate() {
                    let ta = mean(&|r| r.1[fi][i].area_fraction);
                    let tu = mean(&|r| r.1[fi][i].separation);
                    let tk = mean(&|r| {
                        (r.1[fi][j].pressure - r.1[fi][i].pressure)
                            / (r.1[fi][i].separation - r.1[fi][j].separation)
                    });
                    let e = [ta / a - 1.0, tu / u - 1.0, tk / k - 1.0];
                    for (w, e) in worst[fi].iter_mut().zip(e) {
                        *w = w.max(e.abs());
                    }
                    println!(
                        "| {hurst} | {magnification} | {level:.0e} | {a:.4} | {:.3} | {:.4e} | {name} | {:+.1} % | {:+.1} % | {:+.1} % |",
                        u / h_rms,
                        k * h_rms / E,
                        100.0 * e[0],
                        100.0 * e[1],
                        100.0 * e[2]
                    );
                }
            }
        }
    }
    println!("\nThe spots' conductance (k_s = {K_S} W/(m K)), W/(m^2 K), and against it:\n");
    println!("| H | q_s/q_r | p/E* | BEM spots h | k_s K_BEM / E* | Yang-Persson k_s K / E* | Mikic elastic on sigma, m |");
    println!("|---|---|---|---|---|---|---|");
    for r in &conductance_rows {
        println!("{r}");
    }
    for (fi, (_, name)) in FORMS.iter().enumerate() {
        println!(
            "\n{name}: largest |error| A/A0 {:.1} %, u {:.1} %, K {:.1} %",
            100.0 * worst[fi][0],
            100.0 * worst[fi][1],
            100.0 * worst[fi][2]
        );
    }
    println!(
        "\n{n}^2 pixels, {seeds} seeds a surface, {:.0} s",
        started.elapsed().as_secs_f64()
    );
}

/// The `curve` mode: one surface family over a range of pressures, as CSV.
fn curve(n: usize, seeds: u64) {
    let d = 1e-6;
    let qs = 2.0 * PI / (4.0 * d);
    let (hurst, magnification) = (0.8, 16.0);
    let fft = Fft2::new(n);
    let hs = HalfSpace::periodic(n, d, E);
    let thermal = HalfSpace::periodic(n, d, K_S);
    let (spec, q) = family(n, d, hurst, qs, magnification);
    let levels: Vec<f64> = (0..10)
        .map(|i| 1e-4 * 300f64.powf(i as f64 / 9.0))
        .collect();
    let pressures: Vec<f64> = levels.iter().flat_map(|l| [l * E, 1.2 * l * E]).collect();
    let runs: Vec<Run> = (0..seeds)
        .into_par_iter()
        .map(|seed| {
            let surface = generate(&spec, q, n, d, &fft, 1000 + seed);
            let solved = flat_contact_masks(&hs, &surface.heights, &pressures).unwrap();
            let spots: Vec<f64> = solved
                .iter()
                .map(|(_, mask)| mask_stiffness(&thermal, mask).unwrap())
                .collect();
            let bem: Vec<_> = solved.into_iter().map(|(p, _)| p).collect();
            let map = HeightMap::new(n, n, surface.heights.clone(), d).unwrap();
            let psd = Spectrum::from_map(&map, Window::None).unwrap();
            let theory: Vec<_> = FORMS
                .iter()
                .map(|(c, _)| {
                    PerssonTheory::new(&psd, E, *c, None)
                        .unwrap()
                        .curve(&pressures)
                        .unwrap()
                })
                .collect();
            (
                bem,
                theory,
                psd.height_rms(),
                psd.gradient_rms() / 2f64.sqrt(),
                spots,
            )
        })
        .collect();
    let s = seeds as f64;
    println!(
        "p_over_E,bem_area,bem_gap_over_hrms,bem_spots_h,yp_area,yp_gap_over_hrms,yp_h,\
         persson_area,persson_gap_over_hrms,mikic_h"
    );
    for (li, level) in levels.iter().enumerate() {
        let (i, j) = (2 * li, 2 * li + 1);
        let mean = |f: &dyn Fn(&Run) -> f64| runs.iter().map(f).sum::<f64>() / s;
        let h_rms = mean(&|r| r.2);
        let secant = |r: &Run, fi: usize| {
            (r.1[fi][j].pressure - r.1[fi][i].pressure)
                / (r.1[fi][i].separation - r.1[fi][j].separation)
        };
        println!(
            "{level:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e},{:e}",
            mean(&|r| r.0[i].area_fraction),
            mean(&|r| r.0[i].mean_gap) / h_rms,
            mean(&|r| (r.4[i] * r.4[j]).sqrt()),
            mean(&|r| r.1[1][i].area_fraction),
            mean(&|r| r.1[1][i].separation) / h_rms,
            K_S / E * mean(&|r| secant(r, 1)),
            mean(&|r| r.1[0][i].area_fraction),
            mean(&|r| r.1[0][i].separation) / h_rms,
            mean(&|r| mikic_elastic_conductance(K_S, r.2, r.3, 1.1 * level * E, E)),
        );
    }
}

/// The `converge` mode: the same physical surfaces on two grids.
fn converge(seeds: u64, largest: usize) {
    let window = 256e-6;
    let (hurst, magnification) = (0.8, 16.0);
    println!("| pixels | cutoff (pixels) | p/E* | BEM A/A0 | BEM u/h_rms | BEM K h_rms/E* | Yang-Persson A/A0 | u/h_rms | K h_rms/E* |");
    println!("|---|---|---|---|---|---|---|---|---|");
    for (n, cutoff_px) in [(256usize, 4.0), (512, 8.0), (1024, 16.0)]
        .into_iter()
        .filter(|(n, _)| *n <= largest)
    {
        let d = window / n as f64;
        let qs = 2.0 * PI / (cutoff_px * d);
        let fft = Fft2::new(n);
        let hs = HalfSpace::periodic(n, d, E);
        let (spec, q) = family(n, d, hurst, qs, magnification);
        let pressures: Vec<f64> = LEVELS.iter().flat_map(|l| [l * E, 1.2 * l * E]).collect();
        type One = (
            Vec<roughcontact_model::bem::flat::FlatPoint>,
            Vec<roughcontact_model::mechanics::persson::PerssonPoint>,
            f64,
        );
        let runs: Vec<One> = (0..seeds)
            .into_par_iter()
            .map(|seed| {
                let surface = generate(&spec, q, n, d, &fft, 3000 + seed);
                let bem: Vec<_> = flat_contact_masks(&hs, &surface.heights, &pressures)
                    .unwrap()
                    .into_iter()
                    .map(|(p, _)| p)
                    .collect();
                let map = HeightMap::new(n, n, surface.heights.clone(), d).unwrap();
                let psd = Spectrum::from_map(&map, Window::None).unwrap();
                let theory = PerssonTheory::new(&psd, E, Correction::YangPersson2008, None)
                    .unwrap()
                    .curve(&pressures)
                    .unwrap();
                (bem, theory, psd.height_rms())
            })
            .collect();
        let s = seeds as f64;
        for (li, level) in LEVELS.iter().enumerate() {
            let (i, j) = (2 * li, 2 * li + 1);
            let mean = |f: &dyn Fn(&One) -> f64| runs.iter().map(f).sum::<f64>() / s;
            let h = mean(&|r| r.2);
            println!(
                "| {n}^2 | {cutoff_px} | {level:.0e} | {:.4} | {:.3} | {:.4e} | {:.4} | {:.3} | {:.4e} |",
                mean(&|r| r.0[i].area_fraction),
                mean(&|r| r.0[i].mean_gap) / h,
                mean(&|r| (r.0[j].pressure - r.0[i].pressure) / (r.0[i].mean_gap - r.0[j].mean_gap)) * h / E,
                mean(&|r| r.1[i].area_fraction),
                mean(&|r| r.1[i].separation) / h,
                mean(&|r| (r.1[j].pressure - r.1[i].pressure) / (r.1[i].separation - r.1[j].separation)) * h / E,
            );
        }
    }
}

/// The `gas` mode: the gas gap's conductance over the boundary elements' own gap field,
/// `(1/N^2) sum k_g / (g + M)` over the pixels out of contact, against Persson's routes
/// on each realisation's periodogram (Yang and Persson): the integral form over the
/// theory's distribution of separations, the Gaussian of the whole h_rms about the mean
/// separation, and the lumped `k_g / (u + M)`; at M/h_rms 0.01, 0.1 and 1 (continuum to
/// free-molecular), as a Markdown table of the means over the seeds.
fn gas(n: usize, seeds: u64) {
    let d = 1e-6;
    let qs = 2.0 * PI / (4.0 * d);
    let fft = Fft2::new(n);
    let hs = HalfSpace::periodic(n, d, E);
    const RATIOS: [f64; 3] = [0.01, 0.1, 1.0];
    let started = std::time::Instant::now();
    println!(
        "| H | q_s/q_r | p/E* | M/h_rms | BEM h_g h_rms/k_g | P(u) | Gaussian at u | lumped at u |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    let mut worst = [0.0f64; 3];
    for hurst in [0.3, 0.5, 0.8] {
        for magnification in [16.0, 64.0] {
            let (spec, q) = family(n, d, hurst, qs, magnification);
            let pressures: Vec<f64> = LEVELS.iter().map(|l| l * E).collect();
            // per seed, per pressure, per ratio: [BEM, P(u), Gaussian at u, lumped], each
            // times h_rms / k_g
            let runs: Vec<Vec<[[f64; 4]; 3]>> = (0..seeds)
                .into_par_iter()
                .map(|seed| {
                    let surface = generate(&spec, q, n, d, &fft, 1000 + seed);
                    let solved =
                        flat_contact_fields(&hs, &surface.heights, &pressures, true).unwrap();
                    let map = HeightMap::new(n, n, surface.heights.clone(), d).unwrap();
                    let psd = Spectrum::from_map(&map, Window::None).unwrap();
                    let h = psd.height_rms();
                    let theory =
                        PerssonTheory::new(&psd, E, Correction::YangPersson2008, None).unwrap();
                    let curve = theory.curve(&pressures).unwrap();
                    let dists = theory.separation_distributions(&curve).unwrap();
                    solved
                        .iter()
                        .zip(&dists)
                        .map(|(f, dist)| {
                            RATIOS.map(|ratio| {
                                let m = ratio * h;
                                let gas = |form| GapGas {
                                    conductivity: 1.0,
                                    gas_parameter: m,
                                    form,
                                };
                                let bem = f
                                    .gaps
                                    .iter()
                                    .zip(&f.mask)
                                    .filter(|(_, on)| !**on)
                                    .map(|(g, _)| 1.0 / (g + m))
                                    .sum::<f64>()
                                    / (n * n) as f64;
                                [
                                    bem * h,
                                    gas(GapConductance::Integral).over_separations(dist) * h,
                                    gas(GapConductance::Integral).local(dist.separation, h) * h,
                                    gas(GapConductance::Lumped).local(dist.separation, h) * h,
                                ]
                            })
                        })
                        .collect()
                })
                .collect();
            let s = seeds as f64;
            for (li, level) in LEVELS.iter().enumerate() {
                for (ri, ratio) in RATIOS.iter().enumerate() {
                    let mean = |k: usize| runs.iter().map(|r| r[li][ri][k]).sum::<f64>() / s;
                    let bem = mean(0);
                    let e: Vec<f64> = (1..4).map(|k| mean(k) / bem - 1.0).collect();
                    for (w, e) in worst.iter_mut().zip(&e) {
                        *w = w.max(e.abs());
                    }
                    println!(
                        "| {hurst} | {magnification} | {level:.0e} | {ratio} | {bem:.4} | {:+.1} % | {:+.1} % | {:+.1} % |",
                        100.0 * e[0],
                        100.0 * e[1],
                        100.0 * e[2]
                    );
                }
            }
        }
    }
    println!(
        "\nlargest |error|: P(u) {:.1} %, Gaussian at u {:.1} %, lumped {:.1} %",
        100.0 * worst[0],
        100.0 * worst[1],
        100.0 * worst[2]
    );
    println!(
        "\n{n}^2 pixels, {seeds} seeds a surface, {:.0} s",
        started.elapsed().as_secs_f64()
    );
}

/// The `sphere` mode: the rough sphere by the boundary elements against the full model's
/// elastic laws (Persson's and the elastic summits') on the same realised surfaces.
fn sphere(n: usize, seeds: u64) {
    use roughcontact::{CaseSpec, Solver};
    let solver = Solver::default();
    let started = std::time::Instant::now();
    println!("| roughness | roll-off | slope | load | BEM P0 | BEM a_L | BEM A_r | law | P0 error | a_L error | A_r error |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    for (sigma, rolloff, slope) in [
        ("0.5um", "40um", 0.06),
        ("1um", "40um", 0.1),
        ("0.5um", "20um", 0.1),
    ] {
        for load in ["20N", "50N", "200N"] {
            let toml = |law: &str| {
                format!(
                    "load = \"{load}\"\nradius = \"25mm\"\nroughness = \"{sigma}\"\nslope = {slope}\n\
                     modulus = \"112.1GPa\"\nhurst = 0.8\nrolloff = \"{rolloff}\"\n\
                     hardness = \"1e13Pa\"\nasperity_model = \"{law}\"\ngrid = {n}\nseeds = {seeds}\n"
                )
            };
            for law in ["persson", "elastic"] {
                let case = CaseSpec::from_toml(&toml(law), "sphere").unwrap();
                let r = match roughcontact::study::deterministic(&case, &solver) {
                    Ok(r) => r,
                    Err(e) => {
                        println!("| {sigma} | {rolloff} | {slope} | {load} | - | - | - | {law} | {e} | | |");
                        continue;
                    }
                };
                let f = &r.full_model;
                println!(
                    "| {sigma} | {rolloff} | {slope} | {load} | {:.4} GPa | {:.1} um | {:.4e} m^2 | {law} | {:+.1} % | {:+.1} % | {:+.1} % |",
                    r.max_pressure.mean / 1e9,
                    r.macrocontact_radius.mean * 1e6,
                    r.real_contact_area.mean,
                    100.0 * (f.max_pressure / r.max_pressure.mean - 1.0),
                    100.0 * (f.macrocontact_radius / r.macrocontact_radius.mean - 1.0),
                    100.0 * (f.real_contact_area / r.real_contact_area.mean - 1.0),
                );
                for d in r.diagnostics.typed() {
                    eprintln!("{sigma} {rolloff} {load} {law}: {d:?}");
                }
            }
        }
    }
    println!(
        "\n{n}^2 pixels, {seeds} seeds a case, {:.0} s",
        started.elapsed().as_secs_f64()
    );
}
