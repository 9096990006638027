//! FASTSIM and spin creepage in the running wagon (`wheel_rail.creep_law = "fastsim"`,
//! `wheel_rail.spin_creep`; `wagon::elements::tangential_contact`), against closed forms on
//! rigid rails: at small creepage the FASTSIM forces are Kalker's linear ones times the
//! table mesh's no-slip gain; a free coned wheelset under FASTSIM keeps Klingel's kinematic
//! wavelength; and the spin forces of a centred coned wheelset and of a yawing one are
//! −f23·φ with f23 = G·c³·C23 from Hertz's contact radius (Johnson 1985, eq. 4.22:
//! c = (3·F·R/(4E*))^{1/3}) and φ from the wheel's angular velocity about the contact normal.

use std::path::Path;
use wagontrack::contact::fastsim_table::MESH;
use wagontrack::wagon::layout::{self, N_DOF};
use wagontrack::wagon::params::CreepSaturation;
use wagontrack::wagon::{ElementForces, Wagon, WagonParams};

const WAGON: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/sun_cole_2006_wagon.toml");
const SPEED_M_S: f64 = 10.0;

fn params() -> WagonParams {
    WagonParams::load(Path::new(WAGON)).unwrap()
}

/// The tangential forces of the eight contacts at the static state on rigid rails, with the
/// generalised velocities `v`, at 10 m/s.
fn contact_forces(p: &WagonParams, v: &[f64; N_DOF]) -> [[f64; 2]; 8] {
    let wagon = Wagon::new(p).unwrap();
    let st = wagon.static_on_rigid_rails().unwrap();
    let mut rec = ElementForces::default();
    let mut q = [0.0; N_DOF];
    wagon.forces(
        &st.x,
        v,
        &[0.0; N_DOF],
        &st.wheel_loads_n,
        SPEED_M_S,
        &mut q,
        Some(&mut rec),
    );
    rec.tangential_contact_n
}

/// Creepages of 5e-6 (longitudinal) and 1e-5 (lateral) at the leading wheelset: linear forces
/// |β| ≈ 0.5 % of μQ (μ = 0.3), below the 2.65 % at which FASTSIM's first element slides at
/// 20 × 20 (the outermost strip's trailing one: ξ* ≤ (2/π)·c'/n, c' = √(1 − (1 − 1/n)²), and
/// β = (8/3)·ξ*) — FASTSIM is linear here, with its mesh's no-slip gain 1 + 1/(2n²)
/// (tests/contact_fastsim_table.rs). 5e-4 relative: the table's first cell interpolates
/// between the exact no-slip node and its neighbour at t = 1/48 (|β| = 0.043, where FASTSIM
/// is ≈ 2e-3 below linear), weighted t/h ≈ 0.12.
#[test]
fn at_small_creepage_fastsim_is_kalkers_linear_law() {
    let mut v = [0.0; N_DOF];
    v[6 * layout::wheelset(0)] = 5e-6 * SPEED_M_S;
    v[6 * layout::wheelset(0) + 1] = 1e-5 * SPEED_M_S;
    let linear = contact_forces(&params(), &v);
    let mut p = params();
    p.wheel_rail.creep_law = CreepSaturation::Fastsim;
    p.wheel_rail.friction_coefficient = Some(0.3);
    let fastsim = contact_forces(&p, &v);
    let gain = 1.0 + 1.0 / (2.0 * (MESH * MESH) as f64);
    for w in 0..2 {
        for i in 0..2 {
            let r = fastsim[w][i] / (gain * linear[w][i]);
            eprintln!("wheel {w}, component {i}: FASTSIM/(gain·linear) = {r:.6}");
            assert!(linear[w][i].abs() > 10.0, "{linear:?}");
            assert!(
                (r - 1.0).abs() < 5e-4,
                "wheel {w}: {fastsim:?} vs {linear:?}"
            );
        }
    }
}

/// Centred coned wheelset (λ = 0.05, at rest in the creepages, Kalker's linear law): each
/// wheel's spin is φ = −s·(V/r0)·sin γ/V = −s·sin γ/r0, and its lateral force gains
/// −f23·φ = s·f23·sin γ/r0 — outwards on both wheels. A wheelset yawing at ψ̇ on 001's wheel
/// (γ = 0) has φ = ψ̇/V on both wheels and gains −f23·ψ̇/V. 1e-9 relative: rounding of
/// forces of order 1e2 N beside the contact's other terms (≈ 3e3 N of normal load component).
#[test]
fn spin_forces_are_f23_times_the_spin_creepage() {
    let base = {
        let mut p = params();
        p.wheel_rail.tread_conicity = 0.05;
        p
    };
    let with_spin = |p: &WagonParams| {
        let mut p = p.clone();
        p.wheel_rail.spin_creep = true;
        p.wheel_rail.kalker_c23 = Some(1.50);
        p
    };
    let wr = &base.wheel_rail;
    let nu = wr.poisson_ratio;
    let e_star = wr.young_modulus_pa / (2.0 * (1.0 - nu * nu));
    let radius = (3.0 * wr.hertz_coefficient_n_per_m1_5 / (4.0 * e_star)).powi(2);
    let f0 = Wagon::new(&base).unwrap().total_weight_n() / 8.0;
    let c = (3.0 * f0 * radius / (4.0 * e_star)).cbrt();
    let g = wr.young_modulus_pa / (2.0 * (1.0 + nu));
    let f23 = g * c.powi(3) * 1.50;
    let r0 = base.wheelset.cg_height_m;
    let sin_g = 0.05 / (1.0f64 + 0.05 * 0.05).sqrt();
    let rest = [0.0; N_DOF];
    let (off, on) = (
        contact_forces(&base, &rest),
        contact_forces(&with_spin(&base), &rest),
    );
    for w in 0..8 {
        let s = layout::side_sign(w % 2);
        let expected = s * f23 * sin_g / r0;
        let got = on[w][1] - off[w][1];
        eprintln!("cone, wheel {w}: spin force {got:.3} N (closed form {expected:.3} N)");
        assert!(
            (got - expected).abs() < 1e-9 * expected.abs().max(3e3),
            "wheel {w}"
        );
        assert_eq!(on[w][0], off[w][0], "spin has no longitudinal linear force");
    }
    let yaw_rate = 0.02;
    let mut v = [0.0; N_DOF];
    v[6 * layout::wheelset(1) + 5] = yaw_rate;
    let (off, on) = (
        contact_forces(&params(), &v),
        contact_forces(&with_spin(&params()), &v),
    );
    for w in 2..4 {
        let expected = -f23 * yaw_rate / SPEED_M_S;
        let got = on[w][1] - off[w][1];
        eprintln!("yawing, wheel {w}: spin force {got:.4} N (closed form {expected:.4} N)");
        assert!((got - expected).abs() < 1e-9 * 3e3, "wheel {w}");
    }
}
