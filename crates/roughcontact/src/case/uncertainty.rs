//! The uncertainty study's inputs (the `uncertainty` command), resolved from a case and
//! its `vary` and `input_correlation` entries: which keys can vary, the distributions, the
//! sampling plan and the model error's choice. The run and its report
//! (`crate::study::uncertainty`) only evaluate the command on the plan's samples.

use crate::case::spec::CaseSpec;
use roughcontact_core::choices::Model;
use roughcontact_core::error::{ParamError, SolveError};
use roughcontact_core::params::{Command, FrontEnd, Group, Key, Kind, Name, Param};
use roughcontact_model::heat::gas::Gas;
use roughcontact_model::studies::uncertainty::{
    self, Distribution, Evaluate, Factor, ModelError, Plan, Sensitivity,
};

/// An uncertainty study's resolved inputs.
#[derive(Debug, Clone)]
pub struct UncertaintyInputs {
    /// The command evaluated at each sample.
    pub evaluate: Evaluate,
    /// The factors (the varied inputs in table order, then the model error's) and the
    /// samples' design.
    pub plan: Plan,
    /// With `model_error = "validation"`: the model whose error against the measurements
    /// is a factor.
    pub model_error: Option<Model>,
}

impl CaseSpec {
    /// The study's inputs ([`UncertaintyInputs`]) of this case (its `evaluate`, `samples`,
    /// `sampling`, `seed`, `sensitivity`, `model_error` settings) varying `vary` (key,
    /// distribution text; relative spreads about the case's values) with `correlations`
    /// between varied keys.
    pub fn uncertainty_inputs(
        &self,
        vary: &[(Key, String)],
        correlations: &[(Key, Key, f64)],
    ) -> Result<UncertaintyInputs, SolveError> {
        let evaluate: Evaluate = self.choice(Param::Evaluate);
        // the inputs in table order: the order they are given in does not change the
        // samples (a file's [vary] table and the same flags in another order agree)
        let mut vary: Vec<&(Key, String)> = vary.iter().collect();
        vary.sort_by_key(|(k, _)| *k);
        let mut factors = Vec::new();
        for (key, text) in vary {
            if !can_vary(*key, evaluate) {
                return Err(vary_key(&key.name(), evaluate, FrontEnd::Toml)
                    .err()
                    .unwrap_or_else(|| ParamError::missing(Name::Key(*key), "cannot vary"))
                    .into());
            }
            if factors.iter().any(|f: &Factor| f.name == Name::Key(*key)) {
                return Err(ParamError::conflict(
                    roughcontact_core::message::Message::text("")
                        .n(*key)
                        .t(" is varied twice"),
                )
                .into());
            }
            let base = self.get(*key).filter(|v| v.is_finite());
            let d = Distribution::parse(*key, text, base)?;
            factors.push(Factor::input(*key, d)?);
        }
        let index = |k: Key| {
            factors
                .iter()
                .position(|f| f.name == Name::Key(k))
                .ok_or_else(|| {
                    ParamError::missing(
                        Name::Key(k),
                        "is correlated but not varied: give it a distribution too",
                    )
                })
        };
        let pairs = correlations
            .iter()
            .map(|&(a, b, r)| Ok((index(a)?, index(b)?, r)))
            .collect::<Result<Vec<_>, ParamError>>()?;
        let model_error = match self.choice::<ModelError>(Param::ModelError) {
            ModelError::None => None,
            ModelError::Validation => {
                let refuse = |why: &str| -> SolveError {
                    ParamError::invalid(Param::ModelError, f64::NAN, why.to_string()).into()
                };
                if evaluate != Evaluate::Thermal {
                    return Err(refuse(
                        "the model error is of the thermal model: evaluate = thermal",
                    ));
                }
                if self.choice_given(Param::Gas) && self.choice::<Gas>(Param::Gas) != Gas::Vacuum {
                    return Err(refuse(
                        "the model error was measured on joints in a vacuum (the 205 points): \
                         not available with a gas",
                    ));
                }
                let model: Model = self.choice(Param::Model);
                if model == Model::Both {
                    return Err(refuse("choose model full or approx for the model error"));
                }
                factors.push(Factor::model_error());
                Some(model)
            }
        };
        let plan = Plan::new(
            factors,
            &pairs,
            self.count(Param::Samples)
                .unwrap_or(uncertainty::DEFAULT_SAMPLES),
            self.choice(Param::Sampling),
            self.count(Param::Seed).unwrap_or(0),
            self.choice::<Sensitivity>(Param::Sensitivity),
        )?;
        Ok(UncertaintyInputs {
            evaluate,
            plan,
            model_error,
        })
    }
}

/// Whether `key` can vary in an uncertainty run of `evaluate`: a number of the contact,
/// thermal or gas groups that the command takes.
pub fn can_vary(key: Key, evaluate: Evaluate) -> bool {
    let command = match evaluate {
        Evaluate::Thermal => Command::Thermal,
        Evaluate::Solve => Command::Solve,
    };
    matches!(key.param.info().kind, Kind::Quantity(_) | Kind::Curvature)
        && matches!(
            key.param.info().group,
            Group::Contact | Group::Thermal | Group::Gas
        )
        && command.takes(key)
}

/// The keys that can vary for `evaluate`, as `front_end` spells them.
pub fn varying_keys(evaluate: Evaluate, front_end: FrontEnd) -> Vec<String> {
    roughcontact_core::params::all_keys()
        .into_iter()
        .filter(|k| can_vary(*k, evaluate))
        .map(|k| k.spelled(front_end))
        .collect()
}

/// The key a front end names for `vary` (its own spelling or the canonical one), checked
/// to be one that can vary.
pub fn vary_key(name: &str, evaluate: Evaluate, front_end: FrontEnd) -> Result<Key, ParamError> {
    let key =
        Key::parse(name.trim(), front_end).or_else(|| Key::parse(name.trim(), FrontEnd::Toml));
    match key {
        Some(k) if can_vary(k, evaluate) => Ok(k),
        _ => Err(ParamError::Unreadable {
            param: Name::Other(crate::case::spec::VARY),
            text: name.to_string(),
            why: format!(
                "not a parameter that can vary in {evaluate}; these can: {}",
                varying_keys(evaluate, front_end).join(", ")
            ),
        }),
    }
}

/// The two keys of a correlation written `"KEY1,KEY2"` (as `front_end` spells keys).
pub fn correlation_keys(
    pair: &str,
    evaluate: Evaluate,
    front_end: FrontEnd,
) -> Result<(Key, Key), ParamError> {
    let (a, b) = pair.split_once(',').ok_or_else(|| ParamError::Unreadable {
        param: Name::Other(crate::case::spec::INPUT_CORRELATION),
        text: pair.to_string(),
        why: "expected two names, KEY1,KEY2 (e.g. roughness,slope)".into(),
    })?;
    Ok((
        vary_key(a, evaluate, front_end)?,
        vary_key(b, evaluate, front_end)?,
    ))
}

/// The uncertainty study of a case file: its `[vary]` table (keys of the parameter table
/// in TOML spelling, `"body1.modulus"` quoted, to distributions as strings) and its
/// `[input_correlation]` table (`"roughness,slope" = 0.5`). `origin` names the file.
#[allow(clippy::type_complexity)]
pub fn study_from_toml(
    text: &str,
    origin: &str,
    evaluate: Evaluate,
) -> Result<(Vec<(Key, String)>, Vec<(Key, Key, f64)>), ParamError> {
    let unreadable = |what: &'static str, why: String| ParamError::Unreadable {
        param: Name::Other(what),
        text: origin.to_string(),
        why,
    };
    let table: toml::Table = text
        .parse()
        .map_err(|e: toml::de::Error| unreadable("case file", e.message().to_string()))?;
    let mut vary = Vec::new();
    if let Some(v) = table.get(crate::case::spec::VARY) {
        let t = v.as_table().ok_or_else(|| {
            unreadable(
                crate::case::spec::VARY,
                "must be a table of KEY = \"DIST\"".into(),
            )
        })?;
        for (k, d) in t {
            let key = vary_key(k, evaluate, FrontEnd::Toml)?;
            let d = d.as_str().ok_or_else(|| {
                unreadable(
                    crate::case::spec::VARY,
                    format!("{k}: a distribution is a string, e.g. \"10%\""),
                )
            })?;
            vary.push((key, d.to_string()));
        }
    }
    let mut correlations = Vec::new();
    if let Some(c) = table.get(crate::case::spec::INPUT_CORRELATION) {
        let t = c.as_table().ok_or_else(|| {
            unreadable(
                crate::case::spec::INPUT_CORRELATION,
                "must be a table of \"KEY1,KEY2\" = RHO".into(),
            )
        })?;
        for (pair, rho) in t {
            let (a, b) = correlation_keys(pair, evaluate, FrontEnd::Toml)?;
            let rho = rho
                .as_float()
                .or_else(|| rho.as_integer().map(|i| i as f64))
                .ok_or_else(|| {
                    unreadable(
                        crate::case::spec::INPUT_CORRELATION,
                        format!("{pair}: expected a number"),
                    )
                })?;
            correlations.push((a, b, rho));
        }
    }
    Ok((vary, correlations))
}
