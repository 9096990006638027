//! Time integration of the track: Newmark's average-acceleration method (trapezoidal rule,
//! β = 1/4, γ = 1/2; Newmark 1959, J. Eng. Mech. Div. ASCE 85(EM3) 67–94).
//!
//! Why this method: the track's modal spectrum spans from the ~100 Hz track resonance to the
//! Timoshenko shear and torsion branches at tens of kHz. Average acceleration is unconditionally
//! stable and, for the undamped linear track, conserves ½q̇ᵀMq̇ + ½qᵀKq exactly (no numerical
//! dissipation; its only error is a period elongation ≈ (ωΔt)²/12 per mode), so those stiff modes
//! never limit the coupled step (2×10⁻⁴ s by default, set by the wagon's stiff springs). The effective
//! matrix K + (2/Δt)·C + (4/Δt²)·M is constant and is factorised once (structure and
//! elimination in [`super::solve`]); a step forms the right-hand side, solves and updates the
//! state in a few O(n_dof) sweeps over contiguous slices, with no allocation
//! (module `uncoupled_step` when n_m < N_s, `aliased_step` otherwise, `pad_step` for
//! distributed seats with n_m ≥ N_s, whose classes are dense). The rail's own damping
//! C_r (η > 0, [`super::modes`]) is in A, and its right-hand-side term C_r·(2/Δt·q + q̇) is
//! added to the load before the kernel runs; with η = 0 nothing is added.
//!
//! Step (Hughes 2000, The Finite Element Method, §9.1.1, β = 1/4, γ = 1/2):
//!
//! ```text
//! A·q₊ = f₊ + M·(4/Δt²·q + 4/Δt·q̇ + q̈) + C·(2/Δt·q + q̇),   A = K + 2/Δt·C + 4/Δt²·M
//! q̈₊ = 4/Δt²·(q₊ − q) − 4/Δt·q̇ − q̈,   q̇₊ = q̇ + Δt/2·(q̈ + q̈₊)
//! ```

use super::aliased_step::AliasedStep;
use super::model::TrackModel;
use super::modes::PointShape;
use super::newmark::NewmarkCoefficients;
use super::pad_step::PadStep;
use super::supports::SupportField;
use super::uncoupled_step::{UncoupledStep, pair_inverses};
use crate::error::SimulationError;

/// Modal displacement, velocity and acceleration of the track.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackState {
    pub q: Vec<f64>,
    pub qd: Vec<f64>,
    pub qdd: Vec<f64>,
}

impl TrackState {
    /// The track at rest, undeformed.
    pub fn at_rest(model: &TrackModel) -> Self {
        let n = model.n_dof();
        TrackState {
            q: vec![0.0; n],
            qd: vec![0.0; n],
            qdd: vec![0.0; n],
        }
    }
}

impl TrackState {
    /// `Ok` if q and q̇ are finite; otherwise a [`SimulationError::Diverged`] naming the first
    /// non-finite DOF, the time and the step. The track alone is linear and unconditionally
    /// stable, so a non-finite state means a non-finite force came in.
    pub fn check_finite(
        &self,
        model: &TrackModel,
        time_s: f64,
        step: usize,
        dt_s: f64,
    ) -> Result<(), SimulationError> {
        let bad = self.q.iter().chain(&self.qd).position(|v| !v.is_finite());
        match bad {
            None => Ok(()),
            Some(j) => {
                let n = self.q.len();
                let (i, what, value) = if j < n {
                    (j, "", self.q[j])
                } else {
                    (j - n, " velocity", self.qd[j - n])
                };
                Err(SimulationError::Diverged {
                    time_s,
                    step,
                    dt_s,
                    dof: format!("{}{what}", model.dof_name(i)),
                    value,
                    cause: "a non-finite force on the track (the linear track integrator is unconditionally stable)".into(),
                })
            }
        }
    }
}

/// Newmark average-acceleration stepper; owns the factorised effective matrix and its workspace.
#[derive(Debug, Clone)]
pub struct TrackStepper {
    dt_s: f64,
    kernel: Kernel,
    /// Per mode n, ∂w_n(t + Δt)/∂f_n: how the vertical modal displacement at the end of a step
    /// answers the vertical modal load of that step ([`Self::vertical_step_compliance_m_per_n`]).
    vertical_compliance: Vec<f64>,
    /// Scratch state for [`Self::add_load_response`] on the aliased kernel.
    response: TrackState,
    /// The rail's own damping, when η > 0 (`None` keeps the undamped arithmetic exactly).
    rail_damping: Option<RailDampingLoad>,
}

/// The rail damping's part of the step's right-hand side, C_r·(a1·q + q̇), depends only on the
/// state at t; the kernels (whose factorised A already holds a1·C_r) take it as an extra load.
#[derive(Debug, Clone)]
struct RailDampingLoad {
    a1: f64,
    c: Vec<f64>,
    /// Scratch: f₊ + C_r·(a1·q + q̇).
    load: Vec<f64>,
}

impl RailDampingLoad {
    fn fill(&mut self, st: &TrackState, f_next: &[f64]) -> &[f64] {
        let a1 = self.a1;
        for ((((l, f), c), q), v) in self
            .load
            .iter_mut()
            .zip(f_next)
            .zip(&self.c)
            .zip(&st.q)
            .zip(&st.qd)
        {
            *l = f + c * (a1 * q + v);
        }
        &self.load
    }
}

/// Which step kernel: the per-mode one when no two modes share a seat pattern (n_m < N_s), the
/// alias-class one (rank-one coupling per class) otherwise, the dense-class one for distributed
/// seats with n_m ≥ N_s. Same equations, different layout.
#[derive(Debug, Clone)]
enum Kernel {
    Uncoupled(Box<UncoupledStep>),
    Aliased(Box<AliasedStep>),
    Pad(Box<PadStep>),
}

impl Kernel {
    fn step(&mut self, st: &mut TrackState, f: &[f64]) {
        match self {
            Kernel::Uncoupled(k) => k.step(&mut st.q, &mut st.qd, &mut st.qdd, f),
            Kernel::Aliased(k) => k.step(&mut st.q, &mut st.qd, &mut st.qdd, f),
            Kernel::Pad(k) => k.step(&mut st.q, &mut st.qd, &mut st.qdd, f),
        }
    }
}

impl TrackStepper {
    /// Factorise K + (2/Δt)·C + (4/Δt²)·M for the step `dt_s`.
    pub fn new(model: &TrackModel, dt_s: f64) -> Result<Self, SimulationError> {
        if !(dt_s.is_finite() && dt_s > 0.0) {
            return Err(SimulationError::LinearAlgebra {
                what: "track stepper".into(),
                detail: format!("time step {dt_s} s must be finite and > 0"),
            });
        }
        let coefficients = NewmarkCoefficients::new(dt_s);
        let dense = model.supports().chains.iter().any(|c| c.gram.is_some());
        let kernel = match UncoupledStep::new(model, coefficients) {
            Some(k) => Kernel::Uncoupled(Box::new(k)),
            None if dense => Kernel::Pad(Box::new(PadStep::new(model, coefficients))),
            None => Kernel::Aliased(Box::new(AliasedStep::new(model, coefficients))),
        };
        let [vertical_compliance, _, _] =
            pair_inverses(model, SupportField::Vertical, &coefficients);
        Ok(TrackStepper {
            dt_s,
            kernel,
            vertical_compliance,
            response: TrackState::at_rest(model),
            rail_damping: model.rail_damping_diag().map(|c| RailDampingLoad {
                a1: coefficients.a1,
                c: c.to_vec(),
                load: vec![0.0; c.len()],
            }),
        })
    }

    /// One-step compliance between two points of one rail, m/N: the change of the rail's
    /// vertical displacement at `at` at the end of a step per newton of extra downward load at
    /// `load` during that step, Σ_n sin(k_n·X_at)·c_n·sin(k_n·X_load) with c_n the Newmark
    /// compliance of mode n (the displacement entry of the inverse of K + (4/Δt²)·M + seat,
    /// `uncoupled_step::pair_inverses`). The step is linear in the load, so this is exact for
    /// n_m < N_s (the rails and their modes are independent there); for n_m ≥ N_s it leaves out
    /// the seats' coupling of aliased modes. The coupled run uses it to make the wheel–rail
    /// contact implicit ([`crate::simulation::coupled`]). Points on different rails: 0.
    pub fn vertical_step_compliance_m_per_n(&self, at: &PointShape, load: &PointShape) -> f64 {
        at.sin
            .iter()
            .zip(&load.sin)
            .zip(&self.vertical_compliance)
            .map(|((a, b), c)| a * c * b)
            .sum()
    }

    /// [`Self::vertical_step_compliance_m_per_n`] between every pair a ≤ b of `points` (one
    /// rail's wheels), each handed to `write(a, b, compliance)`. For four points (the wagon's
    /// wheels on one rail) the ten sums share one pass over the modes and the products
    /// sin(k_n·X_a)·c_n; each sum Σ_n (sin(k_n·X_a)·c_n)·sin(k_n·X_b) is still taken in mode
    /// order from −0 (as `Iterator::sum` of f64 starts), so it is the single one to the bit.
    pub fn vertical_step_compliances_m_per_n(
        &self,
        points: &[&PointShape],
        mut write: impl FnMut(usize, usize, f64),
    ) {
        let [p0, p1, p2, p3] = points else {
            for (a, at) in points.iter().enumerate() {
                for (b, load) in points.iter().enumerate().skip(a) {
                    write(a, b, self.vertical_step_compliance_m_per_n(at, load));
                }
            }
            return;
        };
        let mut sums = [-0.0; 10];
        for ((((c, s0), s1), s2), s3) in self
            .vertical_compliance
            .iter()
            .zip(&p0.sin)
            .zip(&p1.sin)
            .zip(&p2.sin)
            .zip(&p3.sin)
        {
            let s = [*s0, *s1, *s2, *s3];
            let sc = s.map(|s| s * c);
            let mut pair = 0;
            for (a, sca) in sc.iter().enumerate() {
                for sb in &s[a..] {
                    sums[pair] += sca * sb;
                    pair += 1;
                }
            }
        }
        let mut pair = 0;
        for a in 0..4 {
            for b in a..4 {
                write(a, b, sums[pair]);
                pair += 1;
            }
        }
    }

    pub fn dt_s(&self) -> f64 {
        self.dt_s
    }

    /// Advance one step with the generalized force at t+dt.
    pub fn step(&mut self, st: &mut TrackState, f_next: &[f64]) {
        let f_next = match &mut self.rail_damping {
            Some(d) => d.fill(st, f_next),
            None => f_next,
        };
        self.kernel.step(st, f_next);
    }

    /// Correct a state just produced by [`Self::step`] for an extra load `df` in that step
    /// (non-zero in vertical-displacement entries only, as wheel loads are): the result is what
    /// the step would have given with f_next + df. The step is linear in the load; the
    /// per-mode kernel adds the answer directly, the other two by stepping a state at rest
    /// under df (from rest, the step returns exactly its answer to the load).
    pub fn add_load_response(&mut self, st: &mut TrackState, df: &[f64]) {
        match &mut self.kernel {
            Kernel::Uncoupled(k) => {
                k.add_vertical_load_response(&mut st.q, &mut st.qd, &mut st.qdd, df)
            }
            kernel => {
                let r = &mut self.response;
                for v in [&mut r.q, &mut r.qd, &mut r.qdd] {
                    v.iter_mut().for_each(|x| *x = 0.0);
                }
                kernel.step(r, df);
                for (s, d) in [
                    (&mut st.q, &r.q),
                    (&mut st.qd, &r.qd),
                    (&mut st.qdd, &r.qdd),
                ] {
                    s.iter_mut().zip(d.iter()).for_each(|(s, d)| *s += d);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::model::tests::{four_wheel_shapes, model_001};
    use crate::track::{Rail, TrackParams};
    use std::path::Path;

    /// The pairwise compliances are the single ones to the bit, for four points (the shared
    /// pass) and for three (one at a time), and each pair is reported once, a ≤ b. The single
    /// compliance is itself checked against a step's answer to a unit load (the step from rest
    /// under a load at b, read at a: exact for n_m < N_s, to round-off).
    #[test]
    fn pairwise_compliances_are_the_single_ones() {
        let model = model_001();
        let mut stepper = TrackStepper::new(&model, 1e-4).unwrap();
        let shapes = four_wheel_shapes(&model);
        for count in [4, 3] {
            let points: Vec<&PointShape> = shapes[..count].iter().collect();
            let mut seen = vec![vec![0; count]; count];
            stepper.vertical_step_compliances_m_per_n(&points, |a, b, c| {
                assert!(a <= b);
                seen[a][b] += 1;
                let single = stepper.vertical_step_compliance_m_per_n(points[a], points[b]);
                assert_eq!(
                    c.to_bits(),
                    single.to_bits(),
                    "{count} points, pair {a} {b}"
                );
            });
            for (a, row) in seen.iter().enumerate() {
                for (b, &n) in row.iter().enumerate() {
                    assert_eq!(n, usize::from(a <= b), "{count} points, pair {a} {b}");
                }
            }
        }
        let mut f = vec![0.0; model.n_dof()];
        model.add_point_load(Rail::Left, &shapes[2], -1.0, 0.0, 0.0, &mut f);
        let mut st = TrackState::at_rest(&model);
        stepper.step(&mut st, &f);
        let w = -model.rail_point(Rail::Left, &shapes[0], &st.q).w_m;
        let c = stepper.vertical_step_compliance_m_per_n(&shapes[0], &shapes[2]);
        // The same modal sums by another route (the step's own solve): round-off only.
        assert!(
            (w - c).abs() <= 1e-9 * c.abs(),
            "step {w} vs compliance {c}"
        );
    }

    /// The per-mode kernel and the general alias-class kernel are the same arithmetic: on the one- and
    /// two-layer tracks (n_m < N_s, where both apply), without and with rail damping, 2000 steps
    /// under a load with both lateral and torsional parts must agree to round-off (1e-9 of the
    /// largest displacement).
    #[test]
    fn uncoupled_and_chain_kernels_agree() {
        for (name, eta) in [
            ("sun_cole_2006", 0.0),
            ("nielsen_igeland_1995", 0.0),
            ("sun_cole_2006", 0.02),
            ("nielsen_igeland_1995", 0.02),
        ] {
            let file = format!("{}/track_models/{name}.toml", env!("CARGO_MANIFEST_DIR"));
            let mut p = TrackParams::load(Path::new(&file)).unwrap();
            p.track.rail_loss_factor = eta;
            let model = TrackModel::new(&p).unwrap();
            let mut fast = TrackStepper::new(&model, 5e-5).unwrap();
            assert!(matches!(fast.kernel, Kernel::Uncoupled(_)));
            let mut general = fast.clone();
            let c = NewmarkCoefficients {
                a0: 4.0 / 25e-10,
                a1: 2.0 / 5e-5,
                a2: 4.0 / 5e-5,
                half_dt: 2.5e-5,
            };
            general.kernel = Kernel::Aliased(Box::new(AliasedStep::new(&model, c)));
            let mut shape = model.point_shape();
            model.shape_at(33.3, &mut shape);
            let mut f = vec![0.0; model.n_dof()];
            model.add_point_load(Rail::Right, &shape, -1e5, 2e4, 1e3, &mut f);
            let (mut a, mut b) = (TrackState::at_rest(&model), TrackState::at_rest(&model));
            for _ in 0..2000 {
                fast.step(&mut a, &f);
                general.step(&mut b, &f);
            }
            let scale = b.q.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let diff =
                a.q.iter()
                    .zip(&b.q)
                    .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
            assert!(
                diff < 1e-9 * scale,
                "{name}: kernels differ by {diff} (scale {scale})"
            );
        }
    }
}
