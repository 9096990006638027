//! The coupled wagon–track system and its time step.
//!
//! Sub-systems (001 §2): a vehicle ([`crate::vehicle::Vehicle`]: the 66-DOF wagon of
//! [`crate::wagon`] by default, or a single wheelset), a track ([`crate::track::Track`]: the
//! two modal rails of 001 by default, or the lumped track of the P2 model), joined at the
//! vehicle's N wheels (eight for the wagon) by the Hertz contact of 001 eq. 6
//! ([`crate::contact`]) acting at the moving points
//! X_i(t) = X_ref(t) + x_i, X_ref = X_ref0 + v·t. The model, its state and its step are
//! generic over the vehicle, its wheel count and the track (static dispatch: the step is
//! compiled for each vehicle and track, its N×N contact arrays on the stack).
//!
//! # Time integration
//! One step is the stages of [`crate::integrator::stages`] (step the wagon, predict the track,
//! solve the contacts, correct the track, finish), implemented by `CoupledStep` below
//! (docs/MODEL.md §7). A partitioned scheme, each part with the method that suits its
//! stiffness:
//! - wagon: semi-implicit (symplectic) Euler, v⁺ = v + Δt·a, x⁺ = x + Δt·v⁺, with the
//!   accelerations from (M + M_w + Δt·C)·a = Q(x, v) ([`Vehicle::accelerations_damped`]; for
//!   the wagon `src/wagon/implicit.rs`): the wedge inertia of 001 eq. 2 and the tangent damping C of the
//!   regularised friction (001 eq. 3), creep and dampers are implicit, so the ~2 MN·s/m slope of
//!   eq. 3 inside its 6 mm/s band does not limit the step (an explicit method needs Δt < 7 µs and
//!   rings spuriously above ~2 µs); the step is then limited by the stiff springs (≈ 0.5 ms);
//! - track: Newmark average acceleration ([`crate::track::TrackStepper`]), unconditionally
//!   stable and energy-conserving, so the kHz shear and torsion modes of the Timoshenko rails do
//!   not constrain the step;
//! - contact: solved at t + Δt together with the rails' answer to it
//!   ([`crate::simulation::implicit_contact`]): the track is stepped under the previous loads
//!   at the new wheel positions, the N Hertz equations F = C_H·max(w − r − z, 0)^{3/2} are
//!   solved with w corrected by the rails' one-step compliance, and the step is corrected for
//!   the load change (exact, the step being linear in the load). For n_m < N_s (001's 120 modes
//!   on 146 spans) the compliance is exact and the wheel loads match the end-of-step rail; for
//!   n_m ≥ N_s it leaves out the seats' coupling of aliased modes (its diagonal is 2–5 % low
//!   there), so a small explicit remainder k_H·ΔC ≈ 0.02 is left. Either way the coupling has
//!   no stability limit of its own: evaluating the
//!   Hertz law on the predicted rail instead (explicit) chattered without bound above
//!   Δt ≈ 2×10⁻⁴ s at n_m = 120 and at 2×10⁻⁴ s with n_m = 240 — k_H ≈ 1.2×10⁹ N/m on a rail
//!   whose one-step effective mass is ≈ 20 kg (`tests/sim_physics.rs` checks both).
//!
//! Accuracy: first order in Δt. Step convergence over the whole 001 sweep (README, "Time step
//! and accuracy"; `tests/sim_physics.rs` asserts < 0.5 % at μ_w = 0.3, 4 Hz and μ_w = 0.2,
//! 3 Hz): at the default Δt = 2×10⁻⁴ s, φ changes by at most 0.2 % (0.3 % over all eight
//! wheels) when the step halves, and by at most 0.06 % (0.1 %) when 1×10⁻⁴ s halves, the
//! friction-controlled resonance band (2.7–3 Hz) included. That needs the centre-bowl friction
//! implicit on both the bolster's and the car body's side (`src/wagon/implicit.rs`); with the
//! car body's side explicit φ was 1–5 % low in the band at Δt = 1e-4 s.

use crate::error::SimulationError;
use crate::integrator::{self, Stages};
use crate::irregularity::Irregularity;
use crate::simulation::implicit_contact::ContactProblem;
use crate::simulation::static_contact::WheelCompliance;
use crate::track::interface::{Track, TrackStep};
use crate::track::modal_track::ModalTrack;
use crate::track::{Rail, TrackState};
use crate::vehicle::{RailContact, Vehicle};
use crate::wagon::{ElementForces, ElementState, N_WHEELS, Wagon};

/// Rail of each wheel of the wagon: wheel index 2·(wheelset − 1) + {0 left, 1 right}.
pub const WHEEL_RAIL: [Rail; N_WHEELS] = <Wagon as Vehicle<N_WHEELS>>::WHEEL_RAIL;

/// Everything that stays constant during a run: vehicle `V` with `N` wheels (by default the
/// wagon) on track `T` (by default the modal rails of 001, [`ModalTrack`]).
pub struct CoupledModel<V: Vehicle<N> = Wagon, const N: usize = N_WHEELS, T: Track = ModalTrack> {
    pub vehicle: V,
    pub track: T,
    pub irregularity: std::sync::Arc<dyn Irregularity>,
    pub c_h: f64,
    pub speed_m_s: f64,
    /// Track coordinate of the car-body centre at t = 0, m.
    pub x_ref0_m: f64,
    pub dt_s: f64,
}

/// The state that integrates, of a vehicle with `N` wheels whose elements remember `M`.
#[derive(Clone)]
pub struct CoupledState<M = ElementState, const N: usize = N_WHEELS> {
    pub time_s: f64,
    pub step: usize,
    pub x: Vec<f64>,
    pub v: Vec<f64>,
    pub a: Vec<f64>,
    pub track: TrackState,
    /// Wheel loads at `time_s`, N.
    pub loads_n: [f64; N],
    /// Rail-top deflection under each wheel at `time_s`, m (z up).
    pub rail_w_m: [f64; N],
    /// The vehicle's element memory ([`Vehicle::Memory`]; the wagon's friction memory,
    /// [`crate::wagon::element_state`]).
    pub elements: M,
}

/// Scratch memory, allocated once; nothing in it carries over from one step to the next
/// (the state is all in [`CoupledState`]), so a fresh workspace continues a run exactly.
/// `E`: the vehicle's element forces ([`Vehicle::Evaluation`]); `T` the track.
pub struct Workspace<E = ElementForces, const N: usize = N_WHEELS, T: Track = ModalTrack> {
    stepper: T::Stepper,
    f_track: Vec<f64>,
    /// Whether `f_track` holds lateral loads or torques (then clearing it clears them too).
    f_track_lateral: bool,
    shapes: Vec<T::Shape>,
    /// Element forces of the last step whose detail was asked for.
    pub elements: E,
    /// Between the stages of one step: the element forces of the wagon's force evaluation,
    /// the time at its end, the wheels' contact-point displacements, the trial (start-of-step)
    /// loads and the rail under them.
    evaluation: E,
    t_next_s: f64,
    wheel_x_m: [f64; N],
    wheel_z_m: [f64; N],
    trial_loads_n: [f64; N],
    rail_trial_m: [f64; N],
    /// With `track.static_correction`: the truncated modes' static flexibility between the
    /// wheels at this step's positions ([`crate::track::static_correction`]).
    residual_m_per_n: Option<[[f64; N]; N]>,
    /// A failure of this step's constraint settling ([`Vehicle::step_accelerations`], e.g.
    /// switched friction with no consistent stick/slip state), reported by `finish`.
    switch_error: Option<SimulationError>,
}

/// The state of a coupled model with vehicle `V`.
pub type StateOf<V, const N: usize> = CoupledState<<V as Vehicle<N>>::Memory, N>;
/// The workspace of a coupled model with vehicle `V` on track `T`.
pub type WorkspaceOf<V, const N: usize, T = ModalTrack> =
    Workspace<<V as Vehicle<N>>::Evaluation, N, T>;

impl<V: Vehicle<N>, const N: usize, T: Track> CoupledModel<V, N, T> {
    /// The static flexibility R_ij the track leaves out between the wheels with shapes
    /// `shapes`, m/N, downward per downward load (for the modal track with
    /// `track.static_correction`, [`crate::track::static_correction`]); `None` without it.
    fn static_residual_m_per_n(&self, shapes: &[T::Shape]) -> Option<[[f64; N]; N]> {
        self.track.static_residual_m_per_n(&V::WHEEL_RAIL, shapes)
    }

    /// The shapes of the wheels at track coordinates `xs`.
    fn wheel_shapes(&self, xs: &[f64; N]) -> Vec<T::Shape> {
        let mut shapes = vec![self.track.point_shape(); N];
        self.track.wheel_shapes(xs, &mut shapes);
        shapes
    }

    /// Wheel track coordinates X_i at time `t_s` for wagon displacement `x`.
    fn wheel_positions_m(&self, t_s: f64, x: &[f64]) -> [f64; N] {
        let x_ref = self.x_ref0_m + self.speed_m_s * t_s;
        let off = self.vehicle.wheel_x_offsets_m(x);
        std::array::from_fn(|i| x_ref + off[i])
    }

    /// Static equilibrium of the vehicle on the flexible track at t = 0 (docs/MODEL.md §2: every
    /// simulation starts from it), and the matching track state.
    pub fn static_state(&self) -> Result<StateOf<V, N>, SimulationError> {
        let n_dof = self.vehicle.n_dof();
        let zero = vec![0.0; n_dof];
        let xs = self.wheel_positions_m(0.0, &zero);
        let shapes = self.wheel_shapes(&xs);
        let n = self.track.n_dof();
        let mut g = [[0.0; N]; N];
        let mut f = vec![0.0; n];
        for j in 0..N {
            f.iter_mut().for_each(|v| *v = 0.0);
            self.track
                .add_point_load(V::WHEEL_RAIL[j], &shapes[j], -1.0, 0.0, 0.0, &mut f);
            let q = self.track.static_solve(&f);
            for i in 0..N {
                g[i][j] = -self.track.rail_point(V::WHEEL_RAIL[i], &shapes[i], &q).w_m;
            }
        }
        let residual = self.static_residual_m_per_n(&shapes);
        if let Some(r) = &residual {
            for (gi, ri) in g.iter_mut().zip(r) {
                gi.iter_mut().zip(ri).for_each(|(a, b)| *a += b);
            }
        }
        let compliance = WheelCompliance {
            g_m_per_n: g,
            depth_m: std::array::from_fn(|i| self.irregularity.vertical_m(i, xs[i])),
            c_h: self.c_h,
        };
        let mut failure = None;
        let st = self.vehicle.static_equilibrium(&mut |z: &[f64; N]| {
            compliance.loads(z).unwrap_or_else(|e| {
                failure = Some(e);
                [0.0; N]
            })
        })?;
        if let Some(e) = failure {
            return Err(e);
        }
        let loads = st.wheel_loads_n;
        // The rail's deflection bowl travels with the wheels: start the track in that
        // quasi-steady state, q(t) = q_static(X(t)), with q̇ and q̈ from central differences
        // over one step, so the first step does not see a bowl left behind (without this the
        // wheel loads ring by ~0.5 % for a few milliseconds).
        let h = self.dt_s;
        let bowl = |t: f64| {
            let xs_t = self.wheel_positions_m(t, &st.x);
            self.track_static(&xs_t, &loads)
        };
        let (q_minus, q, q_plus) = (bowl(-h), bowl(0.0), bowl(h));
        let qd = q_plus
            .iter()
            .zip(&q_minus)
            .map(|(p, m)| (p - m) / (2.0 * h))
            .collect();
        let qdd = q_plus
            .iter()
            .zip(&q)
            .zip(&q_minus)
            .map(|((p, c), m)| (p - 2.0 * c + m) / (h * h))
            .collect();
        let mut rail_w_m =
            std::array::from_fn(|i| self.track.rail_point(V::WHEEL_RAIL[i], &shapes[i], &q).w_m);
        add_residual(&mut rail_w_m, residual.as_ref(), &loads);
        Ok(CoupledState {
            time_s: 0.0,
            step: 0,
            x: st.x,
            v: vec![0.0; n_dof],
            a: vec![0.0; n_dof],
            track: TrackState { q, qd, qdd },
            loads_n: loads,
            rail_w_m,
            elements: V::Memory::default(),
        })
    }

    /// Static track displacement under wheel loads `loads_n` at track coordinates `xs`.
    fn track_static(&self, xs: &[f64; N], loads_n: &[f64; N]) -> Vec<f64> {
        let shapes = self.wheel_shapes(xs);
        let mut f = vec![0.0; self.track.n_dof()];
        for (i, shape) in shapes.iter().enumerate() {
            self.track
                .add_point_load(V::WHEEL_RAIL[i], shape, -loads_n[i], 0.0, 0.0, &mut f);
        }
        self.track.static_solve(&f)
    }

    pub fn workspace(&self) -> Result<WorkspaceOf<V, N, T>, SimulationError> {
        let n = self.track.n_dof();
        Ok(Workspace {
            stepper: self.track.stepper(self.dt_s)?,
            f_track: vec![0.0; n],
            f_track_lateral: false,
            shapes: (0..N).map(|_| self.track.point_shape()).collect(),
            elements: V::Evaluation::default(),
            evaluation: V::Evaluation::default(),
            t_next_s: 0.0,
            wheel_x_m: [0.0; N],
            wheel_z_m: [0.0; N],
            trial_loads_n: [0.0; N],
            rail_trial_m: [0.0; N],
            residual_m_per_n: None,
            switch_error: None,
        })
    }

    /// Advance the coupled system by one step: the stages of [`integrator::stages`] (module
    /// doc for the scheme). `detail`: also compute the rail deflections under the wheels and
    /// the element forces of the step (into `ws.elements`), for observers that record them.
    pub fn step(
        &self,
        s: &mut StateOf<V, N>,
        ws: &mut WorkspaceOf<V, N, T>,
        detail: bool,
    ) -> Result<(), SimulationError> {
        integrator::step(&mut CoupledStep {
            model: self,
            s,
            ws,
            detail,
        })
    }

    /// The track's generalised force vector under wheel loads `loads_n` at the wheels' shapes
    /// and, with `contacts`, the lateral contact forces and the torques of both about the
    /// rails' axes ([`Track::contact_torque_nm`]; 001 §2.3: the interface forces the rails
    /// receive). In a passage without lateral excitation (001's) the lateral forces and
    /// torques are zero and the force vector's lateral entries stay untouched.
    fn load_track(
        &self,
        loads_n: &[f64; N],
        contacts: Option<&[RailContact; N]>,
        ws: &mut WorkspaceOf<V, N, T>,
    ) {
        self.track.clear_loads(&mut ws.f_track, ws.f_track_lateral);
        let lateral: [(f64, f64); N] = std::array::from_fn(|i| {
            contacts.map_or((0.0, 0.0), |c| {
                let fy = c[i].lateral_force_n;
                let torque = self.track.contact_torque_nm(
                    V::WHEEL_RAIL[i],
                    c[i].contact_y_m,
                    -loads_n[i],
                    fy,
                );
                (fy, torque)
            })
        });
        ws.f_track_lateral = lateral.iter().any(|&(fy, mx)| fy != 0.0 || mx != 0.0);
        if ws.f_track_lateral {
            for (i, shape) in ws.shapes.iter().enumerate() {
                let (fy, mx) = lateral[i];
                self.track.add_point_load(
                    V::WHEEL_RAIL[i],
                    shape,
                    -loads_n[i],
                    fy,
                    mx,
                    &mut ws.f_track,
                );
            }
            return;
        }
        // Vertical loads alone: per rail, its wheels in order (one pass for the modal rails).
        for rail in [Rail::Left, Rail::Right] {
            let mut loads = [(&ws.shapes[0], 0.0); N];
            let mut count = 0;
            for (i, shape) in ws.shapes.iter().enumerate() {
                if V::WHEEL_RAIL[i] == rail {
                    loads[count] = (shape, -loads_n[i]);
                    count += 1;
                }
            }
            self.track
                .add_vertical_point_loads(rail, &loads[..count], &mut ws.f_track);
        }
    }

    /// Stop at once, with a diagnosis, when the state stops being finite or physical (a wagon
    /// displacement beyond 1 m means the model left its range long before it overflowed).
    fn check_finite(&self, s: &StateOf<V, N>) -> Result<(), SimulationError> {
        if let Some(i) = s.loads_n.iter().position(|f| !f.is_finite()) {
            return Err(SimulationError::Diverged {
                time_s: s.time_s,
                step: s.step,
                dt_s: self.dt_s,
                dof: format!("wheel load {}", self.vehicle.wheel_name(i)),
                value: s.loads_n[i],
                cause: "the rail or wheel displacement under this wheel is not finite: the track \
                        or the wheelset diverged; reduce solver.time_step_s"
                    .into(),
            });
        }
        crate::integrator::check_finite(
            &s.x,
            &s.v,
            &s.a,
            1.0,
            &|i| self.vehicle.dof_name(i),
            s.time_s,
            s.step,
            self.dt_s,
        )
    }
}

/// The truncated modes' static deflection under the wheels, w_i −= Σ_j R_ij·F_j (z up, loads
/// pressing down), when the track has the static correction.
fn add_residual<const N: usize>(
    rail_w_m: &mut [f64; N],
    residual: Option<&[[f64; N]; N]>,
    loads_n: &[f64; N],
) {
    if let Some(r) = residual {
        for (w, ri) in rail_w_m.iter_mut().zip(r) {
            *w -= ri.iter().zip(loads_n).map(|(a, f)| a * f).sum::<f64>();
        }
    }
}

/// One step of the coupled system as the stages of [`integrator::stages`].
struct CoupledStep<'a, V: Vehicle<N>, const N: usize, T: Track> {
    model: &'a CoupledModel<V, N, T>,
    s: &'a mut StateOf<V, N>,
    ws: &'a mut WorkspaceOf<V, N, T>,
    detail: bool,
}

impl<V: Vehicle<N>, const N: usize, T: Track> Stages for CoupledStep<'_, V, N, T> {
    /// Semi-implicit Euler, v⁺ = v + Δt·a, x⁺ = x + Δt·v⁺, with a from the linearly implicit
    /// solve under the start-of-step wheel loads (docs/MODEL.md §7, step 1).
    fn step_vehicle(&mut self) {
        let (m, s, ws) = (self.model, &mut *self.s, &mut *self.ws);
        let dt = m.dt_s;
        ws.switch_error = m
            .vehicle
            .step_accelerations(
                &s.x,
                &s.v,
                &s.loads_n,
                m.speed_m_s,
                dt,
                s.time_s,
                &s.elements,
                &mut s.a,
                &mut ws.evaluation,
            )
            .err();
        for ((x, v), a) in s.x.iter_mut().zip(s.v.iter_mut()).zip(&s.a) {
            *v += dt * a;
            *x += dt * *v;
        }
    }

    /// The track stepped under the start-of-step loads at the wheels' new positions: the
    /// normal loads and, from the vehicle's force evaluation at the step's start, the lateral
    /// contact forces (explicit over the step, like the vehicle's own forces).
    fn predict_track(&mut self) {
        let (m, s, ws) = (self.model, &mut *self.s, &mut *self.ws);
        ws.t_next_s = s.time_s + m.dt_s;
        let xs = m.wheel_positions_m(ws.t_next_s, &s.x);
        ws.wheel_x_m = xs;
        ws.wheel_z_m = m.vehicle.wheel_contact_z_m(&s.x);
        m.track.wheel_shapes(&xs, &mut ws.shapes);
        let trial_loads = s.loads_n;
        ws.trial_loads_n = trial_loads;
        let contacts = if m.track.takes_lateral_loads() {
            m.vehicle.rail_contacts(&s.x, &ws.evaluation)
        } else {
            None
        };
        m.load_track(&trial_loads, contacts.as_ref(), ws);
        ws.stepper.step(&mut s.track, &ws.f_track);
        ws.rail_trial_m = std::array::from_fn(|i| {
            m.track
                .rail_vertical_m(V::WHEEL_RAIL[i], &ws.shapes[i], &s.track.q)
        });
        ws.residual_m_per_n = m.static_residual_m_per_n(&ws.shapes);
        add_residual(
            &mut ws.rail_trial_m,
            ws.residual_m_per_n.as_ref(),
            &trial_loads,
        );
    }

    /// The N Hertz contacts solved with the rails' one-step compliance
    /// ([`crate::simulation::implicit_contact`]).
    fn solve_contacts(&mut self) {
        let (m, s, ws) = (self.model, &mut *self.s, &mut *self.ws);
        let wheel: [f64; N] = std::array::from_fn(|i| {
            m.irregularity.vertical_m(i, ws.wheel_x_m[i]) + ws.wheel_z_m[i]
        });
        let mut compliance = [[0.0; N]; N];
        // Per rail, between its wheels (0 across rails); symmetric: each pair computed once and
        // written to both triangles.
        for rail in [Rail::Left, Rail::Right] {
            let mut wheels = [0; N];
            let mut points = [&ws.shapes[0]; N];
            let mut count = 0;
            for (i, shape) in ws.shapes.iter().enumerate() {
                if V::WHEEL_RAIL[i] == rail {
                    (wheels[count], points[count]) = (i, shape);
                    count += 1;
                }
            }
            ws.stepper
                .vertical_step_compliances_m_per_n(&points[..count], |a, b, c| {
                    let (i, j) = (wheels[a], wheels[b]);
                    compliance[i][j] = c;
                    compliance[j][i] = c;
                });
        }
        if let Some(r) = &ws.residual_m_per_n {
            for (ci, ri) in compliance.iter_mut().zip(r) {
                ci.iter_mut().zip(ri).for_each(|(a, b)| *a += b);
            }
        }
        let problem = ContactProblem {
            c_h: m.c_h,
            rail_trial_m: &ws.rail_trial_m,
            trial_loads_n: &ws.trial_loads_n,
            wheel_m: &wheel,
            compliance_m_per_n: &compliance,
        };
        // The static correction couples a rail's wheels strongly: Newton per rail there; the
        // sweeps otherwise (the default's arithmetic).
        s.loads_n = match ws.residual_m_per_n {
            Some(_) => problem.solve_by_rail(&V::WHEEL_RAIL.map(|r| r.index())),
            None => problem.solve(),
        };
    }

    /// The track's answer to the load change added (exact: the step is linear in the load).
    fn correct_track(&mut self) {
        let (m, s, ws) = (self.model, &mut *self.s, &mut *self.ws);
        let load_change: [f64; N] = std::array::from_fn(|i| s.loads_n[i] - ws.trial_loads_n[i]);
        m.load_track(&load_change, None, ws);
        ws.stepper.add_load_response(&mut s.track, &ws.f_track);
    }

    /// Time advanced, the detail computed if asked for, the state checked.
    fn finish(&mut self) -> Result<(), SimulationError> {
        let (m, s, ws) = (self.model, &mut *self.s, &mut *self.ws);
        s.time_s = ws.t_next_s;
        s.step += 1;
        if self.detail {
            for ((w, rail), shape) in s.rail_w_m.iter_mut().zip(V::WHEEL_RAIL).zip(&ws.shapes) {
                *w = m.track.rail_vertical_m(rail, shape, &s.track.q);
            }
            add_residual(&mut s.rail_w_m, ws.residual_m_per_n.as_ref(), &s.loads_n);
            m.vehicle.evaluate(
                &s.x,
                &s.v,
                &s.a,
                &s.loads_n,
                m.speed_m_s,
                &ws.evaluation,
                &mut ws.elements,
            );
        }
        if let Some(e) = ws.switch_error.take() {
            return Err(e);
        }
        m.check_finite(s)
    }

    /// The element memory advanced from the step's force evaluation, at its start (for the
    /// wagon the friction memory, left rectangle rule, [`crate::wagon::element_state`]).
    fn advance_elements(&mut self) {
        let (m, s, ws) = (self.model, &mut *self.s, &*self.ws);
        m.vehicle
            .advance_memory(&ws.evaluation, m.dt_s, &mut s.elements);
    }
}
