//! The adapters' inputs (001 §2.1; 000 §2, Fig. 6 for the slide pair) and the slide pair's
//! checks.

use super::friction_keys::friction_law;
use super::{Face2Friction, StopsParams, WedgeParams};
use crate::error::InputError;
use crate::input::Check;
use crate::wagon::friction::{Friction, FrictionLawName};
use serde::Deserialize;

/// Adapters (sideframe ↔ wheelset journal): steel–steel contact as stiff springs (001 §2.1).
/// Stiffnesses are per adapter; the seat is split into two contacts ±`seat_half_width_m`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AdapterParams {
    pub seat_half_width_m: f64,
    pub vertical_stiffness_n_per_m: f64,
    /// The seat's x spring (`longitudinal_lateral = "springs"`; unused with
    /// `"planar_friction"`, whose `centring_stiffness_n_per_m` takes its place).
    pub longitudinal_stiffness_n_per_m: f64,
    /// The seat's y spring (as `longitudinal_stiffness_n_per_m`).
    pub lateral_stiffness_n_per_m: f64,
    /// What holds the adapter longitudinally and laterally on its seat: `"springs"` (001 §2.1,
    /// the default) or `"planar_friction"` (000 §2, [`AdapterSlide`]).
    #[serde(default)]
    pub longitudinal_lateral: AdapterSlide,
    /// The slide pair's friction, read with `longitudinal_lateral = "planar_friction"`.
    pub planar_friction: Option<AdapterFrictionParams>,
}

/// What holds the adapter in x and y on the sideframe's pedestal roof (`elements::adapter`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AdapterSlide {
    /// 001 §2.1: stiff linear springs in x and y. The default.
    #[default]
    Springs,
    /// 000 §2 (Fig. 6): the adapter–sideframe slide pair, two-dimensional dry friction on the
    /// seat under the seat's own normal force, with a weak centring spring; the play is the
    /// adapter dead-band stops' (`[stops.adapter_*]`).
    PlanarFriction,
}

/// The adapter slide pair's friction (`[adapter.planar_friction]`).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AdapterFrictionParams {
    pub friction_law: FrictionLawName,
    /// Kinetic coefficient μ_k of the seat (–).
    pub friction_coefficient: f64,
    /// ε of 001 eq. 3, m/s.
    pub friction_regularisation_m_s: f64,
    /// B/A of `friction_law = "sech_stick_slip"` (000 §2: 1.2, the default).
    pub friction_tear_loose_ratio: Option<f64>,
    /// α of `friction_law = "sech_stick_slip"`, s/m (000 §2: 50, the default).
    pub friction_decay_s_per_m: Option<f64>,
    /// Per adapter, in x and in y: the weak spring that makes the static position unique
    /// (`elements::adapter`, "Centring").
    pub centring_stiffness_n_per_m: f64,
}

impl AdapterFrictionParams {
    /// The seat's friction law and coefficients.
    pub fn friction(&self) -> Friction {
        Friction {
            law: friction_law(
                self.friction_law,
                self.friction_tear_loose_ratio,
                self.friction_decay_s_per_m,
            ),
            coefficient: self.friction_coefficient,
            regularisation_m_s: self.friction_regularisation_m_s,
        }
    }
}

impl AdapterParams {
    /// The slide pair's friction parameters when `longitudinal_lateral = "planar_friction"`
    /// (validated to be present), else `None`.
    pub fn slide_friction(&self) -> Option<&AdapterFrictionParams> {
        match self.longitudinal_lateral {
            AdapterSlide::Springs => None,
            AdapterSlide::PlanarFriction => self.planar_friction.as_ref(),
        }
    }
}

/// The adapter slide pair's keys: `[adapter.planar_friction]` present when
/// `longitudinal_lateral = "planar_friction"` reads it, its values in range, both adapter
/// stops active (they are the play; without them only the weak centring spring would bound
/// a sliding adapter), and not with the event-driven law (on the seat or on wedge faces: the
/// switched solve leaves the wheelsets out, which the seat friction couples to the
/// sideframes).
pub(super) fn validate_adapter_friction(
    c: &Check,
    a: &AdapterParams,
    wedge: Option<&WedgeParams>,
    stops: &StopsParams,
) -> Result<(), InputError> {
    if a.longitudinal_lateral == AdapterSlide::Springs {
        return Ok(());
    }
    let f = a
        .planar_friction
        .as_ref()
        .ok_or_else(|| InputError::Missing {
            file: c.file.to_string(),
            key: "adapter.planar_friction".into(),
            expected: "an [adapter.planar_friction] table (friction_law, friction_coefficient, friction_regularisation_m_s, centring_stiffness_n_per_m), because adapter.longitudinal_lateral = \"planar_friction\"".into(),
        })?;
    c.non_negative(
        "adapter.planar_friction.friction_coefficient",
        f.friction_coefficient,
    )?;
    c.positive(
        "adapter.planar_friction.friction_regularisation_m_s",
        f.friction_regularisation_m_s,
    )?;
    c.non_negative(
        "adapter.planar_friction.centring_stiffness_n_per_m",
        f.centring_stiffness_n_per_m,
    )?;
    for (name, stop) in [
        ("adapter_longitudinal", &stops.adapter_longitudinal),
        ("adapter_lateral", &stops.adapter_lateral),
    ] {
        if !stop.as_ref().is_some_and(|s| s.active) {
            return Err(InputError::Missing {
                file: c.file.to_string(),
                key: format!("stops.{name}.active"),
                expected: format!(
                    "true (a [stops.{name}] table with active = true): adapter.longitudinal_lateral = \"planar_friction\" takes the adapter's play from the dead-band stops"
                ),
            });
        }
    }
    if f.friction_law == FrictionLawName::Switched {
        return Err(c.inconsistent(
            "adapter.planar_friction.friction_law = \"switched\" is not available: the event-driven stick/slip law covers the wedge faces only (allowed for the adapters: \"smoothed_coulomb\", \"sech_stick_slip\")".to_string(),
        ));
    }
    let switched_wedges = wedge.is_some_and(|w| {
        w.friction_law == FrictionLawName::Switched
            || w.face2 == Face2Friction::Switched
            || w.per_wedge
                .iter()
                .any(|o| o.friction_law == Some(FrictionLawName::Switched))
    });
    if switched_wedges {
        return Err(c.inconsistent(
            "adapter.longitudinal_lateral = \"planar_friction\" is not available with switched wedge faces (wedge.friction_law or wedge.face2 = \"switched\"): their solve leaves the wheelsets out, which the adapter friction couples to the sideframes; use adapter.longitudinal_lateral = \"springs\" or a smooth wedge law".to_string(),
        ));
    }
    Ok(())
}
