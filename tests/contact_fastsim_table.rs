//! The FASTSIM table ([`wagontrack::contact::fastsim_table`]) against FASTSIM itself
//! ([`wagontrack::contact::creep`]) on a real ellipse: at random off-grid creepages it adds
//! less error than FASTSIM's own mesh has (so the table costs nothing the direct evaluation
//! would have bought); its no-slip slope is Kalker's linear law times the mesh's closed-form
//! gain; full slip is μN along the linear force; bad inputs are refused.
//!
//! The reference ellipse (6 × 4 mm, a/b = 1.5, G = 81 GPa, ν = 0.28, μ = 0.3, N = 100 kN)
//! differs from the one the table is built on (a 5 mm circle scaled to a/b, ν = 0.25,
//! G = 80 GPa, N = 100 kN), so the comparison also checks the similarity the table rests on.

mod common;

use common::Rng;
use wagontrack::contact::creep::{ContactPatch, CreepLaw, CreepModel, Creepages};
use wagontrack::contact::fastsim_table::{FastsimTable, MESH};
use wagontrack::contact::kalker_table::KalkerCoefficients;

const A: f64 = 6e-3;
const B: f64 = 4e-3;
const G: f64 = 8.1e10;
const NU: f64 = 0.28;
const MU: f64 = 0.3;
const N: f64 = 1e5;

/// Direct FASTSIM at `mesh` × `mesh` on the reference ellipse at the creepages whose linear
/// forces are β·μN: F/(μN).
fn direct(beta: [f64; 3], mesh: usize) -> [f64; 2] {
    let c = KalkerCoefficients::new(A / B, NU).unwrap();
    let mu_n = MU * N;
    let model = CreepModel {
        law: CreepLaw::Fastsim {
            strips: mesh,
            elements: mesh,
        },
        shear_modulus_pa: G,
        poisson_ratio: NU,
        friction_coefficient: MU,
    };
    let patch = ContactPatch {
        rolling_semi_axis_m: A,
        lateral_semi_axis_m: B,
        normal_force_n: N,
    };
    let creep = Creepages {
        longitudinal: beta[0] * mu_n / (G * A * B * c.c11),
        lateral: beta[1] * mu_n / (G * A * B * c.c22),
        spin_per_m: beta[2] * mu_n / (G * (A * B).powf(1.5) * c.c23),
    };
    let f = model.force(&patch, &creep).unwrap();
    [f.longitudinal_n / mu_n, f.lateral_n / mu_n]
}

fn distance(p: [f64; 2], q: [f64; 2]) -> f64 {
    (p[0] - q[0]).hypot(p[1] - q[1])
}

/// Random β: each component of either sign, magnitude log-uniform over 1e-2 … 1e2 (no slip to
/// full slip), the spin one zero without spin.
fn random_beta(rng: &mut Rng, spin: bool) -> [f64; 3] {
    std::array::from_fn(|i| {
        if i == 2 && !spin {
            return 0.0;
        }
        let m = 10f64.powf(rng.uniform(-2.0, 2.0));
        if rng.uniform(0.0, 1.0) < 0.5 { -m } else { m }
    })
}

/// Off the grid, the table's error against FASTSIM at its own mesh (20 × 20) is below half
/// the error that mesh itself has against a 100 × 100 one at the same points, in the worst
/// case and on average, with and without spin: interpolating instead of evaluating is the
/// smaller of the two approximations. Absolute bounds beside it (what the README quotes):
/// 1e-3·μN without spin, 2e-2·μN with it (where FASTSIM's kinks — the line of zero lateral
/// slip η* + φ_x*·x' = 0 entering the contact — make the interpolation first order).
#[test]
fn off_grid_the_table_adds_less_error_than_fastsims_mesh_has() {
    for (spin, absolute) in [(false, 1e-3), (true, 2e-2)] {
        let table = FastsimTable::new(A / B, spin).unwrap();
        let mut rng = Rng(0x5eed_f457);
        let (mut worst_table, mut worst_mesh, mut sum_table, mut sum_mesh) = (0.0, 0.0, 0.0, 0.0);
        let samples = 600;
        for _ in 0..samples {
            let beta = random_beta(&mut rng, spin);
            let reference = direct(beta, MESH);
            let e_table = distance(table.ratio(beta), reference);
            let e_mesh = distance(reference, direct(beta, 100));
            worst_table = f64::max(worst_table, e_table);
            worst_mesh = f64::max(worst_mesh, e_mesh);
            sum_table += e_table;
            sum_mesh += e_mesh;
        }
        eprintln!(
            "spin {spin}: table vs FASTSIM {MESH}×{MESH}: max {worst_table:.2e}, mean {:.2e} (·μN); \
             {MESH}×{MESH} vs 100×100: max {worst_mesh:.2e}, mean {:.2e}",
            sum_table / samples as f64,
            sum_mesh / samples as f64
        );
        assert!(worst_table < 0.5 * worst_mesh, "spin {spin}");
        assert!(sum_table < 0.5 * sum_mesh, "spin {spin}");
        assert!(worst_table < absolute, "spin {spin}: {worst_table}");
    }
}

/// Far below saturation (β = 1e-6, no element slides) the table is Kalker's linear law times
/// FASTSIM's no-slip gain at its mesh: for ξ and η the midpoint rule across the strips
/// integrates the strip forces ∝ c(y)² = a²(1 − y²/b²) to 1 + 1/(2n²) of the exact integral
/// (exact along each strip, where the traction is linear), a closed form; for spin, whose
/// strip forces ∝ c(y)³ are not a polynomial, within 1 % (tests/contact_creep.rs: below 1e-4
/// at 160 × 160, second order, so ≈ 6e-3 at 20 × 20). 1e-7 relative: the first cell
/// interpolates between the exact no-slip node and its neighbour at t = h = 1/48, where a few
/// trailing elements slide (≤ 1e-3 below linear), with weight t/h ≈ 2.4e-5, and the stored
/// F/t = ρ_c/(1 − t) of no slip is linear in t to t·h ≈ 1e-8.
#[test]
fn no_slip_is_kalkers_linear_law_times_the_meshs_gain() {
    let gain = 1.0 + 1.0 / (2.0 * (MESH * MESH) as f64);
    let small = 1e-6;
    for spin in [false, true] {
        let table = FastsimTable::new(A / B, spin).unwrap();
        for (bx, by) in [(1.0, 0.0), (0.0, 1.0), (-0.6, 0.8), (0.8, -0.6)] {
            let f = table.ratio([small * bx, small * by, 0.0]);
            for (fi, bi) in f.iter().zip([bx, by]) {
                assert!(
                    (fi + gain * small * bi).abs() < 1e-7 * small,
                    "spin {spin}: {f:?} at ({bx}, {by})"
                );
            }
        }
        if spin {
            let f = table.ratio([0.0, 0.0, small]);
            eprintln!("spin gain {:.5}", -f[1] / small);
            assert!((f[1] / small + 1.0).abs() < 1e-2, "{f:?}");
            assert!(f[0].abs() < 1e-7 * small, "spin alone has no F_x: {f:?}");
        }
    }
}

/// Far beyond saturation FASTSIM slides everywhere (beyond β = (8/3)·(4/π) ≈ 3.4 in pure
/// longitudinal creep on the continuum: the strip's traction slope ξ* meets the bound's
/// (2/π)·2c at the centre strip), and without spin every element's traction points along
/// the same increment (ξ*, η*) ∝ β: the force is μN along −β, to rounding.
#[test]
fn full_slip_is_mu_n_along_the_linear_force() {
    let table = FastsimTable::new(1.0, false).unwrap();
    for rho in [25.0, 1e3, 1e9] {
        for deg in [0.0f64, 10.0, 45.0, 80.0, 90.0, 135.0, 200.0, 300.0] {
            let (s, c) = deg.to_radians().sin_cos();
            let f = table.ratio([rho * c, rho * s, 0.0]);
            let along = -(f[0] * c + f[1] * s);
            let across = -f[0] * s + f[1] * c;
            assert!((along - 1.0).abs() < 1e-12, "ρ {rho}, {deg}°: {f:?}");
            assert!(across.abs() < 1e-12, "ρ {rho}, {deg}°: {f:?}");
        }
    }
    // With spin the tractions turn across the contact, so full slip is at most μN.
    let table = FastsimTable::new(1.0, true).unwrap();
    let mut rng = Rng(11);
    for _ in 0..200 {
        let f = table.ratio(random_beta(&mut rng, true));
        assert!(f[0].hypot(f[1]) <= 1.0 + 1e-12, "{f:?}");
    }
}

/// A semi-axis ratio outside Kalker's table (whose C11, C22, C23 the flexibilities need) is
/// refused with the range; not-finite creepages give NaN, which the step's checks report,
/// and zero creepage no force.
#[test]
fn bad_table_inputs_are_refused() {
    for bad in [0.05, 10.5, f64::NAN, f64::INFINITY, -1.0] {
        let e = FastsimTable::new(bad, false).unwrap_err();
        assert!(
            e.contains("a/b") && e.contains("0.1") && e.contains("10"),
            "{e}"
        );
    }
    let table = FastsimTable::new(1.0, false).unwrap();
    assert!(table.ratio([f64::NAN, 0.1, 0.0]).iter().all(|v| v.is_nan()));
    assert!(
        table
            .ratio([0.1, f64::INFINITY, 0.0])
            .iter()
            .all(|v| v.is_nan())
    );
    assert_eq!(table.ratio([0.0; 3]), [0.0, 0.0]);
}
