//! The specialised products of forward kinematics, precomputed once per chain.
//!
//! Two independent representations of the same constants live here: unit dual quaternions
//! (the fast path) and rotation matrix + translation pairs built with nalgebra (the
//! reference path). Each is classified on its own data into the cheapest product that
//! reproduces it: a pure translation, a rotation about a coordinate axis by a known angle,
//! or a general rotation.

use dq_core::{Quaternion, UnitDualQuaternion, sin_cos};
use nalgebra::{Matrix3, Matrix4, Vector3};

/// Components of a unit rotation (quaternion or matrix entries) at or below this magnitude
/// are rounding residue of angles like π (cos(π/2) ≈ 6e-17) and are treated as zero when
/// choosing a specialised product. Well below any geometric offset a URDF can express.
const SNAP: f64 = 1e-15;

/// A rigid transform as a rotation matrix and a translation, `p ↦ R p + t` (the reference
/// representation, built without dq-core).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Iso {
    pub(crate) r: Matrix3<f64>,
    pub(crate) t: Vector3<f64>,
}

impl Iso {
    pub(crate) const IDENTITY: Self = Self {
        r: Matrix3::new(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0),
        t: Vector3::new(0.0, 0.0, 0.0),
    };

    /// `Trans(xyz) · Rz(yaw) · Ry(pitch) · Rx(roll)`: a URDF origin.
    pub(crate) fn from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Self {
        Self {
            r: matrix_rot_z(rpy[2]) * matrix_rot_y(rpy[1]) * matrix_rot_x(rpy[0]),
            t: Vector3::new(xyz[0], xyz[1], xyz[2]),
        }
    }

    pub(crate) fn translation(v: [f64; 3]) -> Self {
        Self {
            r: Matrix3::identity(),
            t: Vector3::new(v[0], v[1], v[2]),
        }
    }

    pub(crate) fn rot_x(angle: f64) -> Self {
        Self {
            r: matrix_rot_x(angle),
            t: Vector3::zeros(),
        }
    }

    pub(crate) fn rot_z(angle: f64) -> Self {
        Self {
            r: matrix_rot_z(angle),
            t: Vector3::zeros(),
        }
    }

    /// A rotation by `angle` about the unit `axis`.
    pub(crate) fn rotation_about(axis: [f64; 3], angle: f64) -> Self {
        let (s, c) = angle.sin_cos();
        Self {
            r: matrix_axis_angle(axis, c, s),
            t: Vector3::zeros(),
        }
    }

    /// The same transform as a unit dual quaternion's data would give, converted with
    /// nalgebra's quaternion code (used only for user-supplied tool transforms).
    pub(crate) fn from_dual_quaternion(t: UnitDualQuaternion) -> Self {
        let (r, d) = (t.real(), t.dual());
        let qr = nalgebra::Quaternion::new(r.w, r.x, r.y, r.z);
        let qd = nalgebra::Quaternion::new(d.w, d.x, d.y, d.z);
        let tq = (qd * qr.conjugate()) * 2.0;
        let rot = nalgebra::UnitQuaternion::new_normalize(qr).to_rotation_matrix();
        Self {
            r: rot.into_inner(),
            t: Vector3::new(tq.i, tq.j, tq.k),
        }
    }

    pub(crate) fn inverse(self) -> Self {
        let rt = self.r.transpose();
        Self {
            r: rt,
            t: -(rt * self.t),
        }
    }

    pub(crate) fn to_matrix4(self) -> Matrix4<f64> {
        let mut m = Matrix4::identity();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.r);
        m.fixed_view_mut::<3, 1>(0, 3).copy_from(&self.t);
        m
    }
}

impl core::ops::Mul for Iso {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        Self {
            r: self.r * o.r,
            t: self.t + self.r * o.t,
        }
    }
}

fn matrix_rot_x(angle: f64) -> Matrix3<f64> {
    let (s, c) = angle.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

fn matrix_rot_y(angle: f64) -> Matrix3<f64> {
    let (s, c) = angle.sin_cos();
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

fn matrix_rot_z(angle: f64) -> Matrix3<f64> {
    let (s, c) = angle.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// Rodrigues' formula `I + s K + (1 − c) K²` for the unit `axis`, with `c = cos θ`,
/// `s = sin θ`.
#[inline(always)]
fn matrix_axis_angle(axis: [f64; 3], c: f64, s: f64) -> Matrix3<f64> {
    let [x, y, z] = axis;
    let v = 1.0 - c;
    Matrix3::new(
        c + x * x * v,
        x * y * v - z * s,
        x * z * v + y * s,
        y * x * v + z * s,
        c + y * y * v,
        y * z * v - x * s,
        z * x * v - y * s,
        z * y * v + x * s,
        c + z * z * v,
    )
}

/// A URDF origin as a unit dual quaternion: `Trans(xyz) · Rz(yaw) · Ry(pitch) · Rx(roll)`.
pub(crate) fn dq_from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> UnitDualQuaternion {
    let r = Quaternion::rot_z(rpy[2]) * Quaternion::rot_y(rpy[1]) * Quaternion::rot_x(rpy[0]);
    UnitDualQuaternion::from_rotation_translation(r, xyz)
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
    pub(crate) fn of(axis: [f64; 3]) -> Self {
        match axis {
            [x, 0.0, 0.0] if x.abs() == 1.0 => Self::X(x),
            [0.0, y, 0.0] if y.abs() == 1.0 => Self::Y(y),
            [0.0, 0.0, z] if z.abs() == 1.0 => Self::Z(z),
            a => Self::General(a),
        }
    }
}

/// The rotation part of a constant, as a dual-quaternion product.
#[derive(Clone, Copy, Debug, PartialEq)]
enum DqRotation {
    Identity,
    /// A quarter turn about a coordinate axis (`c = |s| = √½`): the product needs no
    /// multiplies but the final scaling by √½.
    Quarter(Axis, bool),
    /// Rotation about x with half-angle cosine and sine.
    X(f64, f64),
    Y(f64, f64),
    Z(f64, f64),
    General(Quaternion),
}

/// The translation part of a constant, stored as half the translation (the dual part of
/// `Trans(v)` is `½ v`).
#[derive(Clone, Copy, Debug, PartialEq)]
enum DqTranslation {
    None,
    X(f64),
    Y(f64),
    Z(f64),
    General(Quaternion),
}

/// `v` with components below `SNAP · |v|` (rounding residue of composing constants, e.g.
/// 3e-18 next to 0.09) set to zero, so single-axis offsets get the single-axis product.
fn snap_translation(v: [f64; 3]) -> [f64; 3] {
    let norm = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    v.map(|c| if c.abs() <= SNAP * norm { 0.0 } else { c })
}

impl DqTranslation {
    fn of(v: [f64; 3]) -> Self {
        match snap_translation(v) {
            [0.0, 0.0, 0.0] => Self::None,
            [x, 0.0, 0.0] => Self::X(0.5 * x),
            [0.0, y, 0.0] => Self::Y(0.5 * y),
            [0.0, 0.0, z] => Self::Z(0.5 * z),
            [x, y, z] => Self::General(Quaternion::pure([0.5 * x, 0.5 * y, 0.5 * z])),
        }
    }

    /// `t · Trans(v)`: the dual part gains `real · ½v`; along a coordinate axis that
    /// product is a signed permutation of `real` (4 multiplies instead of 16).
    #[inline(always)]
    fn apply(&self, t: UnitDualQuaternion) -> UnitDualQuaternion {
        let r = t.real();
        let d = t.dual();
        let add = match *self {
            Self::None => return t,
            // r · (h i), r · (h j), r · (h k), written out.
            Self::X(h) => Quaternion::new(-r.x * h, r.w * h, r.z * h, -r.y * h),
            Self::Y(h) => Quaternion::new(-r.y * h, -r.z * h, r.w * h, r.x * h),
            Self::Z(h) => Quaternion::new(-r.z * h, r.y * h, -r.x * h, r.w * h),
            Self::General(half) => r * half,
        };
        UnitDualQuaternion::from_parts_unchecked(r, d + add)
    }
}

/// A constant transform `Trans(t) · Rot` as the cheapest dual-quaternion product.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct DqConstant {
    translation: DqTranslation,
    rotation: DqRotation,
}

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Axis {
    X,
    Y,
    Z,
}

/// `q · √½ (1 ± e)` for the unit quaternion `e` of `axis` (`negative` picks −): a quarter
/// turn, as sums and differences of coefficients scaled once.
#[inline(always)]
fn quarter_turn(q: Quaternion, axis: Axis, negative: bool) -> Quaternion {
    const H: f64 = core::f64::consts::FRAC_1_SQRT_2;
    let Quaternion { w, x, y, z } = q;
    let (w, x, y, z) = match (axis, negative) {
        (Axis::X, false) => (w - x, x + w, y + z, z - y),
        (Axis::X, true) => (w + x, x - w, y - z, z + y),
        (Axis::Y, false) => (w - y, x - z, y + w, z + x),
        (Axis::Y, true) => (w + y, x + z, y - w, z - x),
        (Axis::Z, false) => (w - z, x + y, y - x, z + w),
        (Axis::Z, true) => (w + z, x - y, y + x, z - w),
    };
    Quaternion::new(H * w, H * x, H * y, H * z)
}

/// Whether the unit half-angle pair `(c, s)` is a quarter turn, within rounding.
fn quarter(c: f64, s: f64) -> Option<bool> {
    let h = core::f64::consts::FRAC_1_SQRT_2;
    ((c - h).abs() <= SNAP && (s.abs() - h).abs() <= SNAP).then_some(s < 0.0)
}

/// `(c, s)` scaled to unit length.
fn unit_pair(c: f64, s: f64) -> (f64, f64) {
    let n = c.hypot(s);
    (c / n, s / n)
}

impl DqConstant {
    pub(crate) fn of(t: UnitDualQuaternion) -> Self {
        let r = t.real();
        let translation = DqTranslation::of(t.translation());
        let small = |x: f64| x.abs() <= SNAP;
        let rotation = if small(r.x) && small(r.y) && small(r.z) && r.w > 0.0 {
            DqRotation::Identity
        } else if small(r.y) && small(r.z) {
            let (c, s) = unit_pair(r.w, r.x);
            quarter(c, s).map_or(DqRotation::X(c, s), |neg| DqRotation::Quarter(Axis::X, neg))
        } else if small(r.x) && small(r.z) {
            let (c, s) = unit_pair(r.w, r.y);
            quarter(c, s).map_or(DqRotation::Y(c, s), |neg| DqRotation::Quarter(Axis::Y, neg))
        } else if small(r.x) && small(r.y) {
            let (c, s) = unit_pair(r.w, r.z);
            quarter(c, s).map_or(DqRotation::Z(c, s), |neg| DqRotation::Quarter(Axis::Z, neg))
        } else {
            DqRotation::General(r)
        };
        Self {
            translation,
            rotation,
        }
    }

    /// `t · self`.
    #[inline(always)]
    pub(crate) fn apply(&self, t: UnitDualQuaternion) -> UnitDualQuaternion {
        let t = self.translation.apply(t);
        match self.rotation {
            DqRotation::Identity => t,
            DqRotation::Quarter(axis, neg) => UnitDualQuaternion::from_parts_unchecked(
                quarter_turn(t.real(), axis, neg),
                quarter_turn(t.dual(), axis, neg),
            ),
            DqRotation::X(c, s) => t.mul_rot_x(c, s),
            DqRotation::Y(c, s) => t.mul_rot_y(c, s),
            DqRotation::Z(c, s) => t.mul_rot_z(c, s),
            DqRotation::General(q) => t.mul_rotation(q),
        }
    }
}

/// One moving joint of the fast path: its constant origin, then its motion.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct DqJointStep {
    pub(crate) origin: DqConstant,
    pub(crate) axis: AxisKind,
    pub(crate) prismatic: bool,
}

impl DqJointStep {
    /// `t · origin · motion(q)`: one half-angle `sin_cos` for a revolute joint.
    #[inline(always)]
    pub(crate) fn apply(&self, t: UnitDualQuaternion, q: f64) -> UnitDualQuaternion {
        let (s, c) = if self.prismatic {
            (0.0, 1.0)
        } else {
            sin_cos(0.5 * q)
        };
        self.apply_with(t, q, s, c)
    }

    /// `t · origin · motion(q)`, given `s = sin(q/2)`, `c = cos(q/2)` (unused when
    /// prismatic).
    #[inline(always)]
    pub(crate) fn apply_with(
        &self,
        t: UnitDualQuaternion,
        q: f64,
        s: f64,
        c: f64,
    ) -> UnitDualQuaternion {
        self.motion_with(self.origin.apply(t), q, s, c)
    }

    /// `t · motion(q)` (no origin), given the half-angle sine and cosine.
    #[inline(always)]
    pub(crate) fn motion_with(
        &self,
        t: UnitDualQuaternion,
        q: f64,
        s: f64,
        c: f64,
    ) -> UnitDualQuaternion {
        if self.prismatic {
            let a = match self.axis {
                AxisKind::X(sign) => [sign, 0.0, 0.0],
                AxisKind::Y(sign) => [0.0, sign, 0.0],
                AxisKind::Z(sign) => [0.0, 0.0, sign],
                AxisKind::General(a) => a,
            };
            return t.mul_translation([q * a[0], q * a[1], q * a[2]]);
        }
        match self.axis {
            AxisKind::X(sign) => t.mul_rot_x(c, sign * s),
            AxisKind::Y(sign) => t.mul_rot_y(c, sign * s),
            AxisKind::Z(sign) => t.mul_rot_z(c, sign * s),
            AxisKind::General(a) => {
                t.mul_rotation(Quaternion::new(c, s * a[0], s * a[1], s * a[2]))
            }
        }
    }
}

impl DqJointStep {
    /// This step as plain coordinate-axis data, if it is one: a revolute joint about a
    /// coordinate axis behind an origin that only translates (or is the identity).
    pub(crate) fn as_axis_step(&self) -> Option<crate::axis_steps::AxisStep> {
        let (turn, sign) = match self.axis {
            _ if self.prismatic => return None,
            AxisKind::X(sign) => (Axis::X, sign),
            AxisKind::Y(sign) => (Axis::Y, sign),
            AxisKind::Z(sign) => (Axis::Z, sign),
            AxisKind::General(_) => return None,
        };
        if self.origin.rotation != DqRotation::Identity {
            return None;
        }
        Some(crate::axis_steps::AxisStep {
            shift: self.origin.translation.half_vector(),
            turn,
            sign,
        })
    }
}

impl DqTranslation {
    /// Half the translation, as a vector.
    fn half_vector(&self) -> [f64; 3] {
        match *self {
            Self::None => [0.0; 3],
            Self::X(h) => [h, 0.0, 0.0],
            Self::Y(h) => [0.0, h, 0.0],
            Self::Z(h) => [0.0, 0.0, h],
            Self::General(half) => [half.x, half.y, half.z],
        }
    }
}

impl DqConstant {
    /// This constant for [`crate::axis_steps`]: as lane data when it rotates about a
    /// coordinate axis (or not at all), else as itself.
    pub(crate) fn as_axis_tip(&self) -> crate::axis_steps::AxisTip {
        let h = core::f64::consts::FRAC_1_SQRT_2;
        let turn = match self.rotation {
            DqRotation::Identity => None,
            DqRotation::Quarter(axis, negative) => Some((axis, h, if negative { -h } else { h })),
            DqRotation::X(c, s) => Some((Axis::X, c, s)),
            DqRotation::Y(c, s) => Some((Axis::Y, c, s)),
            DqRotation::Z(c, s) => Some((Axis::Z, c, s)),
            DqRotation::General(_) => return crate::axis_steps::AxisTip::Constant(*self),
        };
        crate::axis_steps::AxisTip::Lanes {
            shift: self.translation.half_vector(),
            turn,
        }
    }
}

/// The rotation part of a constant, as a matrix product.
#[derive(Clone, Copy, Debug, PartialEq)]
enum MatrixRotation {
    Identity,
    /// A quarter turn about a coordinate axis: a signed exchange of two columns.
    Quarter(Axis, bool),
    /// Rotation about x with full-angle cosine and sine.
    X(f64, f64),
    Y(f64, f64),
    Z(f64, f64),
    General(Matrix3<f64>),
}

/// The translation part of a constant, as a matrix product.
#[derive(Clone, Copy, Debug, PartialEq)]
enum MatrixTranslation {
    None,
    /// Along one coordinate axis (column index, length): `t += length · column`.
    Axis(usize, f64),
    General(Vector3<f64>),
}

/// A constant transform as the cheapest matrix product.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct MatrixConstant {
    translation: MatrixTranslation,
    rotation: MatrixRotation,
}

impl MatrixConstant {
    pub(crate) fn of(iso: Iso) -> Self {
        let m = iso.r;
        let translation = match snap_translation([iso.t.x, iso.t.y, iso.t.z]) {
            [0.0, 0.0, 0.0] => MatrixTranslation::None,
            [x, 0.0, 0.0] => MatrixTranslation::Axis(0, x),
            [0.0, y, 0.0] => MatrixTranslation::Axis(1, y),
            [0.0, 0.0, z] => MatrixTranslation::Axis(2, z),
            [x, y, z] => MatrixTranslation::General(Vector3::new(x, y, z)),
        };
        let small = |x: f64| x.abs() <= SNAP;
        // Off-diagonal entries that must vanish for a rotation about each axis.
        let about_x = small(m[(0, 1)]) && small(m[(0, 2)]) && small(m[(1, 0)]) && small(m[(2, 0)]);
        let about_y = small(m[(0, 1)]) && small(m[(1, 0)]) && small(m[(1, 2)]) && small(m[(2, 1)]);
        let about_z = small(m[(0, 2)]) && small(m[(2, 0)]) && small(m[(1, 2)]) && small(m[(2, 1)]);
        let rotation = if about_x && about_y && about_z && m.diagonal().iter().all(|d| *d > 0.0) {
            MatrixRotation::Identity
        } else if about_x && m[(0, 0)] > 0.0 {
            let (c, s) = unit_pair(m[(1, 1)], m[(2, 1)]);
            quarter_matrix(c, s).map_or(MatrixRotation::X(c, s), |n| {
                MatrixRotation::Quarter(Axis::X, n)
            })
        } else if about_y && m[(1, 1)] > 0.0 {
            let (c, s) = unit_pair(m[(0, 0)], m[(0, 2)]);
            quarter_matrix(c, s).map_or(MatrixRotation::Y(c, s), |n| {
                MatrixRotation::Quarter(Axis::Y, n)
            })
        } else if about_z && m[(2, 2)] > 0.0 {
            let (c, s) = unit_pair(m[(0, 0)], m[(1, 0)]);
            quarter_matrix(c, s).map_or(MatrixRotation::Z(c, s), |n| {
                MatrixRotation::Quarter(Axis::Z, n)
            })
        } else {
            MatrixRotation::General(m)
        };
        Self {
            translation,
            rotation,
        }
    }

    /// `iso · self`.
    #[inline(always)]
    pub(crate) fn apply(&self, iso: &mut Iso) {
        match self.translation {
            MatrixTranslation::None => {}
            MatrixTranslation::Axis(column, length) => {
                for row in 0..3 {
                    iso.t[row] += length * iso.r[(row, column)];
                }
            }
            MatrixTranslation::General(v) => iso.t += iso.r * v,
        }
        match self.rotation {
            MatrixRotation::Identity => {}
            MatrixRotation::Quarter(Axis::X, neg) => swap_columns(&mut iso.r, 1, 2, neg),
            MatrixRotation::Quarter(Axis::Y, neg) => swap_columns(&mut iso.r, 2, 0, neg),
            MatrixRotation::Quarter(Axis::Z, neg) => swap_columns(&mut iso.r, 0, 1, neg),
            MatrixRotation::X(c, s) => rotate_columns(&mut iso.r, 1, 2, c, s),
            MatrixRotation::Y(c, s) => rotate_columns(&mut iso.r, 2, 0, c, s),
            MatrixRotation::Z(c, s) => rotate_columns(&mut iso.r, 0, 1, c, s),
            MatrixRotation::General(m) => iso.r *= m,
        }
    }
}

/// `R ← R · Rot` for a rotation by (c, s) in the plane of columns `i → j` (the two columns a
/// coordinate-axis rotation touches): `col_i' = c col_i + s col_j`, `col_j' = c col_j − s col_i`.
#[inline(always)]
fn rotate_columns(r: &mut Matrix3<f64>, i: usize, j: usize, c: f64, s: f64) {
    for row in 0..3 {
        let (a, b) = (r[(row, i)], r[(row, j)]);
        r[(row, i)] = c * a + s * b;
        r[(row, j)] = c * b - s * a;
    }
}

/// Whether the full-angle pair `(c, s)` is a quarter turn (`c = 0`, `s = ±1`), within
/// rounding.
fn quarter_matrix(c: f64, s: f64) -> Option<bool> {
    (c.abs() <= SNAP && (s.abs() - 1.0).abs() <= SNAP).then_some(s < 0.0)
}

/// [`rotate_columns`] with `c = 0`, `s = ∓1`: `col_i' = ±col_j`, `col_j' = ∓col_i`.
#[inline(always)]
fn swap_columns(r: &mut Matrix3<f64>, i: usize, j: usize, negative: bool) {
    for row in 0..3 {
        let (a, b) = (r[(row, i)], r[(row, j)]);
        if negative {
            r[(row, i)] = -b;
            r[(row, j)] = a;
        } else {
            r[(row, i)] = b;
            r[(row, j)] = -a;
        }
    }
}

/// One moving joint of the reference path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct MatrixJointStep {
    pub(crate) origin: MatrixConstant,
    pub(crate) axis: AxisKind,
    pub(crate) prismatic: bool,
}

impl MatrixJointStep {
    /// `iso ← iso · origin · motion(q)`, given `s = sin q`, `c = cos q` (unused when
    /// prismatic).
    #[inline(always)]
    pub(crate) fn apply_with(&self, iso: &mut Iso, q: f64, s: f64, c: f64) {
        self.origin.apply(iso);
        self.motion_with(iso, q, s, c);
    }

    /// `iso ← iso · motion(q)` (no origin), given the sine and cosine.
    #[inline(always)]
    pub(crate) fn motion_with(&self, iso: &mut Iso, q: f64, s: f64, c: f64) {
        if self.prismatic {
            let a = match self.axis {
                AxisKind::X(sign) => Vector3::new(sign, 0.0, 0.0),
                AxisKind::Y(sign) => Vector3::new(0.0, sign, 0.0),
                AxisKind::Z(sign) => Vector3::new(0.0, 0.0, sign),
                AxisKind::General(a) => Vector3::new(a[0], a[1], a[2]),
            };
            iso.t += iso.r * (a * q);
            return;
        }
        match self.axis {
            AxisKind::X(sign) => rotate_columns(&mut iso.r, 1, 2, c, sign * s),
            AxisKind::Y(sign) => rotate_columns(&mut iso.r, 2, 0, c, sign * s),
            AxisKind::Z(sign) => rotate_columns(&mut iso.r, 0, 1, c, sign * s),
            AxisKind::General(a) => iso.r *= matrix_axis_angle(a, c, s),
        }
    }
}

/// Components a unit quaternion of the octahedral group (the 24 rotations that permute the
/// coordinate axes, with signs) can have.
const OCTAHEDRAL_COMPONENTS: [f64; 4] = [0.0, 0.5, core::f64::consts::FRAC_1_SQRT_2, 1.0];

/// `q` with every component snapped to ±{0, ½, √½, 1} when each is within rounding of one —
/// that is, when `q` turns coordinate axes into coordinate axes; `None` otherwise.
fn octahedral(q: Quaternion) -> Option<Quaternion> {
    let snap = |c: f64| {
        OCTAHEDRAL_COMPONENTS
            .iter()
            .find(|v| (c.abs() - **v).abs() <= 1e-12)
            .map(|v| v.copysign(c))
    };
    let [w, x, y, z] = q.to_array().map(snap);
    let snapped = Quaternion::new(w?, x?, y?, z?);
    ((snapped.norm_squared() - 1.0).abs() <= 1e-12).then_some(snapped)
}

/// `v` with components within rounding of 0 or ±1 set to exactly that (a coordinate axis
/// turned by an octahedral rotation), and tiny leftovers of larger vectors removed.
fn snap_axis(v: [f64; 3]) -> [f64; 3] {
    v.map(|c| {
        if c.abs() <= 1e-12 {
            0.0
        } else if (c.abs() - 1.0).abs() <= 1e-12 {
            1.0f64.copysign(c)
        } else {
            c
        }
    })
}

/// The joint steps of the tip pose with every constant rotation that permutes the coordinate
/// axes (the quarter and half turns of DH tables and UR URDFs) moved to the tip.
///
/// A dual-quaternion product with a quarter turn costs 8 multiplies and 16 additions, where
/// a matrix only swaps two columns; but such a rotation `A` can be carried to the right
/// instead: `A · Trans(t) = Trans(A t) · A` and `A · M(θ, a) = M(θ, A a) · A` for a joint
/// motion `M` about (or along) the axis `a`, and `A t`, `A a` stay single-axis vectors and
/// coordinate axes. So the tip pose is the product of translations and coordinate-axis joint
/// motions alone, times one constant at the end. A constant rotation outside that group
/// stops the carrying: it is applied there, with whatever was carried so far.
///
/// Returns the steps and the final constant (`carried · tip_offset`). Used for
/// [`crate::Chain::fk`] only; link frames and Jacobians need the true intermediate frames.
pub(crate) fn carried_rotation_steps(
    joints: &[(UnitDualQuaternion, [f64; 3], bool)],
    tip_offset: UnitDualQuaternion,
) -> (Vec<DqJointStep>, UnitDualQuaternion) {
    let mut carried = Quaternion::IDENTITY;
    let mut steps = Vec::with_capacity(joints.len());
    for &(origin, axis, prismatic) in joints {
        let t = snap_translation(carried.rotate_vector(origin.translation()));
        let r = carried * origin.real();
        let (origin, axis) = match octahedral(r) {
            Some(turn) => {
                carried = turn;
                (
                    UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, t),
                    snap_axis(turn.rotate_vector(axis)),
                )
            }
            None => {
                carried = Quaternion::IDENTITY;
                (UnitDualQuaternion::from_rotation_translation(r, t), axis)
            }
        };
        steps.push(DqJointStep {
            origin: DqConstant::of(origin),
            axis: AxisKind::of(axis),
            prismatic,
        });
    }
    let tip = UnitDualQuaternion::from_rotation_translation(
        carried * tip_offset.real(),
        carried.rotate_vector(tip_offset.translation()),
    );
    (steps, tip)
}

#[cfg(test)]
mod carried_rotation_tests {
    use super::*;

    /// The 24 rotations that permute the coordinate axes, as products of quarter turns.
    fn octahedral_group() -> Vec<Quaternion> {
        let quarter = [
            Quaternion::rot_x(core::f64::consts::FRAC_PI_2),
            Quaternion::rot_y(core::f64::consts::FRAC_PI_2),
            Quaternion::rot_z(core::f64::consts::FRAC_PI_2),
        ];
        let mut group = vec![Quaternion::IDENTITY];
        let mut grew = true;
        while grew {
            grew = false;
            for g in group.clone() {
                for q in quarter {
                    let p = (g * q).canonical();
                    if !group.iter().any(|h| (h.dot(p).abs() - 1.0).abs() < 1e-12) {
                        group.push(p);
                        grew = true;
                    }
                }
            }
        }
        group
    }

    #[test]
    fn recognises_exactly_the_axis_permuting_rotations() {
        let group = octahedral_group();
        assert_eq!(group.len(), 24);
        for g in &group {
            let snapped = octahedral(*g).expect("an axis-permuting rotation");
            for axis in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]] {
                let turned = snap_axis(snapped.rotate_vector(axis));
                assert_eq!(turned.iter().filter(|c| c.abs() == 1.0).count(), 1);
                assert_eq!(turned.iter().filter(|c| **c == 0.0).count(), 2);
            }
        }
        for angle in [0.1, 1.0, core::f64::consts::FRAC_PI_3] {
            assert!(octahedral(Quaternion::rot_x(angle)).is_none());
        }
        assert!(octahedral(Quaternion::from_axis_angle([0.6, 0.8, 0.0], 1.0)).is_none());
    }

    #[test]
    fn carrying_the_turns_to_the_tip_keeps_the_pose() {
        // Joint origins with quarter/half turns and one general rotation in between.
        let h = core::f64::consts::FRAC_PI_2;
        let origins = [
            (Quaternion::rot_z(core::f64::consts::PI), [0.0, 0.0, 0.1]),
            (Quaternion::rot_x(h), [0.2, 0.0, 0.0]),
            (
                Quaternion::from_axis_angle([0.6, 0.0, 0.8], 0.4),
                [0.0, 0.3, 0.0],
            ),
            (Quaternion::rot_y(-h), [0.0, 0.0, 0.25]),
        ];
        let joints: Vec<_> = origins
            .iter()
            .enumerate()
            .map(|(i, (r, t))| {
                let axis = if i == 2 {
                    [0.0, 1.0, 0.0]
                } else {
                    [0.0, 0.0, 1.0]
                };
                (
                    UnitDualQuaternion::from_rotation_translation(*r, *t),
                    axis,
                    i == 3,
                )
            })
            .collect();
        let tip =
            UnitDualQuaternion::from_rotation_translation(Quaternion::rot_x(h), [0.0, 0.1, 0.0]);
        let (steps, carried_tip) = carried_rotation_steps(&joints, tip);
        let q = [0.3, -1.1, 0.7, 0.05];
        let mut direct = UnitDualQuaternion::IDENTITY;
        let mut carried = UnitDualQuaternion::IDENTITY;
        for (((origin, axis, prismatic), step), qk) in joints.iter().zip(&steps).zip(q) {
            let motion = if *prismatic {
                UnitDualQuaternion::from_rotation_translation(
                    Quaternion::IDENTITY,
                    axis.map(|a| a * qk),
                )
            } else {
                UnitDualQuaternion::from_rotation_translation(
                    Quaternion::from_axis_angle(*axis, qk),
                    [0.0; 3],
                )
            };
            direct = direct * *origin * motion;
            carried = step.apply(carried, qk);
        }
        assert!((direct * tip).approx_eq(carried * carried_tip, 1e-15));
    }
}
