//! FASTSIM and spin creepage end to end from the CLI: `run` on the tiny case with coned
//! treads and `creep_law = "fastsim"` keeps every wheel's Y/Q at the cone's λ (a symmetric
//! passage has no lateral creepage), and with spin creep below it by at most the linear spin
//! force over Q (FASTSIM saturates it, never reverses it); a short `critical-speed` ramp runs
//! under FASTSIM; a missing friction coefficient or spin coefficient, an out-of-range C23 and
//! an unknown law are input errors naming the key.

mod common;

use common::{assert_input_error, scratch, wagontrack};
use std::path::Path;
use wagontrack::wagon::{Wagon, WagonParams};

const TINY: &str = "tests/data/tiny_case.toml";
const LAMBDA: f64 = 0.05;

fn sets(prefix: &str, pairs: &[&str]) -> Vec<String> {
    pairs
        .iter()
        .flat_map(|s| ["--set".to_string(), format!("{prefix}{s}")])
        .collect()
}

const FASTSIM: [&str; 3] = [
    "wheel_rail.tread_conicity=0.05",
    "wheel_rail.creep_law=fastsim",
    "wheel_rail.friction_coefficient=0.3",
];
const SPIN: [&str; 2] = ["wheel_rail.spin_creep=true", "wheel_rail.kalker_c23=1.50"];

fn run(args: &[String]) -> std::process::Output {
    let a: Vec<&str> = args.iter().map(String::as_str).collect();
    wagontrack(&a)
}

/// The tiny case's time histories of wheel 0's Y/Q and Q with the extra `--set`s.
fn y_over_q_and_q(name: &str, extra: &[&str]) -> (Vec<f64>, Vec<f64>, String) {
    let out = scratch(name);
    let mut args: Vec<String> = ["run", TINY, "-q", "-o"].map(String::from).to_vec();
    args.push(out.display().to_string());
    args.extend(sets("wagon.", extra));
    let o = run(&args);
    assert!(o.status.success(), "{}", common::stderr(&o));
    let terms = wagontrack::store::read_attr_str(&out, "", "lateral_terms").unwrap();
    let column = |name: &str| -> Vec<f64> {
        let (v, _) = wagontrack::store::read_f64(&out, &format!("time_history/{name}")).unwrap();
        v.iter().step_by(8).copied().collect()
    };
    (column("y_over_q"), column("wheel_load"), terms)
}

/// Linear spin force s·f23·sin γ/r0 of a centred coned wheel (tests/wheel_rail_fastsim.rs).
fn linear_spin_force_n() -> f64 {
    let mut p = WagonParams::load(Path::new("data/sun_cole_2006_wagon.toml")).unwrap();
    p.wheel_rail.tread_conicity = LAMBDA;
    let wr = &p.wheel_rail;
    let nu = wr.poisson_ratio;
    let e_star = wr.young_modulus_pa / (2.0 * (1.0 - nu * nu));
    let radius = (3.0 * wr.hertz_coefficient_n_per_m1_5 / (4.0 * e_star)).powi(2);
    let f0 = Wagon::new(&p).unwrap().total_weight_n() / 8.0;
    let c = (3.0 * f0 * radius / (4.0 * e_star)).cbrt();
    let f23 = wr.young_modulus_pa / (2.0 * (1.0 + nu)) * c.powi(3) * 1.50;
    f23 * LAMBDA / (1.0 + LAMBDA * LAMBDA).sqrt() / p.wheelset.cg_height_m
}

#[test]
fn a_fastsim_run_keeps_the_cones_y_over_q_and_spin_lowers_it() {
    let (yq, _, terms) = y_over_q_and_q("fastsim_run.h5", &FASTSIM);
    assert!(terms.contains("fastsim"), "{terms}");
    assert!(!yq.is_empty());
    // 1e-6: the lateral creep forces of a symmetric passage are rounding noise (≤ 1e-5 N
    // against 65 kN loads, tests/wheel_rail_outputs.rs).
    for v in &yq {
        assert!((v - LAMBDA).abs() < 1e-6, "Y/Q {v}");
    }
    let mut with_spin = FASTSIM.to_vec();
    with_spin.extend(SPIN);
    let (yq, q, terms) = y_over_q_and_q("fastsim_spin_run.h5", &with_spin);
    assert!(terms.contains("spin_creep"), "{terms}");
    let spin_n = linear_spin_force_n();
    for (v, q) in yq.iter().zip(&q) {
        // The spin force pulls the wheel outwards, the rail inwards: Y falls by FASTSIM's
        // spin force, which is the linear one times the no-slip gain (1 + 1/800, and 1 + 1.5e-3
        // for spin, tests/contact_fastsim_table.rs) at most.
        let drop = LAMBDA - v;
        assert!(drop > 0.0 && drop < 1.002 * spin_n / q, "Y/Q {v}, Q {q}");
    }
}

#[test]
fn a_critical_speed_ramp_runs_under_fastsim() {
    let out = scratch("fastsim_ramp.h5");
    let mut args: Vec<String> = [
        "critical-speed",
        "data/sun_cole_2006_wagon.toml",
        "--speeds-kmh",
        "100:130:30",
        "--seconds-per-speed",
        "2",
        "-q",
        "-o",
    ]
    .map(String::from)
    .to_vec();
    args.push(out.display().to_string());
    args.extend(sets("", &FASTSIM));
    args.extend(sets("", &["stops.flange.active=true"]));
    let o = run(&args);
    assert!(o.status.success(), "{}", common::stderr(&o));
    let (speeds, _) = wagontrack::store::read_f64(&out, "up/speed_kmh").unwrap();
    assert_eq!(speeds.len(), 2);
    let (amplitude, _) = wagontrack::store::read_f64(&out, "up/amplitude_m").unwrap();
    // Bounded by the flange stops' clearance plus their compression (≈ 10 mm in all).
    assert!(
        amplitude.iter().all(|a| a.is_finite() && *a < 0.015),
        "{amplitude:?}"
    );
}

#[test]
fn bad_fastsim_and_spin_keys_are_input_errors() {
    let with = |pairs: &[&str]| {
        let mut args: Vec<String> = ["run", TINY, "-q", "--json"].map(String::from).to_vec();
        args.extend(sets("wagon.", pairs));
        run(&args)
    };
    assert_input_error(
        &with(&["wheel_rail.creep_law=fastsim"]),
        &["wheel_rail.creep_law", "wheel_rail.friction_coefficient"],
    );
    assert_input_error(
        &with(&[
            "wheel_rail.creep_law=fastsim",
            "wheel_rail.friction_coefficient=3.0",
        ]),
        &["wheel_rail.friction_coefficient", "3"],
    );
    assert_input_error(
        &with(&["wheel_rail.spin_creep=true"]),
        &["wheel_rail.spin_creep", "wheel_rail.kalker_c23"],
    );
    assert_input_error(
        &with(&["wheel_rail.spin_creep=true", "wheel_rail.kalker_c23=50"]),
        &["wheel_rail.kalker_c23", "50", "30"],
    );
    assert_input_error(
        &with(&["wheel_rail.kalker_c23=1.5"]),
        &["wheel_rail.kalker_c23", "wheel_rail.spin_creep"],
    );
    assert_input_error(
        &with(&["wheel_rail.creep_law=fastsimm"]),
        &["creep_law", "fastsim"],
    );
}
