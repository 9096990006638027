//! Wagon input: the TOML file of one wagon (`data/sun_cole_2006_wagon.toml` is the wagon of
//! Sun & Cole 2006 (JRC2006-94038), 001, Table 2). Every key carries its unit in its name;
//! unknown keys are rejected; [`WagonParams::validate`] names file, key and allowed range.

use crate::error::InputError;
use crate::input::{self, Check};
use crate::wagon::friction::{Friction, FrictionLaw, FrictionLawName, StickSlip};
use crate::wagon::switched_friction::MAX_FACES;
use serde::Deserialize;
use std::path::Path;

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

/// A friction law from its table's keys: `friction_law` and, for the sech law, its B/A and α
/// (000 §2's values where absent, [`StickSlip::SEED_000`]).
pub fn friction_law(
    name: FrictionLawName,
    tear_loose_ratio: Option<f64>,
    decay_s_per_m: Option<f64>,
) -> FrictionLaw {
    match name {
        FrictionLawName::SmoothedCoulomb => FrictionLaw::SmoothedCoulomb,
        FrictionLawName::SechStickSlip => FrictionLaw::SechStickSlip(StickSlip {
            tear_loose_ratio: tear_loose_ratio.unwrap_or(StickSlip::SEED_000.tear_loose_ratio),
            decay_s_per_m: decay_s_per_m.unwrap_or(StickSlip::SEED_000.decay_s_per_m),
        }),
        FrictionLawName::Switched => FrictionLaw::Switched {
            static_ratio: tear_loose_ratio.unwrap_or(StickSlip::SEED_000.tear_loose_ratio),
        },
    }
}

/// Checks of the sech law's keys in the table at `prefix` (e.g. `wedge`): physical ranges,
/// and none of them given for a law that does not read them (a sweep over B/A on a Coulomb
/// wagon would otherwise change nothing, silently).
fn check_stick_slip_keys(
    c: &Check,
    prefix: &str,
    name: FrictionLawName,
    tear_loose_ratio: Option<f64>,
    decay_s_per_m: Option<f64>,
) -> Result<(), InputError> {
    for (key, value) in [
        ("friction_tear_loose_ratio", tear_loose_ratio),
        ("friction_decay_s_per_m", decay_s_per_m),
    ] {
        let reads = name == FrictionLawName::SechStickSlip
            || (name == FrictionLawName::Switched && key == "friction_tear_loose_ratio");
        if value.is_some() && !reads {
            return Err(c.inconsistent(format!(
                "{prefix}.{key} is set, but {prefix}.friction_law = {name:?} does not read it (friction_tear_loose_ratio: \"sech_stick_slip\" and \"switched\"; friction_decay_s_per_m: \"sech_stick_slip\")"
            )));
        }
    }
    if let Some(r) = tear_loose_ratio {
        // 000: B = 1.2·A; static/kinetic ratios of dry steel and lined faces lie in 1–2.
        c.physical(
            &format!("{prefix}.friction_tear_loose_ratio"),
            r,
            1.0,
            3.0,
            "tear-loose over kinetic friction force B/A (1 = plain Coulomb)",
        )?;
    }
    if let Some(a) = decay_s_per_m {
        // 000 finds the dynamics insensitive to α "within a reasonably wide range" about
        // 50 s/m; 1–10⁴ s/m puts the blend between 1 m/s and 0.1 mm/s.
        c.physical(
            &format!("{prefix}.friction_decay_s_per_m"),
            a,
            1.0,
            1e4,
            "decay rate α of the stick–slip blend, s/m",
        )?;
    }
    Ok(())
}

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

/// One friction wedge's law, overriding the common one (index 1–8: 4·(bogie−1) + k, 001 eq. 1).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WedgeOverride {
    pub index: usize,
    pub friction_law: Option<FrictionLawName>,
    pub friction_coefficient: Option<f64>,
    pub friction_regularisation_m_s: Option<f64>,
    pub friction_tear_loose_ratio: Option<f64>,
    pub friction_decay_s_per_m: Option<f64>,
}

/// How the friction on face 2 (wedge against the sideframe column) is taken.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Face2Friction {
    /// 001 §2.1's assumption: both faces always slide ("friction is 'saturated' on both
    /// surfaces"), both on 001's V_r, the bolster–sideframe vertical velocity
    /// V_b = V_r − cos α·V_2: μ1 = μ_eff(V_b), μ2 = −μ_eff(V_b) (`elements::wedge`). The default.
    #[default]
    Saturated,
    /// A departure from 001: face 2 takes the regularised law on its own sliding speed
    /// V_2 = s·u̇/sin α, so in pure bounce (u̇ = 0) it carries no friction.
    Sliding,
    /// Face 2 event-driven on its own sliding speed V_2 (000 §2's switch conditions,
    /// [`crate::wagon::switched_friction`]): stuck, the wedge is held against the column by a
    /// constraint force up to μ_s·N2; sliding, μ_k·N2 against V_2. μ_k is the wedge's
    /// coefficient, μ_s = μ_k·`friction_tear_loose_ratio` when `friction_law = "switched"`,
    /// else μ_s = μ_k (001 gives one μ). Face 1 keeps `friction_law` on its own V_r.
    Switched,
}

/// How the friction on face 1 (wedge against the bolster) is taken.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Face1Friction {
    /// 001 eq. 3: one direction, vertical — the law on the vertical sliding speed alone, the
    /// bolster's lateral motion past the wedge meets no friction. The default.
    #[default]
    Vertical,
    /// 000 §2's two-dimensional friction on the contact plane (`wagon::planar_friction`): the
    /// law on the sliding speed in the plane of face 1 (vertical and lateral), the force
    /// against that velocity, so lateral sliding also lowers the vertical friction
    /// (`elements::wedge`, "Planar face 1"). A departure from 001.
    Planar,
}

/// Which wedge design (001 §2.1 studies "two types of friction wedges" and models the first):
/// where the wedge spring reacts (`elements::wedge`, `elements::variable_wedge`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WedgeType {
    /// 001's wedge: the spring sits between wedge and sideframe, so its force changes only
    /// with longitudinal bolster motion and the friction is ≈ constant in bounce. The default.
    #[default]
    ConstantDamping,
    /// The spring sits between wedge and bolster, so its force — and the wedge's normal and
    /// friction forces — follow the spring-nest deflection ("load-sensitive" damping).
    VariableDamping,
}

/// Friction wedges (001 eqs. 1–3, Table 2). The same law and coefficient act on face 1
/// (bolster) and face 2 (sideframe column); `face2` says on which sliding speeds the two faces'
/// friction is evaluated.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WedgeParams {
    pub mass_kg: f64,
    pub spring_stiffness_n_per_m: f64,
    pub angle_rad: f64,
    pub preload_n: f64,
    /// L_ww of 001 eq. 2: semi longitudinal distance between the two wedges of a sideframe.
    pub semi_longitudinal_distance_m: f64,
    pub height_m: f64,
    pub friction_law: FrictionLawName,
    pub friction_coefficient: f64,
    /// ε of 001 eq. 3 (5–7 mm/s).
    pub friction_regularisation_m_s: f64,
    /// B/A of `friction_law = "sech_stick_slip"` (000 §2: 1.2, the default).
    pub friction_tear_loose_ratio: Option<f64>,
    /// α of `friction_law = "sech_stick_slip"`, s/m (000 §2: 50, the default).
    pub friction_decay_s_per_m: Option<f64>,
    /// Face-2 friction: "saturated" (001 §2.1, default) or "sliding" (departure, see
    /// [`Face2Friction`]).
    #[serde(default)]
    pub face2: Face2Friction,
    /// Face-1 friction: "vertical" (001, default) or "planar" (000 §2, see [`Face1Friction`]).
    #[serde(default)]
    pub face1: Face1Friction,
    /// `type = "constant_damping"` (001, the default) or `"variable_damping"` ([`WedgeType`]).
    #[serde(rename = "type", default)]
    pub wedge_type: WedgeType,
    #[serde(default)]
    pub per_wedge: Vec<WedgeOverride>,
}

impl WedgeParams {
    /// The friction of wedge `index` (1–8, 001 eq. 1) on both faces: its `[[wedge.per_wedge]]`
    /// entry's keys over the common ones.
    pub fn friction(&self, index: usize) -> Friction {
        let o = self.per_wedge.iter().find(|o| o.index == index);
        let pick = |own: Option<f64>, common: f64| own.unwrap_or(common);
        Friction {
            law: friction_law(
                o.and_then(|o| o.friction_law).unwrap_or(self.friction_law),
                o.and_then(|o| o.friction_tear_loose_ratio)
                    .or(self.friction_tear_loose_ratio),
                o.and_then(|o| o.friction_decay_s_per_m)
                    .or(self.friction_decay_s_per_m),
            ),
            coefficient: pick(
                o.and_then(|o| o.friction_coefficient),
                self.friction_coefficient,
            ),
            regularisation_m_s: pick(
                o.and_then(|o| o.friction_regularisation_m_s),
                self.friction_regularisation_m_s,
            ),
        }
    }
}

/// Linear viscous dampers at the spring nests (alternative to the wedges).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ViscousDamperParams {
    pub vertical_damping_n_s_per_m: f64,
    pub lateral_damping_n_s_per_m: f64,
    pub longitudinal_damping_n_s_per_m: f64,
}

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

/// One kind of dead-band stop (000 §2 item 5, Fig. 6; `elements::dead_band_stop`): a stiff
/// spring with soft impact that acts only beyond a clearance from the design position.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DeadBandStopParams {
    /// Whether the stops of this kind are built; inactive ones cost nothing.
    pub active: bool,
    /// Free travel from the design position before contact, m (per side for two-sided stops).
    pub clearance_m: f64,
    pub stiffness_n_per_m: f64,
    /// Contact damping, acting only in contact and never pulling, N·s/m.
    pub damping_n_s_per_m: f64,
}

/// The dead-band stops of 000 §2 item 5, each kind optional (absent = inactive).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StopsParams {
    /// Adapter–sideframe (pedestal jaw) clearance, longitudinal, two-sided, per adapter.
    pub adapter_longitudinal: Option<DeadBandStopParams>,
    /// Adapter–sideframe clearance, lateral, two-sided, per adapter.
    pub adapter_lateral: Option<DeadBandStopParams>,
    /// Bolster–sideframe lateral stops (bolster gibs), two-sided, per bogie side.
    pub bolster_lateral: Option<DeadBandStopParams>,
    /// Car body–side support (side bearing) clearance, vertical, compression only, per side
    /// bearing; acts beside the constant-contact spring of `[side_bearing]`.
    pub side_bearing: Option<DeadBandStopParams>,
    /// Wheelset–rails flange contact, lateral, two-sided, per wheelset: the flangeway
    /// clearance and the lateral stiffness of rail and flange in contact.
    pub flange: Option<DeadBandStopParams>,
}

impl StopsParams {
    /// Every kind with its table name, present or not.
    pub fn kinds(&self) -> [(&'static str, Option<&DeadBandStopParams>); 5] {
        [
            ("adapter_longitudinal", self.adapter_longitudinal.as_ref()),
            ("adapter_lateral", self.adapter_lateral.as_ref()),
            ("bolster_lateral", self.bolster_lateral.as_ref()),
            ("side_bearing", self.side_bearing.as_ref()),
            ("flange", self.flange.as_ref()),
        ]
    }
}

/// Wheel–rail contact: Hertz normal law (001 eq. 6) and the tangential restraint of the patch.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelRailParams {
    pub hertz_coefficient_n_per_m1_5: f64,
    pub young_modulus_pa: f64,
    pub poisson_ratio: f64,
    /// Kalker's linear creep coefficient C11 (longitudinal) for the patch shape used.
    pub kalker_c11: f64,
    /// Kalker's linear creep coefficient C22 (lateral).
    pub kalker_c22: f64,
    /// Kalker's linear spin coefficient C23 (lateral force from spin), required with
    /// `spin_creep` (Kalker 1990, Appendix E; `contact::kalker_table`).
    #[serde(default)]
    pub kalker_c23: Option<f64>,
    /// Spin creepage in the rolling creep forces (`elements::tangential_contact`): off (the
    /// default) as in the 001 study, whose wheel has no contact angle.
    #[serde(default)]
    pub spin_creep: bool,
    /// Conicity λ of a coned tread on knife-edge rails (dimensionless, tan of the cone's
    /// half-angle: 0.05 for the 1:20 taper of freight wheels); 0 (the default) is 001's wheel,
    /// whose contact point and rolling radius do not depend on the wheelset's lateral shift.
    /// See `elements::tangential_contact` and docs/MODEL.md §4.
    #[serde(default)]
    pub tread_conicity: f64,
    /// How the rolling creep force saturates: `kalker_linear` (the default, unbounded, as the
    /// vertical 001 study needs no more), `shen_hedrick_elkins`, `polach` or `fastsim`
    /// (bounded by μ·Q, Q the wheel's current vertical load; `elements::tangential_contact`,
    /// `contact::fastsim_table`).
    #[serde(default)]
    pub creep_law: CreepSaturation,
    /// Wheel–rail friction coefficient μ of the saturating creep laws (–).
    #[serde(default)]
    pub friction_coefficient: Option<f64>,
    /// Flange angle β of the wheel profile, rad, for Nadal's flange-climb limit of Y/Q
    /// (`wheel_rail_lateral::nadal_limit`; output only, the flange itself is a dead-band stop).
    /// S1002 and most freight profiles: 70° = 1.2217 rad (EN 13715).
    #[serde(default)]
    pub flange_angle_rad: Option<f64>,
    /// Real wheel profile instead of a cone: `"s1002"` (UIC 510-2 / EN 13715, as
    /// `wagontrack profile` names it). With `rail_profile` the contact runs on the pair's
    /// contact geometry functions, tabulated once at model build and interpolated in the step
    /// (`wagon::profiles`, `contact::geometry_table`, docs/MODEL.md §4.3). Absent (the
    /// default): the cone of `tread_conicity`, or 001's wheel.
    #[serde(default)]
    pub wheel_profile: Option<String>,
    /// Real rail profile: `"uic60"` (60E1, EN 13674-1).
    #[serde(default)]
    pub rail_profile: Option<String>,
    /// Rail inclination 1:N towards the track centre with the profiles: N = 20 or 40, 0 for
    /// upright rails (`wagontrack conicity --inclination-1-in`).
    #[serde(default)]
    pub rail_inclination_1_in: Option<f64>,
    /// Track gauge between the gauge points 14 mm below the running surface, m (profiles only;
    /// here, not in the track file, because the rigid-rail runs have no track file).
    #[serde(default)]
    pub track_gauge_m: Option<f64>,
    /// Distance between the wheels' inner faces (back-to-back), m (profiles only).
    #[serde(default)]
    pub flange_back_spacing_m: Option<f64>,
}

/// The creep law of the running simulation (`wheel_rail.creep_law`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CreepSaturation {
    #[default]
    KalkerLinear,
    ShenHedrickElkins,
    Polach,
    /// Kalker's simplified theory, tabulated (`contact::fastsim_table`).
    Fastsim,
}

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

    /// Physical ranges of a freight wagon on three-piece bogies, per key. The bounds are wide
    /// (from light narrow-gauge to heavy-haul designs, with an order of magnitude to spare on
    /// stiffnesses), so they stop typos and absurd values — a 1.5 kg car body, a 1e-308 N/m
    /// centre bowl, a 1e308 kg·m² inertia that would overflow the static solution — not
    /// unusual wagons. Models built in code (tests, studies) are checked by
    /// [`Self::validate`] only.
    pub fn validate_physical(&self, file: &str) -> Result<(), InputError> {
        let c = Check::new(file);
        // Earth's surface gravity is 9.78 m/s² at the equator to 9.83 m/s² at the poles.
        c.physical(
            "gravity_m_s2",
            self.gravity_m_s2,
            9.7,
            9.9,
            "gravity on Earth",
        )?;
        let g = &self.geometry;
        let metres = |key: &str, v: f64, lo: f64, hi: f64, what: &str| {
            c.physical(&format!("geometry.{key}"), v, lo, hi, what)
        };
        // Bogie centres 3 m (short ore cars) to 30 m (long flat cars) apart.
        metres(
            "bogie_centre_semi_distance_m",
            g.bogie_centre_semi_distance_m,
            1.5,
            15.0,
            "half the bogie-centre distance of a freight wagon, m",
        )?;
        // Gauges from 0.6 m to 1.68 m: sideframes and contact points within ±1.5 m.
        metres(
            "suspension_semi_lateral_distance_m",
            g.suspension_semi_lateral_distance_m,
            0.2,
            1.5,
            "half the lateral distance of the suspensions, m",
        )?;
        // Three-piece bogie wheelbases are 1.5–2.1 m.
        metres(
            "semi_wheelbase_m",
            g.semi_wheelbase_m,
            0.4,
            1.5,
            "half a bogie wheelbase, m",
        )?;
        metres(
            "half_contact_distance_m",
            g.half_contact_distance_m,
            0.3,
            1.0,
            "half the contact-point distance for gauges 0.6–1.68 m, m",
        )?;
        // Masses: car body from an empty short car to a loaded heavy-haul car; bolsters and
        // sideframes are castings of a few hundred kg; a wheelset is 0.5–2.5 t.
        for (name, b, lo, hi) in [
            ("car_body", &self.car_body, 1e3, 2e5),
            ("bolster", &self.bolster, 30.0, 3e3),
            ("sideframe", &self.sideframe, 30.0, 3e3),
            ("wheelset", &self.wheelset, 200.0, 5e3),
        ] {
            c.physical(
                &format!("{name}.mass_kg"),
                b.mass_kg,
                lo,
                hi,
                "mass of that body, kg",
            )?;
            // An inertia is m·r² with the radius of gyration r between 1 cm and 30 m (the
            // longest wagon body).
            for (axis, i) in [
                ("roll", b.roll_inertia_kg_m2),
                ("pitch", b.pitch_inertia_kg_m2),
                ("yaw", b.yaw_inertia_kg_m2),
            ] {
                let m = b.mass_kg;
                c.physical(
                    &format!("{name}.{axis}_inertia_kg_m2"),
                    i,
                    m * 1e-4,
                    m * 900.0,
                    "mass × radius of gyration² with the radius from 0.01 m to 30 m, kg·m²",
                )?;
            }
            c.physical(
                &format!("{name}.cg_height_m"),
                b.cg_height_m,
                0.1,
                5.0,
                "height above the rail within the loading gauge, m",
            )?;
        }
        let stiffness = |key: &str, v: f64, lo: f64, hi: f64| {
            c.physical(key, v, lo, hi, "stiffness of that connection, N/m")
        };
        let height = |key: &str, v: f64| c.physical(key, v, 0.05, 3.0, "height above the rail, m");
        let mu = |key: &str, v: f64| {
            c.physical(
                key,
                v,
                0.0,
                1.0,
                "dry friction coefficient of steel or lined faces",
            )
        };
        // ε of 001 eq. 3 is 5–7 mm/s; 10 µm/s … 0.1 m/s keeps it a regularisation.
        let eps = |key: &str, v: f64| {
            c.physical(key, v, 1e-5, 0.1, "friction regularisation velocity, m/s")
        };
        let cb = &self.centre_bowl;
        c.physical(
            "centre_bowl.radius_m",
            cb.radius_m,
            0.05,
            0.5,
            "centre-plate radius, m",
        )?;
        height("centre_bowl.height_m", cb.height_m)?;
        stiffness(
            "centre_bowl.vertical_stiffness_n_per_m",
            cb.vertical_stiffness_n_per_m,
            1e5,
            1e11,
        )?;
        stiffness(
            "centre_bowl.longitudinal_stiffness_n_per_m",
            cb.longitudinal_stiffness_n_per_m,
            1e4,
            1e11,
        )?;
        stiffness(
            "centre_bowl.lateral_stiffness_n_per_m",
            cb.lateral_stiffness_n_per_m,
            1e4,
            1e11,
        )?;
        mu("centre_bowl.friction_coefficient", cb.friction_coefficient)?;
        if cb.friction_law == FrictionLawName::Switched {
            return Err(c.inconsistent(
                "centre_bowl.friction_law = \"switched\" is not available: the event-driven stick/slip law covers the wedge faces only (allowed for the centre bowl: \"smoothed_coulomb\", \"sech_stick_slip\")".to_string(),
            ));
        }
        check_stick_slip_keys(
            &c,
            "centre_bowl",
            cb.friction_law,
            cb.friction_tear_loose_ratio,
            cb.friction_decay_s_per_m,
        )?;
        eps(
            "centre_bowl.friction_regularisation_m_s",
            cb.friction_regularisation_m_s,
        )?;
        let sb = &self.side_bearing;
        c.physical(
            "side_bearing.semi_lateral_distance_m",
            sb.semi_lateral_distance_m,
            0.1,
            1.5,
            "half the side-bearing distance, m",
        )?;
        height("side_bearing.height_m", sb.height_m)?;
        stiffness(
            "side_bearing.vertical_stiffness_n_per_m",
            sb.vertical_stiffness_n_per_m,
            1e3,
            1e10,
        )?;
        let cp = &self.coupler;
        c.physical(
            "coupler.semi_distance_m",
            cp.semi_distance_m,
            1.5,
            30.0,
            "half the over-coupler length, m",
        )?;
        height("coupler.height_m", cp.height_m)?;
        stiffness(
            "coupler.longitudinal_stiffness_n_per_m",
            cp.longitudinal_stiffness_n_per_m,
            1e4,
            1e10,
        )?;
        let n = &self.spring_nest;
        height("spring_nest.height_m", n.height_m)?;
        stiffness(
            "spring_nest.vertical_stiffness_n_per_m",
            n.vertical_stiffness_n_per_m,
            1e4,
            1e9,
        )?;
        stiffness(
            "spring_nest.lateral_stiffness_n_per_m",
            n.lateral_stiffness_n_per_m,
            1e4,
            1e9,
        )?;
        stiffness(
            "spring_nest.longitudinal_stiffness_n_per_m",
            n.longitudinal_stiffness_n_per_m,
            1e4,
            1e9,
        )?;
        if let Some(w) = &self.wedge {
            c.physical(
                "wedge.mass_kg",
                w.mass_kg,
                0.5,
                100.0,
                "mass of a friction wedge, kg",
            )?;
            stiffness(
                "wedge.spring_stiffness_n_per_m",
                w.spring_stiffness_n_per_m,
                1e3,
                1e8,
            )?;
            c.physical(
                "wedge.preload_n",
                w.preload_n,
                0.0,
                1e6,
                "wedge spring preload, N",
            )?;
            c.physical(
                "wedge.semi_longitudinal_distance_m",
                w.semi_longitudinal_distance_m,
                0.02,
                1.0,
                "half the distance of the two wedges of a sideframe, m",
            )?;
            height("wedge.height_m", w.height_m)?;
            mu("wedge.friction_coefficient", w.friction_coefficient)?;
            eps(
                "wedge.friction_regularisation_m_s",
                w.friction_regularisation_m_s,
            )?;
            check_stick_slip_keys(
                &c,
                "wedge",
                w.friction_law,
                w.friction_tear_loose_ratio,
                w.friction_decay_s_per_m,
            )?;
            let any_switched = w.friction_law == FrictionLawName::Switched
                || w.per_wedge
                    .iter()
                    .any(|o| o.friction_law == Some(FrictionLawName::Switched));
            if any_switched && w.face2 == Face2Friction::Saturated {
                return Err(c.inconsistent(
                    "wedge.friction_law = \"switched\" needs wedge.face2 = \"sliding\" (both faces switched, each on its own sliding speed) or \"switched\": \"saturated\" puts both faces on one law of the bolster–sideframe speed, which has no stick state".to_string(),
                ));
            }
            let switched_faces: usize = (1..=8)
                .map(|i| match (w.friction(i).is_switched(), w.face2) {
                    (true, _) => 2,
                    (false, Face2Friction::Switched) => 1,
                    (false, _) => 0,
                })
                .sum();
            if switched_faces > MAX_FACES {
                return Err(c.inconsistent(format!(
                        "wedge.friction_law = \"switched\" (with [[wedge.per_wedge]] and wedge.face2) switches {switched_faces} wedge faces; the exhaustive stick/slip \
                         search takes at most {MAX_FACES} faces (3^{MAX_FACES} patterns): switch \
                         face 2 alone (wedge.face2 = \"switched\", eight faces) or give \
                         friction_law = \"switched\" to at most four wedges in \
                         [[wedge.per_wedge]]"
                )));
            }
            if (any_switched || w.face2 == Face2Friction::Switched)
                && w.face1 == Face1Friction::Planar
            {
                return Err(c.inconsistent(
                    "wedge.face1 = \"planar\" takes a smooth friction law on both faces: with wedge.friction_law = \"switched\" or wedge.face2 = \"switched\" the stick constraint would be one-directional while the face slides in two; use wedge.face1 = \"vertical\" or a smooth law (smoothed_coulomb, sech_stick_slip)".to_string(),
                ));
            }
            for o in &w.per_wedge {
                check_stick_slip_keys(
                    &c,
                    "wedge.per_wedge",
                    o.friction_law.unwrap_or(w.friction_law),
                    o.friction_tear_loose_ratio,
                    o.friction_decay_s_per_m,
                )?;
                if let Some(v) = o.friction_coefficient {
                    mu("wedge.per_wedge.friction_coefficient", v)?;
                }
                if let Some(v) = o.friction_regularisation_m_s {
                    eps("wedge.per_wedge.friction_regularisation_m_s", v)?;
                }
            }
        }
        if let Some(d) = &self.viscous_damper {
            let damping = |key: &str, v: f64| {
                c.physical(key, v, 0.0, 1e7, "damping of a suspension damper, N·s/m")
            };
            damping(
                "viscous_damper.vertical_damping_n_s_per_m",
                d.vertical_damping_n_s_per_m,
            )?;
            damping(
                "viscous_damper.lateral_damping_n_s_per_m",
                d.lateral_damping_n_s_per_m,
            )?;
            damping(
                "viscous_damper.longitudinal_damping_n_s_per_m",
                d.longitudinal_damping_n_s_per_m,
            )?;
        }
        let a = &self.adapter;
        c.physical(
            "adapter.seat_half_width_m",
            a.seat_half_width_m,
            0.01,
            0.5,
            "half the adapter seat width, m",
        )?;
        stiffness(
            "adapter.vertical_stiffness_n_per_m",
            a.vertical_stiffness_n_per_m,
            1e5,
            1e11,
        )?;
        stiffness(
            "adapter.longitudinal_stiffness_n_per_m",
            a.longitudinal_stiffness_n_per_m,
            1e5,
            1e11,
        )?;
        stiffness(
            "adapter.lateral_stiffness_n_per_m",
            a.lateral_stiffness_n_per_m,
            1e5,
            1e11,
        )?;
        if let Some(f) = &a.planar_friction {
            mu(
                "adapter.planar_friction.friction_coefficient",
                f.friction_coefficient,
            )?;
            eps(
                "adapter.planar_friction.friction_regularisation_m_s",
                f.friction_regularisation_m_s,
            )?;
            check_stick_slip_keys(
                &c,
                "adapter.planar_friction",
                f.friction_law,
                f.friction_tear_loose_ratio,
                f.friction_decay_s_per_m,
            )?;
            // Weak against the seat's friction: at most 1e7 N/m (an elastomer pad's order),
            // zero allowed where other elements hold the static position.
            c.physical(
                "adapter.planar_friction.centring_stiffness_n_per_m",
                f.centring_stiffness_n_per_m,
                0.0,
                1e7,
                "weak centring stiffness of the adapter on its seat, N/m",
            )?;
        }
        for (name, stop) in self.stops.kinds() {
            let Some(st) = stop else { continue };
            let key = |k: &str| format!("stops.{name}.{k}");
            // Pedestal, gib and side-bearing plays are a few mm; 50 mm would leave the bogie.
            c.physical(
                &key("clearance_m"),
                st.clearance_m,
                0.0,
                0.05,
                "clearance of a dead-band stop, m",
            )?;
            // From a rubber-faced stop to a steel contact ten times stiffer than the adapters'.
            stiffness(&key("stiffness_n_per_m"), st.stiffness_n_per_m, 1e5, 1e10)?;
            c.physical(
                &key("damping_n_s_per_m"),
                st.damping_n_s_per_m,
                0.0,
                1e6,
                "contact damping of a dead-band stop, N·s/m",
            )?;
        }
        let wr = &self.wheel_rail;
        // 001 Table 2: G = 0.87e11 N/m^1.5; wheel radii and profiles change it within 10×.
        c.physical(
            "wheel_rail.hertz_coefficient_n_per_m1_5",
            wr.hertz_coefficient_n_per_m1_5,
            1e9,
            1e13,
            "Hertz coefficient of steel wheels on steel rails, N/m^1.5",
        )?;
        c.physical(
            "wheel_rail.young_modulus_pa",
            wr.young_modulus_pa,
            5e10,
            5e11,
            "Young's modulus of wheel steel (210 GPa), Pa",
        )?;
        // Kalker's coefficients for ν = 0–0.5 and a/b from 0.1 to 10 lie within 2.5–20.
        c.physical(
            "wheel_rail.kalker_c11",
            wr.kalker_c11,
            0.1,
            30.0,
            "Kalker creep coefficient",
        )?;
        c.physical(
            "wheel_rail.kalker_c22",
            wr.kalker_c22,
            0.1,
            30.0,
            "Kalker creep coefficient",
        )?;
        // Wheel treads are coned 1:40 to 1:10 (0.025–0.1); a worn tread's equivalent
        // conicity reaches ≈ 0.5. Beyond that the small-angle contact of a cone does not hold.
        c.physical(
            "wheel_rail.tread_conicity",
            wr.tread_conicity,
            0.0,
            0.5,
            "conicity of a coned wheel tread (tan of the cone angle)",
        )?;
        match (wr.creep_law, wr.friction_coefficient) {
            (CreepSaturation::KalkerLinear, None) => {}
            (CreepSaturation::KalkerLinear, Some(_)) => {
                return Err(c.inconsistent(
                    "wheel_rail.friction_coefficient is set but wheel_rail.creep_law = \
                     \"kalker_linear\" does not saturate; choose \"shen_hedrick_elkins\", \
                     \"polach\" or \"fastsim\", or remove the coefficient",
                ));
            }
            (_, None) => {
                return Err(c.inconsistent(
                    "wheel_rail.creep_law saturates the creep force at μ·Q: give \
                     wheel_rail.friction_coefficient",
                ));
            }
            // Dry rail 0.3–0.5, wet 0.1–0.2, leaves or grease down to 0.05 (Polach 2005).
            (_, Some(mu)) => {
                c.physical(
                    "wheel_rail.friction_coefficient",
                    mu,
                    0.02,
                    1.0,
                    "wheel–rail friction coefficient",
                )?;
            }
        }
        match (wr.spin_creep, wr.kalker_c23) {
            (true, Some(c23)) => {
                // Kalker's Table E.3: 0.33 (a/b = 0.1) to 18 (a/b = 10).
                c.physical(
                    "wheel_rail.kalker_c23",
                    c23,
                    0.1,
                    30.0,
                    "Kalker spin creep coefficient",
                )?;
            }
            (true, None) => {
                return Err(c.inconsistent(
                    "wheel_rail.spin_creep = true needs Kalker's spin coefficient: give \
                     wheel_rail.kalker_c23 (1.50 for a circular patch at ν = 0.3)",
                ));
            }
            (false, Some(_)) => {
                return Err(c.inconsistent(
                    "wheel_rail.kalker_c23 is set but wheel_rail.spin_creep is off; set \
                     wheel_rail.spin_creep = true, or remove the coefficient",
                ));
            }
            (false, None) => {}
        }
        if let Some(beta) = wr.flange_angle_rad {
            // Worn or old profiles reach down to ≈ 60°, new ones 68–75° (EN 13715: 70°).
            c.physical(
                "wheel_rail.flange_angle_rad",
                beta,
                0.87,
                1.45,
                "flange angle of a wheel profile, rad (50°–83°)",
            )?;
            if wr.friction_coefficient.is_none() {
                return Err(c.inconsistent(
                    "wheel_rail.flange_angle_rad: Nadal's limit needs the flange friction; give \
                     wheel_rail.friction_coefficient (and a saturating wheel_rail.creep_law)",
                ));
            }
        }
        Ok(())
    }

    /// A case's `wedge.friction_coefficient` (key `key` of file `file`) checked against this
    /// wagon's wedges: the same physical range and self-locking rule as the wagon's own μ, but
    /// the error names the case file that set it.
    pub fn check_case_wedge_friction(
        &self,
        file: &str,
        key: &str,
        mu: f64,
    ) -> Result<(), InputError> {
        let c = Check::new(file);
        let w = self.wedge.as_ref().ok_or_else(|| {
            c.inconsistent(format!(
                "{key} is set, but the wagon has no friction wedges (suspension.damper = \"viscous\")"
            ))
        })?;
        c.physical(
            key,
            mu,
            0.0,
            1.0,
            "dry friction coefficient of steel or lined faces",
        )?;
        for index in 1..=8 {
            let peak = w.friction(index).law.peak_ratio();
            not_self_locking(&c, w.angle_rad, mu, peak, key)?;
        }
        Ok(())
    }

    /// Range checks on every value; relations between values (wedge not self-locking, bodies
    /// stacked in the right order).
    pub fn validate(&self, file: &str) -> Result<(), InputError> {
        let c = Check::new(file);
        c.positive("gravity_m_s2", self.gravity_m_s2)?;
        let g = &self.geometry;
        c.positive(
            "geometry.bogie_centre_semi_distance_m",
            g.bogie_centre_semi_distance_m,
        )?;
        c.positive(
            "geometry.suspension_semi_lateral_distance_m",
            g.suspension_semi_lateral_distance_m,
        )?;
        c.positive("geometry.semi_wheelbase_m", g.semi_wheelbase_m)?;
        c.positive(
            "geometry.half_contact_distance_m",
            g.half_contact_distance_m,
        )?;
        if g.semi_wheelbase_m >= g.bogie_centre_semi_distance_m {
            return Err(c.inconsistent(
                "geometry.semi_wheelbase_m must be smaller than geometry.bogie_centre_semi_distance_m (the bogies would overlap)",
            ));
        }
        for (name, b) in [
            ("car_body", &self.car_body),
            ("bolster", &self.bolster),
            ("sideframe", &self.sideframe),
            ("wheelset", &self.wheelset),
        ] {
            c.positive(&format!("{name}.mass_kg"), b.mass_kg)?;
            c.positive(&format!("{name}.roll_inertia_kg_m2"), b.roll_inertia_kg_m2)?;
            c.positive(
                &format!("{name}.pitch_inertia_kg_m2"),
                b.pitch_inertia_kg_m2,
            )?;
            c.positive(&format!("{name}.yaw_inertia_kg_m2"), b.yaw_inertia_kg_m2)?;
            c.positive(&format!("{name}.cg_height_m"), b.cg_height_m)?;
        }
        let cb = &self.centre_bowl;
        c.positive("centre_bowl.radius_m", cb.radius_m)?;
        c.positive("centre_bowl.height_m", cb.height_m)?;
        c.positive(
            "centre_bowl.vertical_stiffness_n_per_m",
            cb.vertical_stiffness_n_per_m,
        )?;
        c.positive(
            "centre_bowl.longitudinal_stiffness_n_per_m",
            cb.longitudinal_stiffness_n_per_m,
        )?;
        c.positive(
            "centre_bowl.lateral_stiffness_n_per_m",
            cb.lateral_stiffness_n_per_m,
        )?;
        c.non_negative("centre_bowl.friction_coefficient", cb.friction_coefficient)?;
        c.positive(
            "centre_bowl.friction_regularisation_m_s",
            cb.friction_regularisation_m_s,
        )?;
        let sb = &self.side_bearing;
        c.positive(
            "side_bearing.semi_lateral_distance_m",
            sb.semi_lateral_distance_m,
        )?;
        c.positive("side_bearing.height_m", sb.height_m)?;
        c.positive(
            "side_bearing.vertical_stiffness_n_per_m",
            sb.vertical_stiffness_n_per_m,
        )?;
        let cp = &self.coupler;
        c.positive("coupler.semi_distance_m", cp.semi_distance_m)?;
        c.positive("coupler.height_m", cp.height_m)?;
        c.positive(
            "coupler.longitudinal_stiffness_n_per_m",
            cp.longitudinal_stiffness_n_per_m,
        )?;
        let n = &self.spring_nest;
        c.positive("spring_nest.height_m", n.height_m)?;
        c.positive(
            "spring_nest.vertical_stiffness_n_per_m",
            n.vertical_stiffness_n_per_m,
        )?;
        c.positive(
            "spring_nest.lateral_stiffness_n_per_m",
            n.lateral_stiffness_n_per_m,
        )?;
        c.positive(
            "spring_nest.longitudinal_stiffness_n_per_m",
            n.longitudinal_stiffness_n_per_m,
        )?;
        match self.suspension.damper {
            DamperKind::FrictionWedge => {
                let w = self.wedge.as_ref().ok_or_else(|| InputError::Missing {
                    file: file.to_string(),
                    key: "wedge".into(),
                    expected: "a [wedge] table, because suspension.damper = \"friction_wedge\""
                        .into(),
                })?;
                validate_wedge(&c, w)?;
            }
            DamperKind::Viscous => {
                let d = self
                    .viscous_damper
                    .as_ref()
                    .ok_or_else(|| InputError::Missing {
                        file: file.to_string(),
                        key: "viscous_damper".into(),
                        expected:
                            "a [viscous_damper] table, because suspension.damper = \"viscous\""
                                .into(),
                    })?;
                c.non_negative(
                    "viscous_damper.vertical_damping_n_s_per_m",
                    d.vertical_damping_n_s_per_m,
                )?;
                c.non_negative(
                    "viscous_damper.lateral_damping_n_s_per_m",
                    d.lateral_damping_n_s_per_m,
                )?;
                c.non_negative(
                    "viscous_damper.longitudinal_damping_n_s_per_m",
                    d.longitudinal_damping_n_s_per_m,
                )?;
            }
        }
        let a = &self.adapter;
        c.positive("adapter.seat_half_width_m", a.seat_half_width_m)?;
        c.positive(
            "adapter.vertical_stiffness_n_per_m",
            a.vertical_stiffness_n_per_m,
        )?;
        c.positive(
            "adapter.longitudinal_stiffness_n_per_m",
            a.longitudinal_stiffness_n_per_m,
        )?;
        c.positive(
            "adapter.lateral_stiffness_n_per_m",
            a.lateral_stiffness_n_per_m,
        )?;
        validate_adapter_friction(&c, a, self.wedge.as_ref(), &self.stops)?;
        for (name, stop) in self.stops.kinds() {
            let Some(st) = stop else { continue };
            c.non_negative(&format!("stops.{name}.clearance_m"), st.clearance_m)?;
            c.positive(
                &format!("stops.{name}.stiffness_n_per_m"),
                st.stiffness_n_per_m,
            )?;
            c.non_negative(
                &format!("stops.{name}.damping_n_s_per_m"),
                st.damping_n_s_per_m,
            )?;
        }
        let wr = &self.wheel_rail;
        c.positive(
            "wheel_rail.hertz_coefficient_n_per_m1_5",
            wr.hertz_coefficient_n_per_m1_5,
        )?;
        c.positive("wheel_rail.young_modulus_pa", wr.young_modulus_pa)?;
        c.open("wheel_rail.poisson_ratio", wr.poisson_ratio, 0.0, 0.5)?;
        c.positive("wheel_rail.kalker_c11", wr.kalker_c11)?;
        c.positive("wheel_rail.kalker_c22", wr.kalker_c22)?;
        validate_profiles(self, &c)
    }
}

/// The wheel profiles `wheel_rail.wheel_profile` accepts (as `wagontrack profile` names them).
pub const WHEEL_PROFILES: [&str; 1] = ["s1002"];
/// The rail profiles `wheel_rail.rail_profile` accepts.
pub const RAIL_PROFILES: [&str; 1] = ["uic60"];
/// The rail inclinations 1:N `wheel_rail.rail_inclination_1_in` accepts (0: upright): the two
/// of European track (1:40 UIC/DB, 1:20 in several networks and EN 15302's examples).
pub const RAIL_INCLINATIONS_1_IN: [f64; 3] = [0.0, 20.0, 40.0];
/// The profile keys' checks (module doc): both profiles or neither; names from the lists;
/// with the profiles the inclination, the gauge and the back-to-back spacing given and in
/// range, no cone and no dead-band flange.
fn validate_profiles(p: &WagonParams, c: &Check) -> Result<(), InputError> {
    let wr = &p.wheel_rail;
    let (wheel, rail) = match (&wr.wheel_profile, &wr.rail_profile) {
        (Some(w), Some(r)) => (w, r),
        (None, None) => {
            let stray = [
                ("rail_inclination_1_in", wr.rail_inclination_1_in.is_some()),
                ("track_gauge_m", wr.track_gauge_m.is_some()),
                ("flange_back_spacing_m", wr.flange_back_spacing_m.is_some()),
            ];
            return match stray.iter().find(|s| s.1) {
                Some((key, _)) => Err(c.inconsistent(format!(
                    "wheel_rail.{key} is given without wheel_rail.wheel_profile and \
                     wheel_rail.rail_profile: it belongs to a profile pair; remove it or name \
                     the profiles"
                ))),
                None => Ok(()),
            };
        }
        (Some(_), None) | (None, Some(_)) => {
            let (given, missing) = if wr.wheel_profile.is_some() {
                ("wheel_profile", "rail_profile")
            } else {
                ("rail_profile", "wheel_profile")
            };
            return Err(InputError::Missing {
                file: c.file.to_string(),
                key: format!("wheel_rail.{missing}"),
                expected: format!(
                    "wheel_rail.{given} is given: the contact needs both profiles (wheel one of \
                     {WHEEL_PROFILES:?}, rail one of {RAIL_PROFILES:?})"
                ),
            });
        }
    };
    let choice = |key: &str, value: &str, allowed: &[&str]| {
        if allowed.iter().any(|a| a.eq_ignore_ascii_case(value.trim())) {
            Ok(())
        } else {
            Err(InputError::OutOfRange {
                file: c.file.to_string(),
                key: format!("wheel_rail.{key}"),
                value: format!("{value:?}"),
                allowed: format!("one of {allowed:?}"),
            })
        }
    };
    choice("wheel_profile", wheel, &WHEEL_PROFILES)?;
    choice("rail_profile", rail, &RAIL_PROFILES)?;
    let required = |key: &str, value: Option<f64>, what: &str| {
        value.ok_or_else(|| InputError::Missing {
            file: c.file.to_string(),
            key: format!("wheel_rail.{key}"),
            expected: format!("{what} (the profiles are given)"),
        })
    };
    let n = required(
        "rail_inclination_1_in",
        wr.rail_inclination_1_in,
        "the rail inclination 1:N, N one of 0 (upright), 20, 40",
    )?;
    if !RAIL_INCLINATIONS_1_IN.contains(&n) {
        return Err(InputError::OutOfRange {
            file: c.file.to_string(),
            key: "wheel_rail.rail_inclination_1_in".into(),
            value: crate::input::short_number(n),
            allowed: "one of 0 (upright), 20 (1:20), 40 (1:40)".into(),
        });
    }
    let gauge = required(
        "track_gauge_m",
        wr.track_gauge_m,
        "the track gauge, m (1.435 standard gauge)",
    )?;
    // Metre gauge (1.000 m) to Iberian broad gauge (1.668 m): where S1002 and UIC60 run.
    c.physical(
        "wheel_rail.track_gauge_m",
        gauge,
        0.95,
        1.7,
        "track gauge, m",
    )?;
    let back = required(
        "flange_back_spacing_m",
        wr.flange_back_spacing_m,
        "the back-to-back spacing of the wheels, m (1.360 on standard gauge)",
    )?;
    // The back-to-back spacing is 60–80 mm less than the gauge on every gauge (1.360 m on
    // 1.435 m, EN 13715's flange thickness 32.5 mm plus the flangeway clearance).
    c.physical(
        "wheel_rail.flange_back_spacing_m",
        back,
        gauge - 0.1,
        gauge - 0.04,
        "back-to-back spacing 40–100 mm less than wheel_rail.track_gauge_m, m",
    )?;
    if wr.tread_conicity != 0.0 {
        return Err(c.inconsistent(format!(
            "wheel_rail.tread_conicity = {} and the profiles (wheel_rail.wheel_profile, \
             wheel_rail.rail_profile) are both given: a cone and real profiles exclude each \
             other; set tread_conicity = 0 or remove the profiles",
            wr.tread_conicity
        )));
    }
    if p.stops.flange.as_ref().is_some_and(|f| f.active) {
        return Err(c.inconsistent(
            "the profiles (wheel_rail.wheel_profile, wheel_rail.rail_profile) and an active \
             [stops.flange]: the profiles' contact geometry has its own flange, a dead-band \
             flange would count it twice; set stops.flange.active = false",
        ));
    }
    Ok(())
}

/// The adapter slide pair's keys: `[adapter.planar_friction]` present when
/// `longitudinal_lateral = "planar_friction"` reads it, its values in range, both adapter
/// stops active (they are the play; without them only the weak centring spring would bound
/// a sliding adapter), and not with the event-driven law (on the seat or on wedge faces: the
/// switched solve leaves the wheelsets out, which the seat friction couples to the
/// sideframes).
fn validate_adapter_friction(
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

/// Wedge checks. Besides the ranges, the wedge must not self-lock: with both faces sliding at
/// coefficient μ the normal forces of 001 eq. 2 have the denominator
/// D = sin α − 2μ cos α − μ² sin α (see `elements::wedge`), which is positive exactly when
/// α > 2·atan μ. A self-locking wedge jams and eq. 2 has no sliding solution.
fn validate_wedge(c: &Check, w: &WedgeParams) -> Result<(), InputError> {
    c.positive("wedge.mass_kg", w.mass_kg)?;
    c.positive("wedge.spring_stiffness_n_per_m", w.spring_stiffness_n_per_m)?;
    c.open(
        "wedge.angle_rad",
        w.angle_rad,
        0.0,
        std::f64::consts::FRAC_PI_2,
    )?;
    c.non_negative("wedge.preload_n", w.preload_n)?;
    c.positive(
        "wedge.semi_longitudinal_distance_m",
        w.semi_longitudinal_distance_m,
    )?;
    c.positive("wedge.height_m", w.height_m)?;
    c.non_negative("wedge.friction_coefficient", w.friction_coefficient)?;
    c.positive(
        "wedge.friction_regularisation_m_s",
        w.friction_regularisation_m_s,
    )?;
    let self_locking = |mu: f64, index: usize, key: &str| {
        not_self_locking(c, w.angle_rad, mu, w.friction(index).law.peak_ratio(), key)
    };
    for index in 1..=8 {
        if !w.per_wedge.iter().any(|o| o.index == index) {
            self_locking(w.friction_coefficient, index, "wedge.friction_coefficient")?;
        }
    }
    for o in &w.per_wedge {
        if !(1..=8).contains(&o.index) {
            return Err(InputError::OutOfRange {
                file: c.file.to_string(),
                key: "wedge.per_wedge.index".into(),
                value: o.index.to_string(),
                allowed: "1..=8 (4·(bogie−1) + k)".into(),
            });
        }
        if let Some(mu) = o.friction_coefficient {
            c.non_negative("wedge.per_wedge.friction_coefficient", mu)?;
        }
        self_locking(
            w.friction(o.index).coefficient,
            o.index,
            "wedge.per_wedge.friction_coefficient",
        )?;
        if let Some(eps) = o.friction_regularisation_m_s {
            c.positive("wedge.per_wedge.friction_regularisation_m_s", eps)?;
        }
    }
    Ok(())
}

/// The wedge is not self-locking at angle α with coefficient μ on both faces, for a law that
/// reaches μ·`peak_ratio` at break-out (B/A for the sech law): α > 2·atan(μ·peak_ratio) (see
/// [`validate_wedge`]).
fn not_self_locking(
    c: &Check,
    angle_rad: f64,
    mu: f64,
    peak_ratio: f64,
    key: &str,
) -> Result<(), InputError> {
    let peak = mu * peak_ratio;
    if angle_rad > 2.0 * peak.atan() {
        return Ok(());
    }
    let law = if peak_ratio == 1.0 {
        String::new()
    } else {
        format!(" (tear-loose μ_s = {peak_ratio}·μ = {peak})")
    };
    Err(c.inconsistent(format!(
        "{key} = {mu}{law} makes the wedge self-locking at wedge.angle_rad = {angle_rad}: need angle > 2·atan(μ_s) = {:.4} rad",
        2.0 * peak.atan()
    )))
}
