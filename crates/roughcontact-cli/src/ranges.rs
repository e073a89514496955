//! Value lists for sweeps: `A:B:log:N`, `A:B:lin:N`, `a,b,c` or a single value, each value
//! with an optional unit suffix of the parameter's kind (`10N:10kN:log:30`).

use roughcontact::case::{read_value, Input, Value};
use roughcontact::params::{FrontEnd, Key};

use crate::error::CliError;

/// Largest number of values in one range: no more than a sweep may have cases.
fn max_values() -> usize {
    usize::try_from(roughcontact::limits::max_sweep_cases()).unwrap_or(usize::MAX)
}

/// Whether `text` describes more than one value.
pub fn is_range(text: &str) -> bool {
    text.contains(':') || text.contains(',')
}

/// The values of `text` for the table's `key`, or with `key = None` plain dimensionless
/// numbers; `flag` names the flag in messages.
pub fn parse(flag: &str, key: Option<Key>, text: &str) -> Result<Vec<f64>, CliError> {
    let value = |t: &str| -> Result<f64, CliError> {
        match key {
            Some(k) => match read_value(k, Input::Text(t)) {
                Ok(Value::Number(v)) => Ok(v),
                Ok(_) => Err(CliError::Input(format!("{flag}: {t:?} is not a number"))),
                Err(e) => Err(CliError::Input(format!(
                    "{flag}: {}",
                    e.render(FrontEnd::Cli)
                ))),
            },
            None => roughcontact::units::parse(t, roughcontact::units::Quantity::Dimensionless)
                .map_err(|e| CliError::Input(format!("{flag}: {e}"))),
        }
    };
    let bad = |why: &str| {
        CliError::Input(format!(
            "{flag}: cannot read {text:?} as a range: {why} (use A:B:log:N, A:B:lin:N or a,b,c)"
        ))
    };
    if text.contains(':') {
        let parts: Vec<&str> = text.split(':').collect();
        if parts.len() != 4 {
            return Err(bad("expected four fields"));
        }
        let (a, b) = (value(parts[0])?, value(parts[1])?);
        let n: usize = parts[3]
            .trim()
            .parse()
            .map_err(|_| bad("N must be a whole number"))?;
        if !(1..=max_values()).contains(&n) {
            return Err(bad(&format!(
                "N must be from 1 to {}",
                roughcontact::limits::sweep_limit_text()
            )));
        }
        if !(a.is_finite() && b.is_finite()) {
            return Err(bad("the ends must be finite"));
        }
        let t = |i: usize| {
            if n == 1 {
                0.0
            } else {
                i as f64 / (n - 1) as f64
            }
        };
        return match parts[2].trim() {
            "log" => {
                if a <= 0.0 || b <= 0.0 {
                    return Err(bad("a logarithmic range needs positive ends"));
                }
                Ok((0..n)
                    .map(|i| {
                        if i == 0 {
                            a
                        } else if i + 1 == n {
                            b
                        } else {
                            (a.ln() + t(i) * (b.ln() - a.ln())).exp()
                        }
                    })
                    .collect())
            }
            "lin" => Ok((0..n)
                .map(|i| {
                    if i + 1 == n && n > 1 {
                        b
                    } else {
                        a + t(i) * (b - a)
                    }
                })
                .collect()),
            _ => Err(bad("the spacing must be log or lin")),
        };
    }
    let items: Vec<&str> = text.split(',').collect();
    if items.len() > max_values() {
        return Err(bad(&format!(
            "more than {} values",
            roughcontact::limits::sweep_limit_text()
        )));
    }
    items.into_iter().map(|t| value(t.trim())).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use roughcontact::Param;

    #[test]
    fn ranges() {
        let load = Some(Key::effective(Param::Load));
        let v = parse("--load", load, "10N:10kN:log:4").unwrap();
        assert_eq!(v.len(), 4);
        assert!((v[1] - 100.0).abs() < 1e-10);
        assert_eq!((v[0], v[3]), (10.0, 1e4)); // the ends are exact
        assert_eq!(
            parse("--alpha", None, "0.01,0.1,1").unwrap(),
            vec![0.01, 0.1, 1.0]
        );
        assert_eq!(
            parse("--x", None, "1:3:lin:3").unwrap(),
            vec![1.0, 2.0, 3.0]
        );
        assert_eq!(parse("--x", None, "5").unwrap(), vec![5.0]);
        for bad in [
            "1:2:log",
            "1:2:cubic:3",
            "0:1:log:3",
            "1:2:log:0",
            "1:2:log:x",
            "a,b",
        ] {
            assert!(parse("--x", None, bad).is_err(), "{bad}");
        }
        assert!(parse("--load", load, "1mm:2mm:log:3")
            .unwrap_err()
            .to_string()
            .contains("unit of a length"));
    }
}
