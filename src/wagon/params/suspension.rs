//! The suspension's spring and damper inputs: side bearings, couplers, spring nests, the
//! damper kind and the viscous dampers (001 §2.1, Table 2).

use serde::Deserialize;

/// Constant-contact side bearings (car body ↔ bolster): one vertical spring each side.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SideBearingParams {
    pub semi_lateral_distance_m: f64,
    pub height_m: f64,
    pub vertical_stiffness_n_per_m: f64,
}

/// Couplers: longitudinal springs from each car end to a reference moving at the nominal speed.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CouplerParams {
    pub semi_distance_m: f64,
    pub height_m: f64,
    pub longitudinal_stiffness_n_per_m: f64,
}

/// Spring nest (bolster ↔ sideframe), one per bogie side.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpringNestParams {
    pub height_m: f64,
    pub vertical_stiffness_n_per_m: f64,
    pub lateral_stiffness_n_per_m: f64,
    pub longitudinal_stiffness_n_per_m: f64,
}

/// Which damper works beside each spring nest.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DamperKind {
    /// Four inertial friction wedges per bogie (001 eqs. 1–3).
    FrictionWedge,
    /// A linear viscous damper in x, y, z at each spring nest.
    Viscous,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SuspensionParams {
    pub damper: DamperKind,
}

/// Linear viscous dampers at the spring nests (alternative to the wedges).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ViscousDamperParams {
    pub vertical_damping_n_s_per_m: f64,
    pub lateral_damping_n_s_per_m: f64,
    pub longitudinal_damping_n_s_per_m: f64,
}
