//! Fourier mode shapes of a simply supported rail and the modal mass and stiffness of each field.
//!
//! Each rail is a Timoshenko beam with torsion (Sun & Cole (001) §2.2; docs/MODEL.md §3). Over
//! the track length L, with k_n = nπ/L, n = 1 … n_m:
//!
//! ```text
//! w(X)  = Σ w_n  sin(k_n X)      vertical displacement (z up)
//! ψ(X)  = Σ ψ_n  cos(k_n X)      vertical bending slope of the cross-section
//! v(X)  = Σ v_n  sin(k_n X)      lateral displacement (y left)
//! χ(X)  = Σ χ_n  cos(k_n X)      lateral bending slope of the cross-section
//! φ(X)  = Σ φ_n  sin(k_n X)      torsion about the rail axis (right-handed about x)
//! ```
//!
//! The slopes ψ, χ are defined so that the shear strains are γ = w′ − ψ and v′ − χ; they are
//! the cross-section rotations of Timoshenko theory (ψ = −θ_y for the right-handed rotation θ_y
//! about +y, χ = +θ_z), which keeps every modal matrix symmetric with the same sign pattern.
//! These shapes satisfy the simply supported end conditions w = M = 0 at X = 0 and X = L exactly.
//!
//! Energies of the vertical pair (Timoshenko 1921; e.g. Grassie, Gregory, Harrison & Johnson 1982,
//! J. Mech. Eng. Sci. 24(2) 77–90, eq. 1):
//! U = ½∫ [E·I·ψ′² + κ·G·A·(w′ − ψ)²] dX, T = ½∫ [ρA·ẇ² + ρI·ψ̇²] dX.
//! Inserting the series and using ∫₀ᴸ sin² = ∫₀ᴸ cos² = L/2 (all cross terms vanish) gives, per
//! mode, the decoupled 2×2 stiffness and diagonal mass
//!
//! ```text
//! K_n = (L/2) [ κGA·k²     −κGA·k        ]     M_n = (L/2) diag(ρA, ρI)
//!             [ −κGA·k     EI·k² + κGA  ]
//! ```
//!
//! and likewise for the lateral pair with I_z and the lateral κ. Saint-Venant torsion:
//! U = ½∫ G·J·φ′², T = ½∫ ρ·I_p·φ̇² → K = (L/2)·G·J·k², M = (L/2)·ρ·I_p.
//!
//! Rail damping (`track.rail_loss_factor` η). A loss factor is hysteretic damping, the complex
//! stiffness K·(1 + iη) of each free-rail mode in the frequency domain; the time stepper needs
//! a viscous law, so each mode gets the viscous damping that dissipates the same energy per
//! cycle at the mode's own natural frequency ω_n (the free, unsupported rail's): per cycle of
//! amplitude X the hysteretic law dissipates π·η·k_n·X², the viscous one π·c·ω·X², equal at
//! ω = ω_n for c_n = η·k_n/ω_n = η·ω_n·m_n, a modal damping ratio ζ_n = η/2. The two laws agree
//! exactly at ω = ω_n (the resonance, where damping matters) and the viscous one is
//! η·ω/ω_n times the hysteretic one elsewhere. Per block, C_n = η·ω_n·M_n (diagonal, like
//! M_n), with ω_n the lower (bending) natural frequency of the free 2×2 pair, so the bending
//! branch of the pair has ζ = η/2 exactly and the shear branch ζ = (η/2)·ω_n/ω_shear. A mode
//! with nodes at every seat (the pinned–pinned mode, k_n = π/a) is exactly such a free mode,
//! so its resonance gets a half-power width Δf = 2ζ·f_n = η·f_n.

use super::params::TrackParams;

/// Modal stiffness and mass of one bending pair (displacement, slope) for one mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BendingPair {
    /// Symmetric 2×2 stiffness [[k_ww, k_wr], [k_wr, k_rr]].
    pub k_ww: f64,
    pub k_wr: f64,
    pub k_rr: f64,
    /// Diagonal mass (displacement, slope).
    pub m_w: f64,
    pub m_r: f64,
    /// Diagonal rail damping η·ω_n·(m_w, m_r) (module doc), N·s/m and N·m·s/rad; 0 for η = 0.
    pub c_w: f64,
    pub c_r: f64,
}

impl BendingPair {
    /// Lower natural frequency of the free pair, ω² the smaller root of
    /// det(K − ω²·M) = m_w·m_r·ω⁴ − (k_ww·m_r + k_rr·m_w)·ω² + (k_ww·k_rr − k_wr²) = 0,
    /// in the cancellation-free form ω² = 2c/(b + √(b² − 4ac)).
    pub fn bending_frequency_rad_per_s(&self) -> f64 {
        let a = self.m_w * self.m_r;
        let b = self.k_ww * self.m_r + self.k_rr * self.m_w;
        let c = self.k_ww * self.k_rr - self.k_wr * self.k_wr;
        (2.0 * c / (b + (b * b - 4.0 * a * c).max(0.0).sqrt())).sqrt()
    }
}

/// The three decoupled beam blocks of one rail for one mode n.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeBlocks {
    pub vertical: BendingPair,
    pub lateral: BendingPair,
    pub torsion_k: f64,
    pub torsion_m: f64,
    /// Torsional rail damping η·√(k/m)·m (module doc), N·m·s/rad.
    pub torsion_c: f64,
}

impl ModeBlocks {
    /// Modal matrices of mode n (1-based) for the rail of `p` on a track of length L.
    pub fn new(p: &TrackParams, n: usize) -> Self {
        let r = &p.rail;
        let half_l = 0.5 * p.length_m();
        let k = n as f64 * std::f64::consts::PI / p.length_m();
        let rho = p.rail_density_kg_per_m3();
        let eta = p.track.rail_loss_factor;
        let pair = |i_m4: f64, kappa: f64| {
            let kga = kappa * r.shear_modulus_pa * r.area_m2;
            let mut bp = BendingPair {
                k_ww: half_l * kga * k * k,
                k_wr: -half_l * kga * k,
                k_rr: half_l * (r.young_modulus_pa * i_m4 * k * k + kga),
                m_w: half_l * r.mass_per_length_kg_per_m,
                m_r: half_l * rho * i_m4,
                c_w: 0.0,
                c_r: 0.0,
            };
            let beta = eta * bp.bending_frequency_rad_per_s();
            (bp.c_w, bp.c_r) = (beta * bp.m_w, beta * bp.m_r);
            bp
        };
        let torsion_k = half_l * r.shear_modulus_pa * r.torsion_constant_m4 * k * k;
        let torsion_m = half_l * rho * r.polar_moment_m4;
        ModeBlocks {
            vertical: pair(r.second_moment_vertical_m4, r.shear_coefficient_vertical),
            lateral: pair(r.second_moment_lateral_m4, r.shear_coefficient_lateral),
            torsion_k,
            torsion_m,
            torsion_c: eta * (torsion_k / torsion_m).sqrt() * torsion_m,
        }
    }
}

/// Values of the displacement mode shapes at one track position X: `sin[n−1] = sin(k_n X)` (the
/// weights of a point load and of a displacement reading there; the slopes' cos(k_n X) take no
/// point force and are not read at a point). Allocated once per wheel; refilled by
/// [`TrackModel::shape_at`](super::TrackModel::shape_at) without allocation.
#[derive(Debug, Clone, PartialEq)]
pub struct PointShape {
    pub x_m: f64,
    pub sin: Vec<f64>,
}

impl PointShape {
    /// A shape buffer for `modes` Fourier terms, initially at X = 0.
    pub fn new(modes: usize) -> Self {
        PointShape {
            x_m: 0.0,
            sin: vec![0.0; modes],
        }
    }

    /// Fill sin(k_n X) for n = 1 … n_m by the angle-addition recurrence
    /// sin((n+1)θ) = sin(nθ)cos θ + cos(nθ) sin θ, cos((n+1)θ) = cos(nθ)cos θ − sin(nθ) sin θ,
    /// θ = πX/L: two trigonometric calls per point instead of n_m. The recurrence is a
    /// rotation, so its round-off grows only linearly (≈ n_m·1e-16).
    pub fn fill(&mut self, x_m: f64, length_m: f64) {
        self.x_m = x_m;
        let (s1, c1) = (std::f64::consts::PI * x_m / length_m).sin_cos();
        let (mut s, mut c) = (s1, c1);
        for sn in self.sin.iter_mut() {
            *sn = s;
            (s, c) = (s * c1 + c * s1, c * c1 - s * s1);
        }
    }

    /// [`Self::fill`] of two shapes (a wheelset's two wheels) at `x_m` in one pass, the two
    /// recurrences side by side: each shape sees exactly the operations of its own fill (the
    /// same bits), and the pair shares SIMD lanes.
    pub fn fill_pair(pair: [&mut PointShape; 2], x_m: [f64; 2], length_m: f64) {
        let [a, b] = pair;
        if a.sin.len() != b.sin.len() {
            a.fill(x_m[0], length_m);
            b.fill(x_m[1], length_m);
            return;
        }
        (a.x_m, b.x_m) = (x_m[0], x_m[1]);
        let first = x_m.map(|x| (std::f64::consts::PI * x / length_m).sin_cos());
        let (s1, c1) = (first.map(|f| f.0), first.map(|f| f.1));
        let (mut s, mut c) = (s1, c1);
        for (sa, sb) in a.sin.iter_mut().zip(b.sin.iter_mut()) {
            (*sa, *sb) = (s[0], s[1]);
            (s, c) = (
                std::array::from_fn(|l| s[l] * c1[l] + c[l] * s1[l]),
                std::array::from_fn(|l| c[l] * c1[l] - s[l] * s1[l]),
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recurrence_matches_direct_evaluation() {
        let mut sh = PointShape::new(2000);
        let (x, l) = (37.123, 100.0);
        sh.fill(x, l);
        for n in [1usize, 2, 17, 500, 2000] {
            let a = n as f64 * std::f64::consts::PI * x / l;
            // Round-off of a rotation recurrence grows ~ n·ε; 1e-11 allows n = 2000 with margin.
            assert!((sh.sin[n - 1] - a.sin()).abs() < 1e-11, "sin n={n}");
        }
    }

    /// The paired fill is each shape's own fill to the bit (different and equal X).
    #[test]
    fn paired_fill_is_the_single_fill() {
        let l = 146.0 * 0.6;
        for x in [[12.3, 12.300001], [40.0, 40.0], [0.7, 80.1]] {
            let (mut a, mut b) = (PointShape::new(120), PointShape::new(120));
            PointShape::fill_pair([&mut a, &mut b], x, l);
            for (shape, x) in [a, b].iter().zip(x) {
                let mut single = PointShape::new(120);
                single.fill(x, l);
                assert_eq!(shape.x_m, x);
                let bits = |s: &PointShape| s.sin.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(shape), bits(&single), "X = {x}");
            }
        }
    }
}
