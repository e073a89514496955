//! Error types: invalid parameters ([`ParamError`]) and solver failures ([`SolveError`]).
//!
//! Every constructor in the crate checks its inputs and returns a [`ParamError`] that
//! names the parameter ([`Name`]) and the rule it broke, e.g.
//! `roughness = -0.000001: must be finite and >= 0`. Solvers that do not converge
//! return a [`SolveError`] with the iteration count and the residual; they never
//! return numbers they do not trust.
//!
//! Errors are typed: the parameter and the rule are data, and each front end phrases them
//! with [`ParamError::render`] (the `Display` form is the library's own, TOML spelling).

use std::fmt;

use crate::message::Message;
use crate::params::{Body, FrontEnd, Key, Name};

/// An input parameter was rejected.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum ParamError {
    /// A numeric parameter broke a rule (sign, range, finiteness).
    Invalid {
        /// The parameter.
        param: Name,
        /// The rejected value, in SI units.
        value: f64,
        /// The rule it broke, e.g. "must be finite and > 0".
        rule: Message,
    },
    /// A text that is not a value of the parameter's kind.
    Unreadable {
        /// The parameter.
        param: Name,
        /// The text as given.
        text: String,
        /// What is wrong with it.
        why: String,
    },
    /// A parameter the model needs was not given.
    Missing {
        /// The parameter.
        param: Name,
        /// Why the model needs it.
        why: Message,
    },
    /// Parameters that conflict (given twice, or mutually exclusive).
    Conflict {
        /// The parameters involved.
        params: Vec<Name>,
        /// What is wrong and what to do.
        why: Message,
    },
    /// A name that is not a parameter.
    Unknown {
        /// The name as given.
        name: String,
        /// Close matches among the known names (canonical spelling).
        suggestions: Vec<Key>,
    },
}

impl ParamError {
    /// Shorthand for [`ParamError::Invalid`].
    pub fn invalid(param: impl Into<Name>, value: f64, rule: impl Into<Message>) -> Self {
        Self::Invalid {
            param: param.into(),
            value,
            rule: rule.into(),
        }
    }

    /// Shorthand for [`ParamError::Missing`].
    pub fn missing(param: impl Into<Name>, why: impl Into<Message>) -> Self {
        Self::Missing {
            param: param.into(),
            why: why.into(),
        }
    }

    /// Shorthand for [`ParamError::Conflict`]; the names are those `why` mentions.
    pub fn conflict(why: Message) -> Self {
        let params = why.names().collect();
        Self::Conflict { params, why }
    }

    /// The parameter the error is about (the first, for a conflict).
    pub fn param(&self) -> Option<Name> {
        match self {
            Self::Invalid { param, .. }
            | Self::Unreadable { param, .. }
            | Self::Missing { param, .. } => Some(*param),
            Self::Conflict { params, .. } => params.first().copied(),
            Self::Unknown { .. } => None,
        }
    }

    /// The same error about body `body`'s key (an effective key becomes `body#.name`).
    pub fn for_body(self, body: Body) -> Self {
        let map = |n: Name| match n {
            Name::Key(k) if k.body.is_none() => Name::Key(Key::body(k.param, body)),
            other => other,
        };
        match self {
            Self::Invalid { param, value, rule } => Self::Invalid {
                param: map(param),
                value,
                rule,
            },
            Self::Unreadable { param, text, why } => Self::Unreadable {
                param: map(param),
                text,
                why,
            },
            Self::Missing { param, why } => Self::Missing {
                param: map(param),
                why,
            },
            other => other,
        }
    }

    /// The error with its subject spelled for `subject` and the names in its text spelled
    /// for `text`. The command line uses the canonical key as the subject (the flag is
    /// given beside it) and flags in the text.
    pub fn render_with(&self, subject: FrontEnd, text: FrontEnd) -> String {
        match self {
            Self::Invalid { param, value, rule } => {
                format!(
                    "{} = {}: {}",
                    param.spelled(subject),
                    value_text(*value),
                    rule.render(text)
                )
            }
            Self::Unreadable {
                param,
                text: t,
                why,
            } => {
                format!("{}: cannot read {t:?}: {why}", param.spelled(subject))
            }
            Self::Missing { param, why } => {
                format!(
                    "{} is missing: {}",
                    param.spelled(subject),
                    why.render(text)
                )
            }
            Self::Conflict { why, .. } => why.render(text),
            Self::Unknown { name, suggestions } => {
                let mut s = format!("unknown parameter {name:?}");
                if !suggestions.is_empty() {
                    let names: Vec<String> =
                        suggestions.iter().map(|k| k.spelled(subject)).collect();
                    s.push_str(&format!("; did you mean {}?", names.join(" or ")));
                }
                s
            }
        }
    }

    /// The error as `front_end` phrases it.
    pub fn render(&self, front_end: FrontEnd) -> String {
        self.render_with(front_end, front_end)
    }
}

/// A value for a message: plain decimals for ordinary magnitudes (`-0.000001`, `50`), the
/// exponent form beyond them (`1e-320`, `1.7e308`), so that no message runs to hundreds
/// of digits.
pub fn value_text(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 || !v.is_finite() || (1e-7..1e16).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.render(FrontEnd::Toml))
    }
}

impl std::error::Error for ParamError {}

/// A solver did not produce a trustworthy answer.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum SolveError {
    /// The inputs were rejected before solving.
    Param(ParamError),
    /// The iteration stopped without meeting the tolerance.
    NotConverged {
        /// Newton iterations performed (all passes together).
        iterations: usize,
        /// Final residual of the discrete equations (in units of sqrt(2) sigma).
        residual: f64,
        /// The tolerance that was not met.
        tolerance: f64,
        /// Final relative load error (integrated pressure / F - 1).
        load_error: f64,
        /// What the user can try.
        hint: Message,
    },
    /// A result came out infinite or NaN for inputs that passed their checks (their
    /// combination is outside what the model can represent in floating point).
    NonFinite {
        /// The result, e.g. "joint_resistance".
        quantity: &'static str,
        /// Its value.
        value: f64,
    },
    /// The microcontact law cannot carry the load: with local (Vickers) microhardness
    /// the equivalent pressure P = H_mic(lambda) erfc(lambda)/2 has a maximum.
    HardnessLawExceeded {
        /// Maximum of P(lambda) for the Vickers law, Pa.
        limit: f64,
        /// Real-to-apparent area ratio at the maximum.
        area_ratio: f64,
    },
    /// The solve spent its work limit without an answer ([`crate::budget`]).
    WorkLimit {
        /// The limit, multiply-adds.
        limit: u64,
        /// Newton iterations performed.
        iterations: usize,
        /// The case's alpha (roughness over the Hertz approach).
        alpha: f64,
        /// What the user can try.
        hint: Message,
    },
    /// The computation was cancelled (a server's timeout) before it had an answer.
    Cancelled,
}

impl From<ParamError> for SolveError {
    fn from(e: ParamError) -> Self {
        SolveError::Param(e)
    }
}

impl SolveError {
    /// A stable identifier of the kind of failure: `invalid_input`, `not_converged`,
    /// `non_finite`, `hardness_law_exceeded`, `work_limit`, `cancelled`.
    pub fn code(&self) -> &'static str {
        match self {
            Self::Param(_) => "invalid_input",
            Self::NotConverged { .. } => "not_converged",
            Self::NonFinite { .. } => "non_finite",
            Self::HardnessLawExceeded { .. } => "hardness_law_exceeded",
            Self::WorkLimit { .. } => "work_limit",
            Self::Cancelled => "cancelled",
        }
    }

    /// The error as `front_end` phrases it.
    pub fn render(&self, front_end: FrontEnd) -> String {
        match self {
            Self::Param(p) => p.render(front_end),
            Self::NotConverged {
                iterations,
                residual,
                tolerance,
                load_error,
                hint,
            } => format!(
                "solver did not converge after {iterations} iterations: residual {residual:.3e} \
                 (tolerance {tolerance:.1e}), relative load error {load_error:.3e}; {}",
                hint.render(front_end)
            ),
            Self::NonFinite { quantity, value } => format!(
                "{quantity} came out {value} for these inputs: the combination is outside what \
                 the model can represent (check the orders of magnitude of the inputs)"
            ),
            Self::HardnessLawExceeded { limit, area_ratio } => format!(
                "the local microhardness law cannot carry this load: the equivalent pressure \
                 of the Vickers law, H_mic(lambda) erfc(lambda)/2, peaks at {limit:.4e} Pa (at \
                 A_r/A_a = {area_ratio:.3}) and the contact needs more; use a constant \
                 microhardness ({}) or a smaller load",
                Name::from(crate::params::Param::Hardness).spelled(front_end)
            ),
            Self::WorkLimit {
                limit,
                iterations,
                alpha,
                hint,
            } => format!(
                "the solver spent its work limit of {limit:.1e} multiply-adds ({}) after \
                 {iterations} iterations without an answer, at alpha = {alpha:.3e}; {}",
                Name::from(crate::params::Param::WorkLimit).spelled(front_end),
                hint.render(front_end)
            ),
            Self::Cancelled => "the computation was cancelled before it had an answer".into(),
        }
    }
}

impl fmt::Display for SolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.render(FrontEnd::Toml))
    }
}

impl std::error::Error for SolveError {}
