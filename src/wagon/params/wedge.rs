//! The friction wedges' inputs (001 eqs. 1–3, Table 2; 000 §2 for the sech, planar and
//! switched laws) and their checks.

use super::WagonParams;
use super::friction_keys::friction_law;
use crate::error::InputError;
use crate::input::Check;
use crate::wagon::friction::{Friction, FrictionLawName};
use serde::Deserialize;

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

impl WagonParams {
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
}

/// Wedge checks. Besides the ranges, the wedge must not self-lock: with both faces sliding at
/// coefficient μ the normal forces of 001 eq. 2 have the denominator
/// D = sin α − 2μ cos α − μ² sin α (see `elements::wedge`), which is positive exactly when
/// α > 2·atan μ. A self-locking wedge jams and eq. 2 has no sliding solution.
pub(super) fn validate_wedge(c: &Check, w: &WedgeParams) -> Result<(), InputError> {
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
pub(super) fn not_self_locking(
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
