//! The physical ranges of a freight wagon on three-piece bogies, per key.

use super::friction_keys::check_stick_slip_keys;
use super::{CreepSaturation, Face1Friction, Face2Friction, WagonParams};
use crate::error::InputError;
use crate::input::Check;
use crate::wagon::friction::FrictionLawName;
use crate::wagon::switched_friction::MAX_FACES;

impl WagonParams {
    /// Physical ranges of a freight wagon on three-piece bogies, per key. The bounds are wide
    /// (from light narrow-gauge to heavy-haul designs, with an order of magnitude to spare on
    /// stiffnesses), so they stop typos and absurd values — a 1.5 kg car body, a 1e-308 N/m
    /// centre bowl, a 1e308 kg·m² inertia that would overflow the static solution — not
    /// unusual wagons. Models built in code (tests, studies) are checked by
    /// [`Self::validate`] only.
    pub fn validate_physical(&self, file: &str) -> Result<(), InputError> {
        let c = Check::new(file);
        // Earth's surface gravity is 9.78 m/s² at the equator to 9.83 m/s² at the poles.
        c.physical(
            "gravity_m_s2",
            self.gravity_m_s2,
            9.7,
            9.9,
            "gravity on Earth",
        )?;
        let g = &self.geometry;
        let metres = |key: &str, v: f64, lo: f64, hi: f64, what: &str| {
            c.physical(&format!("geometry.{key}"), v, lo, hi, what)
        };
        // Bogie centres 3 m (short ore cars) to 30 m (long flat cars) apart.
        metres(
            "bogie_centre_semi_distance_m",
            g.bogie_centre_semi_distance_m,
            1.5,
            15.0,
            "half the bogie-centre distance of a freight wagon, m",
        )?;
        // Gauges from 0.6 m to 1.68 m: sideframes and contact points within ±1.5 m.
        metres(
            "suspension_semi_lateral_distance_m",
            g.suspension_semi_lateral_distance_m,
            0.2,
            1.5,
            "half the lateral distance of the suspensions, m",
        )?;
        // Three-piece bogie wheelbases are 1.5–2.1 m.
        metres(
            "semi_wheelbase_m",
            g.semi_wheelbase_m,
            0.4,
            1.5,
            "half a bogie wheelbase, m",
        )?;
        metres(
            "half_contact_distance_m",
            g.half_contact_distance_m,
            0.3,
            1.0,
            "half the contact-point distance for gauges 0.6–1.68 m, m",
        )?;
        // Masses: car body from an empty short car to a loaded heavy-haul car; bolsters and
        // sideframes are castings of a few hundred kg; a wheelset is 0.5–2.5 t.
        for (name, b, lo, hi) in [
            ("car_body", &self.car_body, 1e3, 2e5),
            ("bolster", &self.bolster, 30.0, 3e3),
            ("sideframe", &self.sideframe, 30.0, 3e3),
            ("wheelset", &self.wheelset, 200.0, 5e3),
        ] {
            c.physical(
                &format!("{name}.mass_kg"),
                b.mass_kg,
                lo,
                hi,
                "mass of that body, kg",
            )?;
            // An inertia is m·r² with the radius of gyration r between 1 cm and 30 m (the
            // longest wagon body).
            for (axis, i) in [
                ("roll", b.roll_inertia_kg_m2),
                ("pitch", b.pitch_inertia_kg_m2),
                ("yaw", b.yaw_inertia_kg_m2),
            ] {
                let m = b.mass_kg;
                c.physical(
                    &format!("{name}.{axis}_inertia_kg_m2"),
                    i,
                    m * 1e-4,
                    m * 900.0,
                    "mass × radius of gyration² with the radius from 0.01 m to 30 m, kg·m²",
                )?;
            }
            c.physical(
                &format!("{name}.cg_height_m"),
                b.cg_height_m,
                0.1,
                5.0,
                "height above the rail within the loading gauge, m",
            )?;
        }
        let stiffness = |key: &str, v: f64, lo: f64, hi: f64| {
            c.physical(key, v, lo, hi, "stiffness of that connection, N/m")
        };
        let height = |key: &str, v: f64| c.physical(key, v, 0.05, 3.0, "height above the rail, m");
        let mu = |key: &str, v: f64| {
            c.physical(
                key,
                v,
                0.0,
                1.0,
                "dry friction coefficient of steel or lined faces",
            )
        };
        // ε of 001 eq. 3 is 5–7 mm/s; 10 µm/s … 0.1 m/s keeps it a regularisation.
        let eps = |key: &str, v: f64| {
            c.physical(key, v, 1e-5, 0.1, "friction regularisation velocity, m/s")
        };
        let cb = &self.centre_bowl;
        c.physical(
            "centre_bowl.radius_m",
            cb.radius_m,
            0.05,
            0.5,
            "centre-plate radius, m",
        )?;
        height("centre_bowl.height_m", cb.height_m)?;
        stiffness(
            "centre_bowl.vertical_stiffness_n_per_m",
            cb.vertical_stiffness_n_per_m,
            1e5,
            1e11,
        )?;
        stiffness(
            "centre_bowl.longitudinal_stiffness_n_per_m",
            cb.longitudinal_stiffness_n_per_m,
            1e4,
            1e11,
        )?;
        stiffness(
            "centre_bowl.lateral_stiffness_n_per_m",
            cb.lateral_stiffness_n_per_m,
            1e4,
            1e11,
        )?;
        mu("centre_bowl.friction_coefficient", cb.friction_coefficient)?;
        if cb.friction_law == FrictionLawName::Switched {
            return Err(c.inconsistent(
                "centre_bowl.friction_law = \"switched\" is not available: the event-driven stick/slip law covers the wedge faces only (allowed for the centre bowl: \"smoothed_coulomb\", \"sech_stick_slip\")".to_string(),
            ));
        }
        check_stick_slip_keys(
            &c,
            "centre_bowl",
            cb.friction_law,
            cb.friction_tear_loose_ratio,
            cb.friction_decay_s_per_m,
        )?;
        eps(
            "centre_bowl.friction_regularisation_m_s",
            cb.friction_regularisation_m_s,
        )?;
        let sb = &self.side_bearing;
        c.physical(
            "side_bearing.semi_lateral_distance_m",
            sb.semi_lateral_distance_m,
            0.1,
            1.5,
            "half the side-bearing distance, m",
        )?;
        height("side_bearing.height_m", sb.height_m)?;
        stiffness(
            "side_bearing.vertical_stiffness_n_per_m",
            sb.vertical_stiffness_n_per_m,
            1e3,
            1e10,
        )?;
        let cp = &self.coupler;
        c.physical(
            "coupler.semi_distance_m",
            cp.semi_distance_m,
            1.5,
            30.0,
            "half the over-coupler length, m",
        )?;
        height("coupler.height_m", cp.height_m)?;
        stiffness(
            "coupler.longitudinal_stiffness_n_per_m",
            cp.longitudinal_stiffness_n_per_m,
            1e4,
            1e10,
        )?;
        let n = &self.spring_nest;
        height("spring_nest.height_m", n.height_m)?;
        stiffness(
            "spring_nest.vertical_stiffness_n_per_m",
            n.vertical_stiffness_n_per_m,
            1e4,
            1e9,
        )?;
        stiffness(
            "spring_nest.lateral_stiffness_n_per_m",
            n.lateral_stiffness_n_per_m,
            1e4,
            1e9,
        )?;
        stiffness(
            "spring_nest.longitudinal_stiffness_n_per_m",
            n.longitudinal_stiffness_n_per_m,
            1e4,
            1e9,
        )?;
        if let Some(w) = &self.wedge {
            c.physical(
                "wedge.mass_kg",
                w.mass_kg,
                0.5,
                100.0,
                "mass of a friction wedge, kg",
            )?;
            stiffness(
                "wedge.spring_stiffness_n_per_m",
                w.spring_stiffness_n_per_m,
                1e3,
                1e8,
            )?;
            c.physical(
                "wedge.preload_n",
                w.preload_n,
                0.0,
                1e6,
                "wedge spring preload, N",
            )?;
            c.physical(
                "wedge.semi_longitudinal_distance_m",
                w.semi_longitudinal_distance_m,
                0.02,
                1.0,
                "half the distance of the two wedges of a sideframe, m",
            )?;
            height("wedge.height_m", w.height_m)?;
            mu("wedge.friction_coefficient", w.friction_coefficient)?;
            eps(
                "wedge.friction_regularisation_m_s",
                w.friction_regularisation_m_s,
            )?;
            check_stick_slip_keys(
                &c,
                "wedge",
                w.friction_law,
                w.friction_tear_loose_ratio,
                w.friction_decay_s_per_m,
            )?;
            let any_switched = w.friction_law == FrictionLawName::Switched
                || w.per_wedge
                    .iter()
                    .any(|o| o.friction_law == Some(FrictionLawName::Switched));
            if any_switched && w.face2 == Face2Friction::Saturated {
                return Err(c.inconsistent(
                    "wedge.friction_law = \"switched\" needs wedge.face2 = \"sliding\" (both faces switched, each on its own sliding speed) or \"switched\": \"saturated\" puts both faces on one law of the bolster–sideframe speed, which has no stick state".to_string(),
                ));
            }
            let switched_faces: usize = (1..=8)
                .map(|i| match (w.friction(i).is_switched(), w.face2) {
                    (true, _) => 2,
                    (false, Face2Friction::Switched) => 1,
                    (false, _) => 0,
                })
                .sum();
            if switched_faces > MAX_FACES {
                return Err(c.inconsistent(format!(
                        "wedge.friction_law = \"switched\" (with [[wedge.per_wedge]] and wedge.face2) switches {switched_faces} wedge faces; the exhaustive stick/slip \
                         search takes at most {MAX_FACES} faces (3^{MAX_FACES} patterns): switch \
                         face 2 alone (wedge.face2 = \"switched\", eight faces) or give \
                         friction_law = \"switched\" to at most four wedges in \
                         [[wedge.per_wedge]]"
                )));
            }
            if (any_switched || w.face2 == Face2Friction::Switched)
                && w.face1 == Face1Friction::Planar
            {
                return Err(c.inconsistent(
                    "wedge.face1 = \"planar\" takes a smooth friction law on both faces: with wedge.friction_law = \"switched\" or wedge.face2 = \"switched\" the stick constraint would be one-directional while the face slides in two; use wedge.face1 = \"vertical\" or a smooth law (smoothed_coulomb, sech_stick_slip)".to_string(),
                ));
            }
            for o in &w.per_wedge {
                check_stick_slip_keys(
                    &c,
                    "wedge.per_wedge",
                    o.friction_law.unwrap_or(w.friction_law),
                    o.friction_tear_loose_ratio,
                    o.friction_decay_s_per_m,
                )?;
                if let Some(v) = o.friction_coefficient {
                    mu("wedge.per_wedge.friction_coefficient", v)?;
                }
                if let Some(v) = o.friction_regularisation_m_s {
                    eps("wedge.per_wedge.friction_regularisation_m_s", v)?;
                }
            }
        }
        if let Some(d) = &self.viscous_damper {
            let damping = |key: &str, v: f64| {
                c.physical(key, v, 0.0, 1e7, "damping of a suspension damper, N·s/m")
            };
            damping(
                "viscous_damper.vertical_damping_n_s_per_m",
                d.vertical_damping_n_s_per_m,
            )?;
            damping(
                "viscous_damper.lateral_damping_n_s_per_m",
                d.lateral_damping_n_s_per_m,
            )?;
            damping(
                "viscous_damper.longitudinal_damping_n_s_per_m",
                d.longitudinal_damping_n_s_per_m,
            )?;
        }
        let a = &self.adapter;
        c.physical(
            "adapter.seat_half_width_m",
            a.seat_half_width_m,
            0.01,
            0.5,
            "half the adapter seat width, m",
        )?;
        stiffness(
            "adapter.vertical_stiffness_n_per_m",
            a.vertical_stiffness_n_per_m,
            1e5,
            1e11,
        )?;
        stiffness(
            "adapter.longitudinal_stiffness_n_per_m",
            a.longitudinal_stiffness_n_per_m,
            1e5,
            1e11,
        )?;
        stiffness(
            "adapter.lateral_stiffness_n_per_m",
            a.lateral_stiffness_n_per_m,
            1e5,
            1e11,
        )?;
        if let Some(f) = &a.planar_friction {
            mu(
                "adapter.planar_friction.friction_coefficient",
                f.friction_coefficient,
            )?;
            eps(
                "adapter.planar_friction.friction_regularisation_m_s",
                f.friction_regularisation_m_s,
            )?;
            check_stick_slip_keys(
                &c,
                "adapter.planar_friction",
                f.friction_law,
                f.friction_tear_loose_ratio,
                f.friction_decay_s_per_m,
            )?;
            // Weak against the seat's friction: at most 1e7 N/m (an elastomer pad's order),
            // zero allowed where other elements hold the static position.
            c.physical(
                "adapter.planar_friction.centring_stiffness_n_per_m",
                f.centring_stiffness_n_per_m,
                0.0,
                1e7,
                "weak centring stiffness of the adapter on its seat, N/m",
            )?;
        }
        for (name, stop) in self.stops.kinds() {
            let Some(st) = stop else { continue };
            let key = |k: &str| format!("stops.{name}.{k}");
            // Pedestal, gib and side-bearing plays are a few mm; 50 mm would leave the bogie.
            c.physical(
                &key("clearance_m"),
                st.clearance_m,
                0.0,
                0.05,
                "clearance of a dead-band stop, m",
            )?;
            // From a rubber-faced stop to a steel contact ten times stiffer than the adapters'.
            stiffness(&key("stiffness_n_per_m"), st.stiffness_n_per_m, 1e5, 1e10)?;
            c.physical(
                &key("damping_n_s_per_m"),
                st.damping_n_s_per_m,
                0.0,
                1e6,
                "contact damping of a dead-band stop, N·s/m",
            )?;
        }
        let wr = &self.wheel_rail;
        // 001 Table 2: G = 0.87e11 N/m^1.5; wheel radii and profiles change it within 10×.
        c.physical(
            "wheel_rail.hertz_coefficient_n_per_m1_5",
            wr.hertz_coefficient_n_per_m1_5,
            1e9,
            1e13,
            "Hertz coefficient of steel wheels on steel rails, N/m^1.5",
        )?;
        c.physical(
            "wheel_rail.young_modulus_pa",
            wr.young_modulus_pa,
            5e10,
            5e11,
            "Young's modulus of wheel steel (210 GPa), Pa",
        )?;
        // Kalker's coefficients for ν = 0–0.5 and a/b from 0.1 to 10 lie within 2.5–20.
        c.physical(
            "wheel_rail.kalker_c11",
            wr.kalker_c11,
            0.1,
            30.0,
            "Kalker creep coefficient",
        )?;
        c.physical(
            "wheel_rail.kalker_c22",
            wr.kalker_c22,
            0.1,
            30.0,
            "Kalker creep coefficient",
        )?;
        // Wheel treads are coned 1:40 to 1:10 (0.025–0.1); a worn tread's equivalent
        // conicity reaches ≈ 0.5. Beyond that the small-angle contact of a cone does not hold.
        c.physical(
            "wheel_rail.tread_conicity",
            wr.tread_conicity,
            0.0,
            0.5,
            "conicity of a coned wheel tread (tan of the cone angle)",
        )?;
        match (wr.creep_law, wr.friction_coefficient) {
            (CreepSaturation::KalkerLinear, None) => {}
            (CreepSaturation::KalkerLinear, Some(_)) => {
                return Err(c.inconsistent(
                    "wheel_rail.friction_coefficient is set but wheel_rail.creep_law = \
                     \"kalker_linear\" does not saturate; choose \"shen_hedrick_elkins\", \
                     \"polach\" or \"fastsim\", or remove the coefficient",
                ));
            }
            (_, None) => {
                return Err(c.inconsistent(
                    "wheel_rail.creep_law saturates the creep force at μ·Q: give \
                     wheel_rail.friction_coefficient",
                ));
            }
            // Dry rail 0.3–0.5, wet 0.1–0.2, leaves or grease down to 0.05 (Polach 2005).
            (_, Some(mu)) => {
                c.physical(
                    "wheel_rail.friction_coefficient",
                    mu,
                    0.02,
                    1.0,
                    "wheel–rail friction coefficient",
                )?;
            }
        }
        match (wr.spin_creep, wr.kalker_c23) {
            (true, Some(c23)) => {
                // Kalker's Table E.3: 0.33 (a/b = 0.1) to 18 (a/b = 10).
                c.physical(
                    "wheel_rail.kalker_c23",
                    c23,
                    0.1,
                    30.0,
                    "Kalker spin creep coefficient",
                )?;
            }
            (true, None) => {
                return Err(c.inconsistent(
                    "wheel_rail.spin_creep = true needs Kalker's spin coefficient: give \
                     wheel_rail.kalker_c23 (1.50 for a circular patch at ν = 0.3)",
                ));
            }
            (false, Some(_)) => {
                return Err(c.inconsistent(
                    "wheel_rail.kalker_c23 is set but wheel_rail.spin_creep is off; set \
                     wheel_rail.spin_creep = true, or remove the coefficient",
                ));
            }
            (false, None) => {}
        }
        if let Some(beta) = wr.flange_angle_rad {
            // Worn or old profiles reach down to ≈ 60°, new ones 68–75° (EN 13715: 70°).
            c.physical(
                "wheel_rail.flange_angle_rad",
                beta,
                0.87,
                1.45,
                "flange angle of a wheel profile, rad (50°–83°)",
            )?;
            if wr.friction_coefficient.is_none() {
                return Err(c.inconsistent(
                    "wheel_rail.flange_angle_rad: Nadal's limit needs the flange friction; give \
                     wheel_rail.friction_coefficient (and a saturating wheel_rail.creep_law)",
                ));
            }
        }
        Ok(())
    }
}
