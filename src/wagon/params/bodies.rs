//! The bodies' inputs: mass, inertias and CG heights (001 Table 2), and the wagon's plan
//! geometry.

use serde::Deserialize;

/// Mass, principal inertias about the body's own centre of gravity, and CG height above the
/// rail top (design position, unloaded). For the wheelset the CG height is the axle height,
/// i.e. the nominal rolling radius.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RigidBodyParams {
    pub mass_kg: f64,
    pub roll_inertia_kg_m2: f64,
    pub pitch_inertia_kg_m2: f64,
    pub yaw_inertia_kg_m2: f64,
    pub cg_height_m: f64,
}

/// Plan geometry of the wagon (001 Table 2).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GeometryParams {
    /// Semi distance of the two bogie centres (001: 5.18 m).
    pub bogie_centre_semi_distance_m: f64,
    /// Semi lateral distance between left and right suspensions (001: 0.8001 m); also the
    /// lateral position of the sideframes, wedges and adapters.
    pub suspension_semi_lateral_distance_m: f64,
    /// Semi wheelbase of a bogie (001: 0.8375 m).
    pub semi_wheelbase_m: f64,
    /// Half the lateral distance between the two wheel–rail contact points of a wheelset.
    pub half_contact_distance_m: f64,
}
