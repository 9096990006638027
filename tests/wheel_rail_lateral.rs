//! The wagon's lateral wheel–rail terms on rigid rails, against closed forms: Klingel's
//! kinematic oscillation of coned wheelsets, the flange stop holding a steady lateral force,
//! and the saturated creep force of a skidding wheelset.
//!
//! Klingel's kinematic oscillation of a coned wheelset (Klingel 1883; Wickens 2003, §2.2): a
//! wheelset with treads of conicity λ, nominal rolling radius r0 and half contact distance e0,
//! rolling without slip on straight rigid rails, moves laterally as a sine of wavelength
//! L = 2π·√(r0·e0/λ). Checked on the 001 wagon on rigid rails with `wheel_rail.tread_conicity`
//! and its wheelsets freed from their sideframes in the horizontal plane (adapter
//! longitudinal and lateral stiffness 1 N/m, against creep coefficients ≈ 1e7 N): each
//! wheelset then carries only its creep forces, as Klingel's free wheelset does.
//!
//! Klingel's form leaves out the wheelset's roll. On coned treads the wheelset rolls by
//! φ = λy/e0 as it shifts, and the roll rate moves the wheel's material point at the contact,
//! r0 below the axle, laterally by r0·φ̇. The two no-slip conditions are then
//! ẏ + r0·φ̇ = V·ψ (lateral) and e0·ψ̇ = −V·λ·y/r0 (longitudinal, the radii r0 ± λy), so
//! ÿ·(1 + r0λ/e0) = −V²·λ·y/(r0·e0) and L = 2π·√(r0·(e0 + r0·λ)/λ): 1.8 % longer than
//! Klingel's on the 001 wheelset at λ = 0.05 (r0λ/(2e0)). The model keeps the roll, so the
//! test compares with this form and reports Klingel's beside it.

use std::path::Path;
use wagontrack::wagon::layout::{self, N_DOF};
use wagontrack::wagon::params::CreepSaturation;
use wagontrack::wagon::rigid_rail::RigidRailRun;
use wagontrack::wagon::{ElementForces, Wagon, WagonParams};

const WAGON: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/sun_cole_2006_wagon.toml");

/// The 001 wagon's parameters with coned treads and free wheelsets (module doc).
fn free_wheelset_params(conicity: f64) -> WagonParams {
    let mut p = WagonParams::load(Path::new(WAGON)).unwrap();
    p.wheel_rail.tread_conicity = conicity;
    p.adapter.longitudinal_stiffness_n_per_m = 1.0;
    p.adapter.lateral_stiffness_n_per_m = 1.0;
    p
}

/// The 001 wagon with coned treads and free wheelsets (module doc).
fn free_wheelset_wagon(conicity: f64) -> Wagon {
    Wagon::new(&free_wheelset_params(conicity)).unwrap()
}

/// The lateral displacement history of wheelset 1 (m) at `speed_m_s` from a 2 mm lateral
/// offset of every wheelset, sampled every step of `dt_s` for `duration_s`.
fn lateral_history(wagon: &Wagon, speed_m_s: f64, dt_s: f64, duration_s: f64) -> Vec<f64> {
    let st = wagon.static_on_rigid_rails().unwrap();
    let mut run = RigidRailRun::from_static(wagon, &st, dt_s, speed_m_s);
    for n in 0..4 {
        run.x[6 * layout::wheelset(n) + 1] = 2e-3;
    }
    let lateral = 6 * layout::wheelset(0) + 1;
    let steps = (duration_s / dt_s).round() as usize;
    let mut y = Vec::with_capacity(steps);
    for _ in 0..steps {
        run.step(&mut |_, _: &mut [f64; N_DOF]| {}, None).unwrap();
        y.push(run.x[lateral]);
    }
    y
}

/// Mean distance between successive downward zero crossings (linear interpolation between
/// samples), skipping the first: the wavelength travelled at `speed_m_s`, m.
fn wavelength_m(y: &[f64], dt_s: f64, speed_m_s: f64) -> f64 {
    let crossings: Vec<f64> = y
        .windows(2)
        .enumerate()
        .filter(|(_, w)| w[0] > 0.0 && w[1] <= 0.0)
        .map(|(i, w)| (i as f64 + w[0] / (w[0] - w[1])) * dt_s)
        .collect();
    assert!(crossings.len() >= 3, "{} crossings", crossings.len());
    let periods = &crossings[1..];
    speed_m_s * (periods[periods.len() - 1] - periods[0]) / (periods.len() - 1) as f64
}

#[test]
fn a_free_coned_wheelset_oscillates_with_klingels_wavelength() {
    klingel_wavelength(CreepSaturation::KalkerLinear);
}

/// The kinematic wavelength does not depend on the creep law while the creep holds the
/// wheelsets to rolling without slip: FASTSIM (μ = 0.3) at the 2 mm amplitude's creepages
/// (|β| ≈ 0.05–0.1, a few per cent below linear) keeps it, with the same bounds.
#[test]
fn a_free_coned_wheelset_keeps_klingels_wavelength_under_fastsim() {
    klingel_wavelength(CreepSaturation::Fastsim);
}

fn klingel_wavelength(law: CreepSaturation) {
    let conicity = 0.05;
    let mut p = free_wheelset_params(conicity);
    if law != CreepSaturation::KalkerLinear {
        p.wheel_rail.creep_law = law;
        p.wheel_rail.friction_coefficient = Some(0.3);
    }
    let wagon = Wagon::new(&p).unwrap();
    let r0 = wagon.params.wheelset.cg_height_m;
    let e0 = wagon.params.geometry.half_contact_distance_m;
    let klingel = 2.0 * std::f64::consts::PI * (r0 * e0 / conicity).sqrt();
    let with_roll = 2.0 * std::f64::consts::PI * (r0 * (e0 + r0 * conicity) / conicity).sqrt();
    let dt = 2e-4;
    let mut deviations = Vec::new();
    for speed in [5.0, 10.0] {
        let y = lateral_history(&wagon, speed, dt, 3.5 * klingel / speed);
        let l = wavelength_m(&y, dt, speed);
        let deviation = l / with_roll - 1.0;
        eprintln!(
            "{law:?}, V = {speed} m/s: wavelength {l:.4} m; kinematic with roll {with_roll:.4} m \
             ({:+.4} %), Klingel {klingel:.4} m ({:+.3} %); amplitude {:.2} mm at the end",
            100.0 * deviation,
            100.0 * (l / klingel - 1.0),
            1e3 * y[y.len() - 1].abs()
        );
        deviations.push(deviation);
    }
    // The kinematic wavelength neglects the wheelset's inertia, whose forces m·ω²·y and
    // I·ω²·ψ against the creep forces f·ω·y/V are of relative size m·V·ω/f ≈ 1e-3 at
    // 5 m/s (ω = 2πV/L), growing with V: 0.1 % bounds it at 5 m/s (18 times less than the
    // roll term, so the test tells the two forms apart), and the deviation must grow as the
    // speed doubles (it comes from the inertia, not from the measurement).
    assert!(deviations[0].abs() < 1e-3, "deviation {:.5}", deviations[0]);
    assert!(deviations[1].abs() > deviations[0].abs());
}

#[test]
fn a_cylindrical_wheelset_does_not_steer_back() {
    // 001's wheel (conicity 0): the rolling radii do not depend on the shift, no creepage
    // steers the wheelset, and the 2 mm offset stays within 2 % of itself over the distance
    // a coned wheelset of λ = 0.05 needs for a whole wavelength (13.7 m at 5 m/s).
    let wagon = free_wheelset_wagon(0.0);
    let y = lateral_history(&wagon, 5.0, 2e-4, 2.75);
    let drift = y.iter().map(|&v| (v - 2e-3).abs()).fold(0.0, f64::max);
    assert!(drift < 0.02 * 2e-3, "drift {drift:e} m");
}

#[test]
fn the_flange_holds_a_steady_lateral_force_beyond_the_flangeway_clearance() {
    // A free wheelset (as above, cylindrical treads) at 10 m/s pushed sideways by a steady
    // 20 kN: the creep forces give way (they only resist a lateral velocity), so it drifts
    // until its flange meets the rail and stands where the flange spring carries the force:
    // y = c + F/k and a flange force of −F, the dead-band stop's closed form at rest.
    let mut p = WagonParams::load(Path::new(WAGON)).unwrap();
    p.adapter.longitudinal_stiffness_n_per_m = 1.0;
    p.adapter.lateral_stiffness_n_per_m = 1.0;
    let flange = p.stops.flange.as_mut().unwrap();
    flange.active = true;
    let (c, k) = (flange.clearance_m, flange.stiffness_n_per_m);
    let wagon = Wagon::new(&p).unwrap();
    let st = wagon.static_on_rigid_rails().unwrap();
    let mut run = RigidRailRun::from_static(&wagon, &st, 2e-4, 10.0);
    let lateral = 6 * layout::wheelset(0) + 1;
    let push_n = 20e3;
    for _ in 0..(3.0 / 2e-4) as usize {
        run.step(&mut |_, q: &mut [f64; N_DOF]| q[lateral] += push_n, None)
            .unwrap();
    }
    let mut rec = ElementForces::default();
    let mut q = [0.0; N_DOF];
    wagon.forces(
        &run.x,
        &run.v,
        &run.a,
        &run.wheel_loads_n,
        10.0,
        &mut q,
        Some(&mut rec),
    );
    let y = run.x[lateral];
    eprintln!(
        "flange: y = {:.4} mm (closed form {:.4}), force {:.1} N, |ẏ| {:.2e} m/s",
        1e3 * y,
        1e3 * (c + push_n / k),
        rec.flange_n[0],
        run.v[lateral].abs()
    );
    // 0.5 % of the spring's 1.33 mm share: at 3 s the wheelset still settles (|ẏ| ≈ 1e-3 m/s,
    // its yaw following through the creep), so the dashpot carries d·ẏ ≈ 40 N, 0.2 % of F.
    assert!((y - (c + push_n / k)).abs() < 0.005 * push_n / k, "y = {y}");
    assert!((rec.flange_n[0] + push_n).abs() < 0.005 * push_n);
}

#[test]
fn a_saturating_creep_law_holds_a_skidding_wheelset_at_mu_q() {
    // A wheelset sliding sideways at 0.5 m/s under a wagon at 10 m/s: lateral creepage 0.05,
    // a linear force f22·0.05 ≈ 25 times μQ (β ≈ 25). The Shen–Hedrick–Elkins law is exactly
    // μQ beyond β = 3; Polach's (2/π)(ε/(1 + ε²) + atan ε), ε = πβ/4, falls short of 1 by
    // (8/(3π))·ε⁻³ ≈ 1e-4 here; FASTSIM slides over the whole contact beyond β ≈ 3.4
    // (tests/contact_fastsim_table.rs), so it is μQ to rounding; Kalker's linear law would
    // give 25·μQ.
    for (law, lower) in [
        (CreepSaturation::ShenHedrickElkins, 1.0),
        (CreepSaturation::Polach, 0.999),
        (CreepSaturation::Fastsim, 1.0 - 1e-12),
    ] {
        let mut p = WagonParams::load(Path::new(WAGON)).unwrap();
        p.wheel_rail.creep_law = law;
        p.wheel_rail.friction_coefficient = Some(0.3);
        let wagon = Wagon::new(&p).unwrap();
        let st = wagon.static_on_rigid_rails().unwrap();
        let mut v = [0.0; N_DOF];
        v[6 * layout::wheelset(0) + 1] = 0.5;
        let mut rec = ElementForces::default();
        let mut q = [0.0; N_DOF];
        let a = [0.0; N_DOF];
        wagon.forces(
            &st.x,
            &v,
            &a,
            &st.wheel_loads_n,
            10.0,
            &mut q,
            Some(&mut rec),
        );
        for w in 0..2 {
            let [fx, fy] = rec.tangential_contact_n[w];
            let ratio = fx.hypot(fy) / (0.3 * st.wheel_loads_n[w]);
            eprintln!("{law:?}: wheel {w}: |F|/(μQ) = {ratio:.5}, F_y = {fy:.0} N");
            assert!(ratio <= 1.0 + 1e-12 && ratio >= lower, "{law:?}: {ratio}");
            assert!(fy < 0.0, "the force opposes the slide");
        }
    }
}
