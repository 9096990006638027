//! Time integration of the wagon alone on rigid, perfect rails: Hertz normal contact of 001
//! eq. 6 with lift-off (δ = −z), the explicit method of [`crate::integrator::zhai`] in the
//! stages of [`crate::integrator::stages`], starting from
//! static equilibrium. Used by `shake` (000 §3.1) and by the free-vibration checks. With a
//! [`RailInput`] the rails carry an irregularity, δ = −μ(X) − z (001 eq. 6 with w_R = 0), which
//! each wheel meets at its own track coordinate (the periodic responses of 002).

use crate::contact::hertz_load_n;
use crate::error::SimulationError;
use crate::integrator;
use crate::irregularity::Irregularity;
use crate::wagon::element_state::ElementState;
use crate::wagon::layout::{N_DOF, N_WHEELS, dof_name};
use crate::wagon::model::{ElementForces, Wagon};
use crate::wagon::statics::StaticState;
use crate::wagon::switched_solve::{SwitchedStep, VelocityUpdate};

/// State and workspace of one run; the wagon stays read-only.
pub struct RigidRailRun<'a> {
    wagon: &'a Wagon,
    pub x: [f64; N_DOF],
    pub v: [f64; N_DOF],
    pub a: [f64; N_DOF],
    a_prev: [f64; N_DOF],
    /// Applied generalised forces of the current step (workspace).
    q: [f64; N_DOF],
    /// Element forces of the current step's force evaluation (workspace).
    forces: ElementForces,
    pub wheel_loads_n: [f64; N_WHEELS],
    pub time_s: f64,
    pub step: usize,
    /// The friction memory ([`crate::wagon::element_state`]).
    pub elements: ElementState,
    pub dt_s: f64,
    pub speed_m_s: f64,
    /// γ·Δt of the linearly implicit friction and damping (see `Wagon::accelerations`);
    /// set to 0 for the plain explicit method.
    pub implicit_damping_s: f64,
    /// The rails' irregularity (None: perfect rails).
    pub rail_input: Option<RailInput>,
}

/// An irregularity on the rigid rails: wheel w meets it at X = x_ref0 + v·t + x_w, x_w its
/// offset from the wagon's nominal reference ([`Wagon::wheel_x_offsets_m`]), as in the coupled
/// run.
#[derive(Debug, Clone)]
pub struct RailInput {
    pub irregularity: std::sync::Arc<dyn Irregularity>,
    /// Track coordinate of the nominal reference at t = 0, m.
    pub x_ref0_m: f64,
}

/// A displacement above this is far outside the model (rigid rails, small rotations): the run
/// has diverged.
const MAX_DISPLACEMENT_M: f64 = 1.0;

impl<'a> RigidRailRun<'a> {
    /// Start at rest from a static state (its accelerations are zero by construction), with
    /// the stiff friction and damping linearly implicit (γ = 1.5).
    pub fn from_static(wagon: &'a Wagon, st: &StaticState, dt_s: f64, speed_m_s: f64) -> Self {
        Self {
            wagon,
            x: st.x,
            v: [0.0; N_DOF],
            a: [0.0; N_DOF],
            a_prev: [0.0; N_DOF],
            q: [0.0; N_DOF],
            forces: ElementForces::default(),
            wheel_loads_n: st.wheel_loads_n,
            time_s: 0.0,
            step: 0,
            elements: ElementState::default(),
            dt_s,
            speed_m_s,
            implicit_damping_s: integrator::IMPLICIT_DAMPING_GAMMA * dt_s,
            rail_input: None,
        }
    }

    /// Resume a run at step `step` (> 0, so Zhai's two-step formula applies) from
    /// displacements `x`, velocities `v` and the previous step's accelerations `a_prev`: the
    /// wheel loads and this step's accelerations follow from them, as at the end of a step.
    #[allow(clippy::too_many_arguments)]
    pub fn resume(
        wagon: &'a Wagon,
        x: [f64; N_DOF],
        v: [f64; N_DOF],
        a_prev: [f64; N_DOF],
        step: usize,
        dt_s: f64,
        speed_m_s: f64,
        rail_input: Option<RailInput>,
    ) -> Result<Self, SimulationError> {
        let mut run = Self {
            wagon,
            x,
            v,
            a: a_prev,
            a_prev,
            q: [0.0; N_DOF],
            forces: ElementForces::default(),
            wheel_loads_n: [0.0; N_WHEELS],
            time_s: step as f64 * dt_s,
            step,
            elements: ElementState::default(),
            dt_s,
            speed_m_s,
            implicit_damping_s: integrator::IMPLICIT_DAMPING_GAMMA * dt_s,
            rail_input,
        };
        let mut stages = RigidRailStep {
            run: &mut run,
            external: &mut |_, _| {},
            record: None,
        };
        integrator::Stages::solve_contacts(&mut stages);
        integrator::Stages::finish(&mut stages)?;
        Ok(run)
    }

    /// Start a run at step `step` (> 0) from displacements `x` and velocities `v` alone: the
    /// previous step's accelerations Zhai's two-step formula needs are taken equal to this
    /// step's, ẍ_{n−1} = ẍ(x, ẋ, t_n). That is how a run from static equilibrium starts (its
    /// first step sets ψ = φ = 0 in [`integrator::advance`], the two-step formula with
    /// ẍ_{n−1} = ẍ_n); it perturbs the first step's velocity by φ·Δt·(ẍ_n − ẍ_{n−1}) =
    /// O(Δt²) against a run that carries ẍ_{n−1} on. Only for memoryless force laws: a
    /// switched wedge face's accelerations read ẍ_{n−1} (through its velocity update) and its
    /// stick/slip memory, neither of which (x, ẋ) holds; the caller refuses those.
    #[allow(clippy::too_many_arguments)]
    pub fn start_at(
        wagon: &'a Wagon,
        x: [f64; N_DOF],
        v: [f64; N_DOF],
        step: usize,
        dt_s: f64,
        speed_m_s: f64,
        rail_input: Option<RailInput>,
    ) -> Result<Self, SimulationError> {
        debug_assert!(
            !wagon.has_switched_faces(),
            "start_at needs memoryless forces"
        );
        // The memoryless accelerations do not read the previous ones: any value will do.
        let mut run = Self::resume(wagon, x, v, [0.0; N_DOF], step, dt_s, speed_m_s, rail_input)?;
        run.a_prev = run.a;
        Ok(run)
    }

    /// The previous step's accelerations (Zhai's ẍ_{n−1}).
    pub fn a_prev(&self) -> &[f64; N_DOF] {
        &self.a_prev
    }

    /// One step (the stages of [`integrator::stages`]). `external(t, q)` adds applied
    /// generalised forces at the new time to `q`.
    pub fn step(
        &mut self,
        external: &mut dyn FnMut(f64, &mut [f64; N_DOF]),
        record: Option<&mut ElementForces>,
    ) -> Result<(), SimulationError> {
        integrator::step(&mut RigidRailStep {
            run: self,
            external,
            record,
        })
    }

    /// Mechanical energy at the current state (see [`Wagon::energy_on_rigid_rails_j`]).
    pub fn energy_j(&self) -> f64 {
        self.wagon.energy_on_rigid_rails_j(&self.x, &self.v)
    }
}

/// One step of a [`RigidRailRun`] as the stages of the coupled scheme: the rails are rigid,
/// so there is no track to predict or correct, and the contact is Hertz on the wheels' own
/// penetration δ = −z.
struct RigidRailStep<'r, 'a, 'f> {
    run: &'r mut RigidRailRun<'a>,
    external: &'f mut dyn FnMut(f64, &mut [f64; N_DOF]),
    record: Option<&'f mut ElementForces>,
}

impl integrator::Stages for RigidRailStep<'_, '_, '_> {
    /// Zhai's two-step update from this and the previous step's accelerations.
    fn step_vehicle(&mut self) {
        let r = &mut *self.run;
        integrator::advance(&mut r.x, &mut r.v, &r.a, &r.a_prev, r.dt_s, r.step == 0);
        r.step += 1;
        r.time_s = r.step as f64 * r.dt_s;
    }

    fn predict_track(&mut self) {}

    fn solve_contacts(&mut self) {
        let r = &mut *self.run;
        let c_h = r.wagon.params.wheel_rail.hertz_coefficient_n_per_m1_5;
        let z = r.wagon.wheel_contact_z_m(&r.x);
        let mut depth_m = [0.0; N_WHEELS];
        if let Some(input) = &r.rail_input {
            let x_ref = input.x_ref0_m + r.speed_m_s * r.time_s;
            let off = r.wagon.wheel_x_offsets_m(&r.x);
            depth_m = std::array::from_fn(|w| input.irregularity.vertical_m(w, x_ref + off[w]));
        }
        r.wheel_loads_n = std::array::from_fn(|w| hertz_load_n(c_h, -depth_m[w] - z[w]));
    }

    fn correct_track(&mut self) {}

    /// The accelerations at the new state (the next step's), under the applied forces at the
    /// new time, then the divergence check. The element forces of the solve's own evaluation
    /// advance the friction memory (as in the coupled run: wedge normal forces without their
    /// inertia part); those at the solved accelerations are evaluated only for a step that is
    /// recorded.
    fn finish(&mut self) -> Result<(), SimulationError> {
        let r = &mut *self.run;
        r.q.fill(0.0);
        (self.external)(r.time_s, &mut r.q);
        r.a_prev = r.a;
        if r.wagon.has_switched_faces() {
            // Zhai's next velocity update, v⁺ = v − φ·Δt·ẍ_{n−1} + (1 + φ)·Δt·ẍ_n.
            let base: [f64; N_DOF] =
                std::array::from_fn(|i| r.v[i] - integrator::PHI * r.dt_s * r.a_prev[i]);
            let step = SwitchedStep {
                x: &r.x,
                v: &r.v,
                wheel_loads_n: &r.wheel_loads_n,
                speed_m_s: r.speed_m_s,
                applied_n: Some(&r.q),
                implicit_damping_s: r.implicit_damping_s,
                update: VelocityUpdate {
                    base: &base,
                    gain_s: (1.0 + integrator::PHI) * r.dt_s,
                },
                elements: &r.elements,
                time_s: r.time_s,
            };
            r.wagon
                .accelerations_switched(&step, &mut r.a, &mut r.forces)?;
        } else {
            r.wagon.accelerations(
                &r.x,
                &r.v,
                &r.wheel_loads_n,
                r.speed_m_s,
                Some(&r.q),
                r.implicit_damping_s,
                &mut r.a,
                Some(&mut r.forces),
            );
        }
        if let Some(rec) = self.record.take() {
            let mut q = [0.0; N_DOF];
            r.wagon.forces(
                &r.x,
                &r.v,
                &r.a,
                &r.wheel_loads_n,
                r.speed_m_s,
                &mut q,
                Some(rec),
            );
            r.wagon.copy_switched_wedge_forces(&r.forces, rec);
        }
        integrator::check_finite(
            &r.x,
            &r.v,
            &r.a,
            MAX_DISPLACEMENT_M,
            &dof_name,
            r.time_s,
            r.step,
            r.dt_s,
        )
    }

    /// The friction memory advanced with the power at the step's end, where this scheme
    /// evaluates the forces (right rectangle rule).
    fn advance_elements(&mut self) {
        let r = &mut *self.run;
        r.wagon
            .advance_element_state(&r.forces, r.dt_s, &mut r.elements);
    }
}
