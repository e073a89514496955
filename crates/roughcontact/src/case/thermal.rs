//! The inputs of the thermal command and of a flat-flat joint's mechanics, resolved from a
//! case: the environment (gas, radiation), the conductivity, the flux tube, the contact or
//! the joint's surface, the load or the nominal pressure, the microhardness and the
//! choices. The reports (`crate::report`) only run the models on them.
//!
//! The resolvers check in the order the reports used to, so that a case with two faults
//! names the same one first.

use crate::case::resolve::Geometry;
use crate::case::resolve::{FlatSurface, NominalPressure};
use crate::case::spec::CaseSpec;
use roughcontact_core::diagnostics::Diagnostic;
use roughcontact_core::error::{ParamError, SolveError};
use roughcontact_core::message::Message;
use roughcontact_core::params::{Body, Choice as _, Key, Param};
use roughcontact_core::{Metre, Newton};
use roughcontact_model::heat::gas::Environment;
use roughcontact_model::heat::layer::{Coating, Layers};
use roughcontact_model::heat::thermal::{ConductanceLaw, Conductivity, MicroResistance};
use roughcontact_model::mechanics::conforming::{Conforming, HardnessMethod};
use roughcontact_model::mechanics::hardness::Microhardness;
use roughcontact_model::surfaces::surface::EquivalentContact;

/// The thermal command's inputs for one case.
#[derive(Debug, Clone)]
pub struct ThermalInputs {
    /// The gas and radiation (`None` in a vacuum without emissivities).
    pub environment: Option<Environment>,
    /// The effective conductivity k_s, W/(m K).
    pub conductivity: Conductivity,
    /// The conductance law of the microcontacts.
    pub conductance_law: ConductanceLaw,
    /// The joint: a curved contact or a flat-flat joint.
    pub joint: ThermalJoint,
    /// The coated bodies, if a coating is given ([`CaseSpec::layers`]).
    pub layers: Option<Layers>,
    /// The largest load before the joint was unloaded to its load, N
    /// ([`CaseSpec::unloading`]); `None`: the loading branch.
    pub unload_from: Option<roughcontact_core::Newton>,
    /// Notes the case's resolution gives (a library conductivity taken at the end of its
    /// table), which go with the mechanics' own after the environment's.
    pub notes: Vec<Diagnostic>,
}

/// The mechanical side of a thermal case.
#[derive(Debug, Clone)]
pub enum ThermalJoint {
    /// Sphere-flat.
    Curved(Box<CurvedThermalInputs>),
    /// Flat-flat.
    Flat(Box<FlatJointInputs>),
}

/// A curved contact's thermal inputs beyond the environment and the conductivity.
#[derive(Debug, Clone)]
pub struct CurvedThermalInputs {
    /// The flux tube's radius b_L, m, if given.
    pub body_radius: Option<Metre>,
    /// The radius the macrogap and the radiation extend to, m: b_L (required with a gas or
    /// radiation), 0 in a vacuum without one.
    pub gap_radius: Metre,
    /// The equivalent contact (roughness required).
    pub contact: EquivalentContact,
    /// F, N.
    pub load: Newton,
    /// The microhardness (required by the plastic law; the summits' laws need it only for
    /// a yield strength).
    pub hardness: Option<Microhardness>,
    /// The approximate model's microcontact resistance (compact or integrated).
    pub micro_resistance: MicroResistance,
    /// The conforming hardness method (the approximate model's integrated resistance and
    /// its microgap).
    pub conforming_hardness: HardnessMethod,
}

impl CurvedThermalInputs {
    /// The conforming model of the contact's surface (the approximate model's local
    /// microcontacts and microgap).
    pub fn conforming(&self) -> Result<Conforming, ParamError> {
        Conforming::new(
            self.contact.roughness(),
            self.contact.slope(),
            self.required_hardness()?,
            self.conforming_hardness,
        )
    }

    /// The microhardness, for the models that need it (the approximate model's).
    pub fn required_hardness(&self) -> Result<Microhardness, ParamError> {
        self.hardness.ok_or_else(|| {
            ParamError::missing(
                Param::Hardness,
                "the approximate thermal model needs the microhardness",
            )
        })
    }
}

/// A flat-flat joint's mechanical inputs.
#[derive(Debug, Clone)]
pub struct FlatJointInputs {
    /// The nominal pressure and the area.
    pub pressure: NominalPressure,
    /// The sum surface.
    pub surface: FlatSurface,
    /// The microhardness.
    pub hardness: Microhardness,
    /// How the conforming model takes the microhardness.
    pub method: HardnessMethod,
    /// The conforming model of the joint.
    pub joint: Conforming,
    /// Whether a model other than the full one was chosen (a flat joint has one model: a
    /// note says so).
    pub model_chosen: bool,
    /// The summits when the joint's mechanics are the law's own (the elastic-plastic
    /// summits); `None`: the plastic mechanics of `joint`.
    pub summits: Option<std::sync::Arc<dyn roughcontact_model::mechanics::micro::MicrocontactLaw>>,
}

impl CaseSpec {
    /// The thermal command's inputs ([`ThermalInputs`]).
    pub fn thermal_inputs(&self) -> Result<ThermalInputs, SolveError> {
        let environment = self.environment()?;
        let (conductivity, joint) = if self.geometry()? == Geometry::Flat {
            let k_s = self.effective_conductivity()?;
            (k_s, ThermalJoint::Flat(Box::new(self.flat_joint_inputs()?)))
        } else {
            self.curved_thermal_inputs(environment.as_ref())?
        };
        let notes = self
            .library_values()
            .iter()
            .filter_map(
                |v| match (v.conductivity_outside, v.conductivity_temperature) {
                    (Some(range), Some(t)) => Some(Diagnostic::MaterialConductivityOutside {
                        body: v.body,
                        material: v.material.clone(),
                        temperature: t,
                        range,
                    }),
                    _ => None,
                },
            )
            .collect();
        Ok(ThermalInputs {
            conductivity,
            conductance_law: self.choice(Param::ConductanceLaw),
            layers: self.layers()?,
            unload_from: self.unloading(&joint)?,
            joint,
            environment,
            notes,
        })
    }

    /// The coated bodies ([`Layers`]), `None` when no body is coated. A coating is its
    /// thickness and conductivity (both); it needs each body's own conductivity (the
    /// layer's constriction is its body's), a microhardness the case gives itself (the
    /// coated surface's: no correlation for a layered surface's hardness could be read, so
    /// a material's is not taken for it), the plastic microcontacts (CMY), and a layer
    /// thinner than the flux tube b_L.
    pub fn layers(&self) -> Result<Option<Layers>, ParamError> {
        // every value given is checked first (both bodies), then whether each pair is whole
        for body in Body::BOTH {
            for p in [Param::CoatingThickness, Param::CoatingConductivity] {
                if let Some(v) = self.body_number(p, body) {
                    roughcontact_core::check::by_rule_as(Key::body(p, body), p, v)?;
                }
            }
        }
        let coating = |body: Body| -> Result<Option<Coating>, ParamError> {
            let (t, k_c) = (
                self.body_number(Param::CoatingThickness, body),
                self.body_number(Param::CoatingConductivity, body),
            );
            match (t, k_c) {
                (None, None) => Ok(None),
                (Some(_), None) => Err(ParamError::missing(
                    Key::body(Param::CoatingConductivity, body),
                    "a coating conducts: give its conductivity k_c",
                )),
                (None, Some(_)) => Err(ParamError::missing(
                    Key::body(Param::CoatingThickness, body),
                    "a coating has a thickness: give it",
                )),
                (Some(thickness), Some(conductivity)) => Ok(Some(Coating {
                    thickness,
                    conductivity,
                })),
            }
        };
        let coating = [coating(Body::One)?, coating(Body::Two)?];
        let Some(first) = (0..2).find(|&i| coating[i].is_some()) else {
            return Ok(None);
        };
        let coated = Key::body(Param::CoatingThickness, Body::BOTH[first]);
        if self.number(Param::Conductivity).is_some() {
            return Err(ParamError::conflict(
                Message::text("a coating changes its own body's constriction: give each body's conductivity (")
                    .n(Key::body(Param::Conductivity, Body::One))
                    .t(", ")
                    .n(Key::body(Param::Conductivity, Body::Two))
                    .t(" or the materials), not the effective ")
                    .n(Param::Conductivity)
                    .t(", beside ")
                    .n(coated),
            ));
        }
        let substrate = |body: Body| {
            self.body_number(Param::Conductivity, body).ok_or_else(|| {
                ParamError::missing(
                    Key::body(Param::Conductivity, body),
                    "a coated joint needs each body's conductivity (the substrates')",
                )
            })
        };
        let conductivity = [substrate(Body::One)?, substrate(Body::Two)?];
        let hardness_given = [Param::Hardness, Param::VickersC1, Param::VickersC2]
            .into_iter()
            .any(|p| {
                self.number(p).is_some()
                    && !matches!(
                        self.origin(Key::effective(p).into()),
                        Some(crate::case::spec::Origin::Library(_))
                    )
            });
        if !hardness_given {
            return Err(ParamError::missing(
                Param::Hardness,
                Message::text("a coated surface's microhardness is its coating's and its substrate's together (no correlation for it could be read): give the microhardness measured on the coated surface (")
                    .n(Param::Hardness)
                    .t(", or ")
                    .n(Param::VickersC1)
                    .t(" and ")
                    .n(Param::VickersC2)
                    .t("), beside ")
                    .n(coated),
            ));
        }
        let law = self.asperity_model();
        if law != roughcontact_model::mechanics::micro::AsperityModel::Plastic {
            return Err(ParamError::conflict(
                Message::text(
                    "a coating's constriction is built on the plastic microcontacts (CMY): ",
                )
                .set(Param::AsperityModel, law.name())
                .t(" is not available with ")
                .n(coated),
            ));
        }
        if self.choice::<MicroResistance>(Param::MicroResistance) == MicroResistance::Integrated
            && self.choice::<roughcontact_core::choices::Model>(Param::Model)
                != roughcontact_core::choices::Model::Full
        {
            return Err(ParamError::conflict(
                Message::text(
                    "the approximate model's coated microcontacts are the compact model's: ",
                )
                .set(Param::MicroResistance, MicroResistance::Integrated.name())
                .t(" is not available with ")
                .n(coated),
            ));
        }
        if let Some(b) = self.body_radius()? {
            for (i, c) in coating.iter().enumerate() {
                if let Some(c) = c.filter(|c| c.thickness >= b) {
                    return Err(ParamError::invalid(
                        Key::body(Param::CoatingThickness, Body::BOTH[i]),
                        c.thickness,
                        Message::text("is thicker than the body: its radius ")
                            .n(Param::BodyRadius)
                            .t(format!(" is {b} m")),
                    ));
                }
            }
        }
        Ok(Some(Layers {
            conductivity,
            coating,
        }))
    }

    /// The largest load before the joint was unloaded to its load (`unload_from`), `None`
    /// when not given. Unloading is built for plastic microcontacts, bare or coated, in a
    /// vacuum, a gas or a fill and with radiation (a curved contact's full model, or a
    /// flat-flat joint of known area and modulus): the unloaded spots are the loaded CMY
    /// spots recovering elastically ([`roughcontact_model::mechanics::micro::unloading`]), a
    /// coating's factor that of the shrunk spots in the loaded ones' flux tubes, the gaps
    /// those of the surface the loading flattened
    /// ([`roughcontact_model::heat::gap::GapGas::unloaded`]).
    pub fn unloading(
        &self,
        joint: &ThermalJoint,
    ) -> Result<Option<roughcontact_core::Newton>, ParamError> {
        let Some(max_load) = self.number(Param::UnloadFrom) else {
            return Ok(None);
        };
        let max_load = roughcontact_core::check::by_rule(Param::UnloadFrom, max_load)?;
        let refuse = |what: Message| {
            Err(ParamError::conflict(
                what.t(" is not available with ").n(Param::UnloadFrom),
            ))
        };
        let below = |load: f64| {
            Err(ParamError::invalid(
                Param::UnloadFrom,
                max_load,
                Message::text("is below the ").n(Param::Load).t(format!(
                    " ({load} N): the largest load is at least the load the joint is unloaded to"
                )),
            ))
        };
        // (a flat joint's summits are those of a law other than the plastic one)
        let law = self.asperity_model();
        if law != roughcontact_model::mechanics::micro::AsperityModel::Plastic {
            return refuse(
                Message::text("unloading is built for the plastic microcontacts (CMY): ")
                    .set(Param::AsperityModel, law.name()),
            );
        }
        let curved = match joint {
            ThermalJoint::Flat(flat) => {
                // the largest load over the joint's area is its largest pressure; the
                // spots' elastic recovery needs the modulus
                let Some(area) = flat.pressure.area else {
                    return Err(ParamError::missing(
                        Param::BodyRadius,
                        Message::text("a flat-flat joint's ")
                            .n(Param::UnloadFrom)
                            .t(" is a load: its area pi b_L^2 makes it a pressure"),
                    ));
                };
                if flat.surface.modulus.is_none() {
                    return Err(ParamError::missing(
                        Param::Modulus,
                        Message::text("the spots' elastic recovery on unloading (")
                            .n(Param::UnloadFrom)
                            .t(") needs the modulus"),
                    ));
                }
                let load = flat.pressure.pressure * area;
                if max_load < load * (1.0 - 1e-12) {
                    return below(load);
                }
                return Ok(Some(max_load));
            }
            ThermalJoint::Curved(curved) => curved,
        };
        let model = self.choice::<roughcontact_core::choices::Model>(Param::Model);
        if model != roughcontact_core::choices::Model::Full {
            return refuse(
                Message::text("unloading is solved ring by ring by the full model: ")
                    .set(Param::Model, model.name()),
            );
        }
        if max_load < curved.load {
            return below(curved.load);
        }
        Ok(Some(max_load))
    }

    fn curved_thermal_inputs(
        &self,
        environment: Option<&Environment>,
    ) -> Result<(Conductivity, ThermalJoint), SolveError> {
        if !self.law().capabilities().has_curved_thermal {
            return Err(SolveError::Param(ParamError::conflict(
                roughcontact_core::message::Message::text(
                    "the thermal model of a curved contact is built on plastic microcontacts (CMY): ",
                )
                .set(
                    Param::AsperityModel,
                    roughcontact_core::params::Choice::name(self.asperity_model()),
                )
                .t(" is not available for it"),
            )));
        }
        let k_s = self.effective_conductivity()?;
        let body_radius = self.body_radius()?;
        let contact = self.contact(true)?;
        let load = self.load()?;
        // the plastic law needs the microhardness; the summits' laws take it if given
        let hardness = if self.law().capabilities().has_correlations {
            Some(self.required_microhardness()?)
        } else {
            self.microhardness()?
        };
        // the gas and radiation are bounded by the flux tube
        let gap_radius = match (environment, body_radius) {
            (Some(e), None) if e.gap().is_some() || e.radiation.is_some() => {
                return Err(ParamError::missing(
                    Param::BodyRadius,
                    "the macrogap (gas or fill) and the radiation of a curved contact extend over \
                     the flux tube: give its radius b_L",
                )
                .into())
            }
            (_, b) => b.unwrap_or(0.0),
        };
        Ok((
            k_s,
            ThermalJoint::Curved(Box::new(CurvedThermalInputs {
                body_radius,
                gap_radius,
                contact,
                load,
                hardness,
                micro_resistance: self.choice(Param::MicroResistance),
                conforming_hardness: self.choice(Param::ConformingHardness),
            })),
        ))
    }

    /// A flat-flat joint's mechanical inputs ([`FlatJointInputs`]).
    pub fn flat_joint_inputs(&self) -> Result<FlatJointInputs, SolveError> {
        if let Some(command) = self.law().capabilities().flat_joint_command {
            return Err(ParamError::conflict(
                Message::text("a flat-flat joint under ")
                    .set(Param::AsperityModel, self.asperity_model().name())
                    .t(format!(" is the {command} command's (roughcontact {command}): its conductance against the pressure")),
            )
            .into());
        }
        let pressure = self.nominal_pressure()?;
        let surface = self.flat_surface()?;
        let hardness = self.required_microhardness()?;
        let method: HardnessMethod = self.choice(Param::ConformingHardness);
        let joint = Conforming::new(surface.roughness, surface.slope, hardness, method)?;
        let summits = self.law().flat_summits(self, &surface)?;
        Ok(FlatJointInputs {
            summits,
            pressure,
            surface,
            hardness,
            method,
            joint,
            model_chosen: self.choice_given(Param::Model)
                && self.choice::<roughcontact_core::choices::Model>(Param::Model)
                    != roughcontact_core::choices::Model::Full,
        })
    }
}
