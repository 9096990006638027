//! The keys every friction element's table shares: `friction_law` and the sech law's B/A
//! and α (000 §2), with their checks.

use crate::error::InputError;
use crate::input::Check;
use crate::wagon::friction::{FrictionLaw, FrictionLawName, StickSlip};

/// A friction law from its table's keys: `friction_law` and, for the sech law, its B/A and α
/// (000 §2's values where absent, [`StickSlip::SEED_000`]).
pub fn friction_law(
    name: FrictionLawName,
    tear_loose_ratio: Option<f64>,
    decay_s_per_m: Option<f64>,
) -> FrictionLaw {
    match name {
        FrictionLawName::SmoothedCoulomb => FrictionLaw::SmoothedCoulomb,
        FrictionLawName::SechStickSlip => FrictionLaw::SechStickSlip(StickSlip {
            tear_loose_ratio: tear_loose_ratio.unwrap_or(StickSlip::SEED_000.tear_loose_ratio),
            decay_s_per_m: decay_s_per_m.unwrap_or(StickSlip::SEED_000.decay_s_per_m),
        }),
        FrictionLawName::Switched => FrictionLaw::Switched {
            static_ratio: tear_loose_ratio.unwrap_or(StickSlip::SEED_000.tear_loose_ratio),
        },
    }
}

/// Checks of the sech law's keys in the table at `prefix` (e.g. `wedge`): physical ranges,
/// and none of them given for a law that does not read them (a sweep over B/A on a Coulomb
/// wagon would otherwise change nothing, silently).
pub(super) fn check_stick_slip_keys(
    c: &Check,
    prefix: &str,
    name: FrictionLawName,
    tear_loose_ratio: Option<f64>,
    decay_s_per_m: Option<f64>,
) -> Result<(), InputError> {
    for (key, value) in [
        ("friction_tear_loose_ratio", tear_loose_ratio),
        ("friction_decay_s_per_m", decay_s_per_m),
    ] {
        let reads = name == FrictionLawName::SechStickSlip
            || (name == FrictionLawName::Switched && key == "friction_tear_loose_ratio");
        if value.is_some() && !reads {
            return Err(c.inconsistent(format!(
                "{prefix}.{key} is set, but {prefix}.friction_law = {name:?} does not read it (friction_tear_loose_ratio: \"sech_stick_slip\" and \"switched\"; friction_decay_s_per_m: \"sech_stick_slip\")"
            )));
        }
    }
    if let Some(r) = tear_loose_ratio {
        // 000: B = 1.2·A; static/kinetic ratios of dry steel and lined faces lie in 1–2.
        c.physical(
            &format!("{prefix}.friction_tear_loose_ratio"),
            r,
            1.0,
            3.0,
            "tear-loose over kinetic friction force B/A (1 = plain Coulomb)",
        )?;
    }
    if let Some(a) = decay_s_per_m {
        // 000 finds the dynamics insensitive to α "within a reasonably wide range" about
        // 50 s/m; 1–10⁴ s/m puts the blend between 1 m/s and 0.1 mm/s.
        c.physical(
            &format!("{prefix}.friction_decay_s_per_m"),
            a,
            1.0,
            1e4,
            "decay rate α of the stick–slip blend, s/m",
        )?;
    }
    Ok(())
}
