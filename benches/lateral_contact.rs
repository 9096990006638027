//! The lateral wheel–rail terms' cost (docs/MODEL.md §4.2): one second (5000 steps of 2e-4 s)
//! of the 001 wagon on straight rigid rails at 130 km/h from a 3 mm lateral kick of the leading
//! wheelset — with coned treads (λ = 0.05), Shen–Hedrick–Elkins creep (μ = 0.3) and the
//! flange stops, as `critical-speed` runs it; the same with FASTSIM's table instead of
//! Shen–Hedrick–Elkins (`contact::fastsim_table`), without and with spin creep; and with 001's
//! wheel and linear creep beside them.
//! Run: `cargo bench --bench lateral_contact`.

use criterion::{Criterion, criterion_group, criterion_main};
use std::path::Path;
use wagontrack::wagon::layout::{self, N_DOF};
use wagontrack::wagon::params::CreepSaturation;
use wagontrack::wagon::rigid_rail::RigidRailRun;
use wagontrack::wagon::{Wagon, WagonParams};

/// The 001 wagon; with `law`, coned treads, that saturating creep law (μ = 0.3), spin creep if
/// `spin`, and the flange stops.
fn wagon(law: Option<CreepSaturation>, spin: bool) -> Wagon {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut p = WagonParams::load(&root.join("data/sun_cole_2006_wagon.toml")).unwrap();
    if let Some(law) = law {
        p.wheel_rail.tread_conicity = 0.05;
        p.wheel_rail.creep_law = law;
        p.wheel_rail.friction_coefficient = Some(0.3);
        p.stops.flange.as_mut().unwrap().active = true;
        if spin {
            p.wheel_rail.spin_creep = true;
            p.wheel_rail.kalker_c23 = Some(1.50);
        }
    }
    Wagon::new(&p).unwrap()
}

fn one_second(w: &Wagon) -> f64 {
    let st = w.static_on_rigid_rails().unwrap();
    let mut run = RigidRailRun::from_static(w, &st, 2e-4, 130.0 / 3.6);
    run.x[6 * layout::wheelset(0) + 1] += 3e-3;
    for _ in 0..5000 {
        run.step(&mut |_, _: &mut [f64; N_DOF]| {}, None).unwrap();
    }
    run.x[6 * layout::wheelset(0) + 1]
}

fn lateral(c: &mut Criterion) {
    let on = wagon(Some(CreepSaturation::ShenHedrickElkins), false);
    let fastsim = wagon(Some(CreepSaturation::Fastsim), false);
    let fastsim_spin = wagon(Some(CreepSaturation::Fastsim), true);
    let off = wagon(None, false);
    let mut group = c.benchmark_group("rigid_rail_1s_130kmh");
    group.sample_size(10);
    group.bench_function("lateral terms on", |b| b.iter(|| one_second(&on)));
    group.bench_function("lateral terms on, fastsim", |b| {
        b.iter(|| one_second(&fastsim))
    });
    group.bench_function("lateral terms on, fastsim with spin", |b| {
        b.iter(|| one_second(&fastsim_spin))
    });
    group.bench_function("001 wheel, linear creep", |b| b.iter(|| one_second(&off)));
    group.finish();
}

criterion_group! {
    name = benches;
    // No plots: criterion's plotters backend needs a system font this project does not ask for.
    config = Criterion::default().without_plots();
    targets = lateral
}
criterion_main!(benches);
