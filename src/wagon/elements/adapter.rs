//! Adapters (sideframe ↔ wheelset journal): the steel–steel contact of 001 §2.1 as stiff linear
//! springs. Each adapter seat is two point contacts at the journal centre line (axle height,
//! sideframe line), ±half the seat width apart laterally, each with half the stiffness in
//! x, y, z. The seat width gives the sideframe its roll restraint about the journal line
//! (k_z·b²) — without it a sideframe whose nest load acts above the journal line would be an
//! inverted pendulum. 000's clearances are the optional adapter dead-band stops
//! (`elements::dead_band_stop`). Journal points lie on the axle, so wheelset spin (pitch) does
//! not deform them.
//!
//! # The slide pair (`adapter.longitudinal_lateral = "planar_friction"`, 000 §2)
//! 000 models "the connections between the side frames and the wheelsets (via adapters) … as
//! slide pairs" (Fig. 6) with "state-dependent normal forces and dry friction on the contact
//! planes between the side frames and the wheelsets", the friction two-dimensional ("the
//! coupling between the longitudinal and lateral dynamics in the adapters", §1), and
//! dead-band stops for the clearances (§2 item 5). With this option the seat's x and y springs
//! are replaced by one [`SlidePair`] per adapter at the journal centre:
//! - normal force: the seat's vertical spring force, N = max(0, −k_z·Δz) with k_z the
//!   adapter's vertical stiffness and Δz the sideframe-relative-to-wheelset vertical
//!   displacement at the journal centre — the sum of the two seat contacts' vertical forces
//!   (a point's displacement t + (R − I)·r is linear in r, so the centre's Δz is the mean of
//!   the contacts'), never negative (a lifted seat carries no friction);
//! - friction: the planar law of [`crate::wagon::planar_friction`] on the in-plane sliding
//!   velocity V = (Δ̇x, Δ̇y) of the sideframe relative to the wheelset at the journal,
//!   F = −μ_eff(|V|)·N·V/|V| on the sideframe, −F on the wheelset: the friction direction
//!   angle of 000 §2 is that of V; in stick the linearly implicit solve returns the force that
//!   balances the in-plane resultant of the other forces up to the law's peak μ_s·N (000's
//!   "nonzero static friction force equilibrium state"), zero when that resultant vanishes;
//! - the play: the adapter dead-band stops `[stops.adapter_longitudinal]`,
//!   `[stops.adapter_lateral]` (000 §2 item 5), which must be active with the option (an input
//!   error otherwise);
//! - centring: a weak spring per adapter in x and y (`centring_stiffness_n_per_m`, split over
//!   the two seat contacts as the stiffnesses above). Friction vanishes at zero velocity, so
//!   without it every position within the play would be a static equilibrium and the static
//!   solve would have no unique answer along the sideframe's yaw about its nest (the one
//!   motion of the sideframe that nothing else restrains: the nest acts at one point and the
//!   wedges' springs ride on the wedge's own DOF-free kinematics); it is kept far below the
//!   seat's friction (1e5 N/m: 0.5 kN at a 5 mm clearance against μN ≈ 19 kN) so it never
//!   decides stick or slip.
//!
//! The friction's band slope √2·μN/ε (≈ 4.4e6 N·s/m per adapter at μ = 0.3, N ≈ 62 kN,
//! ε = 6 mm/s) on the 447.5 kg sideframe puts a real eigenvalue near 2e4 s⁻¹, far beyond an
//! explicit step of 2e-4 s: the pair's tangent ([`SlidePair::damping_coupling`]) enters the
//! linearly implicit solve on both sides, sideframe and wheelset, so the bogie's block then
//! holds its wheelsets (`wagon::implicit_slide`).
//!
//! Stick is the regularised law's (as for the wedges): under a shear ρ·μN, ρ < 1, the seat
//! creeps at the speed where the law carries the shear (≈ ρ·ε/√2 for 001 eq. 3) until the
//! centring spring or a stop takes it; `tests/wagon_adapter_friction.rs` checks that creep and
//! the slip against their closed forms.

use super::{LinearSpringDamper, Link, RelativeMotion};
use crate::wagon::bogie_block::Vec12;
use crate::wagon::friction::Friction;
use crate::wagon::kinematics::Kinematics;
use crate::wagon::layout::{self, side_sign};
use crate::wagon::params::WagonParams;
use nalgebra::Vector3;

/// Sixteen seat contacts, two per adapter: adapter index 2·(wheelset − 1) + side, contact
/// 2·adapter + {0 outer, 1 inner}; forces are on the sideframe.
pub fn build(p: &WagonParams, wheelset_x_m: &[f64; 4]) -> Vec<LinearSpringDamper> {
    let a = &p.adapter;
    // With the slide pair, the weak centring spring takes the x and y springs' place.
    let (kx, ky) = match a.slide_friction() {
        None => (
            a.longitudinal_stiffness_n_per_m,
            a.lateral_stiffness_n_per_m,
        ),
        Some(f) => (f.centring_stiffness_n_per_m, f.centring_stiffness_n_per_m),
    };
    let half = Vector3::new(kx, ky, a.vertical_stiffness_n_per_m) / 2.0;
    let mut v = Vec::with_capacity(16);
    for (n, &x) in wheelset_x_m.iter().enumerate() {
        for side in 0..2 {
            let y = side_sign(side) * p.geometry.suspension_semi_lateral_distance_m;
            for offset in [a.seat_half_width_m, -a.seat_half_width_m] {
                v.push(LinearSpringDamper {
                    link: Link::new(
                        layout::sideframe(n / 2, side),
                        Some(layout::wheelset(n)),
                        [x, y + side_sign(side) * offset, p.wheelset.cg_height_m],
                    ),
                    stiffness_n_per_m: half,
                    damping_n_s_per_m: Vector3::zeros(),
                });
            }
        }
    }
    v
}

/// One link per adapter at the journal centre (axle height, sideframe line), sideframe ↔
/// wheelset, index 2·(wheelset − 1) + side (the adapter dead-band stops,
/// `elements::dead_band_stop`).
pub fn journal_links(p: &WagonParams, wheelset_x_m: &[f64; 4]) -> impl Iterator<Item = Link> {
    let (y, z) = (
        p.geometry.suspension_semi_lateral_distance_m,
        p.wheelset.cg_height_m,
    );
    let wheelset_x_m = *wheelset_x_m;
    (0..8).map(move |i| {
        let (n, side) = (i / 2, i % 2);
        Link::new(
            layout::sideframe(n / 2, side),
            Some(layout::wheelset(n)),
            [wheelset_x_m[n], side_sign(side) * y, z],
        )
    })
}

/// A seat's friction in one evaluation: the force (x, y) on the sideframe, N, and the
/// sideframe's sliding velocity relative to the wheelset at the journal centre, m/s.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct SeatFriction {
    pub force_n: [f64; 2],
    pub sliding_m_s: [f64; 2],
}

impl SeatFriction {
    /// Power the friction dissipates, −F·V ≥ 0, W.
    pub fn dissipation_w(&self) -> f64 {
        -(self.force_n[0] * self.sliding_m_s[0] + self.force_n[1] * self.sliding_m_s[1])
    }

    /// The sliding speed |V| the planar law is evaluated on, m/s.
    pub fn speed_m_s(&self) -> f64 {
        self.sliding_m_s[0].hypot(self.sliding_m_s[1])
    }
}

/// One adapter's slide pair (module doc): planar dry friction on the seat, sideframe (`body`)
/// relative to wheelset (`partner`) at the journal centre.
#[derive(Debug, Clone)]
pub struct SlidePair {
    pub link: Link,
    /// k_z of the whole seat (both contacts), N/m: the normal force's spring.
    pub vertical_stiffness_n_per_m: f64,
    pub friction: Friction,
}

impl SlidePair {
    /// The seat's normal force max(0, −k_z·Δz) at relative vertical displacement Δz, N.
    pub fn normal_n(&self, dz_m: f64) -> f64 {
        (-self.vertical_stiffness_n_per_m * dz_m).max(0.0)
    }

    /// The friction (x, y) on the sideframe at the link's relative motion `m` (module doc).
    fn seat_friction(&self, m: &RelativeMotion) -> SeatFriction {
        let sliding_m_s = [m.velocity.x, m.velocity.y];
        SeatFriction {
            force_n: self
                .friction
                .planar_force_n(self.normal_n(m.displacement.z), sliding_m_s),
            sliding_m_s,
        }
    }

    /// The friction (x, y) on the sideframe (module doc), applied (−F on the wheelset) and
    /// returned with the in-plane sliding velocity it was evaluated on.
    pub fn apply(&self, k: &Kinematics, out: &mut [f64]) -> SeatFriction {
        let m = self.link.motion(k);
        let seat = self.seat_friction(&m);
        let [fx, fy] = seat.force_n;
        self.link.apply_with(k, &m, out, &Vector3::new(fx, fy, 0.0));
        seat
    }

    /// ∂Q/∂ẋ of the friction over (sideframe DOF, wheelset DOF): −N·Σ λ·j_e·j_eᵀ over the
    /// eigenpairs (λ, e) of the planar tangent ([`Friction::planar_tangent`]), j_e = e_x·J_x +
    /// e_y·J_y from the rows of the relative point Jacobian, as outer products u·wᵀ passed to
    /// `add` (none while the seat is unloaded). N depends on the displacements only.
    pub fn damping_coupling(&self, k: &Kinematics, mut add: impl FnMut(&Vec12, &Vec12)) {
        let m = self.link.motion(k);
        let normal = self.normal_n(m.displacement.z);
        if normal == 0.0 {
            return;
        }
        let rows = self.link.relative_jacobian_rows(k);
        for (slope, e) in self.friction.planar_tangent([m.velocity.x, m.velocity.y]) {
            if slope != 0.0 {
                let j = rows[0] * e[0] + rows[1] * e[1];
                add(&(j * (-normal * slope)), &j);
            }
        }
    }

    /// Power dissipated by the friction, −F·V ≥ 0, W.
    pub fn dissipation_w(&self, k: &Kinematics) -> f64 {
        self.seat_friction(&self.link.motion(k)).dissipation_w()
    }
}

/// The eight slide pairs, in adapter order (index 2·(wheelset − 1) + side), when
/// `adapter.longitudinal_lateral = "planar_friction"`; none otherwise.
pub fn slide_pairs(p: &WagonParams, wheelset_x_m: &[f64; 4]) -> Vec<SlidePair> {
    let Some(f) = p.adapter.slide_friction() else {
        return Vec::new();
    };
    let friction = f.friction();
    journal_links(p, wheelset_x_m)
        .map(|link| SlidePair {
            link,
            vertical_stiffness_n_per_m: p.adapter.vertical_stiffness_n_per_m,
            friction,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wagon::friction::tests::eq3;
    use crate::wagon::kinematics::Kinematics;
    use crate::wagon::layout::{N_BODIES, N_DOF};

    /// A pair between body 0 (the "sideframe") and body 1 at the origin, k_z = 1e9 N/m.
    fn pair() -> (SlidePair, [[f64; 3]; N_BODIES]) {
        let pair = SlidePair {
            link: Link::new(0, Some(1), [0.0; 3]),
            vertical_stiffness_n_per_m: 1e9,
            friction: eq3(),
        };
        (pair, [[0.0; 3]; N_BODIES])
    }

    /// 000 §2 on the element: sliding at any angle the friction on the sideframe is μN against
    /// the relative sliding velocity, the reaction on the wheelset opposite; N is the seat
    /// spring's force k_z·(−Δz), and a lifted seat (Δz > 0) carries none.
    #[test]
    fn friction_is_mu_n_against_the_relative_sliding_velocity() {
        let (pair, cg) = pair();
        for angle in [0.0f64, 0.6, 1.9, -2.8] {
            let (mut x, mut v) = ([0.0; N_DOF], [0.0; N_DOF]);
            // Sideframe 62 µm down on the wheelset (N = 62 kN), sliding at 0.1 m/s relative
            // to it while the wheelset itself moves at (0.02, −0.03).
            x[2] = -62e-6;
            v[6] = 0.02;
            v[7] = -0.03;
            v[0] = 0.02 + 0.1 * angle.cos();
            v[1] = -0.03 + 0.1 * angle.sin();
            let k = Kinematics::new(&cg, &x, &v, &[0.0; N_DOF]);
            let mut out = [0.0; N_DOF];
            let [fx, fy] = pair.apply(&k, &mut out).force_n;
            let n = 1e9 * 62e-6;
            // |V| = 0.1 m/s ≫ ε: saturated, |F| = μN to rounding, antiparallel to V.
            assert!(
                (fx.hypot(fy) - 0.2 * n).abs() < 1e-9 * n,
                "{angle}: {fx} {fy}"
            );
            let (vx, vy) = (angle.cos(), angle.sin());
            assert!((fx * vy - fy * vx).abs() < 1e-9 * n && fx * vx + fy * vy < 0.0);
            assert_eq!([out[0], out[1], out[2]], [fx, fy, 0.0]);
            assert_eq!([out[6], out[7], out[8]], [-fx, -fy, 0.0]);
            assert!((pair.dissipation_w(&k) - 0.2 * n * 0.1).abs() < 1e-9 * n);
        }
        assert_eq!(pair.normal_n(1e-6), 0.0);
        assert_eq!(pair.normal_n(-1e-6), 1e3);
    }

    /// The tangent handed to the implicit solve is −∂Q/∂ẋ of the pair: central differences of
    /// the generalised forces in the sideframe's and the wheelset's x, y and yaw velocities,
    /// inside the ε band and outside it.
    #[test]
    fn damping_coupling_is_the_velocity_jacobian_of_the_friction() {
        let (mut pair, mut cg) = pair();
        // Off-centre bodies, so that yaw rates move the journal point.
        cg[0] = [0.3, -0.2, 0.1];
        cg[1] = [-0.5, 0.8, 0.0];
        pair.link = Link::new(0, Some(1), [0.1, 0.4, 0.0]);
        for vel in [[0.001, -0.002], [0.03, 0.01], [0.0, 0.0]] {
            let mut x = [0.0; N_DOF];
            x[2] = -62e-6;
            x[5] = 0.01;
            let mut v = [0.0; N_DOF];
            v[0] = vel[0];
            v[1] = vel[1];
            let k = Kinematics::new(&cg, &x, &v, &[0.0; N_DOF]);
            let mut c = [[0.0; 12]; 12];
            pair.damping_coupling(&k, |u, w| {
                for i in 0..12 {
                    for j in 0..12 {
                        c[i][j] -= u[i] * w[j];
                    }
                }
            });
            for j in [0usize, 1, 5, 6, 7, 11] {
                let h = 1e-9;
                let q = |s: f64| {
                    let mut vp = v;
                    vp[j] += s * h;
                    let k = Kinematics::new(&cg, &x, &vp, &[0.0; N_DOF]);
                    let mut out = [0.0; N_DOF];
                    pair.apply(&k, &mut out);
                    out
                };
                let (p, m) = (q(1.0), q(-1.0));
                for i in [0usize, 1, 5, 6, 7, 11] {
                    let numeric = -(p[i] - m[i]) / (2.0 * h);
                    // Rounding of the differences: ~1e-16·μN/1e-9 ≈ 1e-2 on entries of order
                    // N·√2·μ/ε ≈ 3e6.
                    assert!(
                        (numeric - c[i][j]).abs() < 1e-6 * 3e6,
                        "V {vel:?} [{i}][{j}]: {numeric} vs {}",
                        c[i][j]
                    );
                }
            }
        }
    }
}
