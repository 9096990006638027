//! `adapter.longitudinal_lateral = "planar_friction"` from the command line: the 001 passage
//! runs with the slide pairs and writes its HDF5 with finite φ and ψ and the seats' friction
//! memory; missing or invalid
//! parameters are input errors naming the key and what is allowed.

mod common;
use common::{assert_input_error, scratch, scratch_file, wagontrack};

const OPTION: &str = "wagon.adapter.longitudinal_lateral=planar_friction";
const STOP_X: &str = "wagon.stops.adapter_longitudinal.active=true";
const STOP_Y: &str = "wagon.stops.adapter_lateral.active=true";

/// The full 001 passage at 2.7 Hz (μ_w 0.2) with the slide pairs and their play.
#[test]
fn the_001_passage_runs_with_the_slide_pairs() {
    let out_path = scratch("planar_friction.h5");
    let out = wagontrack(&[
        "run",
        "data/sun_cole_2006_case.toml",
        "--set",
        OPTION,
        "--set",
        STOP_X,
        "--set",
        STOP_Y,
        "--set",
        "irregularity.frequency_hz=2.7",
        "-q",
        "--json",
        "-o",
        out_path.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).expect("JSON summary");
    let (phi, psi) = (json["phi"].as_f64().unwrap(), json["psi"].as_f64().unwrap());
    // 12 mm dips at 2.7 Hz load the wheels dynamically (φ > 1); a wheel carrying several times
    // its static load at 16 km/h, or a negative ψ, would mean a broken run (as `sim_cli`).
    assert!(phi > 1.0 && phi < 5.0, "φ = {phi}");
    assert!((0.0..5.0).contains(&psi), "ψ = {psi}");
    let (loads, shape) = wagontrack::store::read_f64(&out_path, "time_history/wheel_load").unwrap();
    assert_eq!(shape[1], 8);
    assert!(loads.iter().all(|f| f.is_finite()), "wheel loads finite");
    // The seats' friction memory is in the file, one value per adapter, and in the JSON: a
    // seat that slides dissipates (work > 0; its law never pushes) and sticks part of the time.
    let (work, shape) =
        wagontrack::store::read_f64(&out_path, "summary/adapter_friction/work").unwrap();
    assert_eq!(shape, vec![8]);
    assert!(work.iter().all(|&w| w > 0.0), "seat work {work:?} J");
    let (stick, _) =
        wagontrack::store::read_f64(&out_path, "summary/adapter_friction/stick_time").unwrap();
    assert!(stick.iter().all(|&t| t > 0.0), "stick time {stick:?} s");
    let seats = json["adapter_seats"].as_array().expect("JSON seats");
    assert_eq!(seats.len(), 8);
    assert_eq!(seats[0]["work_j"].as_f64().unwrap(), work[0]);
}

fn run_with(sets: &[&str]) -> std::process::Output {
    let mut args = vec!["run", "tests/data/tiny_case.toml", "-q", "-o"];
    let out = scratch("refused.h5");
    let out = out.to_str().unwrap().to_string();
    args.push(&out);
    for s in sets {
        args.push("--set");
        args.push(s);
    }
    wagontrack(&args)
}

/// Without the adapter stops the option has no play: refused, naming the stop's key.
#[test]
fn slide_pairs_without_the_adapter_stops_are_refused() {
    assert_input_error(
        &run_with(&[OPTION]),
        &[
            "sun_cole_2006_wagon.toml",
            "stops.adapter_longitudinal.active",
            "true",
        ],
    );
    assert_input_error(
        &run_with(&[OPTION, STOP_X]),
        &["stops.adapter_lateral.active"],
    );
}

/// Values out of range name the key and the allowed range; an unknown option names both
/// allowed values.
#[test]
fn invalid_slide_pair_parameters_name_the_key_and_range() {
    let prefix = "wagon.adapter.planar_friction";
    for (set, key, range) in [
        (
            "friction_coefficient=1.5",
            "adapter.planar_friction.friction_coefficient",
            "[0, 1]",
        ),
        (
            "friction_coefficient=-0.1",
            "adapter.planar_friction.friction_coefficient",
            ">= 0",
        ),
        (
            "friction_regularisation_m_s=0",
            "adapter.planar_friction.friction_regularisation_m_s",
            "> 0",
        ),
        (
            "centring_stiffness_n_per_m=1e9",
            "adapter.planar_friction.centring_stiffness_n_per_m",
            "[0, 10000000]",
        ),
        (
            "friction_law=\"switched\"",
            "adapter.planar_friction.friction_law",
            "sech_stick_slip",
        ),
        (
            "friction_decay_s_per_m=50",
            "adapter.planar_friction.friction_decay_s_per_m",
            "sech_stick_slip",
        ),
    ] {
        let set = format!("{prefix}.{set}");
        assert_input_error(&run_with(&[OPTION, STOP_X, STOP_Y, &set]), &[key, range]);
    }
    assert_input_error(
        &run_with(&["wagon.adapter.longitudinal_lateral=planar"]),
        &["adapter.longitudinal_lateral", "springs", "planar_friction"],
    );
}

/// The option without its `[adapter.planar_friction]` table: refused, naming the table.
#[test]
fn slide_pairs_without_their_table_are_refused() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/data/sun_cole_2006_wagon.toml"
    ))
    .unwrap();
    let mut skip = false;
    let wagon: String = text
        .lines()
        .filter(|l| {
            if l.starts_with('[') {
                skip = l.trim() == "[adapter.planar_friction]";
            }
            !skip
        })
        .map(|l| {
            if l.starts_with("longitudinal_lateral =") {
                "longitudinal_lateral = \"planar_friction\"".to_string()
            } else if l.starts_with("active = false") {
                "active = true".to_string()
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    let path = scratch_file("no_table_wagon.toml", &wagon);
    assert_input_error(
        &wagontrack(&["static", path.to_str().unwrap()]),
        &[
            "no_table_wagon.toml",
            "adapter.planar_friction",
            "friction_coefficient",
        ],
    );
}
