use super::*;

/// A rule typed once: every default the table holds is stated in its help through
/// `{default}` (not typed again), every placeholder is filled, and the help's range is
/// the support's.
#[test]
fn help_texts_take_their_ranges_and_defaults_from_the_table() {
    for &p in Param::ALL {
        let info = p.info();
        let help = Key::effective(p).help();
        assert!(
            !help.contains('{'),
            "{}: unfilled placeholder in {help:?}",
            info.name
        );
        if let Some(d) = p.default_value() {
            assert!(
                info.help.contains("{default}"),
                "{}: its default {d} is not stated through {{default}}",
                info.name
            );
            // the default obeys the parameter's own rule
            assert!(p.admits(d), "{}: default {d} breaks its rule", info.name);
        }
        if let Some(s) = p.support() {
            let shown = format!("in {s}");
            // (gamma's (1, 5/3] keeps its fraction: the same set, as a person writes it)
            let typed = info.help.contains(", in (") || info.help.contains(", in [");
            if typed && p != Param::GasHeatCapacityRatio {
                assert!(
                    help.contains(&shown),
                    "{}: {help:?} does not show {shown}",
                    info.name
                );
            }
        }
    }
}

#[test]
fn numbers_are_written_short() {
    assert_eq!(Param::Grid.default_count(), Some(128));
    assert_eq!(short_number(1e-8), "1e-8");
    assert_eq!(short_number(0.1), "0.1");
    assert_eq!(short_number(2e10), "2e10");
    assert_eq!(short_number(60.0), "60");
    assert_eq!(short_number(f64::NEG_INFINITY), "-inf");
}

#[test]
fn spellings() {
    let c1 = Key::effective(Param::VickersC1);
    assert_eq!(c1.spelled(FrontEnd::Cli), "--vickers-c1");
    assert_eq!(c1.spelled(FrontEnd::Toml), "vickers_c1");
    assert_eq!(c1.spelled(FrontEnd::Python), "vickers_c1");
    let m1 = Key::body(Param::Modulus, Body::One);
    assert_eq!(m1.spelled(FrontEnd::Cli), "--modulus1");
    assert_eq!(m1.spelled(FrontEnd::Toml), "body1.modulus");
    assert_eq!(m1.spelled(FrontEnd::Python), "modulus1");
    for fe in [FrontEnd::Cli, FrontEnd::Toml, FrontEnd::Python] {
        for k in all_keys() {
            assert_eq!(Key::parse(&k.spelled(fe), fe), Some(k));
        }
    }
    assert_eq!(
        Name::Other("modulus_to_hardness").spelled(FrontEnd::Cli),
        "--modulus-to-hardness"
    );
}

#[test]
fn names_are_unique_snake_case_and_documented() {
    let mut seen = std::collections::HashSet::new();
    for p in Param::ALL {
        let i = p.info();
        assert!(seen.insert(i.name), "{} twice", i.name);
        assert!(i
            .name
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_'));
        match i.bodies {
            Bodies::Effective => {
                assert!(!i.help.is_empty() && i.body_help.is_empty(), "{}", i.name)
            }
            Bodies::Both => assert!(
                !i.help.is_empty() && i.body_help.contains('#'),
                "{}",
                i.name
            ),
            Bodies::PerBody => {
                assert!(i.help.is_empty() && i.body_help.contains('#'), "{}", i.name)
            }
        }
        assert_eq!(Param::from_name(i.name), Some(*p));
    }
    // Per-body keys must not collide with effective ones in any spelling.
    for fe in [FrontEnd::Cli, FrontEnd::Toml, FrontEnd::Python] {
        let spelled: std::collections::HashSet<String> =
            all_keys().iter().map(|k| k.spelled(fe)).collect();
        assert_eq!(spelled.len(), all_keys().len());
    }
}
