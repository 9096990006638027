//! Rigid-body point kinematics and virtual work, finite-rotation safe.
//!
//! A body's orientation is R = Rz(φz)·Ry(φy)·Rx(φx) (Tait–Bryan z-y-x, nalgebra's
//! `Rotation3::from_euler_angles(roll, pitch, yaw)`). A material point designed at world
//! position P (body-relative r = P − CG) is displaced by d = t + R·r − r; its velocity is
//! ṫ + ω × (R·r) with the exact angular velocity ω = G(φ)·φ̇,
//! G = [Rz·Ry·x̂, Rz·ŷ, ẑ]. A force F at the point contributes F to the translational and
//! Gᵀ·((R·r) × F) to the rotational generalised forces — the exact virtual work, so a
//! conservative element stays conservative at any rotation.
//!
//! Approximations (stated): point accelerations (used only for the wedge inertia of 001 eq. 2)
//! drop the centripetal and Ġ·φ̇ terms, and the mass matrix is diagonal in φ (no gyroscopic
//! terms), both exact to first order in the rotations. In this wagon the rotations stay below
//! ~1e-2 rad; wheelset spin is not a DOF (φy is the deviation from nominal rolling).

use crate::wagon::layout::N_BODIES;
use nalgebra::{Matrix3, SMatrix, Vector3};

/// Pose of one body at one evaluation: translation, rotation, angular-rate map, and the
/// generalised velocity and acceleration.
#[derive(Debug, Clone, Copy)]
pub struct Pose {
    pub t: Vector3<f64>,
    pub r: Matrix3<f64>,
    pub g: Matrix3<f64>,
    pub vel: Vector3<f64>,
    pub omega: Vector3<f64>,
    pub acc: Vector3<f64>,
    pub alpha: Vector3<f64>,
}

impl Pose {
    fn new(q: &[f64], qd: &[f64], qdd: &[f64]) -> Self {
        // R = Rz(φz)·Ry(φy)·Rx(φx) written out (one sine and cosine per angle); G's columns
        // are Rz·Ry·x̂ (R's first column) and Rz·ŷ.
        let (sx, cx) = q[3].sin_cos();
        let (sy, cy) = q[4].sin_cos();
        let (sz, cz) = q[5].sin_cos();
        let r = Matrix3::new(
            cz * cy,
            cz * sy * sx - sz * cx,
            cz * sy * cx + sz * sx,
            sz * cy,
            sz * sy * sx + cz * cx,
            sz * sy * cx - cz * sx,
            -sy,
            cy * sx,
            cy * cx,
        );
        let g = Matrix3::new(cz * cy, -sz, 0.0, sz * cy, cz, 0.0, -sy, 0.0, 1.0);
        let rates = Vector3::new(qd[3], qd[4], qd[5]);
        let rate_acc = Vector3::new(qdd[3], qdd[4], qdd[5]);
        Self {
            t: Vector3::new(q[0], q[1], q[2]),
            r,
            g,
            vel: Vector3::new(qd[0], qd[1], qd[2]),
            omega: g * rates,
            acc: Vector3::new(qdd[0], qdd[1], qdd[2]),
            alpha: g * rate_acc,
        }
    }
}

/// One material point at one evaluation: its rotated arm R·r from the body's CG, its
/// displacement from the design position and its velocity.
#[derive(Debug, Clone, Copy)]
pub struct PointMotion {
    pub arm: Vector3<f64>,
    pub displacement: Vector3<f64>,
    pub velocity: Vector3<f64>,
}

/// Poses of all bodies plus the design CGs, for one force evaluation.
#[derive(Debug, Clone)]
pub struct Kinematics {
    pub poses: [Pose; N_BODIES],
    cg: [Vector3<f64>; N_BODIES],
}

impl Kinematics {
    /// Build from generalised displacements, velocities and accelerations (each 6·N_BODIES).
    pub fn new(cg_m: &[[f64; 3]; N_BODIES], x: &[f64], v: &[f64], a: &[f64]) -> Self {
        let poses = std::array::from_fn(|b| {
            let s = 6 * b..6 * b + 6;
            Pose::new(&x[s.clone()], &v[s.clone()], &a[s])
        });
        let cg = std::array::from_fn(|b| Vector3::from(cg_m[b]));
        Self { poses, cg }
    }

    /// Rotated body-relative arm R·r of the material point designed at `point`.
    fn arm(&self, body: usize, point: &Vector3<f64>) -> Vector3<f64> {
        self.poses[body].r * (point - self.cg[body])
    }

    /// Acceleration of the material point with rotated arm `arm` ([`PointMotion::arm`]),
    /// first order (no centripetal term).
    pub fn acceleration_at(&self, body: usize, arm: &Vector3<f64>) -> Vector3<f64> {
        let p = &self.poses[body];
        p.acc + p.alpha.cross(arm)
    }

    /// Point Jacobian J (3×6): velocity of the material point = J·(u̇, v̇, ẇ, φ̇x, φ̇y, φ̇z) of
    /// `body`, i.e. J = [I, −[R·r]×·G]; its transpose maps a point force to generalised forces.
    #[inline]
    pub fn point_jacobian(&self, body: usize, point: &Vector3<f64>) -> SMatrix<f64, 3, 6> {
        self.point_jacobian_at(body, &self.arm(body, point))
    }

    /// [`Self::point_jacobian`] with the point's rotated arm R·r already known
    /// ([`PointMotion::arm`], the same bits as the arm it computes).
    #[inline]
    pub fn point_jacobian_at(&self, body: usize, arm: &Vector3<f64>) -> SMatrix<f64, 3, 6> {
        let rot = -arm.cross_matrix() * self.poses[body].g;
        let mut j = SMatrix::<f64, 3, 6>::zeros();
        j.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&Matrix3::identity());
        j.fixed_view_mut::<3, 3>(0, 3).copy_from(&rot);
        j
    }

    /// Arm, displacement and velocity of the material point of `body` designed at `point`,
    /// sharing one evaluation of the arm (what a force element needs to find its force and
    /// then apply it with [`Self::apply_at`]).
    #[inline]
    pub fn point(&self, body: usize, point: &Vector3<f64>) -> PointMotion {
        let p = &self.poses[body];
        let design_arm = point - self.cg[body];
        let arm = p.r * design_arm;
        PointMotion {
            arm,
            displacement: p.t + arm - design_arm,
            velocity: p.vel + p.omega.cross(&arm),
        }
    }

    /// Add the generalised forces of force `f` acting on `body` at the material point designed
    /// at `point`.
    pub fn apply(&self, out: &mut [f64], body: usize, point: &Vector3<f64>, f: &Vector3<f64>) {
        self.apply_at(out, body, &self.arm(body, point), f);
    }

    /// [`Self::apply`] with the point's rotated arm R·r already known ([`PointMotion::arm`]).
    #[inline]
    pub fn apply_at(&self, out: &mut [f64], body: usize, arm: &Vector3<f64>, f: &Vector3<f64>) {
        let moment = arm.cross(f);
        let q = self.poses[body].g.transpose() * moment;
        let o = &mut out[6 * body..6 * body + 6];
        o[0] += f.x;
        o[1] += f.y;
        o[2] += f.z;
        o[3] += q.x;
        o[4] += q.y;
        o[5] += q.z;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The written-out rotation is nalgebra's z-y-x Tait–Bryan rotation, and G maps the Euler
    /// rates to the angular velocity (checked against R's derivative: [ω]× = Ṙ·Rᵀ).
    #[test]
    fn pose_rotation_and_rate_map_match_nalgebra() {
        let q = [0.0, 0.0, 0.0, 0.4, -0.7, 1.1];
        let qd = [0.0, 0.0, 0.0, 0.3, 0.5, -0.2];
        let pose = Pose::new(&q, &qd, &[0.0; 6]);
        let reference = nalgebra::Rotation3::from_euler_angles(q[3], q[4], q[5]);
        // Same trigonometric products in another order: rounding only.
        assert!((pose.r - reference.matrix()).norm() < 1e-14);
        let h = 1e-6;
        let rot = |t: f64| {
            *nalgebra::Rotation3::from_euler_angles(
                q[3] + t * qd[3],
                q[4] + t * qd[4],
                q[5] + t * qd[5],
            )
            .matrix()
        };
        let w = (rot(h) - rot(-h)) / (2.0 * h) * reference.matrix().transpose();
        let omega = Vector3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)]);
        // Central difference: O(h²) truncation, ~1e-10 rounding on rates of order 1 rad/s.
        assert!(
            (omega - pose.omega).norm() < 1e-8,
            "{omega} vs {}",
            pose.omega
        );
    }

    /// The generalised force of `apply` must equal the virtual work: dW = F·dd for a small
    /// change of the generalised coordinates (checked by central differences at a large
    /// rotation, where a small-angle Jacobian would be visibly wrong).
    #[test]
    fn generalised_force_is_the_virtual_work_at_finite_rotation() {
        let mut cg = [[0.0; 3]; N_BODIES];
        cg[0] = [0.3, -0.2, 1.0];
        let point = Vector3::new(1.5, 0.7, 0.4);
        let f = Vector3::new(120.0, -40.0, 75.0);
        let x: Vec<f64> = (0..6 * N_BODIES)
            .map(|i| [0.01, 0.02, -0.01, 0.4, -0.3, 0.7][i % 6])
            .collect();
        let zero = vec![0.0; 6 * N_BODIES];
        let k = Kinematics::new(&cg, &x, &zero, &zero);
        let mut q = vec![0.0; 6 * N_BODIES];
        k.apply(&mut q, 0, &point, &f);
        for i in 0..6 {
            let h = 1e-6;
            let (mut xp, mut xm) = (x.clone(), x.clone());
            xp[i] += h;
            xm[i] -= h;
            let dp = Kinematics::new(&cg, &xp, &zero, &zero)
                .point(0, &point)
                .displacement;
            let dm = Kinematics::new(&cg, &xm, &zero, &zero)
                .point(0, &point)
                .displacement;
            let work = f.dot(&(dp - dm)) / (2.0 * h);
            // Central differences: O(h²) ≈ 1e-12 relative truncation plus rounding of
            // ~1e-10/h ≈ 1e-4 absolute on forces of order 100 N.
            assert!(
                (work - q[i]).abs() < 1e-6 * 200.0,
                "dof {i}: {work} vs {}",
                q[i]
            );
        }
    }

    /// The point Jacobian reproduces the point velocity and, transposed, `apply`.
    #[test]
    fn point_jacobian_matches_velocity_and_virtual_work() {
        let mut cg = [[0.0; 3]; N_BODIES];
        cg[0] = [0.2, 0.1, 0.9];
        let point = Vector3::new(1.0, -0.6, 0.3);
        let x: Vec<f64> = (0..6 * N_BODIES)
            .map(|i| [0.0, 0.0, 0.0, 0.2, -0.4, 0.6][i % 6])
            .collect();
        let v: Vec<f64> = (0..6 * N_BODIES)
            .map(|i| [0.3, -0.1, 0.2, 0.5, 0.4, -0.7][i % 6])
            .collect();
        let zero = vec![0.0; 6 * N_BODIES];
        let k = Kinematics::new(&cg, &x, &v, &zero);
        let j = k.point_jacobian(0, &point);
        let qd = nalgebra::SVector::<f64, 6>::from_column_slice(&v[0..6]);
        // Both sides are the same algebra in a different order: rounding only.
        assert!((j * qd - k.point(0, &point).velocity).norm() < 1e-12);
        let f = Vector3::new(3.0, -2.0, 5.0);
        let mut q = vec![0.0; 6 * N_BODIES];
        k.apply(&mut q, 0, &point, &f);
        let jt = j.transpose() * f;
        for i in 0..6 {
            assert!((jt[i] - q[i]).abs() < 1e-12, "{i}");
        }
    }

    /// The point velocity is the time derivative of the point displacement.
    #[test]
    fn point_velocity_is_the_derivative_of_the_displacement() {
        let mut cg = [[0.0; 3]; N_BODIES];
        cg[0] = [0.0, 0.0, 1.0];
        let point = Vector3::new(-2.0, 0.5, 0.2);
        let x: Vec<f64> = (0..6 * N_BODIES)
            .map(|i| [0.0, 0.0, 0.0, 0.3, 0.5, -0.6][i % 6])
            .collect();
        let v: Vec<f64> = (0..6 * N_BODIES)
            .map(|i| [0.1, 0.0, 0.2, 0.7, -0.4, 0.9][i % 6])
            .collect();
        let zero = vec![0.0; 6 * N_BODIES];
        let vel = Kinematics::new(&cg, &x, &v, &zero)
            .point(0, &point)
            .velocity;
        let h = 1e-6;
        let xp: Vec<f64> = x.iter().zip(&v).map(|(a, b)| a + h * b).collect();
        let xm: Vec<f64> = x.iter().zip(&v).map(|(a, b)| a - h * b).collect();
        let d = (Kinematics::new(&cg, &xp, &zero, &zero)
            .point(0, &point)
            .displacement
            - Kinematics::new(&cg, &xm, &zero, &zero)
                .point(0, &point)
                .displacement)
            / (2.0 * h);
        // Same central-difference error budget as above, on velocities of order 1 m/s.
        assert!((d - vel).norm() < 1e-8, "{d} vs {vel}");
    }
}
