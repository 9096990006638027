//! Linear viscous damper at each spring nest (bolster ↔ sideframe), the alternative to the
//! friction wedges: f = −C·Δ̇ on the bolster, with C diagonal (longitudinal, lateral,
//! vertical). It lets a user compare a wedge-damped bogie with a viscously damped one, or model
//! a passenger-type bogie.

use super::{LinearSpringDamper, spring_nest};
use crate::wagon::params::{ViscousDamperParams, WagonParams};
use nalgebra::Vector3;

/// One damper per nest, index 2·bogie + side, acting at the nest centre.
pub fn build(
    p: &WagonParams,
    d: &ViscousDamperParams,
    bogie_x_m: &[f64; 2],
) -> Vec<LinearSpringDamper> {
    spring_nest::links(p, bogie_x_m)
        .map(|link| LinearSpringDamper {
            link,
            stiffness_n_per_m: Vector3::zeros(),
            damping_n_s_per_m: Vector3::new(
                d.longitudinal_damping_n_s_per_m,
                d.lateral_damping_n_s_per_m,
                d.vertical_damping_n_s_per_m,
            ),
        })
        .collect()
}
