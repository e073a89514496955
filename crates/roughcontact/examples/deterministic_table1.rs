//! The Table 1 case (H = 3 GPa) on realised surfaces beside the full model:
//! `cargo run --release --example deterministic_table1 -- [grid] [seeds] [window_mm]`.

use roughcontact::case::CaseSpec;
use roughcontact::study;
use roughcontact::Solver;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let grid = args.get(1).map_or("256", |s| s.as_str());
    let seeds = args.get(2).map_or("8", |s| s.as_str());
    let window = args.get(3).map_or("2", |s| s.as_str());
    let toml = format!(
        "load = \"50N\"\nradius = \"25mm\"\nroughness = \"1.41um\"\nslope = 0.107\n\
         modulus = \"112.1GPa\"\nhardness = \"3GPa\"\ngrid = {grid}\nseeds = {seeds}\n\
         window = \"{window}mm\"\n"
    );
    let case = CaseSpec::from_toml(&toml, "example").expect("case");
    let t = std::time::Instant::now();
    let r = study::deterministic(&case, &Solver::default()).expect("solved");
    let secs = t.elapsed().as_secs_f64();
    let e = |x: &study::Estimate| format!("{:.4e} +- {:.1e}", x.mean, x.std_error.unwrap_or(0.0));
    println!(
        "grid {} pixel {:.3} um, {} seeds, {secs:.2} s, max iterations {}",
        r.grid,
        r.pixel * 1e6,
        r.seeds,
        r.iterations
    );
    println!(
        "surface: slope {} gradient {} cutoff {:.1} um rolloff {:.1} um",
        e(&r.surface.slope),
        e(&r.surface.gradient),
        r.surface.cutoff.unwrap_or(f64::NAN) * 1e6,
        r.surface.rolloff.unwrap_or(f64::NAN) * 1e6
    );
    println!(
        "P0 (disk) {} full {:.4e}  ratio {:.4}",
        e(&r.max_pressure),
        r.full_model.max_pressure,
        r.max_pressure_ratio
    );
    println!(
        "a_L {} full {:.4e}  ratio {:.4}  a_L/a_Hz {:.4} (full {:.4})",
        e(&r.macrocontact_radius),
        r.full_model.macrocontact_radius,
        r.macrocontact_radius_ratio,
        r.macrocontact_radius.mean / r.hertz.contact_radius,
        r.full_model.macrocontact_radius / r.hertz.contact_radius
    );
    println!(
        "A_r H/F {} full {:.4}  plastic fraction {}",
        e(&r.real_area_hardness_to_load),
        r.full_model.real_area_hardness_to_load,
        e(&r.plastic_fraction)
    );
    for w in &r.diagnostics.warnings {
        println!("warning: {w}");
    }
}
