//! The pose error every check and refinement of this crate measures.

use dq_core::UnitDualQuaternion;

/// The larger of the translation error and the rotation angle between two poses.
pub(crate) fn residual(a: &UnitDualQuaternion, b: &UnitDualQuaternion) -> f64 {
    let d = a.distance(*b);
    d.rotation.max(d.translation)
}
