//! HDF5 and JSON output of one passage. The file holds the summary (static loads, φ, ψ per
//! wheel and overall, lift-off), the sampled time histories with units, and the full resolved
//! input (case, wagon and track files as TOML text) as root attributes. With the wagon's lateral
//! wheel–rail terms on, also the lateral histories, `summary/lateral` and the root attribute
//! `lateral_terms` naming the terms ([`crate::analysis::lateral_output`]); without them none
//! of these.

use crate::analysis::lateral_output::LateralSummary;
use crate::analysis::passage::RunResult;
use crate::error::Result;
use crate::simulation::case::Case;
use crate::store::H5File;
use crate::wagon::FrictionMemory;
use crate::wagon::layout::WHEEL_NAMES;
use serde_json::json;
use std::path::Path;

/// Root attributes describing the input: the resolved case and the files it names, each with
/// its overrides applied.
pub fn input_attributes(h5: &mut H5File, case: &Case) {
    h5.attr_str("", "software", &crate::build_info::software());
    h5.attr_str("", "case_file", &case.file);
    h5.attr_str("", "case_toml", &case.resolved_toml);
    for (name, table) in [
        ("wagon_toml", &case.wagon_table),
        ("track_toml", &case.track_table),
    ] {
        h5.attr_str("", name, &toml::to_string(table).unwrap_or_default());
    }
    h5.attr_f64("", "speed_m_per_s", case.speed_m_s);
}

/// Summary datasets of a run under `group`.
pub fn write_summary(h5: &mut H5File, group: &str, r: &RunResult) -> Result<()> {
    let per_wheel = |f: &dyn Fn(usize) -> f64| -> Vec<f64> { (0..8).map(f).collect() };
    h5.dataset(
        &format!("{group}/static_wheel_load"),
        &per_wheel(&|i| r.stats[i].static_load_n),
        &[8],
        "N",
    )?;
    h5.dataset(
        &format!("{group}/phi"),
        &per_wheel(&|i| r.stats[i].phi()),
        &[8],
        "1",
    )?;
    h5.dataset(
        &format!("{group}/phi_before_liftoff"),
        &per_wheel(&|i| r.stats[i].phi_before_liftoff()),
        &[8],
        "1",
    )?;
    h5.dataset(
        &format!("{group}/psi"),
        &per_wheel(&|i| r.stats[i].psi()),
        &[8],
        "1",
    )?;
    h5.dataset(
        &format!("{group}/airborne_time"),
        &per_wheel(&|i| r.stats[i].airborne_s),
        &[8],
        "s",
    )?;
    h5.attr_str(group, "wheels", &WHEEL_NAMES.join(" "));
    h5.attr_f64(group, "phi_max", r.phi());
    h5.attr_f64(group, "psi_min", r.psi());
    h5.attr_f64(group, "lifted_off", if r.lifted_off() { 1.0 } else { 0.0 });
    Ok(())
}

/// Friction memory at the end of the run ([`crate::wagon::element_state`]) as three datasets
/// of shape `shape`: friction work, stick time and break-outs.
fn write_friction_memory(
    h5: &mut H5File,
    group: &str,
    memory: &[FrictionMemory],
    shape: &[usize],
) -> Result<()> {
    let work: Vec<f64> = memory.iter().map(|f| f.work_j).collect();
    let stick: Vec<f64> = memory.iter().map(|f| f.stick_time_s).collect();
    let breakouts: Vec<f64> = memory.iter().map(|f| f64::from(f.breakouts)).collect();
    h5.dataset(&format!("{group}/work"), &work, shape, "J")?;
    h5.dataset(&format!("{group}/stick_time"), &stick, shape, "s")?;
    h5.dataset(&format!("{group}/breakouts"), &breakouts, shape, "1")?;
    Ok(())
}

/// The wedge faces' friction memory, each [wedge, face] (8 × 2; wedge 4·bogie + k − 1, face 1
/// on the bolster, face 2 on the sideframe column), and, with the adapter slide pairs, the
/// seats' (8; 2·(wheelset − 1) + side).
fn write_element_friction(h5: &mut H5File, r: &RunResult) -> Result<()> {
    let faces: Vec<FrictionMemory> = r.elements.wedge_faces.iter().flatten().copied().collect();
    write_friction_memory(h5, "summary/wedge_friction", &faces, &[8, 2])?;
    if r.elements.has_adapter_seats() {
        let seats = &r.elements.adapter_seats;
        write_friction_memory(h5, "summary/adapter_friction", seats, &[seats.len()])?;
    }
    Ok(())
}

/// Write a run to `path` atomically.
pub fn write_run(path: &Path, case: &Case, r: &RunResult) -> Result<()> {
    let mut h5 = H5File::new();
    h5.attr_str("", "kind", "run");
    input_attributes(&mut h5, case);
    write_summary(&mut h5, "summary", r)?;
    h5.attr_f64("summary", "simulated_time_s", r.simulated_s);
    write_element_friction(&mut h5, r)?;
    if let Some(lateral) = LateralSummary::of(&r.histories, r.nadal_limit) {
        h5.attr_str("", "lateral_terms", &r.lateral_terms.join("\n"));
        lateral.write(&mut h5, "summary/lateral", &r.lateral_terms)?;
    }
    r.histories.write(&mut h5, "time_history")?;
    write_irregularity(&mut h5, "irregularity", case)?;
    write_impacts(&mut h5, "impact", case, r)?;
    h5.write_atomic(path)
}

/// Most samples of the stored irregularity profile.
const MAX_PROFILE_SAMPLES: f64 = 1e5;

/// The irregularity the run met, under `group`: what every wheel saw, sampled along the track
/// from where the wheels start (X of the car-body centre at t = 0 less the wagon's length; the
/// profile is zero behind them) to where they end, every quarter of the shortest feature (a
/// sampled kind's own grid step for random geometry: λ_min/32), at most 10⁵ samples. `x` [n],
/// `vertical` and `lateral` [n, 8] per wheel (the depth below design, + down; + left), with the
/// kind and, for random geometry, the seed as attributes — the realisation itself, not only its
/// recipe, so a run file shows the track its φ and ψ came from.
pub fn write_irregularity(h5: &mut H5File, group: &str, case: &Case) -> Result<()> {
    let irr = &case.irregularity;
    let irr_input = &case.input.irregularity;
    h5.attr_str(group, "kind", irr_input.kind.name());
    if let Ok(Some(seed)) = irr_input.seed(&crate::input::Check::new(&case.file)) {
        h5.attr_str(group, "seed", &seed.to_string());
    }
    let Some((feature_m, _)) = irr.shortest_feature() else {
        return Ok(());
    };
    let p = &case.input.passage;
    // Wheels lie within a wagon length of the car-body centre; 30 m covers any wagon here.
    let (from_m, to_m) = irr.extent_m();
    let lo = from_m.max(p.start_m - 30.0).max(0.0);
    let hi = to_m.min(p.start_m + p.distance_m + 30.0);
    if hi <= lo {
        return Ok(());
    }
    let step = (0.25 * feature_m).max((hi - lo) / MAX_PROFILE_SAMPLES);
    let n = ((hi - lo) / step).floor() as usize + 1;
    let x: Vec<f64> = (0..n).map(|k| lo + k as f64 * step).collect();
    let per_wheel = |f: &dyn Fn(usize, f64) -> f64| -> Vec<f64> {
        x.iter()
            .flat_map(|&x| (0..8).map(move |w| (w, x)))
            .map(|(w, x)| f(w, x))
            .collect()
    };
    h5.dataset(&format!("{group}/x"), &x, &[n], "m")?;
    h5.dataset_attr_str(&format!("{group}/x"), "description", "track coordinate X")?;
    h5.dataset(
        &format!("{group}/vertical"),
        &per_wheel(&|w, x| irr.vertical_m(w, x)),
        &[n, 8],
        "m",
    )?;
    h5.dataset_attr_str(
        &format!("{group}/vertical"),
        "description",
        "depth of the contact below design level under wheels 1L 1R 2L 2R 3L 3R 4L 4R (+ down)",
    )?;
    h5.dataset(
        &format!("{group}/lateral"),
        &per_wheel(&|w, x| irr.lateral_m(w, x)),
        &[n, 8],
        "m",
    )?;
    h5.dataset_attr_str(
        &format!("{group}/lateral"),
        "description",
        "lateral rail position under each wheel (+ left; not read by the vertical contact)",
    )?;
    Ok(())
}

/// P1 and P2 of the wheels that meet an isolated defect ([`crate::analysis::impact`]) under
/// `group`: per impact the wheel index, arrival, P1 and P2 with their times.
pub fn write_impacts(h5: &mut H5File, group: &str, case: &Case, r: &RunResult) -> Result<()> {
    let peaks = crate::analysis::impact::case_peaks(
        case,
        r,
        &crate::analysis::impact::wheel_offsets_m(case),
    );
    if peaks.is_empty() {
        return Ok(());
    }
    let n = peaks.len();
    let col = |f: &dyn Fn(&crate::analysis::impact::ImpactPeaks) -> f64| -> Vec<f64> {
        peaks.iter().map(f).collect()
    };
    h5.attr_str(
        group,
        "wheels",
        &peaks
            .iter()
            .map(|p| WHEEL_NAMES[p.wheel])
            .collect::<Vec<_>>()
            .join(" "),
    );
    for (name, unit, v) in [
        ("arrival_time", "s", col(&|p| p.arrival_s)),
        ("p1", "N", col(&|p| p.p1_n)),
        ("p1_time", "s", col(&|p| p.p1_time_s)),
        ("p2", "N", col(&|p| p.p2_n)),
        ("p2_time", "s", col(&|p| p.p2_time_s)),
    ] {
        h5.dataset(&format!("{group}/{name}"), &v, &[n], unit)?;
    }
    Ok(())
}

/// The JSON summary printed by `run --json`.
pub fn summary_json(case: &Case, r: &RunResult) -> serde_json::Value {
    let wheels: Vec<_> = (0..8)
        .map(|i| {
            let s = &r.stats[i];
            json!({
                "wheel": WHEEL_NAMES[i],
                "static_wheel_load_n": s.static_load_n,
                "phi": s.phi(),
                "phi_before_liftoff": s.phi_before_liftoff(),
                "psi": s.psi(),
                "lifted_off": s.lifted_off(),
                "airborne_time_s": s.airborne_s,
            })
        })
        .collect();
    let mut summary = json!({
        "case": case.file,
        "speed_m_per_s": case.speed_m_s,
        "speed_kmh": case.speed_m_s * 3.6,
        "track_input_frequency_hz": case.irregularity.wavelength_m().map(|l| case.speed_m_s / l),
        "static_wheel_load_n": r.stats.iter().map(|s| s.static_load_n).sum::<f64>() / 8.0,
        "phi": r.phi(),
        "phi_before_liftoff": r.phi_before_liftoff(),
        "psi": r.psi(),
        "lifted_off": r.lifted_off(),
        "airborne_time_s": r.airborne_s(),
        "wedge_friction_work_j": r.elements.wedge_work_j(),
        "wedge_faces": r.elements.wedge_faces,
        "simulated_time_s": r.simulated_s,
        "wall_time_s": r.wall_s,
        "steps": r.steps,
        "wheels": wheels,
        "impacts": crate::analysis::impact::case_peaks(case, r, &crate::analysis::impact::wheel_offsets_m(case))
            .iter()
            .map(|p| json!({
                "wheel": WHEEL_NAMES[p.wheel],
                "arrival_time_s": p.arrival_s,
                "p1_n": p.p1_n,
                "p1_time_s": p.p1_time_s,
                "p2_n": p.p2_n,
                "p2_time_s": p.p2_time_s,
            }))
            .collect::<Vec<_>>(),
    });
    if let (Some(lateral), Some(map)) = (
        LateralSummary::of(&r.histories, r.nadal_limit),
        summary.as_object_mut(),
    ) {
        for (key, value) in lateral.json(&r.lateral_terms) {
            map.insert(key.into(), value);
        }
    }
    if let (true, Some(map)) = (r.elements.has_adapter_seats(), summary.as_object_mut()) {
        map.insert(
            "adapter_seats".into(),
            json!(r.elements.adapter_seats.as_slice()),
        );
    }
    summary
}
