//! The coupled wagon–track run, 001 case at 2 Hz (μ_w = 0.2): the whole 55 m passage at
//! n_m = 120 (16.4 s simulated; real-time factor = 16.4 s / measured time), and half a second
//! of it at n_m = 60, 120, 240, 480 Fourier modes per rail field (cost against n_m), and the
//! whole passage again with the static correction (`track.static_correction`); and half a
//! second at 2.7 Hz, μ_w = 0.2 with the default wedges, with face 2 switched
//! (`wedge.face2 = "switched"`) and with 000's sech stick–slip law on the wedges and the centre
//! bowls (issue #11: their cost against the default's).
//! Run: `cargo bench --bench coupled_passage`.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use std::path::Path;
use wagontrack::analysis::passage::run_model;
use wagontrack::simulation::Case;
use wagontrack::simulation::run::build_model_on;
use wagontrack::track::TrackParams;

/// Simulated time per iteration, s: long enough to include the static start and thousands of
/// steps, short enough for criterion's ten samples.
const SIMULATED_S: f64 = 0.5;

fn passage(c: &mut Criterion) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let case = Case::load(
        &root.join("data/sun_cole_2006_case.toml"),
        &["irregularity.frequency_hz=2.0".into()],
    )
    .unwrap();
    let base = TrackParams::load(&case.track_path).unwrap();
    let mut group = c.benchmark_group("coupled_half_second_2hz");
    group.sample_size(10);
    for modes in [60, 120, 240, 480] {
        let mut p = base.clone();
        p.track.modes = modes;
        let model = build_model_on(&case, &p).unwrap();
        group.bench_with_input(BenchmarkId::from_parameter(modes), &model, |b, m| {
            b.iter(|| run_model(m, SIMULATED_S, 100.0, &|_| {}).unwrap().phi())
        });
    }
    group.finish();
    full_passage(c, "coupled_full_passage_2hz_nm120", &case, &base);
    // The same passage with the static (residual-flexibility) correction at the wheels
    // (`track.static_correction`): its cost is the ratio of the two.
    let mut corrected = base.clone();
    corrected.track.static_correction = true;
    full_passage(
        c,
        "coupled_full_passage_2hz_nm120_static_correction",
        &case,
        &corrected,
    );
    switched(c, root);
}

/// Half a second of the 001 passage at 2.7 Hz, μ_w = 0.2, n_m = 120, with the default wedges,
/// with face 2 event-driven and with the sech law (B/A = 1.2, α = 50 s/m: 000 §2's defaults)
/// on every wedge and both centre bowls (the points of the README's cost figures).
fn switched(c: &mut Criterion, root: &Path) {
    let mut group = c.benchmark_group("coupled_half_second_2p7hz_mu0p2");
    group.sample_size(10);
    let variants: [(&str, &[&str]); 3] = [
        ("default", &[]),
        ("face2_switched", &["wagon.wedge.face2=switched"]),
        (
            "sech_stick_slip",
            &[
                "wagon.wedge.friction_law=sech_stick_slip",
                "wagon.centre_bowl.friction_law=sech_stick_slip",
            ],
        ),
    ];
    for (name, extra) in variants {
        let mut set = vec![
            "irregularity.frequency_hz=2.7".to_string(),
            "wedge.friction_coefficient=0.2".to_string(),
        ];
        set.extend(extra.iter().map(|s| s.to_string()));
        let case = Case::load(&root.join("data/sun_cole_2006_case.toml"), &set).unwrap();
        let model = build_model_on(&case, &TrackParams::load(&case.track_path).unwrap()).unwrap();
        group.bench_with_input(BenchmarkId::from_parameter(name), &model, |b, m| {
            b.iter(|| run_model(m, SIMULATED_S, 100.0, &|_| {}).unwrap().phi())
        });
    }
    group.finish();
}

/// The whole 55 m passage of `case` on the track `track`.
fn full_passage(c: &mut Criterion, name: &str, case: &Case, track: &TrackParams) {
    let model = build_model_on(case, track).unwrap();
    let mut whole = c.benchmark_group(name);
    whole.sample_size(10);
    whole.bench_function("55 m", |b| {
        b.iter(|| {
            run_model(&model, case.duration_s(), 100.0, &|_| {})
                .unwrap()
                .phi()
        })
    });
    whole.finish();
}

criterion_group! {
    name = benches;
    // No plots: criterion's plotters backend needs a system font this project does not ask for.
    config = Criterion::default().without_plots();
    targets = passage
}
criterion_main!(benches);
