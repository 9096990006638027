//! Tangential wheel–rail restraint (longitudinal and lateral, at each contact point). The
//! coupled simulation supplies only the normal loads; this element keeps the wheelsets' u, v,
//! pitch and yaw from being free.
//!
//! Both forms are linearised at the nominal static wheel load F0 = (total weight)/8:
//! - Parked (speed 0): the stuck Hertz patch as a tangential spring on the wheel's material
//!   point at the contact, k_t = 4(1 − ν)/(2 − ν)·k_n, with k_n = dF/dδ = 1.5·C_H^{2/3}·F0^{1/3}
//!   the normal contact stiffness of 001 eq. 6. The ratio is Mindlin's (1949) tangential
//!   compliance of a circular contact between like elastic bodies, k_t = 8Ga/(2 − ν), divided by
//!   the Hertz normal stiffness k_n = 2E*a with E* = E/(2(1 − ν²)) (Johnson 1985, Contact
//!   Mechanics, §§4.2, 7.2).
//! - Rolling (speed V > 0): Kalker's linear creep law (Kalker 1967; coefficients C11, C22 from
//!   his table for a circular patch, input), F_x = −f11·ξ_x, F_y = −f22·ξ_y with f_ii = G·c²·C_ii,
//!   c² = a·b the patch area over π. Creepages from the wheel's material-point velocity at the
//!   contact: ξ_x = v_x/V (includes −r0·φ̇y ∓ b·φ̇z), ξ_y = v_y/V − φz (the yaw angle term).
//!   Spin creep and the conicity term of the rolling radius are not modelled (no wheel profile):
//!   at speed the lateral position is neutrally stable, as for a cylindrical wheelset.
//!   The patch comes from the Hertz coefficient: C_H = (4/3)·E*·√R for a circular contact gives
//!   R = (3C_H/(4E*))², and a = √(R·δ0), δ0 = (F0/C_H)^{2/3}.

use super::Link;
use crate::wagon::bogie_block::Vec6;
use crate::wagon::kinematics::Kinematics;
use crate::wagon::layout;
use crate::wagon::params::WheelRailParams;
use nalgebra::Vector3;

#[derive(Debug, Clone)]
pub struct TangentialContact {
    /// Wheelset relative to the rail at the contact point (rail top, z = 0).
    pub link: Link,
    /// Parked: tangential patch stiffness (N/m), same in x and y.
    pub patch_stiffness_n_per_m: f64,
    /// Rolling: Kalker coefficients f11, f22 (N).
    pub f11_n: f64,
    pub f22_n: f64,
}

impl TangentialContact {
    /// Apply the tangential force at nominal speed `speed_m_s`; returns (F_x, F_y) on the wheel.
    pub fn apply(&self, k: &Kinematics, out: &mut [f64], speed_m_s: f64) -> [f64; 2] {
        let m = self.link.motion(k);
        let f = if speed_m_s > 0.0 {
            let v = m.velocity;
            let yaw = yaw_angle(k, self.link.body);
            Vector3::new(
                -self.f11_n * v.x / speed_m_s,
                -self.f22_n * (v.y / speed_m_s - yaw),
                0.0,
            )
        } else {
            let d = m.displacement;
            Vector3::new(
                -self.patch_stiffness_n_per_m * d.x,
                -self.patch_stiffness_n_per_m * d.y,
                0.0,
            )
        };
        self.link.apply_with(k, &m, out, &f);
        [f.x, f.y]
    }

    /// ∂Q/∂ẋ of the creep forces on the wheelset's six DOF at speed V > 0,
    /// −J_cᵀ·diag(f11/V, f22/V, 0)·J_c, as two outer products u·wᵀ passed to `add` (none when
    /// parked: the patch is a spring).
    pub fn damping_coupling(
        &self,
        k: &Kinematics,
        speed_m_s: f64,
        mut add: impl FnMut(&Vec6, &Vec6),
    ) {
        if speed_m_s <= 0.0 {
            return;
        }
        let j = k.point_jacobian(self.link.body, &self.link.point);
        for (row, coefficient) in [self.f11_n, self.f22_n].into_iter().enumerate() {
            let jr = j.row(row).transpose();
            add(&(jr * (-coefficient / speed_m_s)), &jr);
        }
    }

    /// Elastic energy of the stuck patch (parked only; creep forces store none).
    pub fn energy_j(&self, k: &Kinematics, speed_m_s: f64) -> f64 {
        if speed_m_s > 0.0 {
            return 0.0;
        }
        let d = self.link.relative_displacement(k);
        0.5 * self.patch_stiffness_n_per_m * (d.x * d.x + d.y * d.y)
    }
}

/// The wheelset's yaw angle (rotation about z of its axle direction).
fn yaw_angle(k: &Kinematics, body: usize) -> f64 {
    let r = &k.poses[body].r;
    // Axle direction = R·ŷ; its angle in the x–y plane from ŷ is the yaw.
    (-r[(0, 1)]).atan2(r[(1, 1)])
}

/// Eight contacts (wheel index 2·(wheelset − 1) + side), linearised at wheel load `f0_n`.
pub fn build(
    wr: &WheelRailParams,
    wheelset_x_m: &[f64; 4],
    wheel_y_m: &[f64; layout::N_WHEELS],
    f0_n: f64,
) -> Vec<TangentialContact> {
    let c_h = wr.hertz_coefficient_n_per_m1_5;
    let nu = wr.poisson_ratio;
    let k_n = 1.5 * c_h.powf(2.0 / 3.0) * f0_n.powf(1.0 / 3.0);
    let patch_stiffness_n_per_m = 4.0 * (1.0 - nu) / (2.0 - nu) * k_n;
    let e_star = wr.young_modulus_pa / (2.0 * (1.0 - nu * nu));
    let radius = (3.0 * c_h / (4.0 * e_star)).powi(2);
    let delta0 = (f0_n / c_h).powf(2.0 / 3.0);
    let c2 = radius * delta0;
    let shear = wr.young_modulus_pa / (2.0 * (1.0 + nu));
    (0..layout::N_WHEELS)
        .map(|w| TangentialContact {
            link: Link::new(
                layout::wheelset(w / 2),
                None,
                [wheelset_x_m[w / 2], wheel_y_m[w], 0.0],
            ),
            patch_stiffness_n_per_m,
            f11_n: shear * c2 * wr.kalker_c11,
            f22_n: shear * c2 * wr.kalker_c22,
        })
        .collect()
}
