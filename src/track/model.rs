//! The assembled track: two rails (Fourier-modal Timoshenko beams with torsion, [`super::modes`])
//! on discrete rail seats ([`super::supports`]), built once from [`TrackParams`] and read-only
//! afterwards. The wheel–rail coupling talks to it through point shapes at moving positions.

use super::modes::{ModeBlocks, PointShape};
use super::params::TrackParams;
use super::supports::{CHI, FIELDS, PHI, PSI, SupportLayout, V, W, dof};
use crate::error::InputError;

/// A rail. `Left` is the rail at y = +d/2 (y points left, docs/MODEL.md §1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rail {
    Left,
    Right,
}

impl Rail {
    pub fn index(self) -> usize {
        match self {
            Rail::Left => 0,
            Rail::Right => 1,
        }
    }
}

/// Displacement (or, from q̇, velocity) of a rail's beam axis at one point: vertical w (up),
/// lateral v (left) and torsion φ (right-handed about x).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RailPoint {
    pub w_m: f64,
    pub v_m: f64,
    pub phi_rad: f64,
}

/// The track model: modal matrices and support structure. See the module docs of
/// [`super::modes`] and [`super::supports`] for the equations.
#[derive(Debug, Clone)]
pub struct TrackModel {
    params: TrackParams,
    length_m: f64,
    modes: usize,
    blocks: Vec<ModeBlocks>,
    supports: SupportLayout,
    sleeper_positions_m: Vec<f64>,
    /// The (diagonal) mass matrix: rail modal masses, then sleeper modal masses.
    mass_diag: Vec<f64>,
    /// The rail's own (diagonal) damping η·ω_n·M_n ([`super::modes`]), zero on sleeper DOF;
    /// `None` for η = 0, so the undamped rail runs exactly the arithmetic it always did.
    rail_damping_diag: Option<Vec<f64>>,
}

/// A diagonal matrix of n_dof entries holding, for every mode and both rails, the five values
/// `per_block` gives for (w, ψ, v, χ, φ); zero elsewhere (the sleeper DOF).
fn rail_diagonal(
    blocks: &[ModeBlocks],
    n_dof: usize,
    per_block: impl Fn(&ModeBlocks) -> [f64; FIELDS],
) -> Vec<f64> {
    let modes = blocks.len();
    let mut d = vec![0.0; n_dof];
    for (i, b) in blocks.iter().enumerate() {
        for rail in 0..2 {
            for (field, v) in [W, PSI, V, CHI, PHI].into_iter().zip(per_block(b)) {
                d[dof(modes, i, rail, field)] = v;
            }
        }
    }
    d
}

impl TrackModel {
    /// Build the model. Parameters are validated again here (a model is never built from
    /// unchecked numbers, whichever way the params were made).
    pub fn new(p: &TrackParams) -> Result<Self, InputError> {
        p.validate("track parameters")?;
        let modes = p.track.modes;
        let length_m = p.length_m();
        let blocks: Vec<ModeBlocks> = (1..=modes).map(|n| ModeBlocks::new(p, n)).collect();
        let supports = SupportLayout::new(p, 2 * FIELDS * modes);
        let n_dof = 2 * FIELDS * modes + supports.sleeper_dofs;
        let mut mass_diag = rail_diagonal(&blocks, n_dof, |b| {
            [
                b.vertical.m_w,
                b.vertical.m_r,
                b.lateral.m_w,
                b.lateral.m_r,
                b.torsion_m,
            ]
        });
        for c in &supports.chains {
            if let Some(s) = c.law.sleeper {
                mass_diag[s.dof] = s.m;
            }
        }
        let rail_damping_diag = (p.track.rail_loss_factor > 0.0).then(|| {
            rail_diagonal(&blocks, n_dof, |b| {
                [
                    b.vertical.c_w,
                    b.vertical.c_r,
                    b.lateral.c_w,
                    b.lateral.c_r,
                    b.torsion_c,
                ]
            })
        });
        let a = p.track.sleeper_spacing_m;
        let sleeper_positions_m = (1..p.track.sleeper_spacings)
            .map(|s| s as f64 * a)
            .collect();
        Ok(TrackModel {
            params: p.clone(),
            length_m,
            modes,
            blocks,
            supports,
            sleeper_positions_m,
            mass_diag,
            rail_damping_diag,
        })
    }

    /// The parameters the model was built from (for storing the resolved input).
    pub fn params(&self) -> &TrackParams {
        &self.params
    }

    /// 10·n_m rail DOF plus, with a second layer, one sleeper DOF per retained alias class, rail
    /// and direction (vertical, lateral).
    pub fn n_dof(&self) -> usize {
        self.mass_diag.len()
    }

    /// Number of Fourier terms n_m per field.
    pub fn modes(&self) -> usize {
        self.modes
    }

    pub fn length_m(&self) -> f64 {
        self.length_m
    }

    /// X of every sleeper, s = 1 … N_s − 1.
    pub fn sleeper_positions_m(&self) -> &[f64] {
        &self.sleeper_positions_m
    }

    pub(crate) fn mode_blocks(&self) -> &[ModeBlocks] {
        &self.blocks
    }

    pub(crate) fn supports(&self) -> &SupportLayout {
        &self.supports
    }

    /// What DOF `i` is, in words (for diagnostics).
    pub fn dof_name(&self, i: usize) -> String {
        let rail_name = |r: usize| if r == 0 { "left" } else { "right" };
        if i < 2 * FIELDS * self.modes {
            let (slot, mode) = (i / self.modes, i % self.modes);
            let field = [
                "vertical displacement w",
                "vertical bending slope",
                "lateral displacement v",
                "lateral bending slope",
                "torsion",
            ][slot / 2];
            return format!(
                "track mode n = {} of the {} rail, {field}",
                mode + 1,
                rail_name(slot % 2)
            );
        }
        self.supports
            .chains
            .iter()
            .find(|c| c.law.sleeper.is_some_and(|s| s.dof == i))
            .map(|c| {
                format!(
                    "sleeper pattern r = {} under the {} rail, {:?}",
                    c.class,
                    rail_name(c.rail),
                    c.field
                )
            })
            .unwrap_or_else(|| format!("track DOF {i} (out of range)"))
    }

    /// Diagonal of the mass matrix.
    pub fn mass_diag(&self) -> &[f64] {
        &self.mass_diag
    }

    /// Diagonal of the rail's own damping matrix, `None` when `track.rail_loss_factor` = 0.
    pub fn rail_damping_diag(&self) -> Option<&[f64]> {
        self.rail_damping_diag.as_deref()
    }

    /// A shape buffer sized for this model.
    pub fn point_shape(&self) -> PointShape {
        PointShape::new(self.modes)
    }

    /// Mode-shape values at X (the sines for all n), by recurrence, no allocation.
    pub fn shape_at(&self, x_m: f64, out: &mut PointShape) {
        out.fill(x_m, self.length_m);
    }

    /// [`Self::shape_at`] for two points in one pass ([`PointShape::fill_pair`]; the same bits).
    pub fn shape_pair_at(&self, x_m: [f64; 2], out: [&mut PointShape; 2]) {
        PointShape::fill_pair(out, x_m, self.length_m);
    }

    /// Add generalized forces of a point load on `rail` at the shape's X: vertical force fz_n
    /// (z up: a wheel pressing down gives fz_n < 0), lateral fy_n (y left), torque mx_nm about x.
    /// Virtual work F·δu(X) = Σ F·sin(k_n X)·δu_n: the force enters each displacement-like DOF
    /// with weight sin(k_n X); the slopes take no point force. Forces act on the beam axis: a
    /// contact point at height h above it and lateral offset e (y) adds the torque
    /// mx = e·fz − h·fy, which the caller includes in `mx_nm`.
    pub fn add_point_load(
        &self,
        rail: Rail,
        s: &PointShape,
        fz_n: f64,
        fy_n: f64,
        mx_nm: f64,
        f: &mut [f64],
    ) {
        for (field, load) in [(W, fz_n), (V, fy_n), (PHI, mx_nm)] {
            if load == 0.0 {
                continue;
            }
            for (fi, sn) in f[self.field_range(rail.index(), field)]
                .iter_mut()
                .zip(&s.sin)
            {
                *fi += load * sn;
            }
        }
    }

    /// [`Self::add_point_load`] of the vertical loads `loads` = (shape, fz_n) on `rail`, in
    /// their order. Four non-zero loads (a rail's wagon wheels) go in one pass over the modes,
    /// each entry f_n += fz·sin(k_n X) load after load as one at a time (the same bits); zero
    /// loads are skipped, as [`Self::add_point_load`] skips them.
    pub fn add_vertical_point_loads(
        &self,
        rail: Rail,
        loads: &[(&PointShape, f64)],
        f: &mut [f64],
    ) {
        let mut active = loads.iter().filter(|(_, fz)| *fz != 0.0);
        let four = [active.next(), active.next(), active.next(), active.next()];
        let (Some(a), Some(b), Some(c), Some(d), None) =
            (four[0], four[1], four[2], four[3], active.next())
        else {
            for &(s, fz_n) in loads {
                self.add_point_load(rail, s, fz_n, 0.0, 0.0, f);
            }
            return;
        };
        let range = self.field_range(rail.index(), W);
        for ((((fi, sa), sb), sc), sd) in f[range]
            .iter_mut()
            .zip(&a.0.sin)
            .zip(&b.0.sin)
            .zip(&c.0.sin)
            .zip(&d.0.sin)
        {
            *fi = (((*fi + a.1 * sa) + b.1 * sb) + c.1 * sc) + d.1 * sd;
        }
    }

    /// The contiguous DOF range of one field of one rail, mode n = 1 first.
    fn field_range(&self, rail: usize, field: usize) -> std::ops::Range<usize> {
        let start = dof(self.modes, 0, rail, field);
        start..start + self.modes
    }

    /// Rail displacement (w up, v left, torsion) at the shape's X from a DOF vector (use with q or
    /// q̇). These are the beam-axis values; a point of the rail head at height h above the axis
    /// moves laterally by v − h·φ (right-handed φ about x turns +z towards −y).
    pub fn rail_point(&self, rail: Rail, s: &PointShape, q: &[f64]) -> RailPoint {
        let at = |field| -> f64 {
            q[self.field_range(rail.index(), field)]
                .iter()
                .zip(&s.sin)
                .map(|(a, b)| a * b)
                .sum()
        };
        RailPoint {
            w_m: at(W),
            v_m: at(V),
            phi_rad: at(PHI),
        }
    }

    /// Zero the vertical-force entries of a generalised-force vector, the only ones
    /// [`Self::add_point_load`] writes when its lateral force and torque are zero: cheaper than
    /// clearing all 10·n_m entries each step when only wheel loads act.
    pub fn clear_vertical_loads(&self, f: &mut [f64]) {
        for rail in 0..2 {
            f[self.field_range(rail, W)].fill(0.0);
        }
    }

    /// Zero the lateral-force and torque entries of a generalised-force vector (what
    /// [`Self::add_point_load`] writes besides the vertical ones).
    pub fn clear_lateral_loads(&self, f: &mut [f64]) {
        for rail in 0..2 {
            for field in [V, PHI] {
                f[self.field_range(rail, field)].fill(0.0);
            }
        }
    }

    /// Vertical rail displacement w (z up) alone, the one field the Hertz contact reads: a third
    /// of the work of [`Self::rail_point`].
    pub fn rail_vertical_m(&self, rail: Rail, s: &PointShape, q: &[f64]) -> f64 {
        q[self.field_range(rail.index(), W)]
            .iter()
            .zip(&s.sin)
            .map(|(a, b)| a * b)
            .sum()
    }

    /// y = (a_k·K + a_c·C + a_m·M)·x, in O(n_dof).
    pub fn apply(&self, a_k: f64, a_c: f64, a_m: f64, x: &[f64], y: &mut [f64]) {
        let modes = self.modes;
        for ((yi, xi), mi) in y.iter_mut().zip(x).zip(&self.mass_diag) {
            *yi = a_m * mi * xi;
        }
        if a_k != 0.0 {
            for (i, b) in self.blocks.iter().enumerate() {
                for rail in 0..2 {
                    for (pair, f0, f1) in [(&b.vertical, W, PSI), (&b.lateral, V, CHI)] {
                        let (i0, i1) = (dof(modes, i, rail, f0), dof(modes, i, rail, f1));
                        y[i0] += a_k * (pair.k_ww * x[i0] + pair.k_wr * x[i1]);
                        y[i1] += a_k * (pair.k_wr * x[i0] + pair.k_rr * x[i1]);
                    }
                    let ip = dof(modes, i, rail, PHI);
                    y[ip] += a_k * b.torsion_k * x[ip];
                }
            }
        }
        self.add_rail_damping(a_c, x, y);
        self.supports.add_apply(a_k, a_c, x, y);
    }

    /// y += a_c·C_rail·x (nothing for an undamped rail).
    fn add_rail_damping(&self, a_c: f64, x: &[f64], y: &mut [f64]) {
        if let (Some(c), true) = (&self.rail_damping_diag, a_c != 0.0) {
            for ((yi, xi), ci) in y.iter_mut().zip(x).zip(c) {
                *yi += a_c * ci * xi;
            }
        }
    }

    /// Accelerations from the equations of motion, q̈ = M⁻¹(f − K q − C q̇), into `out`
    /// (M is diagonal). Use it to start a [`super::TrackState`] consistently.
    pub fn acceleration(&self, q: &[f64], qd: &[f64], f: &[f64], out: &mut [f64]) {
        self.apply(1.0, 0.0, 0.0, q, out);
        // C q̇: the rail's own damping and the seat chains.
        self.add_rail_damping(1.0, qd, out);
        self.supports.add_apply(0.0, 1.0, qd, out);
        for ((o, fi), mi) in out.iter_mut().zip(f).zip(&self.mass_diag) {
            *o = (fi - *o) / mi;
        }
    }

    /// Mechanical energy ½q̇ᵀMq̇ + ½qᵀKq.
    pub fn energy_j(&self, q: &[f64], qd: &[f64]) -> f64 {
        let modes = self.modes;
        let kinetic: f64 = qd
            .iter()
            .zip(&self.mass_diag)
            .map(|(v, m)| 0.5 * m * v * v)
            .sum();
        let mut beam = 0.0;
        for (i, b) in self.blocks.iter().enumerate() {
            for rail in 0..2 {
                for (pair, f0, f1) in [(&b.vertical, W, PSI), (&b.lateral, V, CHI)] {
                    let (a, r) = (q[dof(modes, i, rail, f0)], q[dof(modes, i, rail, f1)]);
                    beam += 0.5 * (pair.k_ww * a * a + 2.0 * pair.k_wr * a * r + pair.k_rr * r * r);
                }
                let p = q[dof(modes, i, rail, PHI)];
                beam += 0.5 * b.torsion_k * p * p;
            }
        }
        kinetic + beam + self.supports.strain_energy_j(q)
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::track::TrackParams;
    use std::path::Path;

    /// 001's track (`track_models/sun_cole_2006.toml`).
    pub(crate) fn model_001() -> TrackModel {
        let file = format!(
            "{}/track_models/sun_cole_2006.toml",
            env!("CARGO_MANIFEST_DIR")
        );
        TrackModel::new(&TrackParams::load(Path::new(&file)).unwrap()).unwrap()
    }

    /// The mode shapes at four wheels of one rail: two bogies of 1.75 m wheelbase, their
    /// centres 8.1 m apart.
    pub(crate) fn four_wheel_shapes(model: &TrackModel) -> Vec<PointShape> {
        [30.0, 31.75, 38.1, 39.85]
            .iter()
            .map(|&x| {
                let mut s = model.point_shape();
                model.shape_at(x, &mut s);
                s
            })
            .collect()
    }

    /// A rail's vertical loads added together are the one-at-a-time sums to the bit (onto
    /// entries already loaded): four
    /// non-zero loads (the shared pass), and with one of them zero (skipped, as one at a time);
    /// the other rail's entries stay untouched.
    #[test]
    fn vertical_point_loads_together_are_the_single_ones() {
        let model = model_001();
        let shapes = four_wheel_shapes(&model);
        for fz in [
            [-61e3, -60.5e3, -59.9e3, -62.2e3],
            [-61e3, 0.0, -59.9e3, -62.2e3],
        ] {
            let loads: Vec<(&PointShape, f64)> = shapes.iter().zip(fz).collect();
            // Entries already loaded (by a wheel at another X), so that the order of the
            // additions shows in the bits.
            let mut before = vec![0.0; model.n_dof()];
            model.add_point_load(Rail::Right, &shapes[0], 1234.5, 0.0, 0.0, &mut before);
            let mut together = before.clone();
            model.add_vertical_point_loads(Rail::Right, &loads, &mut together);
            let mut single = before;
            for &(s, f) in &loads {
                model.add_point_load(Rail::Right, s, f, 0.0, 0.0, &mut single);
            }
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&together), bits(&single), "loads {fz:?}");
            assert!(together.iter().any(|&x| x != 0.0));
        }
    }
}
