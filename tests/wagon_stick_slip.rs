//! The sech stick–slip law of 000 §2 in the wagon: a shaken bolster (000 §3.1's experiment,
//! on rigid rails from static stick) breaks loose at the tear-loose level B = μ_s·N of the
//! wedge loop, not at the kinetic one, and the input keys of the law are checked.

mod common;

use std::path::Path;
use wagontrack::wagon::friction::FrictionLawName;
use wagontrack::wagon::layout::{self, N_DOF};
use wagontrack::wagon::shake::ShakeSpec;
use wagontrack::wagon::{ElementForces, Wagon, WagonParams};

const WAGON: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/sun_cole_2006_wagon.toml");

/// The 001 wagon with μ_k = 0.2 on the wedges, face 2 saturated (001 §2.1), under `law` with
/// 000's B/A = 1.2, α = 50 s/m where the law is the sech one.
fn wagon(law: FrictionLawName) -> Wagon {
    let mut p = WagonParams::load(Path::new(WAGON)).unwrap();
    let w = p.wedge.as_mut().unwrap();
    w.friction_coefficient = 0.2;
    w.friction_law = law;
    if law == FrictionLawName::SechStickSlip {
        w.friction_tear_loose_ratio = Some(1.2);
        w.friction_decay_s_per_m = Some(50.0);
    }
    Wagon::new(&p).unwrap()
}

/// Closed form of the upward-stroke friction of one bogie's four wedges at coefficient μ on
/// both faces (face 2 saturated; derived in `elements::wedge` from 001 eqs. 1–2 with zero
/// acceleration, the same closed form `tests/wagon_wedge.rs` checks the Coulomb loop
/// against): |F| = 4μP′(cot α + μ)/(1 + μ²), P′ = P0 + m_w·g. It grows with μ over the range
/// here, so the largest friction the faces can hold is this at the law's largest μ_eff.
fn up_stroke_level_n(p: &WagonParams, mu: f64) -> f64 {
    let w = p.wedge.as_ref().unwrap();
    let load = w.preload_n + w.mass_kg * p.gravity_m_s2;
    4.0 * mu * load * (1.0 / w.angle_rad.tan() + mu) / (1.0 + mu * mu)
}

/// Bolster 1 pushed up from static stick by 60 kN·sin(2π·1 Hz·t) for the first quarter cycle
/// (the up-stroke break-out is 36–42 kN): the largest total face-1 friction of its four wedges
/// over the run, N.
fn breakout_friction_n(w: &Wagon) -> f64 {
    let spec = ShakeSpec {
        body: layout::bolster(0),
        direction: 2,
        force_amplitude_n: 60e3,
        frequency_hz: 1.0,
        second_force: None,
        duration_s: 0.25,
        // Linearly implicit friction: the band slope is stiff (√2·μ_s·N/ε), the step is set
        // by resolving the break-out, ≈ 6 ms through the band at the bolster's ~1 m/s².
        dt_s: 1e-5,
        implicit_damping: true,
        output_every: 1,
    };
    let h = w.shake(&spec).unwrap();
    h.wedges
        .iter()
        .map(|f| -f[0..4].iter().map(|f| f.f1_n).sum::<f64>())
        .fold(0.0, f64::max)
}

#[test]
fn shaken_bolster_breaks_loose_at_the_tear_loose_level_not_the_kinetic_one() {
    let coulomb = wagon(FrictionLawName::SmoothedCoulomb);
    let sech = wagon(FrictionLawName::SechStickSlip);
    let p = &sech.params;
    let eps = p.wedge.as_ref().unwrap().friction_regularisation_m_s;
    let kinetic = up_stroke_level_n(p, 0.2);
    // The sech law's largest μ_eff lies between its value at V = ε, μ_k + (μ_s − μ_k)·sech(αε),
    // and μ_s = 1.2·μ_k (`friction` unit test).
    let tear_loose_low = up_stroke_level_n(p, 0.2 + 0.04 / (50.0 * eps).cosh());
    let tear_loose = up_stroke_level_n(p, 0.24);
    let (f_coulomb, f_sech) = (breakout_friction_n(&coulomb), breakout_friction_n(&sech));
    eprintln!(
        "break-out friction: Coulomb {f_coulomb:.0} N (closed form {kinetic:.0}), sech {f_sech:.0} N \
         (closed form {tear_loose_low:.0}–{tear_loose:.0})"
    );
    // 0.5 % of the level (≈ 200 N): the recorded friction carries the wedge inertia
    // (m_w·a ≲ 10 N per wedge) and the wedge springs' change with the bolster's small
    // longitudinal motion (≲ 15 N per wedge), 100 N on four wedges, doubled for margin.
    let tol = 0.005;
    assert!(
        (f_coulomb - kinetic).abs() < tol * kinetic,
        "Coulomb break-out {f_coulomb} N vs closed form {kinetic} N"
    );
    assert!(
        f_sech > tear_loose_low * (1.0 - tol) && f_sech < tear_loose * (1.0 + tol),
        "sech break-out {f_sech} N vs closed form {tear_loose_low}–{tear_loose} N"
    );
}

/// B/A on a Coulomb wedge would change nothing: it is an input error naming the key.
#[test]
fn tear_loose_ratio_on_a_coulomb_wedge_is_an_input_error() {
    let text = std::fs::read_to_string(WAGON).unwrap();
    let face2 = "face2 = \"saturated\"";
    assert!(text.contains(face2));
    let bad = text.replace(face2, &format!("friction_tear_loose_ratio = 1.2\n{face2}"));
    let path = common::scratch_file("coulomb_with_tear_loose.toml", &bad);
    let out = common::wagontrack(&["static", path.to_str().unwrap()]);
    common::assert_input_error(
        &out,
        &["wedge.friction_tear_loose_ratio", "sech_stick_slip"],
    );
}

/// 000's B = 1.2·A on 001's wedge (α = 0.654 rad) at μ_k = 0.3 self-locks at break-out
/// (2·atan 0.36 = 0.690 rad > α): an input error, though μ_k alone would not lock.
#[test]
fn tear_loose_coefficient_that_locks_the_wedge_is_an_input_error() {
    let text = std::fs::read_to_string(WAGON).unwrap();
    let coulomb = "friction_law = \"smoothed_coulomb\"                  # 001 eq. 3\nfriction_coefficient = 0.2                         # 001 studies";
    assert!(text.contains(coulomb));
    let bad = text.replace(
        coulomb,
        "friction_law = \"sech_stick_slip\"\nfriction_coefficient = 0.3 # 001 studies",
    );
    let path = common::scratch_file("sech_self_locking.toml", &bad);
    let out = common::wagontrack(&["static", path.to_str().unwrap()]);
    common::assert_input_error(&out, &["wedge.friction_coefficient", "self-locking"]);
}

/// The law is chosen per element: a `[[wedge.per_wedge]]` entry switches its wedge alone to
/// the sech law, and `[centre_bowl]` takes it on its own. Sliding at 0.1 m/s (α·V = 5) the sech
/// law gives μ_k·(1 + (B/A − 1)·sech 5) = μ_k·1.00270, eq. 3 gives μ_k.
#[test]
fn sech_law_is_selectable_per_wedge_and_for_the_centre_bowl() {
    let mut p = WagonParams::load(Path::new(WAGON)).unwrap();
    let table: toml::Table = "index = 3\nfriction_law = \"sech_stick_slip\""
        .parse()
        .unwrap();
    let wp = p.wedge.as_mut().unwrap();
    // μ_k = 0.2: at 0.3 the tear-loose 0.36 would self-lock the wedge (test above).
    wp.friction_coefficient = 0.2;
    wp.per_wedge.push(table.try_into().unwrap());
    p.centre_bowl.friction_law = FrictionLawName::SechStickSlip;
    let mu_bowl = p.centre_bowl.friction_coefficient;
    let w = Wagon::new(&p).unwrap();
    let st = w.static_on_rigid_rails().unwrap();
    let sech_factor = 1.0 + 0.2 / 5f64.cosh();
    let forces = |v: &[f64; N_DOF]| {
        let (mut q, zero) = ([0.0; N_DOF], [0.0; N_DOF]);
        let mut rec = ElementForces::default();
        w.forces(
            &st.x,
            v,
            &zero,
            &st.wheel_loads_n,
            0.0,
            &mut q,
            Some(&mut rec),
        );
        rec
    };
    // Bolster 1 sinking at 0.1 m/s: every wedge of bogie 1 slides on face 1.
    let mut v = [0.0; N_DOF];
    v[6 * layout::bolster(0) + 2] = -0.1;
    let rec = forces(&v);
    for (i, f) in rec.wedge[0..4].iter().enumerate() {
        let expected = if i == 2 { 0.2 * sech_factor } else { 0.2 };
        // Saturated friction: F1 = μ_eff·N1 up to rounding.
        assert!(
            (f.f1_n / f.n1_n - expected).abs() < 1e-12,
            "wedge {}: μ_eff = {} vs {expected}",
            i + 1,
            f.f1_n / f.n1_n
        );
    }
    // Car body sliding forward at 0.1 m/s on both bowls: the bowl friction per bogie is
    // μ_eff·N of its four contacts (the rim springs' share cancels against the state at rest).
    let mut v = [0.0; N_DOF];
    v[6 * layout::CAR_BODY] = 0.1;
    let (moving, resting) = (forces(&v), forces(&[0.0; N_DOF]));
    for b in 0..2 {
        let friction = moving.centre_bowl_n[b][0] - resting.centre_bowl_n[b][0];
        let normal = moving.centre_bowl_n[b][2];
        let expected = -mu_bowl * sech_factor * normal;
        // Rounding of a difference of forces of order 10 kN.
        assert!(
            (friction - expected).abs() < 1e-9 * normal,
            "bowl {b}: {friction} N vs {expected} N"
        );
    }
}

/// The sech law in the 001 passage converges in the step: the tiny case at 2.7 Hz, μ_w = 0.2,
/// with the sech law on every wedge and both centre bowls, φ at the 001 case's 2e-4 s within
/// 1 % of φ at 5e-5 s — the bound the switched faces meet (`wagon_switched_friction.rs`),
/// five times the smoothed law's worst step error over the default sweep (0.21 %, README
/// "Time step and accuracy"). The falling part of the law is a negative damping; taken into
/// the implicit tangent it made this case 2.1 % high at 2e-4 s (and the full 001 passage
/// with the sech bowls φ = 1.905 against 1.357), because implicit negative damping has a pole
/// in its step growth factor (`Friction::implicit_slope_per_m_s`).
#[test]
fn sech_law_passage_converges_in_the_step() {
    use wagontrack::analysis::passage::run_case;
    use wagontrack::simulation::Case;
    let phi = |dt: &str| {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/tiny_case.toml");
        let set = [
            "wagon.wedge.friction_law=sech_stick_slip".to_string(),
            "wagon.centre_bowl.friction_law=sech_stick_slip".to_string(),
            "irregularity.frequency_hz=2.7".to_string(),
            format!("solver.time_step_s={dt}"),
        ];
        let case = Case::load(Path::new(path), &set).unwrap();
        run_case(&case, &|_| {}).unwrap().phi()
    };
    let (coarse, fine) = (phi("2e-4"), phi("5e-5"));
    assert!(
        (coarse - fine).abs() <= 0.01 * fine,
        "φ {coarse} at 2e-4 s vs {fine} at 5e-5 s"
    );
}
