//! FASTSIM tabulated for the running simulation (seed 000, Xia & True, §3.2: "creep forces by
//! FASTSIM tables"). FASTSIM ([`super::creep`], Kalker 1982) costs ≈ 20 µs per contact at
//! 20 × 20 — ten times a whole coupled step at eight contacts — so the step interpolates a
//! table built once per process and semi-axis ratio instead.
//!
//! **Similarity.** With x = a·x', y = b·y' and the traction p = (μN/(a·b))·p', FASTSIM's strip
//! recursion dp = (ξ/L₁ − φ·y/L₃, η/L₂ + φ·x/L₃)·dx and its bound μ·p_z,
//! p_z = (2N/(π·a·b))·(1 − x² /a² − y²/b²), become
//!
//! dp' = (ξ*·1 − φ_y*·y', η* + φ_x*·x')·dx',  |p'| ≤ (2/π)·(1 − x'² − y'²),
//!
//! ξ* = ξ·a²b/(μN·L₁), η* = η·a²b/(μN·L₂), φ_x* = φ·a³b/(μN·L₃), φ_y* = φ·a²b²/(μN·L₃), and
//! F/(μN) = ∫∫ p' dx' dy' over the unit disc. So F/(μN) depends on the creepages only through
//! these groups, and on the ellipse only through φ_y*/φ_x* = b/a. With creep.rs's
//! flexibilities L₁ = 8a/(3G·C11), L₂ = 8a/(3G·C22), L₃ = π·a·√(a/b)/(4G·C23) the groups are
//! the linear forces over μN, β_x = G·a·b·C11·ξ/(μN), β_y = G·a·b·C22·η/(μN),
//! β_s = G·(ab)^{3/2}·C23·φ/(μN): ξ* = (3/8)·β_x, η* = (3/8)·β_y, φ_x* = (4/π)·β_s,
//! φ_y* = (4/π)·(b/a)·β_s. The table's inputs are therefore β = (β_x, β_y, β_s) — the
//! quantities the Shen–Hedrick–Elkins and Polach laws saturate — and it holds
//! F/(μN)(β; a/b). Without spin it does not depend on a/b at all. A mesh of strips and
//! elements scales with the ellipse too, so a table built from FASTSIM at n × n reproduces
//! FASTSIM at n × n at its nodes, for any G, μ, N, a and b.
//!
//! **Symmetry.** Mirroring y → −y maps (β_x, β_y, β_s) to (β_x, −β_y, −β_s) and F to
//! (F_x, −F_y); reversing every creepage reverses F. Together: F_x is odd in β_x at fixed
//! (β_y, β_s), and the table covers β_x ≥ 0, β_y ≥ 0, β_s of either sign.
//!
//! **Grid.** Spherical coordinates in β: ρ = |β|, the azimuth θ ∈ [0, π/2] of (β_x, β_y) and
//! the elevation ϑ ∈ [−π/2, π/2] of β_s (a single ϑ = 0 without spin); ρ mapped to
//! t = ρ/(ρ + ρ_c) ∈ [0, 1], ρ_c = 2 (where the force is half saturated), with t = 1 full
//! slip (FASTSIM at ρ = 10¹²). The table holds F/(μN)/t, which is finite at both ends
//! (at t = 0 it is ρ_c times FASTSIM's no-slip gain, taken at ρ = 10⁻⁹ where no element
//! slides), as components along e = (cos θ, sin θ) and e⊥ = (−sin θ, cos θ): without spin the
//! force is along e both in no slip and in full slip, so these components vary slowly in θ.
//! Trilinear interpolation in (t, θ, ϑ), the value at t multiplied back, and |F/(μN)| capped
//! at 1 (FASTSIM's own bound). The slope at β = 0 is FASTSIM's no-slip gain exactly; the
//! error elsewhere is the interpolation's, O(h²) in the node spacing where FASTSIM is smooth
//! and O(h) at its kinks (tests/contact_fastsim_table.rs measures it).
//!
//! The spin moment is not tabulated (the step has no use for it: the wheelset's yaw moment
//! from it is two orders below the longitudinal creep forces' lever b·F_x).

use super::creep::{ContactPatch, CreepLaw, CreepModel, Creepages};
use super::kalker_table::{A_OVER_B_RANGE, KalkerCoefficients};
use std::f64::consts::{FRAC_PI_2, PI};
use std::sync::{Arc, Mutex};

/// Strips and elements (each) of the FASTSIM the table is built from — the mesh whose cost
/// the README quotes (21 µs); its no-slip forces are the linear theory's times
/// 1 + 1/(2n²) (the midpoint rule across the strips, exact along them).
pub const MESH: usize = 20;
/// Intervals in t, θ and ϑ (module doc).
const N_T: usize = 48;
const N_AZIMUTH: usize = 24;
const N_ELEVATION: usize = 48;
/// ρ at t = ½ (module doc).
const RHO_HALF: f64 = 2.0;

/// F/(μN) over the normalised creepages β (module doc) at one semi-axis ratio.
#[derive(Debug)]
pub struct FastsimTable {
    a_over_b: f64,
    spin: bool,
    /// Per node (t, θ, ϑ), ϑ fastest: F/(μN)/t along e and e⊥.
    values: Vec<[f64; 2]>,
}

impl FastsimTable {
    /// The table at semi-axis ratio `a_over_b` (rolling over lateral), with the spin axis if
    /// `spin`; refused outside Kalker's table (0.1 ≤ a/b ≤ 10), whose C11, C22, C23 the
    /// flexibilities need. Builds (N_T + 1)·(N_AZIMUTH + 1) FASTSIM evaluations, times
    /// N_ELEVATION + 1 with spin.
    pub fn new(a_over_b: f64, spin: bool) -> Result<Self, String> {
        let (lo, hi) = A_OVER_B_RANGE;
        if !(a_over_b.is_finite() && (lo..=hi).contains(&a_over_b)) {
            return Err(format!(
                "FASTSIM table: semi-axis ratio a/b = {a_over_b} outside Kalker's table, \
                 {lo} ≤ a/b ≤ {hi}"
            ));
        }
        let direct = Direct::new(a_over_b);
        let n_el = if spin { N_ELEVATION } else { 0 };
        let mut values = Vec::with_capacity((N_T + 1) * (N_AZIMUTH + 1) * (n_el + 1));
        for i in 0..=N_T {
            let t = i as f64 / N_T as f64;
            let rho = if i == 0 {
                1e-9
            } else if i == N_T {
                1e12
            } else {
                RHO_HALF * t / (1.0 - t)
            };
            // F/t at t → 0 is ρ_c·F/ρ; at t = 1, F.
            let over_t = if i == 0 { RHO_HALF / rho } else { 1.0 / t };
            for j in 0..=N_AZIMUTH {
                let theta = FRAC_PI_2 * j as f64 / N_AZIMUTH as f64;
                let (s, c) = theta.sin_cos();
                for k in 0..=n_el {
                    let el = elevation(k, n_el);
                    let (se, ce) = el.sin_cos();
                    let f = direct.ratio([rho * ce * c, rho * ce * s, rho * se]);
                    values.push([
                        (f[0] * c + f[1] * s) * over_t,
                        (-f[0] * s + f[1] * c) * over_t,
                    ]);
                }
            }
        }
        Ok(Self {
            a_over_b,
            spin,
            values,
        })
    }

    pub fn a_over_b(&self) -> f64 {
        self.a_over_b
    }

    pub fn has_spin(&self) -> bool {
        self.spin
    }

    /// F/(μN) = (F_x, F_y)/(μN) on the wheel at β = (β_x, β_y, β_s) (module doc): opposing
    /// the creepages, −β in no slip, magnitude 1 in full slip. β_s must be 0 on a table
    /// without spin. Not-finite β gives NaN (which the integrator's checks report).
    pub fn ratio(&self, beta: [f64; 3]) -> [f64; 2] {
        debug_assert!(self.spin || beta[2] == 0.0);
        if !beta.iter().all(|b| b.is_finite()) {
            return [f64::NAN; 2];
        }
        // Symmetry (module doc): fold onto β_x ≥ 0, β_y ≥ 0.
        let sx = if beta[0] < 0.0 { -1.0 } else { 1.0 };
        let sy = if beta[1] < 0.0 { -1.0 } else { 1.0 };
        let (bx, by, bs) = (sx * beta[0], sy * beta[1], sy * beta[2]);
        let planar = bx.hypot(by);
        let rho = planar.hypot(bs);
        if rho == 0.0 {
            return [0.0, 0.0];
        }
        let t = rho / (rho + RHO_HALF);
        let theta = by.atan2(bx);
        let el = bs.atan2(planar);
        let n_el = if self.spin { N_ELEVATION } else { 0 };
        let (i, wi) = cell(t, N_T);
        let (j, wj) = cell(theta / FRAC_PI_2, N_AZIMUTH);
        let (k, wk) = if self.spin {
            cell((el + FRAC_PI_2) / PI, N_ELEVATION)
        } else {
            (0, 0.0)
        };
        let stride_j = n_el + 1;
        let stride_i = (N_AZIMUTH + 1) * stride_j;
        let mut h = [0.0; 2];
        for (di, w1) in [(0, 1.0 - wi), (1, wi)] {
            for (dj, w2) in [(0, 1.0 - wj), (1, wj)] {
                for (dk, w3) in [(0, 1.0 - wk), (1, wk)] {
                    let w = w1 * w2 * w3;
                    if w == 0.0 {
                        continue;
                    }
                    let v = self.values[(i + di) * stride_i + (j + dj) * stride_j + k + dk];
                    h[0] += w * v[0];
                    h[1] += w * v[1];
                }
            }
        }
        let (s, c) = theta.sin_cos();
        let (mut fe, mut fp) = (t * h[0], t * h[1]);
        // FASTSIM's |F| never exceeds μN (each element's traction is within μ·p_z, and p_z
        // integrates to N); interpolating the convex 1/t of full slip would overshoot it by
        // up to h²/4 (≈ 1e-4).
        let magnitude = fe.hypot(fp);
        if magnitude > 1.0 {
            fe /= magnitude;
            fp /= magnitude;
        }
        [sx * (fe * c - fp * s), sy * (fe * s + fp * c)]
    }
}

/// The process's table at (`a_over_b`, `spin`), built on first use and shared: a run's a/b
/// is fixed by its wheel and rail (`wagon::elements::tangential_contact`), and the
/// critical-speed ramp builds its wagon once per speed.
pub fn shared(a_over_b: f64, spin: bool) -> Result<Arc<FastsimTable>, String> {
    static TABLES: Mutex<Vec<Arc<FastsimTable>>> = Mutex::new(Vec::new());
    let mut tables = TABLES.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(t) = tables
        .iter()
        .find(|t| t.a_over_b == a_over_b && t.spin == spin)
    {
        return Ok(Arc::clone(t));
    }
    let t = Arc::new(FastsimTable::new(a_over_b, spin)?);
    tables.push(Arc::clone(&t));
    Ok(t)
}

/// Elevation of node k of n (0 without spin).
fn elevation(k: usize, n: usize) -> f64 {
    if n == 0 {
        0.0
    } else {
        -FRAC_PI_2 + PI * k as f64 / n as f64
    }
}

/// Cell index and weight of `u` ∈ [0, 1] on n intervals.
fn cell(u: f64, n: usize) -> (usize, f64) {
    let x = (u * n as f64).clamp(0.0, n as f64);
    let i = (x.floor() as usize).min(n - 1);
    (i, x - i as f64)
}

/// FASTSIM at n × n in the normalised creepages: a reference ellipse of ratio a/b (any size,
/// G, μ, N give the same F/(μN), module doc) with the creepages that make the linear forces
/// β·μN.
struct Direct {
    model: CreepModel,
    patch: ContactPatch,
    /// μN/(G·a·b·C11), μN/(G·a·b·C22), μN/(G·(ab)^{3/2}·C23): creepage per unit β.
    per_beta: [f64; 3],
}

impl Direct {
    fn new(a_over_b: f64) -> Self {
        let (nu, g, mu, n) = (0.25, 8e10, 0.3, 1e5);
        let c = KalkerCoefficients::new(a_over_b, nu).expect("a/b checked against the table");
        let (a, b) = (5e-3 * a_over_b.sqrt(), 5e-3 / a_over_b.sqrt());
        let mu_n = mu * n;
        Self {
            model: CreepModel {
                law: CreepLaw::Fastsim {
                    strips: MESH,
                    elements: MESH,
                },
                shear_modulus_pa: g,
                poisson_ratio: nu,
                friction_coefficient: mu,
            },
            patch: ContactPatch {
                rolling_semi_axis_m: a,
                lateral_semi_axis_m: b,
                normal_force_n: n,
            },
            per_beta: [
                mu_n / (g * a * b * c.c11),
                mu_n / (g * a * b * c.c22),
                mu_n / (g * (a * b).powf(1.5) * c.c23),
            ],
        }
    }

    fn ratio(&self, beta: [f64; 3]) -> [f64; 2] {
        let creep = Creepages {
            longitudinal: beta[0] * self.per_beta[0],
            lateral: beta[1] * self.per_beta[1],
            spin_per_m: beta[2] * self.per_beta[2],
        };
        let f = self
            .model
            .force(&self.patch, &creep)
            .expect("a/b and ν inside Kalker's table");
        let mu_n = self.model.friction_coefficient * self.patch.normal_force_n;
        [f.longitudinal_n / mu_n, f.lateral_n / mu_n]
    }
}
