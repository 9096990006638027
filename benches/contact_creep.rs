//! One creep force evaluation of a 6 × 4 mm contact under 100 kN at a creepage in the
//! partial-slip range (ξ = 2e-3, η = 1e-3, φ = 0.3 1/m): Kalker linear, Shen–Hedrick–Elkins,
//! Polach and FASTSIM at 20 × 20 and 50 × 50 (the `creep` command's default mesh), so that the cost of a
//! creep law in a future time step (eight contacts per step) shows up as a number; and the
//! FASTSIM table's interpolation at the same contact (`contact::fastsim_table`, with spin),
//! what the time step pays instead of FASTSIM 20 × 20.
//! Run: `cargo bench --bench contact_creep`.

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use wagontrack::contact::creep::{ContactPatch, CreepLaw, CreepModel, Creepages};
use wagontrack::contact::fastsim_table::FastsimTable;
use wagontrack::contact::kalker_table::KalkerCoefficients;

fn creep(c: &mut Criterion) {
    let patch = ContactPatch {
        rolling_semi_axis_m: 6e-3,
        lateral_semi_axis_m: 4e-3,
        normal_force_n: 1e5,
    };
    let creep = Creepages {
        longitudinal: 2e-3,
        lateral: 1e-3,
        spin_per_m: 0.3,
    };
    let laws = [
        ("kalker_linear", CreepLaw::KalkerLinear),
        ("shen_hedrick_elkins", CreepLaw::ShenHedrickElkins),
        ("polach", CreepLaw::Polach),
        (
            "fastsim_20x20",
            CreepLaw::Fastsim {
                strips: 20,
                elements: 20,
            },
        ),
        (
            "fastsim_50x50",
            CreepLaw::Fastsim {
                strips: 50,
                elements: 50,
            },
        ),
    ];
    for (name, law) in laws {
        let model = CreepModel {
            law,
            shear_modulus_pa: 8.1e10,
            poisson_ratio: 0.28,
            friction_coefficient: 0.3,
        };
        c.bench_function(&format!("creep_{name}"), |b| {
            b.iter(|| model.force(black_box(&patch), black_box(&creep)))
        });
    }
    // The same contact as the table's input: the linear forces over μN.
    let (a, bb) = (patch.rolling_semi_axis_m, patch.lateral_semi_axis_m);
    let k = KalkerCoefficients::new(a / bb, 0.28).unwrap();
    let (g, mu_n) = (8.1e10, 0.3 * patch.normal_force_n);
    let beta = [
        g * a * bb * k.c11 * creep.longitudinal / mu_n,
        g * a * bb * k.c22 * creep.lateral / mu_n,
        g * (a * bb).powf(1.5) * k.c23 * creep.spin_per_m / mu_n,
    ];
    let table = FastsimTable::new(a / bb, true).unwrap();
    c.bench_function("creep_fastsim_table", |b| {
        b.iter(|| table.ratio(black_box(beta)))
    });
}

// No plots: criterion's plotting backend needs a system font, which a bare machine lacks.
criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = creep
}
criterion_main!(benches);
