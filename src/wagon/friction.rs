//! Friction laws behind one abstraction, chosen per friction element in the input
//! (`friction_law = "smoothed_coulomb" | "sech_stick_slip" | "switched"`).
//!
//! A law maps the sliding velocity V (of the body the force acts on, relative to its partner)
//! and the normal force N ≥ 0 to the friction force on that body, F = −μ_eff(V)·N, so F·V ≤ 0
//! always. Both laws are memoryless: the stick value of 000 is not carried as state but found
//! by the linearly implicit wagon solve ([`crate::wagon::implicit`]) from the law's stiff
//! slope inside its band |V| < ε (see [`FrictionLaw::SechStickSlip`]). A law with internal
//! state would be carried in [`crate::wagon::element_state`] and advanced once per accepted
//! step; `force_n` must stay a pure function of the state so that the trial evaluations
//! inside a step never change it.

use serde::Deserialize;

/// The friction law as the input names it (`friction_law = "…"`); its parameters come from
/// the same table ([`FrictionLaw`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FrictionLawName {
    SmoothedCoulomb,
    SechStickSlip,
    Switched,
}

/// 000 §2's tear-loose parameters: B/A, the tear-loose force over the Coulomb (kinetic) force,
/// and the decay rate α of the sech blend.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StickSlip {
    /// B/A = μ_s/μ_k (–); 000: B = 1.2·A.
    pub tear_loose_ratio: f64,
    /// α (s/m); 000: "we have found it convenient to set to 50 s/m".
    pub decay_s_per_m: f64,
}

impl StickSlip {
    /// 000 §2's values: B = 1.2·A, α = 50 s/m.
    pub const SEED_000: Self = Self {
        tear_loose_ratio: 1.2,
        decay_s_per_m: 50.0,
    };
}

/// The friction laws an element can use.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FrictionLaw {
    /// 001 eq. 3: Coulomb friction μN, smoothed for |V| < ε by
    /// μ_eff = μ·(V/ε)/√((1 + (V/ε)⁴)/2); μ_eff = ±μ for |V| ≥ ε. The smoothing is C¹ at |V| = ε
    /// (value μ, slope 0) and has slope √2·μ/ε at V = 0.
    SmoothedCoulomb,
    /// The stick–slip law of Xia & True (000 §2, the equation after "It is well suited for
    /// numerical implementation"), F_fr = F_st·sech(αV) + F_sl·(1 − sech(αV)): the friction
    /// drops from a stick value, at most the tear-loose force B, to the Coulomb value A = μ_k·N
    /// as the sliding speed grows, at the rate α (000: α = 50 s/m, B = 1.2·A; the blend is
    /// then practically complete at 0.1 m/s, sech(5) ≈ 0.013).
    ///
    /// Here, with μ_k = `coefficient`, μ_s = (B/A)·μ_k and r(s) the 001 eq. 3 shape
    /// ([`FrictionLaw::SmoothedCoulomb`] divided by μ),
    ///
    ///   μ_eff(V) = r(V/ε)·[μ_k + (μ_s − μ_k)·sech(αV)]
    ///            = r(V/ε)·[μ_s·sech(αV) + μ_k·(1 − sech(αV))].
    ///
    /// How it relates to 000's definition: 000 takes F_sl = A·sign(V) and F_st from the
    /// external shear force F between the bodies, F_st = F while |F| ≤ B and B·sign(F) beyond.
    /// - Stick (|V| < ε): 000 collapses the DOF and sets the friction to F. Here the band
    ///   slope (√2·μ_eff(0⁺)/ε·N, stiff) is treated implicitly, so the solve returns the
    ///   friction that balances the external shear force with a creep speed |V| ≪ ε — 000's
    ///   F_st — as long as |F| stays below the band's peak, max r·g ≈ μ_s·N·(1 − O((αε)²)):
    ///   B = μ_s·N is the cap (at 001's ε = 6 mm/s and α = 50 s/m the peak is within 0.8 % of
    ///   B). Beyond it the face breaks loose.
    /// - Slip: the sech weight multiplies B (as 000's F_st = B·sign(F) when |F| > B, the
    ///   break-out case) rather than the current capped shear force. The two readings differ
    ///   when a sliding face decelerates towards stick with |F| < B: 000 then blends towards
    ///   F, this law towards B, so it brakes a little harder just before it sticks again.
    /// - Departures: the stick is a creep inside ε (001's regularisation) instead of 000's
    ///   exact stick with switch conditions, and for |V| < ε the friction is shaped by r;
    ///   with B/A = 1 the law is exactly [`FrictionLaw::SmoothedCoulomb`] (bit for bit: the
    ///   sech term's weight μ_s − μ_k is then 0).
    ///
    /// Between ε and ≈ 3/α the slope is negative (friction falls with speed): the negative
    /// damping that drives stick–slip, which the implicit solve takes exactly from
    /// [`Friction::slope_per_m_s`].
    SechStickSlip(StickSlip),
    /// Event-driven Coulomb friction with switch conditions (000 §2, the body on a plate,
    /// eqs. 1–8): in slip the kinetic force μ_k·N against the sliding direction, with no
    /// smoothing band; in stick the relative degree of freedom collapses and the friction is
    /// the constraint force that holds the sliding velocity at zero, as long as it stays
    /// within μ_s·N, μ_s = `static_ratio`·μ_k. The stick/slip state is carried per face in
    /// [`crate::wagon::element_state`] and the constraint solved with the wagon's accelerations
    /// ([`crate::wagon::switched_friction`]). The memoryless functions below give the slip
    /// branch only (μ_k·sign V, slope 0); only the wedge faces take this law (an input error
    /// elsewhere).
    Switched {
        /// μ_s/μ_k (–), from `friction_tear_loose_ratio` (000: B = 1.2·A).
        static_ratio: f64,
    },
}

/// One friction element's law and its coefficients.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Friction {
    pub law: FrictionLaw,
    /// Coulomb (kinetic) coefficient μ (–), μ_k of [`FrictionLaw::SechStickSlip`].
    pub coefficient: f64,
    /// ε of 001 eq. 3: the sliding speed above which μ_eff = μ (m/s).
    pub regularisation_m_s: f64,
}

/// 001 eq. 3 at coefficient μ and s = V/ε: μ·s/√((1 + s⁴)/2) inside the band, ±μ outside.
fn regularised(mu: f64, s: f64) -> f64 {
    if s >= 1.0 {
        mu
    } else if s <= -1.0 {
        -mu
    } else {
        mu * s / ((1.0 + s * s * s * s) / 2.0).sqrt()
    }
}

/// d/dV of [`regularised`] at fixed μ: μ·(1 − s⁴)/(2ε·((1 + s⁴)/2)^{3/2}) inside the band
/// (√2·μ/ε at V = 0), 0 outside.
fn regularised_slope(mu: f64, s: f64, epsilon_m_s: f64) -> f64 {
    if s.abs() >= 1.0 {
        return 0.0;
    }
    let s4 = s * s * s * s;
    let h = (1.0 + s4) / 2.0;
    mu * (1.0 - s4) / (2.0 * epsilon_m_s * h * h.sqrt())
}

impl FrictionLaw {
    /// The largest |μ_eff| the law reaches over its coefficient μ: 1 for 001 eq. 3, B/A for
    /// the sech law (an upper bound, reached to O((αε)²), see [`FrictionLaw::SechStickSlip`]).
    /// The wedge's self-locking check takes the break-out coefficient μ·`peak_ratio`.
    pub fn peak_ratio(&self) -> f64 {
        match self {
            FrictionLaw::SmoothedCoulomb => 1.0,
            FrictionLaw::SechStickSlip(p) => p.tear_loose_ratio,
            FrictionLaw::Switched { static_ratio } => *static_ratio,
        }
    }
}

impl StickSlip {
    /// The sech blend g(V) = μ_k + (μ_s − μ_k)·sech(αV) and its derivative
    /// g′(V) = −(μ_s − μ_k)·α·sech(αV)·tanh(αV), 1/(m/s).
    fn blend(&self, mu_k: f64, v_m_s: f64) -> (f64, f64) {
        let excess = self.tear_loose_ratio * mu_k - mu_k;
        let x = self.decay_s_per_m * v_m_s;
        let sech = 1.0 / x.cosh();
        (
            mu_k + excess * sech,
            -excess * self.decay_s_per_m * sech * x.tanh(),
        )
    }
}

impl Friction {
    /// Signed effective coefficient μ_eff(V), with the sign of V (the law divided by N).
    pub fn effective_coefficient(&self, sliding_velocity_m_s: f64) -> f64 {
        let s = sliding_velocity_m_s / self.regularisation_m_s;
        match self.law {
            FrictionLaw::SmoothedCoulomb => regularised(self.coefficient, s),
            FrictionLaw::SechStickSlip(p) => {
                regularised(p.blend(self.coefficient, sliding_velocity_m_s).0, s)
            }
            FrictionLaw::Switched { .. } => {
                if sliding_velocity_m_s == 0.0 {
                    0.0
                } else {
                    self.coefficient.copysign(sliding_velocity_m_s)
                }
            }
        }
    }

    /// Slope dμ_eff/dV, 1/(m/s): for 001 eq. 3, μ·(1 − s⁴)/(2ε·((1 + s⁴)/2)^{3/2}) with s = V/ε
    /// inside the smoothing band (√2·μ/ε at V = 0), 0 where the friction is saturated; for the
    /// sech law, the product rule on r(s)·g(V): that slope at μ = g(V) plus r(s)·g′(V). It is
    /// the damping a friction element adds per newton of normal force, which the linearly
    /// implicit wagon integration treats implicitly ([`crate::wagon::implicit`]).
    pub fn slope_per_m_s(&self, sliding_velocity_m_s: f64) -> f64 {
        let s = sliding_velocity_m_s / self.regularisation_m_s;
        match self.law {
            FrictionLaw::SmoothedCoulomb => {
                regularised_slope(self.coefficient, s, self.regularisation_m_s)
            }
            FrictionLaw::SechStickSlip(p) => {
                let (g, dg) = p.blend(self.coefficient, sliding_velocity_m_s);
                regularised_slope(g, s, self.regularisation_m_s) + regularised(1.0, s) * dg
            }
            FrictionLaw::Switched { .. } => 0.0,
        }
    }

    /// The slope the linearly implicit wagon step takes as the element's damping
    /// ([`crate::wagon::implicit`]), 1/(m/s): [`Self::slope_per_m_s`] wherever it is ≥ 0 (001
    /// eq. 3 everywhere), 0 on the falling part of the sech law (ε < |V| ≲ 3/α, where friction
    /// drops towards μ_k: a negative damping c = −N·μ′). The falling part stays in the force,
    /// evaluated at the step's start, and so is explicit. Taken implicitly, a negative damping
    /// gives the step the growth factor 1/(1 − h·c/m_eff), which has a pole at h·c/m_eff = 1:
    /// on the 001 wagon the light bolster (365 kg, 6.5 kg·m² in pitch) under a centre bowl with
    /// the sech law (N ≈ 0.24 MN per bowl) meets it at the default 2e-4 s, and the 2.7 Hz, μ_w = 0.2
    /// passage then gave φ = 1.905 without diverging (1.357 at 2.5e-5 s). Explicitly the factor
    /// is 1 + h·|c|/m_eff against the exact e^{h·|c|/m_eff}: no pole, the same first order.
    /// The step-convergence study is in the README ("Stick–slip friction").
    pub fn implicit_slope_per_m_s(&self, sliding_velocity_m_s: f64) -> f64 {
        let slope = self.slope_per_m_s(sliding_velocity_m_s);
        match self.law {
            FrictionLaw::SechStickSlip(_) => slope.max(0.0),
            FrictionLaw::SmoothedCoulomb | FrictionLaw::Switched { .. } => slope,
        }
    }

    /// Friction force on the body that slides at `sliding_velocity_m_s` relative to its partner
    /// under normal force `normal_n` (≥ 0): F = −μ_eff(V)·N, opposing V.
    pub fn force_n(&self, normal_n: f64, sliding_velocity_m_s: f64) -> f64 {
        -self.effective_coefficient(sliding_velocity_m_s) * normal_n.max(0.0)
    }

    /// Whether the law is event-driven ([`FrictionLaw::Switched`]): stick/slip state and a
    /// stick constraint instead of a force law.
    pub fn is_switched(&self) -> bool {
        matches!(self.law, FrictionLaw::Switched { .. })
    }

    /// The same element with friction switched off (μ = 0), for linearisations that leave
    /// friction out.
    pub fn switched_off(&self) -> Self {
        Self {
            coefficient: 0.0,
            ..*self
        }
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// 001 eq. 3 at μ = 0.2, ε = 6 mm/s: the law the friction tests share.
    pub(crate) fn eq3() -> Friction {
        Friction {
            law: FrictionLaw::SmoothedCoulomb,
            coefficient: 0.2,
            regularisation_m_s: 0.006,
        }
    }

    #[test]
    fn saturates_at_mu_n_beyond_epsilon_and_is_continuous_there() {
        let f = eq3();
        assert_eq!(f.force_n(1000.0, 0.01), -200.0);
        assert_eq!(f.force_n(1000.0, -0.01), 200.0);
        // Just inside ε the smoothed branch must meet μN (C⁰ at |V| = ε); the gap is the
        // first-order change over 1e-9·ε of a curve with zero slope there, i.e. ~1e-16 relative.
        let inside = f.force_n(1000.0, 0.006 * (1.0 - 1e-9));
        assert!((inside + 200.0).abs() < 1e-9, "{inside}");
    }

    /// The analytic slope of `f` against central differences at `speeds`: on a smooth curve
    /// of curvature ~μ/ε² ≈ 6e3 (the sech adds ~(μ_s − μ_k)·α² = 100) the truncation error is
    /// ~1e-14, the rounding 1e-16/1e-9 ≈ 1e-7 in a slope of order 47.
    fn assert_slope_matches_central_differences(f: &Friction, speeds: &[f64]) {
        for &v in speeds {
            let h = 1e-9;
            let fd = (f.effective_coefficient(v + h) - f.effective_coefficient(v - h)) / (2.0 * h);
            assert!(
                (fd - f.slope_per_m_s(v)).abs() < 1e-5,
                "V = {v}: {fd} vs {}",
                f.slope_per_m_s(v)
            );
        }
    }

    #[test]
    fn analytic_slope_matches_central_differences() {
        assert_slope_matches_central_differences(
            &eq3(),
            &[-0.0059, -0.003, 0.0, 0.001, 0.0045, 0.0061],
        );
    }

    #[test]
    fn slope_at_zero_is_sqrt2_mu_over_epsilon() {
        let f = eq3();
        let dv = 1e-9;
        let slope = -f.force_n(1.0, dv) / dv;
        let expected = 2f64.sqrt() * 0.2 / 0.006;
        // s⁴ term is 1e-28 relative at this dv: only rounding remains.
        assert!(
            (slope - expected).abs() < 1e-6 * expected,
            "{slope} vs {expected}"
        );
    }

    fn sech_law(tear_loose_ratio: f64) -> Friction {
        Friction {
            law: FrictionLaw::SechStickSlip(StickSlip {
                tear_loose_ratio,
                decay_s_per_m: 50.0,
            }),
            ..eq3()
        }
    }

    /// 000's limits: far above 1/α the friction is the kinetic A = μ_k·N, and the largest
    /// value, reached near ε, is the tear-loose B = 1.2·A up to the O((αε)²) shortfall of the
    /// sech at αε = 0.3: B·(1 − 0.2/1.2·(1 − sech 0.3)) ≤ peak ≤ B.
    #[test]
    fn sech_law_tends_to_kinetic_and_peaks_at_the_tear_loose_force() {
        let f = sech_law(1.2);
        let n = 1000.0;
        for v in [1.0, -1.0, 5.0] {
            // sech(50) ≈ 4e-22: the blend is μ_k to rounding.
            assert!((f.force_n(n, v) + v.signum() * 200.0).abs() < 1e-9, "{v}");
        }
        // At 0.1 m/s (α·V = 5) 000 calls the change from B to A practically complete: the
        // excess over A is (B − A)·sech 5 = 40 N·0.0135 = 0.54 N.
        let excess = -f.force_n(n, 0.1) - 200.0;
        let expected = 40.0 / 5f64.cosh();
        assert!((excess - expected).abs() < 1e-9, "{excess} vs {expected}");
        let peak = (0..=20_000)
            .map(|i| -f.force_n(n, 0.012 * i as f64 / 20_000.0))
            .fold(0.0, f64::max);
        let b = 1.2 * 200.0;
        let lower = b - 40.0 * (1.0 - 1.0 / 0.3f64.cosh());
        assert!(
            peak <= b && peak >= lower,
            "peak {peak}, B {b}, lower {lower}"
        );
        assert_eq!(f.law.peak_ratio(), 1.2);
        // Odd in V, as friction must be.
        assert_eq!(f.force_n(n, -0.004), -f.force_n(n, 0.004));
    }

    #[test]
    fn sech_law_slope_matches_central_differences() {
        let f = sech_law(1.2);
        assert_slope_matches_central_differences(
            &f,
            &[
                -0.05, -0.0059, -0.003, 0.0, 0.001, 0.0045, 0.0061, 0.02, 0.3,
            ],
        );
        // Beyond ε the slope is the sech's alone and negative (friction falls with speed).
        assert!(f.slope_per_m_s(0.02) < 0.0);
    }

    /// B/A = 1 removes the sech term: the law is 001 eq. 3 bit for bit (what makes the tear-loose
    /// ratio usable as a sweep axis from plain Coulomb upward).
    #[test]
    fn sech_law_at_ratio_one_is_smoothed_coulomb_exactly() {
        let (f, c) = (sech_law(1.0), eq3());
        for i in -300..=300 {
            let v = i as f64 * 1e-4;
            assert_eq!(
                f.effective_coefficient(v),
                c.effective_coefficient(v),
                "{v}"
            );
            assert_eq!(f.slope_per_m_s(v), c.slope_per_m_s(v), "{v}");
        }
    }
    /// The implicit step's slope is the law's own wherever that is ≥ 0 (every speed of 001
    /// eq. 3, the sech law's stick band) and 0 only on the sech law's falling part.
    #[test]
    fn implicit_slope_drops_only_the_falling_part() {
        let (sech, c) = (sech_law(1.2), eq3());
        let mut falling = 0;
        for i in -3000..=3000 {
            let v = i as f64 * 1e-4;
            assert_eq!(c.implicit_slope_per_m_s(v), c.slope_per_m_s(v), "{v}");
            let exact = sech.slope_per_m_s(v);
            if exact < 0.0 {
                falling += 1;
                assert_eq!(sech.implicit_slope_per_m_s(v), 0.0, "{v}");
            } else {
                assert_eq!(sech.implicit_slope_per_m_s(v), exact, "{v}");
            }
        }
        // ε < |V| ≤ 0.3 m/s falls: the sech term decays over ≈ 3/α = 0.06 m/s and beyond.
        assert!(falling > 5000, "{falling}");
    }
}
