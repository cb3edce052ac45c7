//! The reference representation of a chain: each constant as a rotation matrix and a
//! translation built with nalgebra (without dq-core's algebra), classified on its own data
//! into the cheapest matrix product that reproduces it, and the joint steps of the
//! homogeneous-matrix forward kinematics.

use dq_core::{SinCos, UnitDualQuaternion};
use nalgebra::{Matrix3, Matrix4, Vector3};

use crate::axes::{Axis, AxisKind, JointStep, SNAP, snap_translation, unit_sin_cos};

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
        let (sin, cos) = angle.sin_cos();
        Self {
            r: matrix_axis_angle(axis, SinCos { sin, cos }),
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

/// Rodrigues' formula `I + s K + (1 − c) K²` for the unit `axis`, with `s = sin θ`,
/// `c = cos θ`.
#[inline(always)]
fn matrix_axis_angle(axis: [f64; 3], angle: SinCos) -> Matrix3<f64> {
    let SinCos { sin: s, cos: c } = angle;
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

/// The rotation part of a constant, as a matrix product.
#[derive(Clone, Copy, Debug, PartialEq)]
enum MatrixRotation {
    Identity,
    /// A quarter turn about a coordinate axis: a signed exchange of two columns.
    Quarter(Axis, bool),
    /// Rotation about x, by the full angle's sine and cosine.
    X(SinCos),
    Y(SinCos),
    Z(SinCos),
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
            let angle = unit_sin_cos(m[(2, 1)], m[(1, 1)]);
            quarter_matrix(angle).map_or(MatrixRotation::X(angle), |n| {
                MatrixRotation::Quarter(Axis::X, n)
            })
        } else if about_y && m[(1, 1)] > 0.0 {
            let angle = unit_sin_cos(m[(0, 2)], m[(0, 0)]);
            quarter_matrix(angle).map_or(MatrixRotation::Y(angle), |n| {
                MatrixRotation::Quarter(Axis::Y, n)
            })
        } else if about_z && m[(2, 2)] > 0.0 {
            let angle = unit_sin_cos(m[(1, 0)], m[(0, 0)]);
            quarter_matrix(angle).map_or(MatrixRotation::Z(angle), |n| {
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
            MatrixRotation::X(angle) => rotate_columns(&mut iso.r, 1, 2, angle),
            MatrixRotation::Y(angle) => rotate_columns(&mut iso.r, 2, 0, angle),
            MatrixRotation::Z(angle) => rotate_columns(&mut iso.r, 0, 1, angle),
            MatrixRotation::General(m) => iso.r *= m,
        }
    }
}

/// `R ← R · Rot` for a rotation by the angle with sine `s` and cosine `c` in the plane of
/// columns `i → j` (the two columns a coordinate-axis rotation touches):
/// `col_i' = c col_i + s col_j`, `col_j' = c col_j − s col_i`.
#[inline(always)]
fn rotate_columns(r: &mut Matrix3<f64>, i: usize, j: usize, angle: SinCos) {
    let SinCos { sin: s, cos: c } = angle;
    for row in 0..3 {
        let (a, b) = (r[(row, i)], r[(row, j)]);
        r[(row, i)] = c * a + s * b;
        r[(row, j)] = c * b - s * a;
    }
}

/// Whether the full angle's sine and cosine are a quarter turn (cosine 0, sine ±1), within
/// rounding (`Some(negative)`).
fn quarter_matrix(angle: SinCos) -> Option<bool> {
    let SinCos { sin, cos } = angle;
    (cos.abs() <= SNAP && (sin.abs() - 1.0).abs() <= SNAP).then_some(sin < 0.0)
}

/// [`rotate_columns`] with cosine 0, sine ∓1: `col_i' = ±col_j`, `col_j' = ∓col_i`.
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
pub(crate) type MatrixJointStep = JointStep<MatrixConstant>;

impl MatrixJointStep {
    /// `iso ← iso · origin · motion(q)`, given the sine and cosine of `q` (unused when
    /// prismatic).
    #[inline(always)]
    pub(crate) fn apply_with(&self, iso: &mut Iso, q: f64, angle: SinCos) {
        self.origin.apply(iso);
        self.motion_with(iso, q, angle);
    }

    /// `iso ← iso · motion(q)` (no origin), given the sine and cosine of `q`.
    #[inline(always)]
    pub(crate) fn motion_with(&self, iso: &mut Iso, q: f64, angle: SinCos) {
        if self.prismatic {
            let a = Vector3::from(self.axis.vector());
            iso.t += iso.r * (a * q);
            return;
        }
        match self.axis {
            AxisKind::X(sign) => rotate_columns(&mut iso.r, 1, 2, angle.with_sin_scaled(sign)),
            AxisKind::Y(sign) => rotate_columns(&mut iso.r, 2, 0, angle.with_sin_scaled(sign)),
            AxisKind::Z(sign) => rotate_columns(&mut iso.r, 0, 1, angle.with_sin_scaled(sign)),
            AxisKind::General(a) => iso.r *= matrix_axis_angle(a, angle),
        }
    }
}
