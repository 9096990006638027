//! Wagon input: the TOML file of one wagon (`data/sun_cole_2006_wagon.toml` is the wagon of
//! Sun & Cole 2006 (JRC2006-94038), 001, Table 2). Every key carries its unit in its name;
//! unknown keys are rejected; [`WagonParams::validate`] names file, key and allowed range.
//!
//! One file per part of the wagon file: the bodies, the suspension, the centre bowl, the wedges,
//! the adapters, the stops and the wheel–rail contact, with the friction keys they share; the
//! checks of the whole file in `validate` (what the equations need) and `physical` (what a
//! freight wagon can be).

mod adapter;
mod bodies;
mod centre_bowl;
mod friction_keys;
mod physical;
mod stops;
mod suspension;
mod validate;
mod wedge;
mod wheel_rail;

pub use adapter::{AdapterFrictionParams, AdapterParams, AdapterSlide};
pub use bodies::{GeometryParams, RigidBodyParams};
pub use centre_bowl::{CentreBowlParams, FrictionDirections};
pub use friction_keys::friction_law;
pub use stops::{DeadBandStopParams, StopsParams};
pub use suspension::{
    CouplerParams, DamperKind, SideBearingParams, SpringNestParams, SuspensionParams,
    ViscousDamperParams,
};
pub use wedge::{Face1Friction, Face2Friction, WedgeOverride, WedgeParams, WedgeType};
pub use wheel_rail::{
    CreepPatch, CreepSaturation, RAIL_INCLINATIONS_1_IN, RAIL_PROFILES, WHEEL_PROFILES,
    WheelRailParams,
};

use crate::error::InputError;
use crate::input;
use serde::Deserialize;
use std::path::Path;

/// The whole wagon input file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WagonParams {
    pub gravity_m_s2: f64,
    pub geometry: GeometryParams,
    pub car_body: RigidBodyParams,
    pub bolster: RigidBodyParams,
    pub sideframe: RigidBodyParams,
    pub wheelset: RigidBodyParams,
    pub centre_bowl: CentreBowlParams,
    pub side_bearing: SideBearingParams,
    pub coupler: CouplerParams,
    pub spring_nest: SpringNestParams,
    pub suspension: SuspensionParams,
    pub wedge: Option<WedgeParams>,
    pub viscous_damper: Option<ViscousDamperParams>,
    pub adapter: AdapterParams,
    /// Dead-band stops (000 §2 item 5); absent: none.
    #[serde(default)]
    pub stops: StopsParams,
    pub wheel_rail: WheelRailParams,
}

impl WagonParams {
    /// Read, deserialise and validate a wagon file (ranges and physical ranges).
    pub fn load(path: &Path) -> Result<Self, InputError> {
        input::load_checked(path, Self::validate_input)
    }

    /// Deserialise and validate a table (after `--set` overrides); `file` names it in errors.
    pub fn from_table(file: &str, table: &toml::Table) -> Result<Self, InputError> {
        input::from_table_checked(file, table, Self::validate_input)
    }

    /// The checks of every wagon a user gives: [`Self::validate`] (what the equations need),
    /// then [`Self::validate_physical`] (what a freight wagon can be).
    pub fn validate_input(&self, file: &str) -> Result<(), InputError> {
        self.validate(file)?;
        self.validate_physical(file)
    }
}
