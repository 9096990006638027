//! Tangential wheel–rail (creep) forces of an elliptic contact: Kalker's linear theory, the
//! Shen–Hedrick–Elkins and Polach saturations of it, and FASTSIM (Kalker's simplified theory). Pure
//! functions of the contact ellipse, the normal force and the creepages. The running simulation
//! uses the saturations ([`shen_hedrick_elkins`], [`polach`]) on its own linear forces and
//! FASTSIM through its table ([`super::fastsim_table`]), not this evaluation.
//!
//! Conventions: a is the semi-axis in the rolling direction x, b the lateral one (y); the
//! creepages are the rigid slip of the wheel over the rail divided by the rolling speed —
//! longitudinal ξ, lateral η (dimensionless) and spin φ (1/m), so that the rigid slip at a
//! point of the contact is (ξ − φ·y, η + φ·x) (Kalker 1990, Three-Dimensional Elastic Bodies
//! in Rolling Contact, ch. 1); forces are those the rail puts on the wheel, opposing the slip.
//!
//! - **Linear** (Kalker 1967, 1990 Appendix E): F_x = −G·a·b·C11·ξ,
//!   F_y = −G·a·b·C22·η − G·(a·b)^{3/2}·C23·φ, C_ij from [`super::kalker_table`]. Valid for
//!   small creepage only: it grows without the friction limit.
//! - **Shen–Hedrick–Elkins** (Shen, Hedrick & Elkins 1983, A comparison of alternative creep
//!   force models for rail vehicle dynamic analysis, Proc. 8th IAVSD Symposium, VSD 12 suppl.):
//!   the linear resultant F_R, β = F_R/(μN), is saturated by the Johnson–Vermeulen cubic,
//!   F = μN·(β − β²/3 + β³/27) for β ≤ 3 and μN beyond, and both components are scaled by F/F_R.
//!   The cubic has slope 1 at 0 (the linear theory) and reaches μN with zero slope at β = 3.
//! - **Polach** (Polach 1999, A fast wheel–rail forces calculation computer code, VSD 33
//!   suppl., 728–739; Polach 2005, Wear 258, 992–1000, with its reduction factors k_A = k_S = 1):
//!   F = μN·(2/π)·(ε/(1 + ε²) + arctan ε), ε = (2/3)·C·π·a²·b·s/(μN) the gradient of the
//!   tangential stress, C = (3/8)·(G/a)·c the contact's shear stiffness chosen so that the
//!   slope at s → 0 is the linear theory's. In terms of the linear resultant's ratio
//!   β = F_R/(μN) that is ε = π·β/4, and both components are scaled by F/F_R as above. The
//!   formula is the exact force of a strip with the Hertzian semi-elliptic pressure over which
//!   the tangential stress grows linearly from the leading edge until it meets μ·p (checked by
//!   quadrature in the tests). Polach's own spin term (a separate lateral force from spin, with
//!   the adhesion area's lever) is not built: spin enters through the linear resultant, as in
//!   Shen–Hedrick–Elkins.
//! - **FASTSIM** (Kalker 1982, A fast algorithm for the simplified theory of rolling contact,
//!   VSD 11, 1–13): the contact is a bed of independent springs, displacement = L·traction, with
//!   the flexibilities chosen so that the no-slip total forces are the linear theory's:
//!   L₁ = 8a/(3·G·C11), L₂ = 8a/(3·G·C22), L₃ = π·a·√(a/b)/(4·G·C23) (derived in the tests). Along
//!   each strip y the traction builds up from the leading edge x = c(y) = a·√(1 − y²/b²) as
//!   p(x − dx) = p(x) + (ξ/L₁ − φ·y/L₃, η/L₂ + φ·x/L₃)·dx and is capped at the traction bound
//!   μ·p_z with Kalker's parabolic pressure p_z = (2N/(π·a·b))·(1 − x²/a² − y²/b²) (the
//!   simplified theory's choice, not Hertz's ellipsoid). The traction is evaluated at element
//!   centres (midpoint rule along and across the strips), so the no-slip forces are exact along
//!   x and converge to second order in the strip width; where the bound acts the kink of the
//!   traction makes the convergence first order. Strips and elements are inputs.

use super::kalker_table::KalkerCoefficients;

/// The contact ellipse and its normal force.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactPatch {
    /// Semi-axis in the rolling direction, a (m).
    pub rolling_semi_axis_m: f64,
    /// Lateral semi-axis, b (m).
    pub lateral_semi_axis_m: f64,
    pub normal_force_n: f64,
}

/// Creepages (module doc).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Creepages {
    pub longitudinal: f64,
    pub lateral: f64,
    pub spin_per_m: f64,
}

/// Tangential force on the wheel, N.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CreepForce {
    pub longitudinal_n: f64,
    pub lateral_n: f64,
}

/// Which creep force law (module doc).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CreepLaw {
    KalkerLinear,
    ShenHedrickElkins,
    Polach,
    /// FASTSIM with `strips` strips across the contact and `elements` elements along each.
    Fastsim {
        strips: usize,
        elements: usize,
    },
}

/// Material and friction of the contact, and the law.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CreepModel {
    pub law: CreepLaw,
    /// Combined shear modulus of wheel and rail steel, G (Pa).
    pub shear_modulus_pa: f64,
    pub poisson_ratio: f64,
    pub friction_coefficient: f64,
}

impl CreepModel {
    /// The creep force of `patch` at `creep`; `None` if the ellipse's a/b or ν lies outside
    /// Kalker's table ([`KalkerCoefficients::new`]).
    pub fn force(&self, patch: &ContactPatch, creep: &Creepages) -> Option<CreepForce> {
        let (a, b) = (patch.rolling_semi_axis_m, patch.lateral_semi_axis_m);
        let c = KalkerCoefficients::new(a / b, self.poisson_ratio)?;
        let g = self.shear_modulus_pa;
        let linear = || CreepForce {
            longitudinal_n: -g * a * b * c.c11 * creep.longitudinal,
            lateral_n: -g * a * b * c.c22 * creep.lateral
                - g * (a * b).powf(1.5) * c.c23 * creep.spin_per_m,
        };
        let mu_n = self.friction_coefficient * patch.normal_force_n;
        Some(match self.law {
            CreepLaw::KalkerLinear => linear(),
            CreepLaw::ShenHedrickElkins => saturate(linear(), mu_n, shen_hedrick_elkins),
            CreepLaw::Polach => saturate(linear(), mu_n, polach),
            CreepLaw::Fastsim { strips, elements } => {
                let flex = [
                    8.0 * a / (3.0 * g * c.c11),
                    8.0 * a / (3.0 * g * c.c22),
                    std::f64::consts::PI * a * (a / b).sqrt() / (4.0 * g * c.c23),
                ];
                fastsim(patch, creep, flex, mu_n, strips.max(1), elements.max(1))
            }
        })
    }
}

/// The Shen–Hedrick–Elkins saturation F/(μN) at β = F_R/(μN) (module doc).
pub fn shen_hedrick_elkins(beta: f64) -> f64 {
    if beta <= 3.0 {
        beta - beta * beta / 3.0 + beta * beta * beta / 27.0
    } else {
        1.0
    }
}

/// Polach's saturation F/(μN) at β = F_R/(μN) (module doc): (2/π)·(ε/(1 + ε²) + arctan ε),
/// ε = π·β/4.
pub fn polach(beta: f64) -> f64 {
    let e = std::f64::consts::FRAC_PI_4 * beta;
    std::f64::consts::FRAC_2_PI * (e / (1.0 + e * e) + e.atan())
}

/// A linear creep force saturated by `law` (F/(μN) as a function of β = F_R/(μN)), in the
/// direction of the linear force (module doc).
pub fn saturate(linear: CreepForce, mu_n: f64, law: fn(f64) -> f64) -> CreepForce {
    let f_r = linear.longitudinal_n.hypot(linear.lateral_n);
    if f_r == 0.0 || mu_n <= 0.0 {
        return CreepForce {
            longitudinal_n: 0.0,
            lateral_n: 0.0,
        };
    }
    let scale = mu_n * law(f_r / mu_n) / f_r;
    CreepForce {
        longitudinal_n: scale * linear.longitudinal_n,
        lateral_n: scale * linear.lateral_n,
    }
}

/// FASTSIM (module doc) with flexibilities `flex` = [L₁, L₂, L₃] (m/Pa).
fn fastsim(
    patch: &ContactPatch,
    creep: &Creepages,
    flex: [f64; 3],
    mu_n: f64,
    strips: usize,
    elements: usize,
) -> CreepForce {
    let (a, b) = (patch.rolling_semi_axis_m, patch.lateral_semi_axis_m);
    let mu = if patch.normal_force_n > 0.0 {
        mu_n / patch.normal_force_n
    } else {
        0.0
    };
    let dy = 2.0 * b / strips as f64;
    let strip = |j: usize| {
        let y = -b + (j as f64 + 0.5) * dy;
        let c = a * (1.0 - (y / b).powi(2)).max(0.0).sqrt();
        (y, c, 2.0 * c / elements as f64)
    };
    let shape = |x: f64, y: f64| (1.0 - (x / a).powi(2) - (y / b).powi(2)).max(0.0);
    // p₀ such that the mesh's pressures sum to N exactly (→ 2N/(π·a·b) as the mesh refines),
    // so that full slip gives μN on any mesh.
    let weight: f64 = (0..strips)
        .map(|j| {
            let (y, c, dx) = strip(j);
            (0..elements)
                .map(|i| shape(c - (i as f64 + 0.5) * dx, y) * dx * dy)
                .sum::<f64>()
        })
        .sum();
    let p0 = if weight > 0.0 {
        patch.normal_force_n.max(0.0) / weight
    } else {
        0.0
    };
    let (mut fx, mut fy) = (0.0, 0.0);
    for j in 0..strips {
        let (y, c, dx) = strip(j);
        let (mut px, mut py) = (0.0, 0.0);
        for i in 0..elements {
            // Element centres x_i = c − (i + ½)·dx: half an element from the leading edge to
            // the first, a whole one between the others; the slip at the step's midpoint.
            let step = if i == 0 { 0.5 * dx } else { dx };
            let x = c - (i as f64 + 0.5) * dx;
            let x_mid = x + 0.5 * step;
            px += (creep.longitudinal / flex[0] - creep.spin_per_m * y / flex[2]) * step;
            py += (creep.lateral / flex[1] + creep.spin_per_m * x_mid / flex[2]) * step;
            let bound = mu * p0 * shape(x, y);
            let magnitude = px.hypot(py);
            if magnitude > bound {
                let s = bound / magnitude;
                px *= s;
                py *= s;
            }
            fx += px * dx * dy;
            fy += py * dx * dy;
        }
    }
    CreepForce {
        longitudinal_n: -fx,
        lateral_n: -fy,
    }
}
