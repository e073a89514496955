//! Error types: invalid parameters ([`ParamError`]) and solver failures ([`SolveError`]).
//!
//! Every constructor in the crate checks its inputs and returns a [`ParamError`] that
//! names the parameter and the rule it broke, e.g.
//! `rms_roughness = -1e-6: must be finite and >= 0`. Solvers that do not converge
//! return a [`SolveError`] with the iteration count and the residual; they never
//! return numbers they do not trust.

use thiserror::Error;

/// An input parameter was rejected.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ParamError {
    /// A numeric parameter broke a rule (sign, range, finiteness).
    #[error("{name} = {value}: {rule}")]
    Invalid {
        /// Parameter name as used in the library (snake_case).
        name: String,
        /// The rejected value, in SI units.
        value: f64,
        /// The rule it broke, e.g. "must be finite and > 0".
        rule: String,
    },
    /// A parameter the model needs was not given.
    #[error("{name} is missing: {why}")]
    Missing {
        /// Parameter name.
        name: String,
        /// Why the model needs it.
        why: String,
    },
    /// Two parameters conflict (given twice, or mutually exclusive).
    #[error("{0}")]
    Conflict(String),
}

impl ParamError {
    /// Shorthand for [`ParamError::Invalid`].
    pub fn invalid(name: impl Into<String>, value: f64, rule: impl Into<String>) -> Self {
        Self::Invalid {
            name: name.into(),
            value,
            rule: rule.into(),
        }
    }

    /// Shorthand for [`ParamError::Missing`].
    pub fn missing(name: impl Into<String>, why: impl Into<String>) -> Self {
        Self::Missing {
            name: name.into(),
            why: why.into(),
        }
    }

    /// The same error with the parameter name prefixed, e.g. `body1.` + `rms_roughness`.
    pub fn in_context(self, prefix: &str) -> Self {
        match self {
            Self::Invalid { name, value, rule } => Self::Invalid {
                name: format!("{prefix}{name}"),
                value,
                rule,
            },
            Self::Missing { name, why } => Self::Missing {
                name: format!("{prefix}{name}"),
                why,
            },
            other => other,
        }
    }
}

/// A solver did not produce a trustworthy answer.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum SolveError {
    /// The inputs were rejected before solving.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// The iteration stopped without meeting the tolerance.
    #[error(
        "solver did not converge after {iterations} iterations: residual {residual:.3e} \
         (tolerance {tolerance:.1e}), relative load error {load_error:.3e}; {hint}"
    )]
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
        hint: String,
    },
    /// The microcontact law cannot carry the load: with local (Vickers) microhardness
    /// the equivalent pressure P = H_mic(lambda) erfc(lambda)/2 has a maximum.
    #[error(
        "the local microhardness law cannot carry this load: the equivalent pressure of \
         the Vickers law, H_mic(lambda) erfc(lambda)/2, peaks at {limit:.4e} Pa (at \
         A_r/A_a = {area_ratio:.3}) and the contact needs more; use a constant \
         microhardness (--hardness) or a smaller load"
    )]
    HardnessLawExceeded {
        /// Maximum of P(lambda) for the Vickers law, Pa.
        limit: f64,
        /// Real-to-apparent area ratio at the maximum.
        area_ratio: f64,
    },
}
