//! The adapter–sideframe slide pair (`adapter.longitudinal_lateral = "planar_friction"`,
//! 000 §2, Fig. 6): on one seat against the closed forms of planar Coulomb friction (stick
//! below μN with the regularised law's creep, slip above with acceleration (P − μN)/m and the
//! work μN·slip distance); on the wagon, the seat friction follows the 2-D sliding velocity
//! with magnitude μ·N under the seat's own normal force; and the wagon's implicit solve
//! carries its tangent.

mod common;

use std::path::Path;
use wagontrack::wagon::elements::Link;
use wagontrack::wagon::elements::adapter::SlidePair;
use wagontrack::wagon::friction::{Friction, FrictionLaw, StickSlip};
use wagontrack::wagon::kinematics::Kinematics;
use wagontrack::wagon::layout::{self, N_BODIES, N_DOF};
use wagontrack::wagon::params::AdapterSlide;
use wagontrack::wagon::{ElementForces, Wagon, WagonParams};

const WAGON: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/sun_cole_2006_wagon.toml");

/// The 001 wagon with the slide pairs (the data file's `[adapter.planar_friction]`, both
/// adapter stops on), the seat law `law`.
fn slide_wagon(law: FrictionLaw, wedge_mass_kg: Option<f64>) -> Wagon {
    let mut p = WagonParams::load(Path::new(WAGON)).unwrap();
    p.adapter.longitudinal_lateral = AdapterSlide::PlanarFriction;
    let f = p.adapter.planar_friction.as_mut().unwrap();
    if let FrictionLaw::SechStickSlip(s) = law {
        f.friction_law = wagontrack::wagon::friction::FrictionLawName::SechStickSlip;
        f.friction_tear_loose_ratio = Some(s.tear_loose_ratio);
        f.friction_decay_s_per_m = Some(s.decay_s_per_m);
    }
    for stop in [
        &mut p.stops.adapter_longitudinal,
        &mut p.stops.adapter_lateral,
    ] {
        stop.as_mut().unwrap().active = true;
    }
    if let Some(m) = wedge_mass_kg {
        p.wedge.as_mut().unwrap().mass_kg = m;
    }
    Wagon::new(&p).unwrap()
}

/// One seat with the law `law`: the sideframe's 447.5 kg (001 Table 2) on a fixed wheelset, sliding in x and y
/// under a constant push P at angle θ, its seat at Δz = −62 µm on k_z = 1e9 N/m (N = 62 kN,
/// the 001 wagon's order), and the data file's centring spring
/// k_c = 1e5 N/m. Integrated with backward Euler on the pair's own tangent
/// ([`SlidePair::damping_coupling`], as the wagon solve takes it): (m − h·∂Q/∂ẋ)·a = Q,
/// v += h·a, x += h·v. Returns (displacement, velocity, friction on the body, friction work).
fn push_one_seat(
    law: Friction,
    push_n: f64,
    theta: f64,
    t_end_s: f64,
) -> ([f64; 2], [f64; 2], [f64; 2], f64) {
    const M: f64 = 447.5;
    const KC: f64 = 1e5;
    let pair = SlidePair {
        link: Link::new(0, None, [0.0; 3]),
        vertical_stiffness_n_per_m: 1e9,
        friction: law,
    };
    let cg = [[0.0; 3]; N_BODIES];
    let dt = 1e-4;
    let p = [push_n * theta.cos(), push_n * theta.sin()];
    let (mut x, mut v) = ([0.0; N_DOF], [0.0; N_DOF]);
    x[2] = -62e-6;
    let mut friction = [0.0; 2];
    let mut work = 0.0;
    for _ in 0..(t_end_s / dt).round() as usize {
        let k = Kinematics::new(&cg, &x, &v, &[0.0; N_DOF]);
        let mut q = [0.0; N_DOF];
        friction = pair.apply(&k, &mut q).force_n;
        let mut a = [[M, 0.0], [0.0, M]];
        pair.damping_coupling(&k, |u, w| {
            for r in 0..2 {
                for c in 0..2 {
                    a[r][c] -= dt * u[r] * w[c];
                }
            }
        });
        let b = [p[0] + q[0] - KC * x[0], p[1] + q[1] - KC * x[1]];
        let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
        let acc = [
            (b[0] * a[1][1] - a[0][1] * b[1]) / det,
            (a[0][0] * b[1] - a[1][0] * b[0]) / det,
        ];
        for d in 0..2 {
            v[d] += dt * acc[d];
            x[d] += dt * v[d];
        }
        // The friction's power at the step's end velocity (the implicit step's friction).
        let k = Kinematics::new(&cg, &x, &v, &[0.0; N_DOF]);
        work += dt * pair.dissipation_w(&k);
    }
    ([x[0], x[1]], [v[0], v[1]], friction, work)
}

fn seat_law() -> Friction {
    Friction {
        law: FrictionLaw::SmoothedCoulomb,
        coefficient: 0.3,
        regularisation_m_s: 0.006,
    }
}

/// The creep speed at which 001 eq. 3 carries a shear ρ·μN (ρ < 1): r(s) = s/√((1 + s⁴)/2) =
/// ρ solves to s² = (1 − √(1 − ρ⁴))/ρ², V = ε·s.
fn creep_speed(rho: f64) -> f64 {
    0.006 * ((1.0 - (1.0 - rho.powi(4)).sqrt()) / (rho * rho)).sqrt()
}

/// Below μN the seat sticks in 001 eq. 3's sense: it creeps along P at the speed where the
/// regularised friction carries the shear, V*(ρ), ρ = P/(μN), so after T its displacement lies
/// between V*(ρ_min)·T and V*(ρ)·T, where ρ_min = (P − k_c·V*(ρ)·T)/(μN) is the shear left
/// once the centring spring has taken its largest share (closed forms). The friction then
/// balances P less the spring force. Above μN it slides along P with acceleration
/// (P − μN)/m, and the friction work equals μN times the slip distance, from the energy
/// balance of the push.
#[test]
fn seat_sticks_below_mu_n_and_slides_above_with_the_coulomb_closed_form() {
    let mu_n = 0.3 * 62e3;
    let t_end = 0.2;
    for (rho, theta) in [(0.3, 0.4f64), (0.7, -2.2)] {
        let push = rho * mu_n;
        let (x, _, f, _) = push_one_seat(seat_law(), push, theta, t_end);
        let d = x[0].hypot(x[1]);
        let upper = creep_speed(rho) * t_end;
        let rho_min = (push - 1e5 * upper) / mu_n;
        let lower = creep_speed(rho_min) * t_end;
        // The creep speed is approached from below (no overshoot of a first-order relaxation
        // under backward Euler), with the time constant m/(N·μ_eff′) ≤ 0.12 ms at the band
        // slope of ρ = 0.7: the lag is V*·τ, 6e-4 of V*·T; 2e-3 leaves room for the discrete
        // start over the first steps (Δt = 0.1 ms).
        assert!(
            d <= upper && d >= lower * (1.0 - 2e-3),
            "ρ {rho}: displacement {d} m outside [{lower}, {upper}]"
        );
        // Along P: the planar law creeps parallel to the shear (rounding, 1e-9).
        assert!((x[0] * theta.sin() - x[1] * theta.cos()).abs() < 1e-9 * d);
        // The friction holds P less the centring spring. The creep slows as the spring builds
        // up, dV/dt = V*′(ρ)·k_c·V*/(μN); the friction returned is the one at the start of
        // the step, which the implicit step corrects by h·N·μ′·Δv, so the balance is off by
        // (m + Δt·N·√2μ/ε)·dV/dt, plus the spring's lag of one step, k_c·V*·Δt. Twice that
        // bound (V*′ by central differences of the closed form).
        let slope = (creep_speed(rho + 1e-6) - creep_speed(rho - 1e-6)) / 2e-6;
        let decel = slope * 1e5 * creep_speed(rho) / mu_n;
        let effective_mass = 447.5 + 1e-4 * 62e3 * 2f64.sqrt() * 0.3 / 0.006;
        let bound = 2.0 * (effective_mass * decel + 1e5 * creep_speed(rho) * 1e-4);
        for (c, (fc, xc)) in f.iter().zip(x).enumerate() {
            let pc = push * [theta.cos(), theta.sin()][c];
            let r = fc + pc - 1e5 * xc;
            assert!(
                r.abs() < bound,
                "ρ {rho}: F {f:?} + P − k_c·x = {r} N vs {bound} N"
            );
        }
    }
    let t_end = 0.05;
    for (ratio, theta) in [(1.2, 0.9f64), (2.0, 2.6)] {
        let push = ratio * mu_n;
        let (x, v, f, work) = push_one_seat(seat_law(), push, theta, t_end);
        let speed = v[0].hypot(v[1]);
        let d = x[0].hypot(x[1]);
        // Slip: speed (P − μN)/m·T along P. The start-up inside ε (friction below μN) adds at
        // most μN·ε/(P − μN) m/s; the centring spring removes at most k_c·|x|·T/m; the
        // implicit step is exact for a constant acceleration.
        let free = (push - mu_n) / 447.5 * t_end;
        let start_up = mu_n * 0.006 / (push - mu_n);
        let spring = 1e5 * d * t_end / 447.5;
        assert!(
            speed <= free + start_up && speed >= free - spring,
            "P/μN {ratio}: speed {speed} vs {free} (+{start_up}, −{spring})"
        );
        assert!((v[0] * theta.sin() - v[1] * theta.cos()).abs() < 1e-9 * speed);
        // Saturated: |F| = μN against V (rounding).
        assert!((f[0].hypot(f[1]) - mu_n).abs() < 1e-9 * mu_n);
        assert!(f[0] * v[0] + f[1] * v[1] < 0.0);
        // Energy balance of the push. For the discrete step (v += Δt·a, x += Δt·v),
        // P·d = ½m|v|² + ½k_c|x|² + W + Σ½m|Δv|² − Σ½k_c|Δx|², W the friction work at the end
        // velocities: the step's loss Σ½m|Δv|² ≤ ½m·(P/m)²·Δt·T and its spring gain
        // Σ½k_c|Δx|² ≤ ½k_c·|v_end|²·Δt·T (the speed grows monotonically) bound the balance.
        let (dt, m) = (1e-4, 447.5);
        let kinetic = 0.5 * m * speed * speed;
        let spring_energy = 0.5 * 1e5 * d * d;
        let loss = 0.5 * push * push / m * dt * t_end;
        let gain = 0.5 * 1e5 * speed * speed * dt * t_end;
        let balance = push * d - kinetic - spring_energy;
        assert!(
            balance >= work - gain && balance <= work + loss,
            "P/μN {ratio}: P·d − energies {balance} J vs friction work {work} J (−{gain}, +{loss})"
        );
        // The friction work is μN·(slip distance), less the start-up deficit inside ε: at
        // most μN·ε·t_band with t_band ≤ m·ε/(P − μN), the time to pass ε.
        let deficit = mu_n * 0.006 * m * 0.006 / (push - mu_n);
        assert!(
            work <= mu_n * d * (1.0 + 1e-12) && work >= mu_n * d - deficit,
            "P/μN {ratio}: work {work} J vs μN·s {} J (−{deficit})",
            mu_n * d
        );
    }
}

/// 000 §2's sech law on one seat (B/A = 1.2, α = 50 s/m, μ_k = 0.3): a push of 1.1·μ_k·N,
/// which slides a Coulomb seat, is held below the tear-loose force μ_s·N = 1.2·μ_k·N. In the
/// band the law is r(V/ε)·g(V), g falling from μ_s at V = 0 to g(ε) = μ_k·(1 + 0.2·sech(αε))
/// at ε, so the creep speed lies between 001 eq. 3's at μ_s and at g(ε) (the closed form
/// above; the centring spring's share as there). Beyond μ_s·N it slides with an acceleration
/// between (P − μ_s·N)/m and (P − μ_k·N)/m.
#[test]
fn sech_seat_holds_beyond_the_kinetic_force_up_to_the_tear_loose_force() {
    let law = Friction {
        law: FrictionLaw::SechStickSlip(StickSlip::SEED_000),
        ..seat_law()
    };
    let (n, m, t_end) = (62e3, 447.5, 0.2);
    let (mu_k, mu_s) = (0.3, 0.36);
    let g_eps = mu_k * (1.0 + 0.2 / (50.0f64 * 0.006).cosh());
    let push = 1.1 * mu_k * n;
    let theta = 1.1f64;
    let (x, _, _, _) = push_one_seat(law, push, theta, t_end);
    let d = x[0].hypot(x[1]);
    let upper = creep_speed(push / (g_eps * n)) * t_end;
    let lower = creep_speed((push - 1e5 * upper) / (mu_s * n)) * t_end;
    // The band slope is lower near the top of the band (r′ at s = 0.75 is 0.45 of r′(0)), so
    // the start-up lag τ/T is up to 1e-3; 5e-3 leaves room for the discrete start.
    assert!(
        d <= upper && d >= lower * (1.0 - 5e-3),
        "sech stick: displacement {d} m outside [{lower}, {upper}]"
    );
    assert!((x[0] * theta.sin() - x[1] * theta.cos()).abs() < 1e-9 * d);
    // The Coulomb seat under the same push slides, against the centring spring: while it
    // moves forward (ωT = 2.99 < π, ω = √(k_c/m)) x(t) = (P − μN)/k_c·(1 − cos ωt). The
    // start-up inside ε delays it by at most t_band = m·ε/(P − μN) ≈ 1.4 ms, at a speed of at
    // most (P − μN)/(m·ω); backward Euler damps the oscillator by (ωΔt)²/2 per step, 2e-3 over
    // the 2000 steps (3e-3 of x allowed).
    let (xc, _, _, _) = push_one_seat(seat_law(), push, theta, t_end);
    let omega = (1e5f64 / m).sqrt();
    let excess = push - mu_k * n;
    let slide = excess / 1e5 * (1.0 - (omega * t_end).cos());
    let tolerance = excess / (m * omega) * m * 0.006 / excess + 3e-3 * slide;
    let dc = xc[0].hypot(xc[1]);
    assert!(
        (dc - slide).abs() < tolerance && dc > 20.0 * d,
        "Coulomb seat at 1.1·μN: slid {dc} m vs {slide} m (± {tolerance}); sech seat {d} m"
    );
    let t_end = 0.05;
    let push = 2.0 * mu_k * n;
    let (x, v, _, _) = push_one_seat(law, push, theta, t_end);
    let speed = v[0].hypot(v[1]);
    // Start-up and spring bounds as for 001 eq. 3 above (with μ_k the smallest coefficient).
    let start_up = mu_s * n * 0.006 / (push - mu_s * n);
    let spring = 1e5 * x[0].hypot(x[1]) * t_end / m;
    let (slow, fast) = ((push - mu_s * n) / m * t_end, (push - mu_k * n) / m * t_end);
    assert!(
        speed >= slow - spring && speed <= fast + start_up,
        "sech slip: speed {speed} outside [{slow} − {spring}, {fast} + {start_up}]"
    );
}

/// The wagon at its static position on rigid rails, wheelset 1 moving at `v` (x, y), nothing
/// else moving: the element forces.
fn forces_with_wheelset_velocity(w: &Wagon, v: [f64; 2]) -> ElementForces {
    let st = w.static_on_rigid_rails().unwrap();
    let mut vel = [0.0; N_DOF];
    vel[6 * layout::wheelset(0)] = v[0];
    vel[6 * layout::wheelset(0) + 1] = v[1];
    let mut rec = ElementForces::default();
    let mut q = [0.0; N_DOF];
    w.forces(
        &st.x,
        &vel,
        &[0.0; N_DOF],
        &st.wheel_loads_n,
        0.0,
        &mut q,
        Some(&mut rec),
    );
    rec
}

/// 000 §2's friction direction angle on the wagon: wheelset 1 sliding under its two seats at
/// (V_x, V_y) in several directions, above ε and inside it, for 001 eq. 3 and the sech law.
/// Each seat's friction on the sideframe (the adapter force less its value at rest, the
/// centring spring's) is parallel to the wheelset's velocity (the sideframe slides at −V
/// relative to it, the friction opposes that), its components in the ratio V_x : V_y, its
/// magnitude μ_eff(|V|)·N with N the seat's vertical force — not the √2 larger sum of two
/// one-dimensional laws at 45°.
#[test]
fn seat_friction_follows_the_two_dimensional_sliding_velocity() {
    let sech = FrictionLaw::SechStickSlip(StickSlip::SEED_000);
    for law in [FrictionLaw::SmoothedCoulomb, sech] {
        let w = slide_wagon(law, None);
        let friction = Friction { law, ..seat_law() };
        let rest = forces_with_wheelset_velocity(&w, [0.0, 0.0]);
        for (speed, angle) in [(0.05, 0.785f64), (0.05, 2.0), (0.003, -0.785), (0.004, 2.8)] {
            let v = [speed * angle.cos(), speed * angle.sin()];
            let rec = forces_with_wheelset_velocity(&w, v);
            for seat in 0..2 {
                let normal = rest.adapter_n[seat][2];
                assert!(normal > 5e4, "seat {seat} loaded: {normal} N");
                let f = [
                    rec.adapter_n[seat][0] - rest.adapter_n[seat][0],
                    rec.adapter_n[seat][1] - rest.adapter_n[seat][1],
                ];
                let expected = friction.effective_coefficient(speed) * normal;
                // Rounding of N·μ (1e-9 relative) and of the subtraction of the spring part
                // (≤ 1e-16 × the 1e5 N/m × µm forces).
                assert!(
                    (f[0].hypot(f[1]) - expected).abs() < 1e-9 * expected,
                    "{law:?} V {v:?} seat {seat}: |F| {} vs μ_eff·N {expected}",
                    f[0].hypot(f[1])
                );
                assert!(
                    (f[0] * v[1] - f[1] * v[0]).abs() < 1e-9 * expected * speed
                        && f[0] * v[0] + f[1] * v[1] > 0.0,
                    "{law:?} V {v:?} seat {seat}: F {f:?} not along V"
                );
            }
            // The other wheelsets' seats do not slide: no friction there.
            for seat in 2..8 {
                for c in 0..2 {
                    assert_eq!(rec.adapter_n[seat][c], rest.adapter_n[seat][c]);
                }
            }
        }
    }
}

/// The implicit solve carries the seat friction's tangent: the accelerations from
/// (M + M_w + h·C)·ẍ = Q satisfy M·ẍ = Q(x, ẋ + h·ẍ) up to the Taylor remainder of the
/// linearisation, a small fraction of h·C·ẍ that falls by 4 when h halves (as the existing
/// check in `wagon_stabilised`; light wedges, whose dropped inertia–friction term would
/// dominate otherwise), over all 66 rows: the car body, bolsters, sideframes and wheelsets of
/// the nested block elimination. Without the slide pairs' terms in the block the residual is
/// half the implicit term (117 N of 229 N when they were left out) and of first order in h.
#[test]
fn implicit_accelerations_include_the_seat_friction_tangent() {
    let w = slide_wagon(FrictionLaw::SmoothedCoulomb, Some(1e-3));
    let st = w.static_on_rigid_rails().unwrap();
    let speed = 3.35;
    // A few mm/s on every DOF, the wheelsets' x and y too: the seats inside their 6 mm/s band.
    let v: [f64; N_DOF] = std::array::from_fn(|i| 1e-3 * ((i % 7) as f64 - 3.0));
    let residual = |h: f64| {
        let (r, lin, _) = common::implicit::residual(&w, &st.x, &st.wheel_loads_n, &v, speed, h);
        (r, lin)
    };
    let (r0, _) = residual(0.0);
    let (r1, _) = residual(2.5e-7);
    let (r2, lin2) = residual(1.25e-7);
    assert!(
        lin2 > 100.0,
        "the seats must be inside their band: h·C·a = {lin2} N"
    );
    assert!(r2 < 0.2 * lin2, "residual {r2} N vs implicit term {lin2} N");
    assert!(r1 / r2 > 3.2, "order: residual {r1} N at h, {r2} N at h/2");
    // h = 0: the wedges' inertia only, direct block solves: rounding of forces of order the
    // weight (≈ 5e5 N; 1e-10 of it leaves a factor ~1e5 over the double-precision rounding).
    assert!(r0 < 1e-10 * w.total_weight_n(), "h = 0: residual {r0} N");
}

/// The seats' friction memory closes the energy balance of a free vibration on rigid rails
/// (the four sideframes started from static at 0.5 m/s forward and 0.2 m/s to the side, so
/// the seats slide in both directions, 0.3 s): the energy lost, E(0) − E(T), equals the
/// friction work the element state records — wedge faces plus adapter seats — plus the
/// dead-band stops' dashpot work. The centre bowls' friction, which the element state does not
/// record, is switched off. The work is the rectangle rule P·Δt over the steps (first order,
/// `wagon::element_state`), so the balance closes to O(Δt): its residual must be a small
/// fraction of the work and halve with the step (asserted: below 0.75 of itself). A seat work
/// that was missing, of the wrong sign or counted twice would leave ≈ 200 J open.
#[test]
fn seat_friction_work_closes_the_energy_balance() {
    use wagontrack::wagon::rigid_rail::RigidRailRun;
    let mut p = slide_wagon(FrictionLaw::SmoothedCoulomb, None).params;
    p.centre_bowl.friction_coefficient = 0.0;
    let w = Wagon::new(&p).unwrap();
    let st = w.static_on_rigid_rails().unwrap();
    // (E(0) − E(T) − recorded work, recorded seat work per seat), J.
    let balance = |dt: f64| {
        let mut run = RigidRailRun::from_static(&w, &st, dt, 0.0);
        for s in 0..4 {
            run.v[6 * layout::sideframe(s / 2, s % 2)] += 0.5;
            run.v[6 * layout::sideframe(s / 2, s % 2) + 1] += 0.2;
        }
        let e0 = run.energy_j();
        let mut stops_j = 0.0;
        for _ in 0..(0.3 / dt).round() as usize {
            run.step(&mut |_, _| {}, None).unwrap();
            stops_j += dt * w.stop_dissipation_w(&run.x, &run.v);
        }
        let m = &run.elements;
        let seats: Vec<f64> = m.adapter_seats.iter().map(|s| s.work_j).collect();
        let work = m.wedge_work_j() + seats.iter().sum::<f64>() + stops_j;
        println!(
            "Δt {dt}: lost {} J, wedges {} J, seats {seats:?} J, stops {stops_j} J",
            e0 - run.energy_j(),
            m.wedge_work_j()
        );
        (e0 - run.energy_j() - work, seats)
    };
    let (coarse, seats) = balance(1e-5);
    let (fine, _) = balance(5e-6);
    let seats_j: f64 = seats.iter().sum();
    assert!(seats.iter().all(|&s| s > 0.0), "{seats:?}");
    assert!(
        coarse.abs() < 1e-3 * seats_j,
        "E(0) − E(T) − work = {coarse} J against {seats_j} J of seat work"
    );
    assert!(
        fine.abs() < 0.75 * coarse.abs(),
        "residual {coarse} J at 1e-5 s, {fine} J at 5e-6 s: not falling with the step"
    );
}
