//! Spring nest (bolster ↔ sideframe), one per bogie side: vertical stiffness K_se
//! (001 Table 2, 2.555 MN/m per nest, so that (1/2π)·√(2K_se/(0.5·m_c + m_b)) = 2.3 Hz) and the
//! shear stiffnesses of the coil group laterally and longitudinally (data file). Linear:
//! f = −K·Δ on the bolster, Δ = bolster − sideframe at the nest centre. The nest force reported
//! is the force on the bolster; its z component is the nest load (positive in compression).

use super::{LinearSpringDamper, Link};
use crate::wagon::layout::{self, side_sign};
use crate::wagon::params::WagonParams;
use nalgebra::Vector3;

/// The four nest links, bolster ↔ sideframe at the nest centre, index 2·bogie + side (shared
/// with the viscous dampers, which act at the nests).
pub fn links(p: &WagonParams, bogie_x_m: &[f64; 2]) -> impl Iterator<Item = Link> {
    let (y, z) = (
        p.geometry.suspension_semi_lateral_distance_m,
        p.spring_nest.height_m,
    );
    let bogie_x_m = *bogie_x_m;
    (0..layout::N_NESTS).map(move |i| {
        let (bogie, side) = (i / 2, i % 2);
        Link::new(
            layout::bolster(bogie),
            Some(layout::sideframe(bogie, side)),
            [bogie_x_m[bogie], side_sign(side) * y, z],
        )
    })
}

/// The four nests: index 2·bogie + side.
pub fn build(p: &WagonParams, bogie_x_m: &[f64; 2]) -> Vec<LinearSpringDamper> {
    let n = &p.spring_nest;
    links(p, bogie_x_m)
        .map(|link| LinearSpringDamper {
            link,
            stiffness_n_per_m: Vector3::new(
                n.longitudinal_stiffness_n_per_m,
                n.lateral_stiffness_n_per_m,
                n.vertical_stiffness_n_per_m,
            ),
            damping_n_s_per_m: Vector3::zeros(),
        })
        .collect()
}
