//! The 66-DOF wagon of 001 ([`Wagon`], `src/wagon`) as a [`Vehicle`] with eight wheels: each
//! method hands over to the wagon's own (the trait adds no physics).

use crate::error::SimulationError;
use crate::track::Rail;
use crate::vehicle::{RailContact, Vehicle, VehicleStatic};
use crate::wagon::layout::{WHEEL_NAMES, dof_name};
use crate::wagon::switched_solve::{SwitchedStep, VelocityUpdate};
use crate::wagon::wheel_rail_lateral::wheel_lateral_force_n;
use crate::wagon::{ElementForces, ElementState, N_DOF, N_WHEELS, Wagon};

impl Vehicle<N_WHEELS> for Wagon {
    type Evaluation = ElementForces;
    type Memory = ElementState;

    /// Wheel index 2·(wheelset − 1) + {0 left, 1 right}.
    const WHEEL_RAIL: [Rail; N_WHEELS] = [
        Rail::Left,
        Rail::Right,
        Rail::Left,
        Rail::Right,
        Rail::Left,
        Rail::Right,
        Rail::Left,
        Rail::Right,
    ];

    fn n_dof(&self) -> usize {
        N_DOF
    }

    fn wheel_name(&self, wheel: usize) -> &'static str {
        WHEEL_NAMES[wheel]
    }

    fn dof_name(&self, dof: usize) -> String {
        dof_name(dof)
    }

    fn total_weight_n(&self) -> f64 {
        Wagon::total_weight_n(self)
    }

    fn hertz_coefficient_n_per_m1_5(&self) -> f64 {
        self.params.wheel_rail.hertz_coefficient_n_per_m1_5
    }

    fn wheel_x_offsets_m(&self, x: &[f64]) -> [f64; N_WHEELS] {
        Wagon::wheel_x_offsets_m(self, x)
    }

    fn wheel_contact_z_m(&self, x: &[f64]) -> [f64; N_WHEELS] {
        Wagon::wheel_contact_z_m(self, x)
    }

    fn accelerations_damped(
        &self,
        x: &[f64],
        v: &[f64],
        wheel_loads_n: &[f64; N_WHEELS],
        speed_m_s: f64,
        h_s: f64,
        a: &mut [f64],
        evaluation: &mut ElementForces,
    ) {
        let a: &mut [f64; N_DOF] = a
            .try_into()
            .expect("the coupled state holds the wagon's 66 accelerations");
        Wagon::accelerations_damped(self, x, v, wheel_loads_n, speed_m_s, h_s, a, evaluation);
    }

    /// Without switched faces the memoryless solve; with them one force evaluation, the
    /// wheelsets, and the car body and bogies from the box problem
    /// ([`Wagon::accelerations_switched`]).
    fn step_accelerations(
        &self,
        x: &[f64],
        v: &[f64],
        wheel_loads_n: &[f64; N_WHEELS],
        speed_m_s: f64,
        h_s: f64,
        time_s: f64,
        memory: &ElementState,
        a: &mut [f64],
        evaluation: &mut ElementForces,
    ) -> Result<(), SimulationError> {
        let a: &mut [f64; N_DOF] = a
            .try_into()
            .expect("the coupled state holds the wagon's 66 accelerations");
        if !self.has_switched_faces() {
            Wagon::accelerations_damped(self, x, v, wheel_loads_n, speed_m_s, h_s, a, evaluation);
            return Ok(());
        }
        let base: [f64; N_DOF] = std::array::from_fn(|i| v[i]);
        let step = SwitchedStep {
            x,
            v,
            wheel_loads_n,
            speed_m_s,
            applied_n: None,
            implicit_damping_s: h_s,
            update: VelocityUpdate {
                base: &base,
                gain_s: h_s,
            },
            elements: memory,
            time_s,
        };
        self.accelerations_switched(&step, a, evaluation)
    }

    /// The reaction of the tangential contact force on each wheel
    /// ([`crate::wagon::elements::tangential_contact`], lateral component) at the wheel's
    /// contact point (the wheelset's lateral displacement carries it; no profiles), with the
    /// flange force on the wheel that carries it ([`wheel_lateral_force_n`]).
    fn rail_contacts(
        &self,
        x: &[f64],
        evaluation: &ElementForces,
    ) -> Option<[RailContact; N_WHEELS]> {
        let y = self.wheel_y_m(x);
        let on_wheel = wheel_lateral_force_n(evaluation);
        Some(std::array::from_fn(|i| RailContact {
            lateral_force_n: -on_wheel[i],
            contact_y_m: y[i],
        }))
    }

    fn evaluate(
        &self,
        x: &[f64],
        v: &[f64],
        a: &[f64],
        wheel_loads_n: &[f64; N_WHEELS],
        speed_m_s: f64,
        step: &ElementForces,
        out: &mut ElementForces,
    ) {
        let mut scratch = [0.0; N_DOF];
        self.forces(x, v, a, wheel_loads_n, speed_m_s, &mut scratch, Some(out));
        self.copy_switched_wedge_forces(step, out);
    }

    fn static_equilibrium(
        &self,
        contact: &mut dyn FnMut(&[f64; N_WHEELS]) -> [f64; N_WHEELS],
    ) -> Result<VehicleStatic<N_WHEELS>, SimulationError> {
        let st = Wagon::static_equilibrium(self, contact)?;
        Ok(VehicleStatic {
            x: st.x.to_vec(),
            wheel_loads_n: st.wheel_loads_n,
        })
    }

    fn advance_memory(&self, evaluation: &ElementForces, dt_s: f64, memory: &mut ElementState) {
        self.advance_element_state(evaluation, dt_s, memory);
    }
}
