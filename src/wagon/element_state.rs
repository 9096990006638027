//! What the wagon's friction contacts remember from one accepted step to the next: the
//! friction work each wedge face has done, the time it has spent sticking and how often it
//! broke loose (docs/MODEL.md §7, "Element state").
//!
//! The adapter seats' slide pairs (`adapter.longitudinal_lateral = "planar_friction"`, 000 §2,
//! Fig. 6) keep the same memory per seat: friction work (the adapter wear 000 attributes to
//! the seats' dry friction), time in the law's stick band |V| < ε and break-outs.
//!
//! The state is part of the integrated state of a run (the coupled run's
//! `CoupledState::elements`, the rigid-rail run's `RigidRailRun::elements`) and is advanced
//! once per accepted step, in the last stage of [`crate::integrator::stages`], from the
//! kinematics of the step's own force evaluation — never inside the trial evaluations of the
//! implicit solves, so a force law that reads it sees the same value in every evaluation of a
//! step. The friction laws of the wagon today (001 eq. 3) are memoryless and only write it;
//! the friction work is the quantity a wear estimate of the wedge faces needs (wear volume ∝
//! friction work, Archard), and stick time and break-outs describe the stick–slip cycle 000
//! §2 studies.
//!
//! Friction work over a step is the rectangle rule P·Δt with the power P = F·V of the step's
//! force evaluation (first order, like the wagon's time scheme). In the coupled run that is
//! the evaluation Q(x, ẋ) at the step's start on which the implicit solve is built, recorded
//! at no extra cost: its wedge normal forces leave out the wedge inertia m_w·a_w, which the
//! solve adds implicitly (its share of the work, μ·m_w·∫a_w·V dt, is a boundary term that does
//! not grow over cycles; in the 001 passage at μ_w = 0.2, 2.7 Hz the large face works agree
//! within 1 % with an evaluation that includes it, at 0.4 % more instructions per step
//! against 4.5 % for that extra evaluation).
//! On rigid rails it is the evaluation at the step's end with the solved accelerations, inertia
//! included.

use crate::wagon::layout::{N_WEDGES, N_WHEELS};
use crate::wagon::model::{ElementForces, Wagon};
use crate::wagon::switched_friction::FaceMode;

/// One friction face's memory.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct FrictionMemory {
    /// Work done by the friction force, ∫F·V dt, J (≥ 0 when the face dissipates; face 2
    /// `saturated` can return energy in combined motions, see `elements::wedge`).
    pub work_j: f64,
    /// Time spent inside the friction law's stick band |V| < ε, s.
    pub stick_time_s: f64,
    /// Whether the face was in its stick band at the last accepted step.
    pub sticking: bool,
    /// Number of stick → slip transitions (break-outs).
    pub breakouts: u32,
    /// The stick/slip state of a switched face (`switched_friction`; unused otherwise). Runs
    /// start from static equilibrium, stuck.
    #[serde(skip)]
    pub mode: FaceMode,
    /// A switched face's normal force at the last accepted step, N: the bound of its next
    /// step's friction (`switched_friction`, lagged normal force). `None` before the first.
    #[serde(skip)]
    pub normal_n: Option<f64>,
}

impl FrictionMemory {
    /// Advance over one accepted step of `dt_s` with friction power `power_w` and the sliding
    /// speed `speed_m_s` the law is evaluated on, stick band `stick_band_m_s`.
    pub fn advance(&mut self, dt_s: f64, power_w: f64, speed_m_s: f64, stick_band_m_s: f64) {
        self.work_j += power_w * dt_s;
        let sticking = speed_m_s.abs() < stick_band_m_s;
        if sticking {
            self.stick_time_s += dt_s;
        } else if self.sticking {
            self.breakouts += 1;
        }
        self.sticking = sticking;
    }

    /// Advance a switched face (`switched_friction`) over one accepted step: its state
    /// `mode` (a stuck step counts as stick time) and normal force from the step's solve.
    pub fn advance_switched(&mut self, dt_s: f64, power_w: f64, mode: FaceMode, normal_n: f64) {
        self.normal_n = Some(normal_n);
        self.work_j += power_w * dt_s;
        let sticking = mode == FaceMode::Stick;
        if sticking {
            self.stick_time_s += dt_s;
        }
        if !sticking && self.mode == FaceMode::Stick {
            self.breakouts += 1;
        }
        self.sticking = sticking;
        self.mode = mode;
    }
}

/// The memory of every friction face of the wagon.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct ElementState {
    /// Faces 1 (bolster) and 2 (sideframe column) of each wedge, wedge index as
    /// `ElementForces::wedge` (4·bogie + k − 1). Empty-handed (all zero) for a viscously
    /// damped wagon.
    pub wedge_faces: [[FrictionMemory; 2]; N_WEDGES],
    /// The adapter seats' slide pairs, index 2·(wheelset − 1) + side as
    /// `ElementForces::adapter_n`; all zero without them.
    pub adapter_seats: [FrictionMemory; N_WHEELS],
}

impl ElementState {
    /// Total friction work of all wedge faces, J.
    pub fn wedge_work_j(&self) -> f64 {
        self.wedge_faces.iter().flatten().map(|f| f.work_j).sum()
    }

    /// Whether the run had adapter slide pairs (any seat remembers something).
    pub fn has_adapter_seats(&self) -> bool {
        self.adapter_seats
            .iter()
            .any(|s| *s != FrictionMemory::default())
    }
}

impl Wagon {
    /// Advance `state` over one accepted step of `dt_s` from the step's force evaluation
    /// `evaluation`: the wedge forces and sliding speeds (`ElementForces::wedge`) and the
    /// slide pairs' seat friction (`ElementForces::adapter_seat`).
    pub fn advance_element_state(
        &self,
        evaluation: &ElementForces,
        dt_s: f64,
        state: &mut ElementState,
    ) {
        for (pair, (seat, memory)) in self
            .slide_pairs
            .iter()
            .zip(evaluation.adapter_seat.iter().zip(&mut state.adapter_seats))
        {
            memory.advance(
                dt_s,
                seat.dissipation_w(),
                seat.speed_m_s(),
                pair.friction.regularisation_m_s,
            );
        }
        let wedges = &evaluation.wedge;
        for ((wedge, f), faces) in self.wedges.iter().zip(wedges).zip(&mut state.wedge_faces) {
            let [p1, p2] = wedge.face_powers_w(f);
            let [v1, v2] = wedge.law_speeds_m_s(f);
            let switched = wedge.switched();
            let laws = [&wedge.friction_face1, &wedge.friction_face2];
            let normals = [f.n1_n, f.n2_n];
            for (face, (p, v)) in [(p1, v1), (p2, v2)].into_iter().enumerate() {
                if switched[face] {
                    faces[face].advance_switched(dt_s, p, f.modes[face], normals[face]);
                } else {
                    faces[face].advance(dt_s, p, v, laws[face].regularisation_m_s);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A face that slides, sticks for three steps and slides again: one break-out, three
    /// steps of stick time, work the sum of P·Δt.
    #[test]
    fn memory_counts_stick_time_and_breakouts() {
        let mut m = FrictionMemory::default();
        let dt = 1e-3;
        let speeds = [0.1, 0.001, -0.002, 0.0, 0.05, 0.06];
        for v in speeds {
            m.advance(dt, 10.0, v, 0.006);
        }
        assert_eq!(m.breakouts, 1);
        assert!((m.stick_time_s - 3.0 * dt).abs() < 1e-15);
        assert!((m.work_j - 6.0 * 10.0 * dt).abs() < 1e-12);
        assert!(!m.sticking);
    }
}
