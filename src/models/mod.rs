//! One small file per FMU, each mapping its declared variables onto the core, and the table
//! of them all (registry.rs), whose entries entry.rs defines. A model reads its values through slot constants of its
//! declaration, so it cannot name a variable its interface does not have.

pub mod closed_loop;
pub mod controller;
pub mod declaration;
pub mod entry;
mod joints;
pub mod pass_through;
pub mod plant;
pub mod presets;
pub mod registry;
pub mod robot;
pub mod system;

use crate::core::arm2::TwoLinkArm;
use crate::core::num::Nums;
use crate::core::Vector;
use crate::fmu::declaration::Declaration;

/// The two Reals at these store slots (a per-joint parameter or signal).
pub(crate) fn pair(reals: &[f64], slots: [usize; 2]) -> Vector<2> {
    Vector::<2>::new(reals[slots[0]], reals[slots[1]])
}

/// The slots of the paper's arm parameters m1, m2, l1, l2, r1, r2, I1, I2, g in a declaration.
pub(crate) const fn paper_arm_slots(d: &Declaration) -> [usize; 9] {
    [
        d.slot("m1", 0),
        d.slot("m2", 0),
        d.slot("l1", 0),
        d.slot("l2", 0),
        d.slot("r1", 0),
        d.slot("r2", 0),
        d.slot("I1", 0),
        d.slot("I2", 0),
        d.slot("g", 0),
    ]
}

/// The 2-DOF arm whose m1, m2, l1, l2, r1, r2, I1, I2, g sit at these store slots, checked.
pub(crate) fn two_link_arm(
    reals: &[f64],
    [m1, m2, l1, l2, r1, r2, i1, i2, g]: [usize; 9],
) -> Result<TwoLinkArm, String> {
    let arm = TwoLinkArm {
        m1: reals[m1],
        m2: reals[m2],
        l1: reals[l1],
        l2: reals[l2],
        r1: reals[r1],
        r2: reals[r2],
        i1: reals[i1],
        i2: reals[i2],
        g: reals[g],
    };
    arm.check()?;
    Ok(arm)
}

/// Per-joint torque limits when `enabled`; `name` is the limit's variable, for the message.
pub(crate) fn torque_limit<const N: usize>(
    enabled: bool,
    limit: Vector<N>,
    name: &str,
) -> Result<Option<Vector<N>>, String> {
    if !enabled {
        return Ok(None);
    }
    if limit.iter().any(|&l| !(l > 0.0)) {
        return Err(format!("{name} = {} must be positive to saturate", Nums(limit.as_slice())));
    }
    Ok(Some(limit))
}
