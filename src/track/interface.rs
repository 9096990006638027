//! The track seam of the coupled run: what the coupled step ([`crate::simulation::coupled`])
//! asks of a track, as the traits [`Track`] and [`TrackStep`] (docs/MODEL.md §7).
//!
//! A track is a linear structure with a generalised displacement vector q (length
//! [`Track::n_dof`], stepped as a [`TrackState`] of q, q̇, q̈) that the wheels load at their
//! contact points. The coupled step needs from it:
//! - a *point shape* per wheel, where the wheel stands ([`Track::wheel_shapes`]): how a point
//!   load there enters the generalised force and how the rail displacement there is read from
//!   q (for the modal rails the Fourier mode shapes at X; for a lumped track the wheel's own
//!   track mass);
//! - point loads in all rail fields — vertical fz, lateral fy and the torque mx about the
//!   rail's axis — added to the generalised force ([`Track::add_point_load`]), and the rail
//!   displacement at a point in all fields ([`Track::rail_point`]);
//! - a time step that is linear in the load ([`Track::stepper`], [`TrackStep::step`]), a
//!   correction of a step for a change of the vertical loads ([`TrackStep::add_load_response`])
//!   and the one-step vertical compliance between two points
//!   ([`TrackStep::vertical_step_compliance_m_per_n`]), with which the Hertz contacts are
//!   solved implicitly ([`crate::simulation::implicit_contact`]);
//! - a static solve K·q = f ([`Track::static_solve`]) for the start from static equilibrium,
//!   and the static flexibility its discretisation leaves out at the wheels, if it corrects
//!   for it ([`Track::static_residual_m_per_n`]).
//!
//! The coupled model is generic over its track (static dispatch: the step is compiled for each
//! track; no virtual call in the hot loop). Implementations: [`super::modal_track::ModalTrack`]
//! (the two Fourier-modal Timoshenko rails on discrete seats of 001 §2.2, the default) and
//! [`super::lumped::LumpedTrack`] (one equivalent track mass, spring and damper under each
//! wheel, Jenkins et al. 1974). A new track model is a new file here implementing both traits
//! (copy `lumped.rs`), a `kind` in [`super::kind::TrackKind`] and its arm in
//! `simulation::run`.

use super::model::{Rail, RailPoint};
use super::stepper::TrackState;
use crate::error::SimulationError;

/// A track as the coupled step uses it (module doc).
pub trait Track: Send + Sync {
    /// What a point load and a displacement reading at one wheel need (module doc).
    type Shape: Clone + Send + Sync;
    /// The factorised time step of this track.
    type Stepper: TrackStep<Self::Shape> + Send;

    /// Length of q.
    fn n_dof(&self) -> usize;
    /// Length of track the wheels may use, m (infinite for a track without ends).
    fn length_m(&self) -> f64;
    /// A shape buffer sized for this track.
    fn point_shape(&self) -> Self::Shape;
    /// The shapes of the wheels (wheel i at track coordinate `xs[i]`) into `out`.
    fn wheel_shapes(&self, xs: &[f64], out: &mut [Self::Shape]);

    /// Add the generalised force of a point load on `rail` at shape `s` to `f`: vertical
    /// `fz_n` (z up: a wheel pressing down gives fz < 0), lateral `fy_n` (y left), torque
    /// `mx_nm` about the rail's axis (right-handed about x). A field the track does not model
    /// takes no load.
    fn add_point_load(
        &self,
        rail: Rail,
        s: &Self::Shape,
        fz_n: f64,
        fy_n: f64,
        mx_nm: f64,
        f: &mut [f64],
    );
    /// [`Self::add_point_load`] of vertical loads alone, `loads` = (shape, fz_n) of wheels on
    /// `rail` in wheel order, each entry of `f` receiving them in that order (a track may
    /// add them in one pass, the sums being the one-at-a-time ones to the bit).
    fn add_vertical_point_loads(&self, rail: Rail, loads: &[(&Self::Shape, f64)], f: &mut [f64]) {
        for &(s, fz_n) in loads {
            self.add_point_load(rail, s, fz_n, 0.0, 0.0, f);
        }
    }
    /// Zero what [`Self::add_point_load`] wrote into `f`: its vertical entries, and its
    /// lateral and torsional ones too when `lateral` (when lateral loads or torques were
    /// added since the last clear).
    fn clear_loads(&self, f: &mut [f64], lateral: bool);
    /// The torque about `rail`'s axis, N·m, of a contact force on it (vertical `fz_n`, lateral
    /// `fy_n`) at lateral coordinate `contact_y_m` (y left, from the track centre line) on the
    /// rail top: mx = e·fz − h·fy, e the contact's lateral offset from the rail's axis and h
    /// the rail top's height above it. The default, 0, is a track without torsion.
    fn contact_torque_nm(&self, _rail: Rail, _contact_y_m: f64, _fz_n: f64, _fy_n: f64) -> f64 {
        0.0
    }
    /// Whether the track takes the wheels' lateral forces and torques (a lateral or
    /// torsional field to put them in, and the case asks for it); the default is no.
    fn takes_lateral_loads(&self) -> bool {
        false
    }
    /// Rail displacement at shape `s` of `rail` from q (or, from q̇, its velocity), all fields.
    fn rail_point(&self, rail: Rail, s: &Self::Shape, q: &[f64]) -> RailPoint;
    /// The vertical rail displacement alone (z up), the field the Hertz contact reads.
    fn rail_vertical_m(&self, rail: Rail, s: &Self::Shape, q: &[f64]) -> f64;

    /// Static solution q of K·q = f.
    fn static_solve(&self, f: &[f64]) -> Vec<f64>;
    /// The static flexibility R_ij the track's discretisation leaves out between the wheels
    /// with shapes `shapes` on `rails`, m/N (downward deflection at i per downward newton at
    /// j), added at the contacts only; `None` (the default) for a track that needs none.
    fn static_residual_m_per_n<const N: usize>(
        &self,
        _rails: &[Rail; N],
        _shapes: &[Self::Shape],
    ) -> Option<[[f64; N]; N]> {
        None
    }
    /// The time stepper for steps of `dt_s`.
    fn stepper(&self, dt_s: f64) -> Result<Self::Stepper, SimulationError>;
}

/// One time step of a track (the coupled step's predict and correct, module doc), for point
/// shapes `S`.
pub trait TrackStep<S> {
    /// Advance `st` by one step under the generalised force `f_next` at its end.
    fn step(&mut self, st: &mut TrackState, f_next: &[f64]);
    /// Correct a state just produced by [`Self::step`] for an extra load `df` in that step,
    /// non-zero in vertical entries only (exact: the step is linear in the load).
    fn add_load_response(&mut self, st: &mut TrackState, df: &[f64]);
    /// The change of the vertical rail displacement at `at` at the end of a step per newton
    /// of extra downward load at `load` during it, m/N (0 across rails or unconnected points).
    fn vertical_step_compliance_m_per_n(&self, at: &S, load: &S) -> f64;
    /// [`Self::vertical_step_compliance_m_per_n`] between every pair a ≤ b of `points` (at
    /// `points[a]`, loaded at `points[b]`), each handed to `write(a, b, compliance)`; a track
    /// may share the work between the pairs, the values staying the single ones to the bit.
    fn vertical_step_compliances_m_per_n(
        &self,
        points: &[&S],
        mut write: impl FnMut(usize, usize, f64),
    ) {
        for (a, at) in points.iter().enumerate() {
            for (b, load) in points.iter().enumerate().skip(a) {
                write(a, b, self.vertical_step_compliance_m_per_n(at, load));
            }
        }
    }
}
