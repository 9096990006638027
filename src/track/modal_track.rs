//! The modal track of 001 §2.2 behind the track seam ([`super::interface`]): the two
//! Fourier-modal Timoshenko rails on discrete seats ([`TrackModel`]) with, when
//! `track.static_correction` is set, the truncated modes' static flexibility at the wheels
//! ([`StaticCorrection`]). Every method hands over to the model, the stepper or the correction
//! (the trait adds no arithmetic: the default 001 runs are bit-identical to the concrete code
//! they replace).

use super::interface::{Track, TrackStep};
use super::model::{Rail, RailPoint, TrackModel};
use super::modes::PointShape;
use super::static_correction::StaticCorrection;
use super::stepper::{TrackState, TrackStepper};
use crate::error::SimulationError;

/// The modal rails and their optional static correction. Dereferences to its [`TrackModel`]
/// (the modal operations a caller may want beyond the seam: energy, receptance, DOF names).
#[derive(Debug, Clone)]
pub struct ModalTrack {
    pub model: TrackModel,
    /// With `track.static_correction`: the truncated modes' static flexibility at the wheels.
    pub static_correction: Option<Box<StaticCorrection>>,
}

impl ModalTrack {
    /// The track of `model`, with the static correction its parameters ask for.
    pub fn new(model: TrackModel) -> Self {
        let static_correction = model
            .params()
            .track
            .static_correction
            .then(|| Box::new(StaticCorrection::new(&model)));
        ModalTrack {
            model,
            static_correction,
        }
    }
}

impl std::ops::Deref for ModalTrack {
    type Target = TrackModel;
    fn deref(&self) -> &TrackModel {
        &self.model
    }
}

impl Track for ModalTrack {
    type Shape = PointShape;
    type Stepper = TrackStepper;

    fn n_dof(&self) -> usize {
        self.model.n_dof()
    }

    fn length_m(&self) -> f64 {
        self.model.length_m()
    }

    fn point_shape(&self) -> PointShape {
        self.model.point_shape()
    }

    /// Mode shapes at each X, two consecutive wheels (a wheelset's) in one pass
    /// ([`TrackModel::shape_pair_at`]).
    fn wheel_shapes(&self, xs: &[f64], out: &mut [PointShape]) {
        // One shape per position: then the chunks below pair up one for one.
        assert_eq!(xs.len(), out.len(), "one mode shape per wheel position");
        for (xs, out) in xs.chunks(2).zip(out.chunks_mut(2)) {
            match (xs, out) {
                (&[xa, xb], [a, b]) => self.model.shape_pair_at([xa, xb], [a, b]),
                (&[x], [a]) => self.model.shape_at(x, a),
                _ => unreachable!("equal-length slices chunk alike"),
            }
        }
    }

    fn add_point_load(
        &self,
        rail: Rail,
        s: &PointShape,
        fz_n: f64,
        fy_n: f64,
        mx_nm: f64,
        f: &mut [f64],
    ) {
        self.model.add_point_load(rail, s, fz_n, fy_n, mx_nm, f);
    }

    fn add_vertical_point_loads(&self, rail: Rail, loads: &[(&PointShape, f64)], f: &mut [f64]) {
        self.model.add_vertical_point_loads(rail, loads, f);
    }

    fn clear_loads(&self, f: &mut [f64], lateral: bool) {
        self.model.clear_vertical_loads(f);
        if lateral {
            self.model.clear_lateral_loads(f);
        }
    }

    /// `track.lateral_contact_loads` (default true).
    fn takes_lateral_loads(&self) -> bool {
        self.model.params().track.lateral_contact_loads
    }

    /// mx = e·fz − h·fy: e from the rail's centre line at y = ±d/2 (`track.
    /// rail_centre_distance_m`), h = `rail.top_height_above_axis_m` (0 when absent).
    fn contact_torque_nm(&self, rail: Rail, contact_y_m: f64, fz_n: f64, fy_n: f64) -> f64 {
        let p = self.model.params();
        let half = 0.5 * p.track.rail_centre_distance_m;
        let rail_y_m = match rail {
            Rail::Left => half,
            Rail::Right => -half,
        };
        let h = p.rail.top_height_above_axis_m.unwrap_or(0.0);
        (contact_y_m - rail_y_m) * fz_n - h * fy_n
    }

    fn rail_point(&self, rail: Rail, s: &PointShape, q: &[f64]) -> RailPoint {
        self.model.rail_point(rail, s, q)
    }

    fn rail_vertical_m(&self, rail: Rail, s: &PointShape, q: &[f64]) -> f64 {
        self.model.rail_vertical_m(rail, s, q)
    }

    fn static_solve(&self, f: &[f64]) -> Vec<f64> {
        self.model.static_solve(f)
    }

    fn static_residual_m_per_n<const N: usize>(
        &self,
        rails: &[Rail; N],
        shapes: &[PointShape],
    ) -> Option<[[f64; N]; N]> {
        self.static_correction
            .as_ref()
            .map(|c| c.residual_m_per_n(&self.model, rails, shapes))
    }

    fn stepper(&self, dt_s: f64) -> Result<TrackStepper, SimulationError> {
        TrackStepper::new(&self.model, dt_s)
    }
}

impl TrackStep<PointShape> for TrackStepper {
    fn step(&mut self, st: &mut TrackState, f_next: &[f64]) {
        TrackStepper::step(self, st, f_next);
    }

    fn add_load_response(&mut self, st: &mut TrackState, df: &[f64]) {
        TrackStepper::add_load_response(self, st, df);
    }

    fn vertical_step_compliance_m_per_n(&self, at: &PointShape, load: &PointShape) -> f64 {
        TrackStepper::vertical_step_compliance_m_per_n(self, at, load)
    }

    fn vertical_step_compliances_m_per_n(
        &self,
        points: &[&PointShape],
        write: impl FnMut(usize, usize, f64),
    ) {
        TrackStepper::vertical_step_compliances_m_per_n(self, points, write);
    }
}
