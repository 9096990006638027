//! Accelerations of the wagon with its stiff local couplings solved implicitly, for time steps
//! far above the explicit stability limit of the regularised friction.
//!
//! The smoothed Coulomb law of 001 eq. 3 is a damper of coefficient μ_eff′(V)·N inside its
//! band |V| < ε: at V = 0, √2·μ·N/ε ≈ 1.9×10⁶ N·s/m per wedge face for μ = 0.2, N1 ≈ 39 kN,
//! ε = 6 mm/s, on bolster and sideframe motions of a few hundred kg (or kg·m²). Its real
//! eigenvalues reach ~1.5×10⁵ s⁻¹, so Zhai's explicit method is stable only below
//! Δt ≈ 7 µs ([`Wagon::explicit_step_limit_s`]). Instead the accelerations solve
//!
//!   (M + M_w + h·C)·ẍ = Q(x, ẋ),   C = −∂Q/∂ẋ,   M_w = −∂Q/∂ẍ,
//!
//! i.e. the velocity-dependent forces are evaluated at ẋ + h·ẍ, linearised (the linearly
//! implicit, Rosenbrock–Euler treatment of stiff damping used in multibody codes, e.g.
//! MuJoCo's "implicit" integrator). M_w is the wedges' constrained mass (001 eq. 2: their
//! accelerations are kinematic, so their reactions are affine in ẍ; always implicit, since
//! lagging it is unstable, see `elements::wedge`). C holds the wedge friction of both faces
//! (the exact tangent ∂Q/∂μ·μ′·∂V/∂ẋ, including the change of N1, N2 with μ), the viscous
//! dampers, the centre-bowl friction on both of its sides (car body and bolster) and, at speed,
//! the wheelsets' creep damping f11/V, f22/V. The blocks stay small: the car body with the two
//! bogies' bolsters and sideframes (6 + 2 × 18 DOF, a nested arrowhead solved by Schur
//! complements, see `Wagon::solve_car_body_and_bogies`), and each wheelset (6 DOF).
//! Saturated friction (|V| > ε) has zero slope and is unchanged; the normal forces in C are
//! frozen over the step.
//!
//! The bowl friction must be implicit on both sides even though the car body is 130 times
//! heavier than a bolster: in stick its band slope (≈ 1.1×10⁷ N·s/m per bowl in x) makes the
//! bowl a stiff damper between the two. Linearising only the bolster's half (the car body's
//! velocity held at the start of the step) leaves h·C·ẍ_car out of the friction on the bolster
//! and h·C·ẍ_bolster out of the reaction on the car body, force errors of order h·C·ẍ with
//! h·C ≈ 1.1×10³ kg at Δt = 1e-4 s, three times the bolster's mass (365 kg). That made φ first
//! order in Δt with a large constant in the friction-controlled band (μ_w = 0.2, 3 Hz:
//! φ = 1.210, 1.231, 1.263 at Δt = 100, 50, 25 µs, tending to 1.280); with both sides implicit
//! φ = 1.2805 at 100 and at 50 µs.
//!
//! Choice of h: with a backward-Euler velocity update v⁺ = v + h·ẍ, h = Δt (L-stable for any
//! damping); with Zhai's two-step update ([`crate::integrator::advance`]),
//! h = [`crate::integrator::IMPLICIT_DAMPING_GAMMA`]·Δt = 1.5·Δt, which makes a purely damped
//! mode in the stiff limit decay with roots ±1/√3 ([`crate::wagon::rigid_rail`] does this).
//! The error is first order in h during stick phases (the `wagon_stabilised` test: ~2 % of the
//! response at Δt = 1e-5 s against an explicit reference at 3.4 µs); the step is then bounded by
//! the stiff springs, [`Wagon::stabilised_step_limit_s`] ≈ 0.5 ms on rigid rails.

use crate::wagon::kinematics::Kinematics;
use crate::wagon::layout::{self, N_DOF, N_WHEELS};
use crate::wagon::model::{ElementForces, Wagon};
use nalgebra::{SMatrix, SVector};

impl Wagon {
    /// The coupled run's entry: [`Self::accelerations`] with no applied forces and the
    /// velocity-dependent forces implicit over `h_s` (0 = explicit, wedge inertia still
    /// implicit).
    #[allow(clippy::too_many_arguments)]
    pub fn accelerations_damped(
        &self,
        x: &[f64],
        v: &[f64],
        wheel_loads_n: &[f64; N_WHEELS],
        speed_m_s: f64,
        h_s: f64,
        a: &mut [f64; N_DOF],
        record: Option<&mut ElementForces>,
    ) {
        self.accelerations(x, v, wheel_loads_n, speed_m_s, None, h_s, a, record);
    }

    /// Accelerations ẍ from (M + M_w + h·C)·ẍ = Q(x, ẋ) (module doc), h = `implicit_damping_s`;
    /// h = 0 keeps only the (always implicit) wedge inertia.
    ///
    /// `applied_n` adds external generalised forces (e.g. the `shake` excitation). `record`
    /// gets the element forces at the solved accelerations. A singular block (not physical: it
    /// is the bodies' mass plus positive terms) leaves NaN, which the integrator's
    /// finite-state check reports.
    #[allow(clippy::too_many_arguments)]
    pub fn accelerations(
        &self,
        x: &[f64],
        v: &[f64],
        wheel_loads_n: &[f64; N_WHEELS],
        speed_m_s: f64,
        applied_n: Option<&[f64; N_DOF]>,
        implicit_damping_s: f64,
        a: &mut [f64; N_DOF],
        record: Option<&mut ElementForces>,
    ) {
        let zero = [0.0; N_DOF];
        let mut q = [0.0; N_DOF];
        let k = Kinematics::new(&self.layout.cg_m, x, v, &zero);
        self.forces_at(&k, wheel_loads_n, speed_m_s, &mut q, None);
        if let Some(f) = applied_n {
            for (qi, fi) in q.iter_mut().zip(f) {
                *qi += fi;
            }
        }
        for i in 0..N_DOF {
            a[i] = q[i] / self.mass_diag()[i];
        }
        let h = implicit_damping_s;
        if !self.wedges.is_empty() || h > 0.0 {
            self.solve_car_body_and_bogies(&k, h, &q, a);
        }
        if h > 0.0 && speed_m_s > 0.0 {
            for n in 0..4 {
                let b = layout::wheelset(n);
                let mut m = SMatrix::<f64, 6, 6>::from_diagonal(&SVector::from_column_slice(
                    &self.mass_diag()[6 * b..6 * b + 6],
                ));
                for c in &self.tangential[2 * n..2 * n + 2] {
                    m -= c.damping_coupling(&k, speed_m_s) * h;
                }
                let rhs = SVector::<f64, 6>::from_column_slice(&q[6 * b..6 * b + 6]);
                let sol = m
                    .lu()
                    .solve(&rhs)
                    .unwrap_or_else(|| SVector::repeat(f64::NAN));
                a[6 * b..6 * b + 6].copy_from_slice(sol.as_slice());
            }
        }
        if let Some(r) = record {
            self.forces(x, v, a, wheel_loads_n, speed_m_s, &mut q, Some(r));
        }
    }

    /// The car body and the two bogies of [`Self::accelerations`]: 6 + 2 × 18 DOF, coupled only
    /// through the centre bowls' friction (between the car body and each bolster), so the
    /// system is an arrowhead of the car body and the two bogie blocks A_i,
    ///
    /// [A_c E_0 E_1; F_0 A_0 0; F_1 0 A_1]·(ẍ_c, ẍ_0, ẍ_1) = (Q_c, Q_0, Q_1),
    ///
    /// E_i, F_i nonzero in the bolster columns/rows only. Each bogie block is solved for its
    /// right-hand side and for F_i ([`solve_bogie_block`]); the car body's accelerations then
    /// solve the 6×6 Schur complement A_c − Σ E_i·A_i⁻¹·F_i, and the bogies' follow by back
    /// substitution. With h = 0 the couplings vanish and the car body is its diagonal mass.
    fn solve_car_body_and_bogies(
        &self,
        k: &Kinematics,
        h: f64,
        q: &[f64; N_DOF],
        a: &mut [f64; N_DOF],
    ) {
        let car = 6 * layout::CAR_BODY;
        let mut schur =
            Block6::from_diagonal(&Vec6::from_column_slice(&self.mass_diag()[car..car + 6]));
        let mut rhs_c = Vec6::from_column_slice(&q[car..car + 6]);
        let mut solved = [SMatrix::<f64, 18, 7>::zeros(); 2];
        for (bogie, x) in solved.iter_mut().enumerate() {
            let global = Self::bogie_dofs(bogie);
            let mut m = self.bogie_block(k, bogie, h);
            let (mut e, mut f) = (Block6::zeros(), Block6::zeros());
            if h > 0.0 {
                let bolster = layout::bolster(bogie);
                let mut c = SMatrix::<f64, 12, 12>::zeros();
                for bowl in self
                    .bowls
                    .iter()
                    .filter(|b| b.link.partner == Some(bolster))
                {
                    debug_assert_eq!(bowl.link.body, layout::CAR_BODY);
                    c += bowl.damping_coupling(k);
                }
                c *= h;
                schur -= c.fixed_view::<6, 6>(0, 0);
                e -= c.fixed_view::<6, 6>(0, 6);
                f -= c.fixed_view::<6, 6>(6, 0);
                let mut bb = m.fixed_view_mut::<6, 6>(0, 0);
                bb -= c.fixed_view::<6, 6>(6, 6);
            }
            // Right-hand sides: F_i in the bolster rows (columns 0–5), Q_i (column 6).
            let mut r = SMatrix::<f64, 18, 7>::zeros();
            r.fixed_view_mut::<6, 6>(0, 0).copy_from(&f);
            for l in 0..18 {
                r[(l, 6)] = q[global[l]];
            }
            *x = solve_bogie_block(&m, &r);
            let bolster_rows = x.fixed_rows::<6>(0);
            schur -= e * bolster_rows.fixed_columns::<6>(0);
            rhs_c -= e * bolster_rows.column(6);
        }
        let a_c = schur
            .lu()
            .solve(&rhs_c)
            .unwrap_or_else(|| Vec6::repeat(f64::NAN));
        a[car..car + 6].copy_from_slice(a_c.as_slice());
        for (bogie, x) in solved.iter().enumerate() {
            let a_b = x.column(6) - x.fixed_columns::<6>(0) * a_c;
            let global = Self::bogie_dofs(bogie);
            for l in 0..18 {
                a[global[l]] = a_b[l];
            }
        }
    }

    /// Global DOF index of each of a bogie block's 18 local DOF (bolster, left sideframe,
    /// right sideframe).
    fn bogie_dofs(bogie: usize) -> [usize; 18] {
        let base = [
            layout::bolster(bogie),
            layout::sideframe(bogie, 0),
            layout::sideframe(bogie, 1),
        ];
        std::array::from_fn(|l| 6 * base[l / 6] + l % 6)
    }

    /// One bogie's 18-DOF block of M + M_w + h·C (bolster, left sideframe, right sideframe):
    /// wedges, dampers; the centre bowls' share is added by the caller, which couples the
    /// bolster to the car body.
    fn bogie_block(&self, k: &Kinematics, bogie: usize, h: f64) -> SMatrix<f64, 18, 18> {
        let (bolster, sideframe_left) = (layout::bolster(bogie), layout::sideframe(bogie, 0));
        let global = Self::bogie_dofs(bogie);
        let mut m = SMatrix::<f64, 18, 18>::zeros();
        for l in 0..18 {
            m[(l, l)] = self.mass_diag()[global[l]];
        }
        // Subtract a 12×12 coupling over (bolster, sideframe of `side`) from the block.
        let mut subtract = |c: &SMatrix<f64, 12, 12>, side: usize, scale: f64| {
            let map = |i: usize| if i < 6 { i } else { 6 * side + i - 6 };
            for i in 0..12 {
                for j in 0..12 {
                    m[(map(i), map(j))] -= scale * c[(i, j)];
                }
            }
        };
        let side_of = |partner: Option<usize>| {
            if partner == Some(sideframe_left) {
                1
            } else {
                2
            }
        };
        for wedge in self.wedges.iter().filter(|w| w.link.body == bolster) {
            let side = side_of(wedge.link.partner);
            subtract(&wedge.inertia_and_damping_coupling(k, h), side, 1.0);
        }
        if h > 0.0 {
            for d in self.dampers.iter().filter(|d| d.link.body == bolster) {
                subtract(&d.damping_coupling(k), side_of(d.link.partner), h);
            }
        }
        m
    }
}

type Block6 = SMatrix<f64, 6, 6>;
type Vec6 = SVector<f64, 6>;

/// Solve the bogie block A·x = r for C right-hand sides. Every element of the block joins the
/// bolster to a sideframe (wedges, dampers) or acts on the bolster alone (the bolster's own
/// share of the centre bowls), so the two sideframes are not coupled to each other and A is an
/// arrowhead of 6×6 blocks,
///
/// A = [B C1 C2; D1 S1 0; D2 0 S2]:
///
/// the sideframes are eliminated into the bolster's Schur complement
/// B − Σ Ci·Si⁻¹·Di, three 6×6 factorisations instead of one 18×18. (Should a future element
/// couple the sideframes, the general LU takes over.) A singular block gives NaN, which the
/// integrator's finite-state check reports.
fn solve_bogie_block<const C: usize>(
    m: &SMatrix<f64, 18, 18>,
    r: &SMatrix<f64, 18, C>,
) -> SMatrix<f64, 18, C> {
    let nan = || SMatrix::<f64, 18, C>::repeat(f64::NAN);
    let coupled = m
        .fixed_view::<6, 6>(6, 12)
        .iter()
        .chain(m.fixed_view::<6, 6>(12, 6).iter())
        .any(|v| *v != 0.0);
    if coupled {
        return m.clone_owned().lu().solve(r).unwrap_or_else(nan);
    }
    let block = |i: usize, j: usize| -> Block6 { m.fixed_view::<6, 6>(6 * i, 6 * j).into_owned() };
    let part = |i: usize| -> SMatrix<f64, 6, C> { r.fixed_rows::<6>(6 * i).into_owned() };
    let mut schur = block(0, 0);
    let mut rhs_b = part(0);
    let mut eliminated = [(Block6::zeros(), SMatrix::<f64, 6, C>::zeros()); 2];
    for side in 1..3 {
        let lu = block(side, side).lu();
        let (Some(s_inv_d), Some(s_inv_r)) = (lu.solve(&block(side, 0)), lu.solve(&part(side)))
        else {
            return nan();
        };
        let c = block(0, side);
        schur -= c * s_inv_d;
        rhs_b -= c * s_inv_r;
        eliminated[side - 1] = (s_inv_d, s_inv_r);
    }
    let Some(x_b) = schur.lu().solve(&rhs_b) else {
        return nan();
    };
    let mut x = SMatrix::<f64, 18, C>::zeros();
    x.fixed_rows_mut::<6>(0).copy_from(&x_b);
    for (side, (s_inv_d, s_inv_r)) in eliminated.iter().enumerate() {
        x.fixed_rows_mut::<6>(6 * (side + 1))
            .copy_from(&(s_inv_r - s_inv_d * x_b));
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arrowhead_solve_matches_the_general_lu() {
        // A diagonally dominant arrowhead with non-symmetric couplings, as the wedge blocks are.
        let mut m = SMatrix::<f64, 18, 18>::zeros();
        for i in 0..18 {
            for j in 0..18 {
                let (bi, bj) = (i / 6, j / 6);
                if bi == bj || bi == 0 || bj == 0 {
                    m[(i, j)] =
                        ((i * 7 + j * 3) % 11) as f64 * 0.1 + if i == j { 50.0 } else { 0.0 };
                }
            }
        }
        let r = SVector::<f64, 18>::from_fn(|i, _| (i as f64).sin());
        let reference = m.lu().solve(&r).unwrap();
        let x = solve_bogie_block(&m, &r);
        // Both are direct solves of a well-conditioned system: agreement to rounding.
        assert!((x - reference).norm() < 1e-12 * reference.norm());
    }
}
