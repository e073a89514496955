use super::*;
use crate::studies::uncertainty::dist::Distribution;
use roughcontact_core::params::{Name, Support};

fn free(mean: f64, std: f64) -> Truncated {
    Truncated::new(
        Name::Other("x"),
        Distribution::normal(Name::Other("x"), mean, std).unwrap(),
        Support::between(f64::NEG_INFINITY, false, f64::INFINITY, false),
    )
    .unwrap()
}

/// A Gaussian likelihood (mean `m`, covariance from sds `s` and correlation `r`) under
/// broad normal priors: the posterior is (to the priors' width) that Gaussian.
fn gaussian(m: [f64; 2], s: [f64; 2], r: f64) -> impl Fn(&[f64]) -> f64 + Sync {
    move |x: &[f64]| {
        let a = (x[0] - m[0]) / s[0];
        let b = (x[1] - m[1]) / s[1];
        -0.5 * (a * a - 2.0 * r * a * b + b * b) / (1.0 - r * r)
    }
}

#[test]
fn the_map_and_laplace_of_a_gaussian_are_its_mean_and_covariance() {
    // priors 1000 sds wide: their curvature is 1e-6 of the likelihood's
    let c = Coordinates::new(vec![free(0.0, 1000.0), free(0.0, 1000.0)]);
    let like = gaussian([3.0, -2.0], [0.5, 2.0], 0.6);
    let opt = map_point(&c, &like, 4000);
    let x = c.values(&opt.z);
    assert!(
        (x[0] - 3.0).abs() < 1e-3 && (x[1] + 2.0).abs() < 4e-3,
        "{x:?}"
    );
    let cov = laplace_covariance(&c, &like, &[3.0, -2.0]).unwrap();
    assert!((cov[0][0] / 0.25 - 1.0).abs() < 1e-4, "{cov:?}");
    assert!((cov[1][1] / 4.0 - 1.0).abs() < 1e-4);
    assert!((cov[0][1] / (0.6 * 0.5 * 2.0) - 1.0).abs() < 1e-4);
}

#[test]
fn the_sampler_recovers_a_correlated_gaussian_within_monte_carlo_error() {
    let c = Coordinates::new(vec![free(0.0, 1000.0), free(0.0, 1000.0)]);
    let like = gaussian([3.0, -2.0], [0.5, 2.0], 0.6);
    let log_p = |z: &[f64]| {
        let x = c.values(z);
        like(&x) + c.log_prior_z(z)
    };
    let centre = c.coordinates(&[3.0, -2.0]);
    let start = ball(&centre, &[1e-3, 1e-3], 16, 7);
    let config = SamplerConfig {
        walkers: 16,
        batch: 500,
        max_steps: 20000,
        seed: 7,
        de_share: DE_SHARE,
    };
    let (chains, d) = sample(&log_p, &start, &config, &|| false);
    assert!(d.converged, "{d:?}");
    assert!(d.acceptance > 0.2 && d.acceptance < 0.9, "{d:?}");
    let samples: Vec<Vec<f64>> = (d.warmup..chains.steps())
        .flat_map(|s| {
            (0..chains.walkers)
                .map(|w| {
                    let k = (s * chains.walkers + w) * chains.dim;
                    c.values(&chains.z[k..k + chains.dim])
                })
                .collect::<Vec<_>>()
        })
        .collect();
    let a = Marginal::of(&samples.iter().map(|s| s[0]).collect::<Vec<_>>());
    let b = Marginal::of(&samples.iter().map(|s| s[1]).collect::<Vec<_>>());
    // Monte Carlo error of a mean: sd / sqrt(ESS); 4 of them is the bound
    let se = |sd: f64, i: usize| 4.0 * sd / d.effective_samples[i].sqrt();
    assert!((a.mean - 3.0).abs() < se(0.5, 0), "{a:?} {d:?}");
    assert!((b.mean + 2.0).abs() < se(2.0, 1), "{b:?}");
    // the sds within 10 % (their Monte Carlo error at ESS >= 400 is about 4 %)
    assert!((a.std / 0.5 - 1.0).abs() < 0.1 && (b.std / 2.0 - 1.0).abs() < 0.1);
    let r = correlation(&samples)[0][1];
    assert!((r - 0.6).abs() < 0.05, "{r}");
    // the same seed, the same chains
    let (again, _) = sample(&log_p, &start, &config, &|| false);
    assert_eq!(again.z, chains.z);
}

#[test]
fn the_differential_evolution_mixture_mixes_faster_than_the_stretch_move_alone() {
    // a 4-D Gaussian with scales over two decades and a correlated pair
    let c = Coordinates::new((0..4).map(|_| free(0.0, 1e4)).collect());
    let sd = [0.1, 1.0, 3.0, 10.0];
    let log_p = |z: &[f64]| {
        let x = c.values(z);
        let (a, b) = (x[0] / sd[0], x[1] / sd[1]);
        let q = (a * a - 1.6 * a * b + b * b) / (1.0 - 0.64)
            + (x[2] / sd[2]).powi(2)
            + (x[3] / sd[3]).powi(2);
        -0.5 * q + c.log_prior_z(z)
    };
    let centre = c.coordinates(&[0.0; 4]);
    let start = ball(&centre, &[1e-4; 4], 16, 3);
    let run = |de_share: f64| {
        let config = SamplerConfig {
            walkers: 16,
            batch: 250,
            max_steps: 40_000,
            seed: 3,
            de_share,
        };
        sample(&log_p, &start, &config, &|| false).1
    };
    let (mix, stretch) = (run(DE_SHARE), run(0.0));
    assert!(mix.converged && stretch.converged, "{mix:?} {stretch:?}");
    let worst = |d: &Diagnostics| d.autocorrelation_time.iter().cloned().fold(0.0, f64::max);
    println!(
        "tau: mixture {:?}, stretch {:?}",
        mix.autocorrelation_time, stretch.autocorrelation_time
    );
    println!("steps: mixture {}, stretch {}", mix.steps, stretch.steps);
    // measured: 18.5 / 54.7 = 0.34 (worst parameters, seed 3); 0.6 leaves room for the
    // estimates' own error (about 10 % each at 50 tau)
    assert!(worst(&mix) < 0.6 * worst(&stretch), "{mix:?} {stretch:?}");
}

#[test]
fn a_run_continued_from_its_first_steps_gives_the_same_chains() {
    let c = Coordinates::new(vec![free(0.0, 1000.0), free(0.0, 1000.0)]);
    let like = gaussian([3.0, -2.0], [0.5, 2.0], 0.6);
    let log_p = |z: &[f64]| {
        let x = c.values(z);
        like(&x) + c.log_prior_z(z)
    };
    let start = ball(&c.coordinates(&[3.0, -2.0]), &[1e-3, 1e-3], 16, 7);
    // a step limit before convergence: both runs end at it
    let config = SamplerConfig {
        walkers: 16,
        batch: 100,
        max_steps: 300,
        seed: 11,
        de_share: DE_SHARE,
    };
    let (whole, d) = sample(&log_p, &start, &config, &|| false);
    assert_eq!(whole.steps(), 300, "{d:?}");
    for cut in [1, 150, 200] {
        let mut first = whole.clone();
        first.z.truncate(cut * 16 * 2);
        first.log_p.truncate(cut * 16);
        first.moved.truncate(cut * 16);
        first.accepted = first.moved.iter().filter(|m| **m).count();
        first.proposed = cut * 16;
        let mut added = Vec::new();
        let (again, d2) = sample_from(
            &log_p,
            &start,
            Some(first),
            &config,
            &|| false,
            &mut |_, from| added.push(from),
        );
        assert_eq!(again, whole, "cut at {cut}");
        assert_eq!(d2, d);
        assert_eq!(added.first(), Some(&cut));
    }
}

#[test]
fn a_bounded_prior_is_respected_and_its_density_is_uniform_in_z() {
    let u = Truncated::new(
        Name::Other("u"),
        Distribution::uniform(Name::Other("u"), 1.0, 3.0).unwrap(),
        Support::between(0.0, false, f64::INFINITY, false),
    )
    .unwrap();
    let c = Coordinates::new(vec![u]);
    for z in [-30.0, -2.0, 0.0, 1.5, 30.0] {
        let x = c.values(&[z])[0];
        assert!((1.0..=3.0).contains(&x));
        assert!((c.coordinates(&[x])[0] - z).abs() < 1e-6 || z.abs() > 20.0);
    }
    assert!((c.values(&[0.0])[0] - 2.0).abs() < 1e-12);
    assert!((c.log_prior(&[2.0]) - (0.5f64).ln()).abs() < 1e-12);
    let outside = c.log_prior(&[3.5]);
    assert!(outside.is_infinite() && outside < 0.0, "{outside}");
    // ln u(1-u) at z = 0 is 2 ln(1/2)
    assert!((c.log_prior_z(&[0.0]) - 2.0 * 0.5f64.ln()).abs() < 1e-12);
}

#[test]
fn diagnostics_tell_mixed_chains_from_stuck_ones() {
    // independent draws: tau near 1, R-hat near 1
    let mut rng = rand_pcg::Pcg64::seed_from_u64(3);
    let draws: Vec<Vec<f64>> = (0..8)
        .map(|_| (0..2000).map(|_| normal_quantile(unit(&mut rng))).collect())
        .collect();
    let t = autocorrelation_time(&draws);
    assert!((t - 1.0).abs() < 0.2, "{t}");
    assert!((split_rhat(&draws) - 1.0).abs() < 0.01);
    // chains at different places: R-hat far above 1
    let apart: Vec<Vec<f64>> = draws
        .iter()
        .enumerate()
        .map(|(i, c)| c.iter().map(|x| x + i as f64).collect())
        .collect();
    assert!(split_rhat(&apart) > 1.5);
    // an AR(1) chain with phi = 0.9: tau = (1 + phi)/(1 - phi) = 19
    let ar: Vec<Vec<f64>> = draws
        .iter()
        .map(|c| {
            let mut x = 0.0;
            c.iter()
                .map(|e| {
                    x = 0.9 * x + e;
                    x
                })
                .collect()
        })
        .collect();
    let t = autocorrelation_time(&ar);
    assert!((t / 19.0 - 1.0).abs() < 0.25, "{t}");
}

#[test]
fn a_singular_hessian_has_no_laplace_covariance() {
    let c = Coordinates::new(vec![free(0.0, 1e6), free(0.0, 1e6)]);
    // depends on x0 + x1 only: the other direction is flat (to the priors' 1e-12)
    let like = |x: &[f64]| -0.5 * (x[0] + x[1] - 1.0).powi(2);
    assert!(laplace_covariance(&c, &like, &[0.5, 0.5]).is_none());
    assert!(invert_spd(&[vec![1.0, 2.0], vec![2.0, 1.0]]).is_none());
    let inv = invert_spd(&[vec![4.0, 2.0], vec![2.0, 3.0]]).unwrap();
    // [[3, -2], [-2, 4]] / 8
    assert!((inv[0][0] - 0.375).abs() < 1e-14 && (inv[0][1] + 0.25).abs() < 1e-14);
    assert!((inv[1][1] - 0.5).abs() < 1e-14);
}
