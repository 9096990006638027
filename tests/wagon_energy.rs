//! Free vibration with friction and damping on never gains mechanical energy, on
//! rigid rails from a displaced static state, for the wedge-damped and the viscously damped
//! wagon. Energies are measured against the static state's (the minimum of the potential
//! energy, at rest): the excess must never rise, never fall below zero, and must mostly be
//! dissipated.

use std::path::Path;
use wagontrack::wagon::layout;
use wagontrack::wagon::rigid_rail::RigidRailRun;
use wagontrack::wagon::{Wagon, WagonParams};

fn wagon(file: &str) -> Wagon {
    let path = format!("{}/data/{file}", env!("CARGO_MANIFEST_DIR"));
    Wagon::new(&WagonParams::load(Path::new(&path)).unwrap()).unwrap()
}

/// Mechanical energy of the static state at rest, J.
fn static_energy(w: &Wagon) -> f64 {
    let st = w.static_on_rigid_rails().unwrap();
    w.energy_on_rigid_rails_j(&st.x, &[0.0; layout::N_DOF])
}

/// Energy samples of a free vibration started 30 mm above static (car body) and 5 mm
/// (bolster 1), with a 2 mrad car-body roll, so bounce, pitch and roll all move; bolster 1
/// also `bolster_lateral_m` to the side.
fn free_vibration_energy(
    w: &Wagon,
    duration_s: f64,
    dt_s: f64,
    bolster_lateral_m: f64,
) -> Vec<f64> {
    let st = w.static_on_rigid_rails().unwrap();
    let mut run = RigidRailRun::from_static(w, &st, dt_s, 0.0);
    run.x[2] += 0.03;
    run.x[3] += 0.002;
    run.x[6 * layout::bolster(0) + 1] += bolster_lateral_m;
    run.x[6 * layout::bolster(0) + 2] += 0.005;
    let mut energy = vec![run.energy_j()];
    let steps = (duration_s / dt_s) as usize;
    for _ in 0..steps {
        run.step(&mut |_, _| {}, None).unwrap();
        energy.push(run.energy_j());
    }
    energy
}

/// Largest rise of energy from any sample to any later one.
fn largest_rise(e: &[f64]) -> f64 {
    let mut min_so_far = f64::INFINITY;
    let mut rise = 0.0f64;
    for &v in e {
        min_so_far = min_so_far.min(v);
        rise = rise.max(v - min_so_far);
    }
    rise
}

#[test]
fn wedge_damped_free_vibration_loses_energy() {
    assert_friction_dissipates(&wagon("sun_cole_2006_wagon.toml"), 0.0, "001 eq. 3");
}

/// A friction-damped free vibration of `w` (0.6 s, bolster 1 also `bolster_lateral_m` to the
/// side) never gains energy beyond the scheme's own error and loses most of its excess over
/// the static state. The step `shake` uses: 1e-5 s with the friction linearly implicit (3× the
/// explicit limit), so this also checks that the stabilisation does not feed energy in. The
/// discrete energy of a conservative run fluctuates by the integrator's truncation error;
/// measure it on the same wagon with friction off (no dissipation but Zhai's own numerical
/// damping) and allow that much, plus rounding on a 1e5 J total energy.
fn assert_friction_dissipates(w: &Wagon, bolster_lateral_m: f64, name: &str) {
    let dt = 1e-5;
    let e = free_vibration_energy(w, 0.6, dt, bolster_lateral_m);
    let conservative = free_vibration_energy(&w.with_friction_off(), 0.6, dt, bolster_lateral_m);
    let scheme_error = largest_rise(&conservative) + 1e-9 * e[0].abs();
    let rise = largest_rise(&e);
    println!("{name}: rise {rise} J, scheme error {scheme_error} J");
    assert!(
        rise <= scheme_error,
        "{name}: energy rose by {rise} J (scheme error {scheme_error} J)"
    );
    check_excess_above_static(&e, static_energy(w), scheme_error);
}

/// The energy stays above the static state's (by at most the scheme error below it: the
/// static state minimises the potential energy) and at least half of the initial excess over
/// it is dissipated. The initial displacements put ≈ 1.5e4 J above the static state, so a run that
/// only lost a rounding error would fail.
fn check_excess_above_static(e: &[f64], e_static: f64, scheme_error: f64) {
    let initial_excess = e[0] - e_static;
    let lowest = e.iter().cloned().fold(f64::INFINITY, f64::min) - e_static;
    assert!(
        lowest >= -scheme_error,
        "energy fell {} J below the static state's (scheme error {scheme_error} J)",
        -lowest
    );
    let end = e[e.len() - 1] - e_static;
    println!("excess over static: initial {initial_excess} J, end {end} J, lowest {lowest} J");
    assert!(
        end < 0.5 * initial_excess,
        "kept {end} J of {initial_excess} J"
    );
}

#[test]
fn viscously_damped_free_vibration_loses_energy() {
    let w = wagon("sun_cole_2006_wagon_viscous.toml");
    // No friction: the stiffest mode is ~610 Hz and Zhai's method is stable to ω·Δt = 2.
    let dt = 5e-5;
    let e = free_vibration_energy(&w, 3.0, dt, 0.0);
    let mut undamped_params = w.params.clone();
    let d = undamped_params.viscous_damper.as_mut().unwrap();
    d.vertical_damping_n_s_per_m = 0.0;
    d.lateral_damping_n_s_per_m = 0.0;
    d.longitudinal_damping_n_s_per_m = 0.0;
    let undamped = Wagon::new(&undamped_params).unwrap();
    let scheme_error =
        largest_rise(&free_vibration_energy(&undamped, 3.0, dt, 0.0)) + 1e-9 * e[0].abs();
    let rise = largest_rise(&e);
    assert!(
        rise <= scheme_error,
        "energy rose by {rise} J (scheme error {scheme_error} J)"
    );
    check_excess_above_static(&e, static_energy(&w), scheme_error);
}

/// The same free vibration with 000 §2's planar friction on the wedges' bolster faces
/// (`wedge.face1 = "planar"`, face 2 sliding on its own speed: each face's law opposes its own
/// sliding, so every face dissipates), started also 5 mm to the side (bolster 1), so that the
/// faces slide vertically and laterally at once.
#[test]
fn planar_wedge_free_vibration_loses_energy() {
    let mut p = wagon("sun_cole_2006_wagon.toml").params;
    let wedge = p.wedge.as_mut().unwrap();
    wedge.face1 = wagontrack::wagon::params::Face1Friction::Planar;
    wedge.face2 = wagontrack::wagon::params::Face2Friction::Sliding;
    assert_friction_dissipates(&Wagon::new(&p).unwrap(), 0.005, "planar face 1");
}

/// The sech stick–slip law of 000 §2 and the adapter slide pairs (000 §2, Fig. 6) in the same
/// free vibration: friction never adds energy per law (001 eq. 3, the sech law) and per
/// element (wedge faces, centre bowls, adapter seats; the switched law has its own check in
/// `tests/wagon_switched_friction.rs`). Each case is compared with itself with every friction
/// switched off (`Wagon::with_friction_off`: the scheme's own energy error on the same
/// wagon), started 5 mm to the side so that the bowls and the adapter seats slide as well.
#[test]
fn friction_never_adds_energy_per_law_and_element() {
    use wagontrack::wagon::friction::FrictionLawName;
    use wagontrack::wagon::params::AdapterSlide;
    let base = wagon("sun_cole_2006_wagon.toml").params;
    let sech = |p: &mut WagonParams| {
        let wp = p.wedge.as_mut().unwrap();
        // μ_k = 0.2: at 0.3 the tear-loose 0.36 would self-lock the wedge
        // (tests/wagon_stick_slip.rs).
        wp.friction_coefficient = 0.2;
        wp.friction_law = FrictionLawName::SechStickSlip;
        p.centre_bowl.friction_law = FrictionLawName::SechStickSlip;
    };
    let slide_pairs = |p: &mut WagonParams, law: FrictionLawName| {
        p.adapter.longitudinal_lateral = AdapterSlide::PlanarFriction;
        p.adapter.planar_friction.as_mut().unwrap().friction_law = law;
        for stop in [
            &mut p.stops.adapter_longitudinal,
            &mut p.stops.adapter_lateral,
        ] {
            stop.as_mut().unwrap().active = true;
        }
    };
    type Setup = Box<dyn Fn(&mut WagonParams)>;
    let cases: [(&str, Setup); 3] = [
        ("sech law on wedges and bowls", Box::new(sech)),
        (
            "adapter slide pairs, 001 eq. 3",
            Box::new(move |p| slide_pairs(p, FrictionLawName::SmoothedCoulomb)),
        ),
        (
            "adapter slide pairs and wedges, sech law",
            Box::new(move |p| {
                sech(p);
                slide_pairs(p, FrictionLawName::SechStickSlip)
            }),
        ),
    ];
    for (name, setup) in cases {
        let mut p = base.clone();
        setup(&mut p);
        assert_friction_dissipates(&Wagon::new(&p).unwrap(), 0.005, name);
    }
}
