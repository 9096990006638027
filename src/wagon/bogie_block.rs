//! The per-bogie matrix of the linearly implicit wagon step ([`crate::wagon::implicit`]) as
//! the arrowhead of 6×6 blocks it is, and its direct solve.
//!
//! Every element that enters the implicit matrix joins the bolster to one sideframe (wedges,
//! viscous dampers) or acts on the bolster alone (centre-bowl friction), so over (bolster,
//! left sideframe, right sideframe)
//!
//!   A = [B C1 C2; D1 S1 0; D2 0 S2],
//!
//! and the elements' contributions are low-rank: a wedge's is five outer products u·wᵀ, a
//! damper's three. They are accumulated straight into the blocks (no 18×18 matrix is formed),
//! and the solve eliminates the sideframes into the bolster's Schur complement
//! B − Σ Ci·Si⁻¹·Di: three 6×6 factorisations instead of one 18×18. The bogie blocks are in turn
//! coupled to the car body through the centre bowls' friction; [`BogieMatrix::solve`] also
//! returns the response to that coupling, for the car body's Schur complement.

use nalgebra::{SMatrix, SVector};

pub type Block6 = SMatrix<f64, 6, 6>;
pub type Vec6 = SVector<f64, 6>;
pub type Vec12 = SVector<f64, 12>;

/// One bogie's implicit matrix, block by block (module doc).
#[derive(Debug, Clone)]
pub struct BogieMatrix {
    bolster: Block6,
    /// Ci: bolster rows, sideframe-i columns.
    bolster_sideframe: [Block6; 2],
    /// Di: sideframe-i rows, bolster columns.
    sideframe_bolster: [Block6; 2],
    sideframe: [Block6; 2],
}

impl BogieMatrix {
    /// The block-diagonal matrix of the bolster's and the sideframes' mass blocks.
    pub fn diagonal(bolster: Block6, sideframes: [Block6; 2]) -> Self {
        Self {
            bolster,
            bolster_sideframe: [Block6::zeros(); 2],
            sideframe_bolster: [Block6::zeros(); 2],
            sideframe: sideframes,
        }
    }

    /// A −= u·wᵀ, with u and w over (bolster DOF, DOF of sideframe `side` ∈ {0, 1}).
    pub fn subtract_outer(&mut self, side: usize, u: &Vec12, w: &Vec12) {
        let ((ub, us), (wb, ws)) = (halves(u), halves(w));
        subtract_outer6(&mut self.bolster, &ub, &wb);
        subtract_outer6(&mut self.bolster_sideframe[side], &ub, &ws);
        subtract_outer6(&mut self.sideframe_bolster[side], &us, &wb);
        subtract_outer6(&mut self.sideframe[side], &us, &ws);
    }

    /// B −= u·wᵀ on the bolster block alone.
    pub fn subtract_bolster_outer(&mut self, u: &[f64; 6], w: &[f64; 6]) {
        subtract_outer6(&mut self.bolster, u, w);
    }

    /// Solve A·x = r and A·Y = [G; 0; 0], r and x split as (bolster, left sideframe, right
    /// sideframe), G a 6×6 load on the bolster rows alone (the centre bowls' coupling to the
    /// car body, [`crate::wagon::implicit`]). `None` if a block is singular (not physical: the
    /// blocks are masses plus positive terms).
    pub fn solve(&self, r: &[Vec6; 3], g: &Block6) -> Option<([Vec6; 3], [Block6; 3])> {
        let mut schur = self.bolster;
        let mut rhs_b = r[0];
        let mut eliminated = [SMatrix::<f64, 6, 7>::zeros(); 2];
        for side in 0..2 {
            // Si⁻¹·[Di | ri] in one elimination.
            let mut rhs = SMatrix::<f64, 6, 7>::zeros();
            rhs.fixed_columns_mut::<6>(0)
                .copy_from(&self.sideframe_bolster[side]);
            rhs.set_column(6, &r[side + 1]);
            let sol = solve6(self.sideframe[side], rhs)?;
            // [B | r_b] −= Ci·Si⁻¹·[Di | ri]: rank-one updates over the columns k of Ci.
            let c = &self.bolster_sideframe[side];
            for k in 0..6 {
                let ck: [f64; 6] = std::array::from_fn(|i| c[(i, k)]);
                let row: [f64; 6] = std::array::from_fn(|j| sol[(k, j)]);
                subtract_outer6(&mut schur, &ck, &row);
                for (rb, ci) in rhs_b.iter_mut().zip(ck) {
                    *rb -= ci * sol[(k, 6)];
                }
            }
            eliminated[side] = sol;
        }
        let mut rhs = SMatrix::<f64, 6, 7>::zeros();
        rhs.set_column(0, &rhs_b);
        rhs.fixed_columns_mut::<6>(1).copy_from(g);
        let sol_b = solve6(schur, rhs)?;
        let (x_b, y_b): (Vec6, Block6) = (
            sol_b.column(0).into_owned(),
            sol_b.fixed_columns::<6>(1).into_owned(),
        );
        // xi = Si⁻¹·ri − Si⁻¹·Di·x_b, Yi = −Si⁻¹·Di·Y_b.
        let x_side = |i: usize| {
            let e = &eliminated[i];
            e.column(6) - e.fixed_columns::<6>(0) * x_b
        };
        let y_side = |i: usize| -(eliminated[i].fixed_columns::<6>(0) * y_b);
        Some(([x_b, x_side(0), x_side(1)], [y_b, y_side(0), y_side(1)]))
    }
}

/// The two 6-DOF halves of a vector over two bodies.
pub fn halves(v: &Vec12) -> ([f64; 6], [f64; 6]) {
    (
        std::array::from_fn(|i| v[i]),
        std::array::from_fn(|i| v[6 + i]),
    )
}

/// a −= u·wᵀ for a 6×6 block (column-major storage: a[6j + i] = a_ij).
pub fn subtract_outer6(a: &mut Block6, u: &[f64; 6], w: &[f64; 6]) {
    let a: &mut [f64; 36] = a
        .as_mut_slice()
        .try_into()
        .expect("a 6×6 block has 36 entries");
    for j in 0..6 {
        for i in 0..6 {
            a[6 * j + i] -= u[i] * w[j];
        }
    }
}

/// Solve the 6×6 system A·X = B (K right-hand sides) by Gaussian elimination with partial
/// pivoting; `None` for a zero or non-finite pivot.
pub fn solve6<const K: usize>(
    mut a: Block6,
    mut b: SMatrix<f64, 6, K>,
) -> Option<SMatrix<f64, 6, K>> {
    for col in 0..6 {
        let pivot_row = (col..6)
            .max_by(|&i, &j| a[(i, col)].abs().total_cmp(&a[(j, col)].abs()))
            .unwrap_or(col);
        let pivot = a[(pivot_row, col)];
        if pivot == 0.0 || !pivot.is_finite() {
            return None;
        }
        if pivot_row != col {
            a.swap_rows(pivot_row, col);
            b.swap_rows(pivot_row, col);
        }
        for row in col + 1..6 {
            let f = a[(row, col)] / pivot;
            if f == 0.0 {
                continue;
            }
            for j in col + 1..6 {
                a[(row, j)] -= f * a[(col, j)];
            }
            for j in 0..K {
                b[(row, j)] -= f * b[(col, j)];
            }
        }
    }
    for col in (0..6).rev() {
        for j in 0..K {
            let mut v = b[(col, j)];
            for k in col + 1..6 {
                v -= a[(col, k)] * b[(k, j)];
            }
            b[(col, j)] = v / a[(col, col)];
        }
    }
    Some(b)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A diagonally dominant arrowhead with non-symmetric couplings, as the wedge blocks are,
    /// built from outer products; the block solve must match nalgebra's general 18×18 LU.
    #[test]
    fn arrowhead_solve_matches_the_general_lu() {
        let mass: Vec<f64> = (0..18).map(|i| 50.0 + i as f64).collect();
        let diag =
            |p: usize| Block6::from_diagonal(&Vec6::from_column_slice(&mass[6 * p..6 * p + 6]));
        let mut blocks = BogieMatrix::diagonal(diag(0), [diag(1), diag(2)]);
        let mut full = SMatrix::<f64, 18, 18>::from_diagonal(&SVector::from_column_slice(&mass));
        let map = |side: usize, i: usize| if i < 6 { i } else { 6 * (side + 1) + i - 6 };
        for t in 0..6 {
            let side = t % 2;
            let u = Vec12::from_fn(|i, _| ((3 * i + 5 * t) % 7) as f64 * 0.4 - 1.0);
            let w = Vec12::from_fn(|i, _| ((2 * i + t) % 5) as f64 * 0.3 - 0.5);
            blocks.subtract_outer(side, &u, &w);
            for i in 0..12 {
                for j in 0..12 {
                    full[(map(side, i), map(side, j))] -= u[i] * w[j];
                }
            }
        }
        let u6 = Vec6::from_fn(|i, _| 0.2 * i as f64);
        blocks.subtract_bolster_outer(&u6.into(), &u6.into());
        for i in 0..6 {
            for j in 0..6 {
                full[(i, j)] -= u6[i] * u6[j];
            }
        }
        let r = SVector::<f64, 18>::from_fn(|i, _| (i as f64).sin());
        let reference = full.lu().solve(&r).unwrap();
        let parts = [0, 1, 2].map(|p| Vec6::from_column_slice(&r.as_slice()[6 * p..6 * p + 6]));
        let g = Block6::from_fn(|i, j| ((i + 2 * j) % 5) as f64 - 2.0);
        let (x, y) = blocks.solve(&parts, &g).unwrap();
        let mut g_full = SMatrix::<f64, 18, 6>::zeros();
        g_full.fixed_rows_mut::<6>(0).copy_from(&g);
        let y_reference = full.lu().solve(&g_full).unwrap();
        // Both are direct solves of a well-conditioned system: agreement to rounding.
        for p in 0..3 {
            let refp = reference.fixed_rows::<6>(6 * p);
            assert!((x[p] - refp).norm() < 1e-12 * reference.norm(), "block {p}");
            let refy = y_reference.fixed_rows::<6>(6 * p);
            assert!(
                (y[p] - refy).norm() < 1e-12 * y_reference.norm(),
                "G, block {p}"
            );
        }
    }

    /// Partial pivoting: a zero leading entry must not stop the elimination; a singular
    /// matrix is reported, not divided by.
    #[test]
    fn solve6_pivots_and_reports_singular_matrices() {
        let mut a = Block6::identity();
        a.swap_rows(0, 1);
        let b = Vec6::from_fn(|i, _| i as f64 + 1.0);
        let x = solve6(a, b).unwrap();
        assert!((a * x - b).norm() < 1e-15);
        let mut singular = Block6::identity();
        singular[(3, 3)] = 0.0;
        assert!(solve6(singular, b).is_none());
    }
}
