//! The vocabulary both representations of a chain's constants classify with: coordinate
//! axes, joint axes along them, and the rounding residue treated as zero when choosing a
//! specialised product.

use dq_core::SinCos;

/// Components of a unit rotation (quaternion or matrix entries) at or below this magnitude
/// are rounding residue of angles like π (cos(π/2) ≈ 6e-17) and are treated as zero when
/// choosing a specialised product. Well below any geometric offset a URDF can express.
pub(crate) const SNAP: f64 = 1e-15;

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Axis {
    X,
    Y,
    Z,
}

/// A unit vector along a coordinate axis, if `axis` is exactly one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum AxisKind {
    X(f64),
    Y(f64),
    Z(f64),
    General([f64; 3]),
}

impl AxisKind {
    /// The unit axis as a vector.
    #[inline(always)]
    pub(crate) fn vector(self) -> [f64; 3] {
        match self {
            Self::X(sign) => [sign, 0.0, 0.0],
            Self::Y(sign) => [0.0, sign, 0.0],
            Self::Z(sign) => [0.0, 0.0, sign],
            Self::General(a) => a,
        }
    }

    pub(crate) fn of(axis: [f64; 3]) -> Self {
        match axis {
            [x, 0.0, 0.0] if x.abs() == 1.0 => Self::X(x),
            [0.0, y, 0.0] if y.abs() == 1.0 => Self::Y(y),
            [0.0, 0.0, z] if z.abs() == 1.0 => Self::Z(z),
            a => Self::General(a),
        }
    }
}

/// `v` with components below `SNAP · |v|` (rounding residue of composing constants, e.g.
/// 3e-18 next to 0.09) set to zero, so single-axis offsets get the single-axis product.
pub(crate) fn snap_translation(v: [f64; 3]) -> [f64; 3] {
    let norm = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|c| if c.abs() <= SNAP * norm { 0.0 } else { c })
}

/// The sine and cosine of the angle of the point `(cos, sin)`: the point scaled to unit
/// length.
pub(crate) fn unit_sin_cos(sin: f64, cos: f64) -> SinCos {
    let n = cos.hypot(sin);
    SinCos {
        sin: sin / n,
        cos: cos / n,
    }
}

/// One moving joint of a forward-kinematics pass: its constant origin, in the pass's own
/// representation, then its motion about or along its axis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct JointStep<Origin> {
    pub(crate) origin: Origin,
    pub(crate) axis: AxisKind,
    pub(crate) prismatic: bool,
}
