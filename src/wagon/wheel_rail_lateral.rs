//! The lateral wheel–rail forces of the wagon's eight wheels as railway dynamics reports them
//! (issue #16, item 6): the lateral force Y of each wheel on its rail, Nadal's derailment
//! quotient Y/Q and the flange contact flag, from one force evaluation ([`ElementForces`]).
//!
//! Y is the whole lateral force of the contact: the creep force
//! ([`crate::wagon::elements::tangential_contact`]), the coned tread's normal-load component
//! λ·Q, and, on the wheel whose flange is against its rail, the flange force
//! ([`crate::wagon::elements::dead_band_stop`], `flange`). Sign: the force on the rail,
//! positive towards that rail's field side (outwards, away from the track centre line) — the
//! convention of the derailment criteria, in which a flange pressing its rail outwards gives
//! Y > 0. Q is the wheel's vertical load (the Hertz normal force of 001 eq. 6, vertical on the
//! knife-edge rails of this model).
//!
//! Y/Q is the quotient of Nadal's flange-climb criterion (Nadal 1908, *Locomotives à vapeur*,
//! Paris; EN 14363:2016 §7.6 and its limit (Y/Q)_lim = 0.8). Nadal's limit
//! (tan β − μ)/(1 + μ·tan β) — the quotient at which the flange, at angle β with friction μ,
//! starts to climb — is evaluated when the wagon file gives the flange angle
//! (`wheel_rail.flange_angle_rad`, [`nadal_limit`]); EN 14363 assesses a 2 m sliding mean,
//! where these are instantaneous values.

use crate::wagon::ElementForces;
use crate::wagon::layout::{self, N_WHEELS};
use crate::wagon::params::{CreepSaturation, WagonParams};

/// The lateral force of each wheel's contact on the wheel, N (y left): the tangential force
/// (creep and the coned tread's normal-load component) and, on the wheel that carries it, the
/// flange force. A flange force pushing the wheelset right (< 0) acts on the left wheel's
/// flange (even index), one pushing it left on the right wheel's.
pub fn wheel_lateral_force_n(e: &ElementForces) -> [f64; N_WHEELS] {
    std::array::from_fn(|i| {
        let flange = e.flange_n[i / 2];
        let on_this_wheel = if i % 2 == 0 {
            flange < 0.0
        } else {
            flange > 0.0
        };
        let creep_n = e.tangential_contact_n[i][1];
        if on_this_wheel {
            creep_n + flange
        } else {
            creep_n
        }
    })
}

/// Y of each wheel, N: the lateral force on its rail, + towards the rail's field side
/// (module doc).
pub fn lateral_force_on_rail_n(e: &ElementForces) -> [f64; N_WHEELS] {
    let on_wheel = wheel_lateral_force_n(e);
    std::array::from_fn(|i| -layout::side_sign(i % 2) * on_wheel[i])
}

/// Y/Q; NaN for a wheel off its rail (Q ≤ 0), where the quotient has no meaning.
pub fn y_over_q(y_n: f64, q_n: f64) -> f64 {
    if q_n > 0.0 { y_n / q_n } else { f64::NAN }
}

/// Whether each wheel's flange gap is closed (its wheelset past the flangeway clearance
/// towards this wheel's side, whatever the force).
pub fn flange_contact(e: &ElementForces) -> [bool; N_WHEELS] {
    std::array::from_fn(|i| {
        let side = e.flange_gap_closed[i / 2];
        if i % 2 == 0 { side > 0.0 } else { side < 0.0 }
    })
}

/// Nadal's flange-climb limit of Y/Q (Nadal 1908; EN 14363:2016 §7.6): the wheel's lateral
/// and vertical forces balanced on a flange at angle β to the horizontal with friction μ
/// against climbing, Y/Q = (tan β − μ)/(1 + μ·tan β). `None` without a flange angle in the file
/// (the friction coefficient is then required on input).
pub fn nadal_limit(p: &WagonParams) -> Option<f64> {
    let wr = &p.wheel_rail;
    let (beta, mu) = (wr.flange_angle_rad?, wr.friction_coefficient?);
    let t = beta.tan();
    Some((t - mu) / (1.0 + mu * t))
}

/// The lateral wheel–rail terms of the wagon file that are on (each off in the 001 files):
/// `wheel_rail.tread_conicity` ≠ 0, real profiles (`wheel_rail.wheel_profile`), a saturating `wheel_rail.creep_law`, spin creep, an active
/// `[stops.flange]`. Empty: the wagon runs with 001's wheel, whose lateral forces are the
/// linear creep forces of a symmetric passage (rounding noise) and are not reported.
pub fn lateral_terms(p: &WagonParams) -> Vec<String> {
    let wr = &p.wheel_rail;
    let mut on = Vec::new();
    if wr.tread_conicity != 0.0 {
        on.push(format!("wheel_rail.tread_conicity = {}", wr.tread_conicity));
    }
    if let (Some(wheel), Some(rail)) = (&wr.wheel_profile, &wr.rail_profile) {
        on.push(format!(
            "wheel_rail.wheel_profile = {wheel:?} on wheel_rail.rail_profile = {rail:?}"
        ));
    }
    let law = match wr.creep_law {
        CreepSaturation::KalkerLinear => None,
        CreepSaturation::ShenHedrickElkins => Some("shen_hedrick_elkins"),
        CreepSaturation::Polach => Some("polach"),
        CreepSaturation::Fastsim => Some("fastsim"),
    };
    if let Some(law) = law {
        on.push(format!("wheel_rail.creep_law = {law}"));
    }
    if wr.spin_creep {
        on.push("wheel_rail.spin_creep = true".into());
    }
    if p.stops.flange.as_ref().is_some_and(|f| f.active) {
        on.push("stops.flange.active = true".into());
    }
    on
}
