//! Friction in a contact plane (000 §2, "two-dimensional dry friction"): one isotropic law on
//! the two-dimensional sliding velocity V = (V₁, V₂) of the body relative to its partner,
//!
//!   F = −μ_eff(|V|)·N·V/|V|,
//!
//! so the force is antiparallel to V (its direction is 000's "friction direction angle" of the
//! sliding velocity), |F| is the one-dimensional law of [`crate::wagon::friction`] at the
//! sliding speed |V|, and F = 0 at V = 0. In stick the friction is not set here: as for one
//! direction, the stiff band slope of the law, treated implicitly by the wagon solve
//! ([`crate::wagon::implicit`]), returns the force that balances the external shear force in
//! the plane — 000's "nonzero static friction force equilibrium state" — up to μ·N in any
//! direction (the test below pushes a block at an angle).
//!
//! The implicit solve needs the tangent −∂F/∂V per newton of normal force, a symmetric 2×2
//! matrix given by its eigenpairs ([`Friction::planar_tangent`]): μ′(|V|) along V̂ (the law's
//! own slope) and μ_eff(|V|)/|V| across it (turning the direction costs nothing in magnitude
//! but turns the force), both μ′(0) at V = 0 since μ_eff(s)/s → μ′(0).

use crate::wagon::friction::Friction;

/// One eigenpair (λ, unit e) of the symmetric planar tangent Σ λ·e·eᵀ, λ in 1/(m/s).
pub type TangentPair = (f64, [f64; 2]);

impl Friction {
    /// Friction force in the plane on the body sliding at `v` (m/s, two in-plane components)
    /// under normal force `normal_n` (module doc): −μ_eff(|V|)·N·V/|V|, zero at V = 0.
    pub fn planar_force_n(&self, normal_n: f64, v: [f64; 2]) -> [f64; 2] {
        let speed = v[0].hypot(v[1]);
        if speed == 0.0 {
            return [0.0; 2];
        }
        let f = self.force_n(normal_n, speed);
        [f * v[0] / speed, f * v[1] / speed]
    }

    /// The vector coefficient μ_eff(|V|)·V/|V| (zero at V = 0): the planar friction per newton
    /// of normal force on the partner, i.e. −[`Self::planar_force_n`]/N.
    pub fn planar_coefficients(&self, v: [f64; 2]) -> [f64; 2] {
        let speed = v[0].hypot(v[1]);
        if speed == 0.0 {
            return [0.0; 2];
        }
        let mu = self.effective_coefficient(speed);
        [mu * v[0] / speed, mu * v[1] / speed]
    }

    /// ∂/∂V of [`Self::planar_coefficients`] as a matrix, row i = ∂c_i/∂V: Σ λ·e·eᵀ over the
    /// eigenpairs of [`Self::planar_tangent`].
    pub fn planar_tangent_matrix(&self, v: [f64; 2]) -> [[f64; 2]; 2] {
        let mut t = [[0.0; 2]; 2];
        for (lambda, e) in self.planar_tangent(v) {
            for (i, row) in t.iter_mut().enumerate() {
                for (j, tij) in row.iter_mut().enumerate() {
                    *tij += lambda * e[i] * e[j];
                }
            }
        }
        t
    }

    /// −∂F/∂V of [`Self::planar_force_n`] per newton of normal force as its two eigenpairs
    /// (module doc), as the implicit step takes it: along V̂ the law's slope without the sech
    /// law's falling part ([`Friction::implicit_slope_per_m_s`]).
    pub fn planar_tangent(&self, v: [f64; 2]) -> [TangentPair; 2] {
        let speed = v[0].hypot(v[1]);
        if speed == 0.0 {
            let s0 = self.implicit_slope_per_m_s(0.0);
            return [(s0, [1.0, 0.0]), (s0, [0.0, 1.0])];
        }
        let e = [v[0] / speed, v[1] / speed];
        [
            (self.implicit_slope_per_m_s(speed), e),
            (self.effective_coefficient(speed) / speed, [-e[1], e[0]]),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wagon::friction::{FrictionLaw, StickSlip};

    use crate::wagon::friction::tests::eq3;

    /// 000 §2: sliding at an angle, the planar friction is μN against the sliding direction.
    #[test]
    fn planar_friction_opposes_the_sliding_velocity_with_mu_n() {
        let n = 1000.0;
        for angle in [0.3f64, 0.785, 2.0, -1.2] {
            let v = [0.1 * angle.cos(), 0.1 * angle.sin()];
            let [fx, fy] = eq3().planar_force_n(n, v);
            // Saturated (|V| = 0.1 m/s ≫ ε): |F| = μN to rounding, antiparallel to V.
            assert!((fx.hypot(fy) - 200.0).abs() < 1e-9, "{angle}: {fx} {fy}");
            assert!((fx * v[1] - fy * v[0]).abs() < 1e-9 && fx * v[0] + fy * v[1] < 0.0);
        }
        assert_eq!(eq3().planar_force_n(n, [0.0, 0.0]), [0.0; 2]);
    }

    /// The tangent the implicit solve uses is the Jacobian of the planar friction — central
    /// differences in both directions, inside and outside the ε band, for both laws — with one
    /// departure: on the sech law's falling part (|V| = 0.058 m/s here, μ′ < 0) its eigenvalue
    /// along V̂ is 0 instead of μ′ ([`Friction::implicit_slope_per_m_s`]); the differences
    /// are checked against the exact slope μ′ there, so the departure is only that one value.
    #[test]
    fn planar_tangent_is_the_jacobian_of_the_planar_friction() {
        let sech = Friction {
            law: FrictionLaw::SechStickSlip(StickSlip::SEED_000),
            ..eq3()
        };
        for law in [eq3(), sech] {
            for v in [[0.001, 0.002], [-0.004, 0.001], [0.05, -0.03], [0.0, 0.003]] {
                let mut t = law.planar_tangent(v);
                let speed = v[0].hypot(v[1]);
                assert_eq!(t[0].0, law.implicit_slope_per_m_s(speed));
                t[0].0 = law.slope_per_m_s(speed);
                let h = 1e-9;
                for (c, dv) in [[h, 0.0], [0.0, h]].iter().enumerate() {
                    let f = |s: f64| law.planar_force_n(1.0, [v[0] + s * dv[0], v[1] + s * dv[1]]);
                    let (p, m) = (f(1.0), f(-1.0));
                    for r in 0..2 {
                        let numeric = -(p[r] - m[r]) / (2.0 * h);
                        let analytic: f64 = t.iter().map(|(l, e)| l * e[r] * e[c]).sum();
                        // The rounding of the differences, ~1e-16/1e-9 on slopes of order
                        // √2·μ/ε ≈ 47 (as in `friction`).
                        assert!(
                            (numeric - analytic).abs() < 1e-5,
                            "V {v:?} [{r}][{c}]: {numeric} vs {analytic}"
                        );
                    }
                }
            }
        }
        // The falling part is really there at the sech point (so the line above is tested).
        assert!(sech.slope_per_m_s(0.05f64.hypot(0.03)) < -1e-3);
    }

    /// A block of mass m on a plane under normal force N, pushed by a constant in-plane force
    /// P at an angle θ, integrated with the friction linearly implicit (backward Euler on the
    /// tangent, as the wagon solve does): below μN it sticks (creeps at |V| ≪ ε, the friction
    /// equals −P); above, it slides along P with acceleration (|P| − μN)/m (closed form of
    /// Coulomb sliding in a plane: the friction turns to oppose V, which aligns with P).
    #[test]
    fn block_pushed_at_an_angle_sticks_below_mu_n_and_slides_along_the_resultant() {
        let (m, n, dt) = (100.0, 1000.0, 1e-4);
        let mu_n = 0.2 * n;
        for (push, theta) in [(150.0, 0.7f64), (190.0, -2.1), (260.0, 0.7), (400.0, 2.5)] {
            let p = [push * theta.cos(), push * theta.sin()];
            let mut v = [0.0f64; 2];
            let steps = 20_000;
            let mut friction = [0.0; 2];
            for _ in 0..steps {
                // (m/dt + N·T)·Δv = P + F(v): the linearly implicit step.
                friction = eq3().planar_force_n(n, v);
                let t = eq3().planar_tangent(v);
                let mut a = [[m / dt, 0.0], [0.0, m / dt]];
                for (l, e) in t {
                    for r in 0..2 {
                        for c in 0..2 {
                            a[r][c] += n * l * e[r] * e[c];
                        }
                    }
                }
                let b = [p[0] + friction[0], p[1] + friction[1]];
                let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
                v[0] += (b[0] * a[1][1] - a[0][1] * b[1]) / det;
                v[1] += (a[0][0] * b[1] - a[1][0] * b[0]) / det;
            }
            let t_end = steps as f64 * dt;
            let speed = v[0].hypot(v[1]);
            if push < mu_n {
                // Stick: the creep speed balances P inside the band, |V| = P/(N·μ′(0)) to
                // first order, far below ε; the friction balances P to the step's residual.
                assert!(speed < 0.006 * push / mu_n, "{push}: creeping at {speed}");
                for r in 0..2 {
                    assert!(
                        (friction[r] + p[r]).abs() < 1e-6 * push,
                        "{push}: {friction:?}"
                    );
                }
            } else {
                // Slip: outside the ε band the implicit step is exact for a constant
                // acceleration (P − μN)/m; inside it, during at most ε·m/(P − μN) of start-up,
                // the friction is below μN, which adds at most μN·ε/(P − μN) to the speed.
                let expected = (push - mu_n) / m * t_end;
                let start_up = mu_n * 0.006 / (push - mu_n);
                assert!(
                    speed >= expected && speed <= expected + start_up,
                    "{push}: {speed} vs {expected} (+ {start_up})"
                );
                let along = (v[0] * p[0] + v[1] * p[1]) / (speed * push);
                assert!(along > 1.0 - 1e-12, "{push}: direction cosine {along}");
            }
        }
    }
}
