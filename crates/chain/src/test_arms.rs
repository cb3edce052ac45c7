//! Arms shared by the unit tests of several modules.

use crate::{Chain, DhConvention, DhJoint};

/// The UR5 as its standard DH table (UR's published parameters).
pub(crate) fn ur5_dh() -> Chain {
    let h = core::f64::consts::FRAC_PI_2;
    let rows = [
        (0.089159, 0.0, h),
        (0.0, -0.425, 0.0),
        (0.0, -0.39225, 0.0),
        (0.10915, 0.0, h),
        (0.09465, 0.0, -h),
        (0.0823, 0.0, 0.0),
    ];
    let joints: Vec<_> = rows
        .iter()
        .map(|&(d, a, alpha)| DhJoint::revolute(d, a, alpha, 0.0))
        .collect();
    Chain::from_dh(DhConvention::Standard, &joints).unwrap()
}
