//! The centre bowl's inputs (001 §2.1; 000 §2 for its planar friction).

use super::friction_keys::friction_law;
use crate::wagon::friction::{Friction, FrictionLawName};
use serde::Deserialize;

/// Centre bowl (car body ↔ bolster): four point contacts on a circle, each a spring in x, y, z
/// (no tension in z) with friction in x, y (001 §2.1).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CentreBowlParams {
    pub radius_m: f64,
    pub height_m: f64,
    pub vertical_stiffness_n_per_m: f64,
    pub longitudinal_stiffness_n_per_m: f64,
    pub lateral_stiffness_n_per_m: f64,
    pub friction_law: FrictionLawName,
    pub friction_coefficient: f64,
    pub friction_regularisation_m_s: f64,
    /// B/A of `friction_law = "sech_stick_slip"` (000 §2: 1.2, the default).
    pub friction_tear_loose_ratio: Option<f64>,
    /// α of `friction_law = "sech_stick_slip"`, s/m (000 §2: 50, the default).
    pub friction_decay_s_per_m: Option<f64>,
    /// How the friction in x and y is combined: "independent" (001 §2.1, the default) or
    /// "planar" (000 §2).
    #[serde(default)]
    pub friction_directions: FrictionDirections,
}

/// The directions of a contact's friction in its plane.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FrictionDirections {
    /// 001 §2.1: one friction element per direction, each on its own sliding speed, so
    /// sliding at 45° meets √2·μN. The default.
    #[default]
    Independent,
    /// 000 §2: isotropic friction in the contact plane, opposing the 2-D sliding velocity,
    /// |F| = μ_eff(|V|)·N along −V/|V| ("friction direction angle").
    Planar,
}

impl CentreBowlParams {
    /// The bowl contacts' friction (both directions).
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
