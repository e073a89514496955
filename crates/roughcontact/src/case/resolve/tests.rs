use super::*;
use approx::assert_relative_eq;

fn table1() -> CaseSpec {
    let mut c = CaseSpec::default();
    for (p, v) in [
        (Param::Load, 50.0),
        (Param::Radius, 0.025),
        (Param::Roughness, 1.41e-6),
        (Param::Slope, 0.107),
        (Param::Modulus, 112.1e9),
        (Param::VickersC1, 6.27e9),
        (Param::VickersC2, -0.15),
    ] {
        c.set(p, v).unwrap();
    }
    c
}

#[test]
fn table1_resolves() {
    let c = table1();
    let contact = c.contact(true).unwrap();
    assert_relative_eq!(contact.radius(), 0.025, max_relative = 1e-15);
    assert_relative_eq!(c.load().unwrap(), 50.0, max_relative = 1e-15);
    assert!(matches!(
        c.microhardness().unwrap(),
        Some(Microhardness::Vickers(_))
    ));
}

#[test]
fn per_body_resolves_like_effective() {
    let mut c = CaseSpec::default();
    c.set(Param::Load, 50.0).unwrap();
    for b in Body::BOTH {
        c.set_body(Param::Modulus, b, 224.2e9).unwrap();
        c.set_body(Param::Poisson, b, 0.0).unwrap();
        c.set_body(Param::Radius, b, 0.05).unwrap();
        c.set_body(Param::Roughness, b, 1e-6).unwrap();
    }
    c.set_body(Param::Slope, B1, 0.06).unwrap();
    c.set_body(Param::Slope, B2, 0.08).unwrap();
    let contact = c.contact(true).unwrap();
    assert_relative_eq!(contact.modulus(), 112.1e9, max_relative = 1e-14);
    assert_relative_eq!(contact.radius(), 0.025, max_relative = 1e-14);
    assert_relative_eq!(
        contact.roughness(),
        2f64.sqrt() * 1e-6,
        max_relative = 1e-14
    );
    assert_relative_eq!(contact.slope(), 0.1, max_relative = 1e-14);
}

#[test]
fn flatness_gives_radius_eq31() {
    let mut c = CaseSpec::default();
    c.set(Param::BodyRadius, 0.0125).unwrap();
    c.set(Param::OutOfFlatness, 5e-6).unwrap();
    // rho = b^2 / (2 delta) = 1.5625e-4 / 1e-5 = 15.625 m
    assert_relative_eq!(c.effective_radius().unwrap(), 15.625, max_relative = 1e-14);
    c.set(Param::Radius, 1.0).unwrap();
    assert!(c.effective_radius().is_err());
}

#[test]
fn conflicts_and_missing() {
    let mut c = table1();
    c.set(Param::Hardness, 3e9).unwrap();
    assert!(c
        .microhardness()
        .unwrap_err()
        .to_string()
        .contains("hardness given twice"));
    let mut c = table1();
    c.remove(Param::VickersC2);
    assert!(c
        .microhardness()
        .unwrap_err()
        .to_string()
        .contains("vickers_c2 is missing"));
    let mut c = table1();
    c.set_body(Param::Modulus, B1, 1e9).unwrap();
    assert!(c
        .contact(true)
        .unwrap_err()
        .to_string()
        .contains("modulus given both"));
    let mut c = table1();
    c.set_body(Param::Roughness, B2, 1e-6).unwrap();
    assert!(c
        .contact(true)
        .unwrap_err()
        .to_string()
        .contains("roughness given both"));
    let mut c = table1();
    c.remove(Param::Roughness);
    assert!(c
        .contact(true)
        .unwrap_err()
        .to_string()
        .contains("roughness is missing"));
    assert!(c.contact(false).is_ok());
    let mut c = table1();
    c.set(Param::Load, -1.0).unwrap();
    assert_eq!(
        c.load().unwrap_err().to_string(),
        "load = -1: must be finite and > 0"
    );
    let mut c = table1();
    c.remove(Param::Modulus);
    c.set_body(Param::Modulus, B1, -5.0).unwrap();
    c.set_body(Param::Poisson, B1, 0.3).unwrap();
    c.set_body(Param::Modulus, B2, 5e9).unwrap();
    c.set_body(Param::Poisson, B2, 0.3).unwrap();
    let e = c.contact(true).unwrap_err().to_string();
    assert!(e.starts_with("body1.modulus = -5"), "{e}");
    c.set_body(Param::Modulus, B1, 5e9).unwrap();
    c.set_body(Param::Poisson, B2, 0.7).unwrap();
    let e = c.contact(true).unwrap_err().to_string();
    assert!(
        e.starts_with("body2.poisson = 0.7: must be finite and in (-1, 0.5]"),
        "{e}"
    );
}

#[test]
fn conflict_messages_name_keys_per_front_end() {
    let mut c = table1();
    c.set(Param::Hardness, 3e9).unwrap();
    let e = c.microhardness().unwrap_err();
    assert!(e
        .render(roughcontact_core::params::FrontEnd::Cli)
        .contains("--vickers-c1 and --vickers-c2"));
    assert!(e
        .render(roughcontact_core::params::FrontEnd::Python)
        .contains("vickers_c1 and vickers_c2"));
    let mut c = table1();
    c.set(Param::SummitRadius, 2e-5).unwrap();
    let e = c.problem().unwrap_err();
    assert!(
        e.render(roughcontact_core::params::FrontEnd::Cli)
            .contains("(--asperity-model elastic)"),
        "{e}"
    );
    assert!(!e.to_string().contains("--"), "{e}");
}
