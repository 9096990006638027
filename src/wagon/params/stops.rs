//! The dead-band stops' inputs (000 §2 item 5, Fig. 6).

use serde::Deserialize;

/// One kind of dead-band stop (000 §2 item 5, Fig. 6; `elements::dead_band_stop`): a stiff
/// spring with soft impact that acts only beyond a clearance from the design position.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DeadBandStopParams {
    /// Whether the stops of this kind are built; inactive ones cost nothing.
    pub active: bool,
    /// Free travel from the design position before contact, m (per side for two-sided stops).
    pub clearance_m: f64,
    pub stiffness_n_per_m: f64,
    /// Contact damping, acting only in contact and never pulling, N·s/m.
    pub damping_n_s_per_m: f64,
}

/// The dead-band stops of 000 §2 item 5, each kind optional (absent = inactive).
#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StopsParams {
    /// Adapter–sideframe (pedestal jaw) clearance, longitudinal, two-sided, per adapter.
    pub adapter_longitudinal: Option<DeadBandStopParams>,
    /// Adapter–sideframe clearance, lateral, two-sided, per adapter.
    pub adapter_lateral: Option<DeadBandStopParams>,
    /// Bolster–sideframe lateral stops (bolster gibs), two-sided, per bogie side.
    pub bolster_lateral: Option<DeadBandStopParams>,
    /// Car body–side support (side bearing) clearance, vertical, compression only, per side
    /// bearing; acts beside the constant-contact spring of `[side_bearing]`.
    pub side_bearing: Option<DeadBandStopParams>,
    /// Wheelset–rails flange contact, lateral, two-sided, per wheelset: the flangeway
    /// clearance and the lateral stiffness of rail and flange in contact.
    pub flange: Option<DeadBandStopParams>,
}

impl StopsParams {
    /// Every kind with its table name, present or not.
    pub fn kinds(&self) -> [(&'static str, Option<&DeadBandStopParams>); 5] {
        [
            ("adapter_longitudinal", self.adapter_longitudinal.as_ref()),
            ("adapter_lateral", self.adapter_lateral.as_ref()),
            ("bolster_lateral", self.bolster_lateral.as_ref()),
            ("side_bearing", self.side_bearing.as_ref()),
            ("flange", self.flange.as_ref()),
        ]
    }
}
