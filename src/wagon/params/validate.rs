//! The range checks every wagon needs for its equations, and the relations between values.

use super::adapter::validate_adapter_friction;
use super::wedge::validate_wedge;
use super::wheel_rail::validate_profiles;
use super::{DamperKind, WagonParams};
use crate::error::InputError;
use crate::input::Check;

impl WagonParams {
    /// Range checks on every value; relations between values (wedge not self-locking, bodies
    /// stacked in the right order).
    pub fn validate(&self, file: &str) -> Result<(), InputError> {
        let c = Check::new(file);
        c.positive("gravity_m_s2", self.gravity_m_s2)?;
        let g = &self.geometry;
        c.positive(
            "geometry.bogie_centre_semi_distance_m",
            g.bogie_centre_semi_distance_m,
        )?;
        c.positive(
            "geometry.suspension_semi_lateral_distance_m",
            g.suspension_semi_lateral_distance_m,
        )?;
        c.positive("geometry.semi_wheelbase_m", g.semi_wheelbase_m)?;
        c.positive(
            "geometry.half_contact_distance_m",
            g.half_contact_distance_m,
        )?;
        if g.semi_wheelbase_m >= g.bogie_centre_semi_distance_m {
            return Err(c.inconsistent(
                "geometry.semi_wheelbase_m must be smaller than geometry.bogie_centre_semi_distance_m (the bogies would overlap)",
            ));
        }
        for (name, b) in [
            ("car_body", &self.car_body),
            ("bolster", &self.bolster),
            ("sideframe", &self.sideframe),
            ("wheelset", &self.wheelset),
        ] {
            c.positive(&format!("{name}.mass_kg"), b.mass_kg)?;
            c.positive(&format!("{name}.roll_inertia_kg_m2"), b.roll_inertia_kg_m2)?;
            c.positive(
                &format!("{name}.pitch_inertia_kg_m2"),
                b.pitch_inertia_kg_m2,
            )?;
            c.positive(&format!("{name}.yaw_inertia_kg_m2"), b.yaw_inertia_kg_m2)?;
            c.positive(&format!("{name}.cg_height_m"), b.cg_height_m)?;
        }
        let cb = &self.centre_bowl;
        c.positive("centre_bowl.radius_m", cb.radius_m)?;
        c.positive("centre_bowl.height_m", cb.height_m)?;
        c.positive(
            "centre_bowl.vertical_stiffness_n_per_m",
            cb.vertical_stiffness_n_per_m,
        )?;
        c.positive(
            "centre_bowl.longitudinal_stiffness_n_per_m",
            cb.longitudinal_stiffness_n_per_m,
        )?;
        c.positive(
            "centre_bowl.lateral_stiffness_n_per_m",
            cb.lateral_stiffness_n_per_m,
        )?;
        c.non_negative("centre_bowl.friction_coefficient", cb.friction_coefficient)?;
        c.positive(
            "centre_bowl.friction_regularisation_m_s",
            cb.friction_regularisation_m_s,
        )?;
        let sb = &self.side_bearing;
        c.positive(
            "side_bearing.semi_lateral_distance_m",
            sb.semi_lateral_distance_m,
        )?;
        c.positive("side_bearing.height_m", sb.height_m)?;
        c.positive(
            "side_bearing.vertical_stiffness_n_per_m",
            sb.vertical_stiffness_n_per_m,
        )?;
        let cp = &self.coupler;
        c.positive("coupler.semi_distance_m", cp.semi_distance_m)?;
        c.positive("coupler.height_m", cp.height_m)?;
        c.positive(
            "coupler.longitudinal_stiffness_n_per_m",
            cp.longitudinal_stiffness_n_per_m,
        )?;
        let n = &self.spring_nest;
        c.positive("spring_nest.height_m", n.height_m)?;
        c.positive(
            "spring_nest.vertical_stiffness_n_per_m",
            n.vertical_stiffness_n_per_m,
        )?;
        c.positive(
            "spring_nest.lateral_stiffness_n_per_m",
            n.lateral_stiffness_n_per_m,
        )?;
        c.positive(
            "spring_nest.longitudinal_stiffness_n_per_m",
            n.longitudinal_stiffness_n_per_m,
        )?;
        match self.suspension.damper {
            DamperKind::FrictionWedge => {
                let w = self.wedge.as_ref().ok_or_else(|| InputError::Missing {
                    file: file.to_string(),
                    key: "wedge".into(),
                    expected: "a [wedge] table, because suspension.damper = \"friction_wedge\""
                        .into(),
                })?;
                validate_wedge(&c, w)?;
            }
            DamperKind::Viscous => {
                let d = self
                    .viscous_damper
                    .as_ref()
                    .ok_or_else(|| InputError::Missing {
                        file: file.to_string(),
                        key: "viscous_damper".into(),
                        expected:
                            "a [viscous_damper] table, because suspension.damper = \"viscous\""
                                .into(),
                    })?;
                c.non_negative(
                    "viscous_damper.vertical_damping_n_s_per_m",
                    d.vertical_damping_n_s_per_m,
                )?;
                c.non_negative(
                    "viscous_damper.lateral_damping_n_s_per_m",
                    d.lateral_damping_n_s_per_m,
                )?;
                c.non_negative(
                    "viscous_damper.longitudinal_damping_n_s_per_m",
                    d.longitudinal_damping_n_s_per_m,
                )?;
            }
        }
        let a = &self.adapter;
        c.positive("adapter.seat_half_width_m", a.seat_half_width_m)?;
        c.positive(
            "adapter.vertical_stiffness_n_per_m",
            a.vertical_stiffness_n_per_m,
        )?;
        c.positive(
            "adapter.longitudinal_stiffness_n_per_m",
            a.longitudinal_stiffness_n_per_m,
        )?;
        c.positive(
            "adapter.lateral_stiffness_n_per_m",
            a.lateral_stiffness_n_per_m,
        )?;
        validate_adapter_friction(&c, a, self.wedge.as_ref(), &self.stops)?;
        for (name, stop) in self.stops.kinds() {
            let Some(st) = stop else { continue };
            c.non_negative(&format!("stops.{name}.clearance_m"), st.clearance_m)?;
            c.positive(
                &format!("stops.{name}.stiffness_n_per_m"),
                st.stiffness_n_per_m,
            )?;
            c.non_negative(
                &format!("stops.{name}.damping_n_s_per_m"),
                st.damping_n_s_per_m,
            )?;
        }
        let wr = &self.wheel_rail;
        c.positive(
            "wheel_rail.hertz_coefficient_n_per_m1_5",
            wr.hertz_coefficient_n_per_m1_5,
        )?;
        c.positive("wheel_rail.young_modulus_pa", wr.young_modulus_pa)?;
        c.open("wheel_rail.poisson_ratio", wr.poisson_ratio, 0.0, 0.5)?;
        c.positive("wheel_rail.kalker_c11", wr.kalker_c11)?;
        c.positive("wheel_rail.kalker_c22", wr.kalker_c22)?;
        validate_profiles(self, &c)
    }
}
