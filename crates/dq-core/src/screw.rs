//! Screw parameters of a rigid transform (Chasles' theorem) and the dual-quaternion
//! logarithm, exponential, power and ScLERP built on them.
//!
//! A unit dual quaternion is `cos(θ̂/2) + L sin(θ̂/2)` with dual angle `θ̂ = θ + ε d` and
//! screw axis the dual vector `L = l + ε m` (`l` unit direction, `m = p × l` its moment for
//! any point `p` on the axis): rotate by `θ` about the axis, slide by `d` along it. Its
//! logarithm is the pure dual quaternion `½ θ̂ L = ½ (θ l + ε (d l + θ m))`.

use crate::quaternion::{cross, dot3, norm3};
use crate::quaternion_log_exp::sinc_cos;
use crate::{DualQuaternion, Quaternion, UnitDualQuaternion};

/// The screw parameters of a rigid transform: a rotation by `angle` about the line with unit
/// direction `axis` and moment `moment`, combined with a translation by `pitch` along it.
///
/// `pitch` is the dual part `d` of the dual angle `θ + ε d` — the translation along the axis,
/// as the dual-quaternion literature uses the word; the classical pitch of screw theory is
/// `d / θ`, which is infinite for a pure translation, so it is not stored.
///
/// ```
/// use dq_core::{Quaternion, Screw, UnitDualQuaternion};
/// // A quarter turn about the vertical line through (1, 0, 0), rising 0.5 on the way.
/// let s = Screw::through_point([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], std::f64::consts::FRAC_PI_2, 0.5);
/// let t = UnitDualQuaternion::from_screw(s);
/// let p = t.transform_point([1.0, 0.0, 0.0]); // a point on the axis only rises
/// assert!((p[0] - 1.0).abs() < 1e-15 && p[1].abs() < 1e-15 && (p[2] - 0.5).abs() < 1e-15);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Screw {
    /// Unit direction `l` of the screw axis.
    pub axis: [f64; 3],
    /// Rotation angle `θ` about the axis, radians.
    pub angle: f64,
    /// Translation `d` along the axis (the dual part of the dual angle).
    pub pitch: f64,
    /// Moment `m = p × l` of the axis line (`p` any point on it); orthogonal to `axis`.
    pub moment: [f64; 3],
}

impl Screw {
    /// The screw about the line through `point` with unit direction `axis`.
    ///
    /// ```
    /// use dq_core::Screw;
    /// let s = Screw::through_point([0.0, 0.0, 1.0], [0.0, 2.0, 5.0], 1.0, 0.0);
    /// assert_eq!(s.moment, [2.0, 0.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn through_point(axis: [f64; 3], point: [f64; 3], angle: f64, pitch: f64) -> Self {
        Self {
            axis,
            angle,
            pitch,
            moment: cross(point, axis),
        }
    }

    /// The point of the axis nearest the origin, `l × m`.
    ///
    /// ```
    /// use dq_core::Screw;
    /// let s = Screw::through_point([0.0, 0.0, 1.0], [0.0, 2.0, 5.0], 1.0, 0.0);
    /// assert_eq!(s.point_nearest_origin(), [0.0, 2.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn point_nearest_origin(self) -> [f64; 3] {
        cross(self.axis, self.moment)
    }
}

/// Below this |vector part| of the rotation (≈ half-angle) the series of the logarithm are used;
/// the first omitted terms are then below 1e-20.
const LOG_SERIES_LIMIT: f64 = 1e-3;

impl UnitDualQuaternion {
    /// The screw parameters of this transform, with the angle in `[0, π]` (the sign of the
    /// quaternion does not matter).
    ///
    /// A pure translation has angle 0, axis along the translation, pitch its length and
    /// moment 0; the identity has axis `[0, 0, 1]` and everything else 0. For a rotation angle
    /// near zero with a translation across the axis, the axis lies far away and the moment is
    /// large, as the geometry says; nothing is NaN.
    ///
    /// ```
    /// use dq_core::{Quaternion, Screw, UnitDualQuaternion};
    /// let t = UnitDualQuaternion::from_rotation_translation(Quaternion::rot_x(0.7), [2.0, 0.0, 0.0]);
    /// let s = t.screw();
    /// assert!((s.angle - 0.7).abs() < 1e-15 && (s.pitch - 2.0).abs() < 1e-15);
    /// assert!(s.moment.iter().all(|c| c.abs() < 1e-15));
    /// let back = UnitDualQuaternion::from_screw(s);
    /// assert!(back.approx_eq(t, 1e-15));
    /// ```
    #[inline]
    #[must_use]
    pub fn screw(self) -> Screw {
        let (r, t) = (self.real(), self.translation());
        let r = if r.w < 0.0 { -r } else { r };
        let v = r.vector();
        let s = norm3(v);
        if s == 0.0 {
            let d = norm3(t);
            let axis = if d == 0.0 {
                [0.0, 0.0, 1.0]
            } else {
                [t[0] / d, t[1] / d, t[2] / d]
            };
            return Screw {
                axis,
                angle: 0.0,
                pitch: d,
                moment: [0.0; 3],
            };
        }
        let l = [v[0] / s, v[1] / s, v[2] / s];
        let d = dot3(t, l);
        // m = ½ (t × l + cot(θ/2) t⊥), with cot(θ/2) = w / s and t⊥ = t − d l. For small
        // angles cot(θ/2) is huge, so t⊥ is projected twice ("twice is enough") to keep the
        // rounding of its along-axis part at the size of t⊥, not of t: then m ⊥ l to rounding.
        let cot = r.w / s;
        let once: [f64; 3] = core::array::from_fn(|i| t[i] - d * l[i]);
        let residual = dot3(once, l);
        let across: [f64; 3] = core::array::from_fn(|i| once[i] - residual * l[i]);
        let txl = cross(t, l);
        let moment = core::array::from_fn(|i| 0.5 * (txl[i] + cot * across[i]));
        Screw {
            axis: l,
            angle: 2.0 * s.atan2(r.w),
            pitch: d,
            moment,
        }
    }

    /// The transform with the given screw parameters: `cos(θ̂/2) + (l + ε m) sin(θ̂/2)`.
    /// `axis` must be unit and `moment` orthogonal to it (as [`UnitDualQuaternion::screw`]
    /// returns them; checked in debug builds).
    ///
    /// ```
    /// use dq_core::{Screw, UnitDualQuaternion};
    /// let s = Screw { axis: [1.0, 0.0, 0.0], angle: 0.0, pitch: 3.0, moment: [0.0; 3] };
    /// assert_eq!(UnitDualQuaternion::from_screw(s).translation(), [3.0, 0.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn from_screw(screw: Screw) -> Self {
        let Screw {
            axis: l,
            angle,
            pitch: d,
            moment: m,
        } = screw;
        let crate::SinCos { sin, cos } = crate::fast::sin_cos(0.5 * angle);
        let half_d = 0.5 * d;
        let real = Quaternion::new(cos, sin * l[0], sin * l[1], sin * l[2]);
        let dual = Quaternion::new(
            -half_d * sin,
            half_d * cos * l[0] + sin * m[0],
            half_d * cos * l[1] + sin * m[1],
            half_d * cos * l[2] + sin * m[2],
        );
        Self::from_parts_unchecked(real, dual)
    }

    /// The logarithm: the pure dual quaternion `½ (θ l + ε (d l + θ m))` (scalar parts 0),
    /// for the rotation in the arc this quaternion describes (`q` and `−q` have different
    /// logarithms, with half-angles `φ` and `π − φ`). [`UnitDualQuaternion::exp`] inverts
    /// it exactly.
    ///
    /// Computed from the rotation and translation without forming the screw axis, with
    /// series near zero angle: a pure translation `t` gives `ε t/2`, the identity gives 0,
    /// and nothing is NaN. Only `−1 + ε…` (a full turn) is singular; it is mapped to the
    /// full turn about the translation direction (or about x).
    ///
    /// ```
    /// use dq_core::{Quaternion, UnitDualQuaternion};
    /// let shift = UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, [2.0, 0.0, 0.0]);
    /// assert_eq!(shift.log().dual, Quaternion::new(0.0, 1.0, 0.0, 0.0));
    /// let t = UnitDualQuaternion::from_rotation_translation(Quaternion::rot_y(2.0), [1.0, 2.0, 3.0]);
    /// assert!(UnitDualQuaternion::exp(t.log()).approx_eq(t, 1e-15));
    /// ```
    #[inline]
    #[must_use]
    pub fn log(self) -> DualQuaternion {
        let (r, t) = (self.real(), self.translation());
        let (w, v) = (r.w, r.vector());
        let s = norm3(v);
        if s == 0.0 && w < 0.0 {
            // A full turn: any axis works; take the translation's direction so the moment is 0.
            let d = norm3(t);
            let l = if d == 0.0 {
                [1.0, 0.0, 0.0]
            } else {
                [t[0] / d, t[1] / d, t[2] / d]
            };
            let h = core::f64::consts::PI;
            return DualQuaternion::new(
                Quaternion::pure([h * l[0], h * l[1], h * l[2]]),
                Quaternion::pure([0.5 * t[0], 0.5 * t[1], 0.5 * t[2]]),
            );
        }
        // Half-angle h; k = h/s, κ = (1 − k w)/s² (the coefficient of the along-axis part).
        let h = s.atan2(w);
        let (k, kappa) = if s < LOG_SERIES_LIMIT && w > 0.0 {
            let h2 = h * h;
            let k = if s == 0.0 { 1.0 / w } else { h / s };
            (k, 1.0 / 3.0 + h2 * (2.0 / 15.0 + h2 * (2.0 / 63.0)))
        } else {
            let k = h / s;
            (k, (1.0 - k * w) / (s * s))
        };
        // b = ½ [h cot h · t + (1 − h cot h)(t·l) l + h (t × l)]
        let tv = dot3(t, v);
        let txv = cross(t, v);
        let b: [f64; 3] =
            core::array::from_fn(|i| 0.5 * (k * w * t[i] + kappa * tv * v[i] + k * txv[i]));
        DualQuaternion::new(
            Quaternion::pure([k * v[0], k * v[1], k * v[2]]),
            Quaternion::pure(b),
        )
    }

    /// The exponential of a pure dual quaternion `(a, b)` (vector parts of `xi.real` and
    /// `xi.dual`; their scalar parts are ignored, since they would only scale the result off
    /// the unit constraint). The inverse of [`UnitDualQuaternion::log`]; with `a = h l`:
    /// real `= cos h + sinc h · a`, dual `= −(a·b) sinc h + sinc h · b + (a·b)(cos h − sinc h)/h² · a`,
    /// with series near `h = 0` (so a pure `ε t/2` gives the translation `t` exactly).
    ///
    /// ```
    /// use dq_core::{DualQuaternion, Quaternion, UnitDualQuaternion};
    /// let xi = DualQuaternion::new(Quaternion::ZERO, Quaternion::pure([0.5, 0.0, 1.0]));
    /// assert_eq!(UnitDualQuaternion::exp(xi).translation(), [1.0, 0.0, 2.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn exp(xi: DualQuaternion) -> Self {
        let (a, b) = (xi.real.vector(), xi.dual.vector());
        let h = norm3(a);
        let (sinc, cos) = sinc_cos(h);
        // g = (cos h − sinc h)/h² = −1/3 + h²/30 − h⁴/840 + …
        let g = if h < LOG_SERIES_LIMIT {
            let h2 = h * h;
            -1.0 / 3.0 + h2 * (1.0 / 30.0 - h2 / 840.0)
        } else {
            (cos - sinc) / (h * h)
        };
        let ab = dot3(a, b);
        let real = Quaternion::new(cos, sinc * a[0], sinc * a[1], sinc * a[2]);
        let dual = Quaternion::new(
            -ab * sinc,
            sinc * b[0] + ab * g * a[0],
            sinc * b[1] + ab * g * a[1],
            sinc * b[2] + ab * g * a[2],
        );
        Self::from_parts_unchecked(real, dual)
    }

    /// The power `selfᵗ = exp(t · log self)`: the same screw motion carried `t` times as far
    /// (rotation `tθ`, slide `td`, same axis). Follows the arc this quaternion describes;
    /// see [`UnitDualQuaternion::sclerp`] for the shortest one.
    ///
    /// ```
    /// use dq_core::{Quaternion, UnitDualQuaternion};
    /// let t = UnitDualQuaternion::from_rotation_translation(Quaternion::rot_z(0.6), [1.0, 0.0, 0.3]);
    /// let half = t.powf(0.5);
    /// assert!((half * half).approx_eq(t, 1e-15));
    /// ```
    #[inline]
    #[must_use]
    pub fn powf(self, t: f64) -> Self {
        Self::exp(self.log().scale(t))
    }

    /// Screw linear interpolation: `self · (self⁻¹ · other)ᵗ`, the relative motion taken with
    /// `w ≥ 0` so the rotation turns the short way (at most π). `t = 0` gives `self`, `t = 1`
    /// gives `other` (up to the sign of the quaternion), and the motion has constant screw
    /// velocity. Equal rotations interpolate the translation linearly; no NaN for equal
    /// poses.
    ///
    /// ```
    /// use dq_core::{Quaternion, UnitDualQuaternion};
    /// let a = UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, [0.0, 0.0, 0.0]);
    /// let b = UnitDualQuaternion::from_rotation_translation(Quaternion::IDENTITY, [2.0, 4.0, 0.0]);
    /// assert_eq!(a.sclerp(b, 0.25).translation(), [0.5, 1.0, 0.0]);
    /// ```
    #[inline]
    #[must_use]
    pub fn sclerp(self, other: Self, t: f64) -> Self {
        let rel = self.inverse() * other;
        let rel = if rel.real().w < 0.0 {
            Self::from_parts_unchecked(-rel.real(), -rel.dual())
        } else {
            rel
        };
        self * rel.powf(t)
    }
}
