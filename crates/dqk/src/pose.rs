//! Numbers and poses from the command line and from JSON input lines.
//!
//! A pose is `translation` (metres) plus a rotation, given either as a quaternion
//! `[w, x, y, z]` (norm within [`QUATERNION_TOLERANCE`] of 1, then normalised) or, the way a
//! UR controller shows it, as a rotation vector `[rx, ry, rz]` (axis × angle, radians).

use dq_core::{Quaternion, UnitDualQuaternion};
use serde::de::{Deserializer, Error as _, SeqAccess, Visitor};

/// How far a quaternion's norm may be from 1 before it is rejected (hand-typed values carry
/// 4–6 digits); within this it is normalised.
pub const QUATERNION_TOLERANCE: f64 = 1e-3;

/// Parses a comma-separated list of finite numbers (spaces around the commas allowed).
/// `what` names the argument in the message.
///
/// # Errors
/// A message naming the argument and the (1-based) item that is not a finite number.
///
/// ```
/// use dqk::pose::parse_numbers;
/// assert_eq!(parse_numbers("0.1, -2,3e-1", "--joints").unwrap(), vec![0.1, -2.0, 0.3]);
/// let e = parse_numbers("1,x", "--joints").unwrap_err();
/// assert_eq!(e, "--joints: item 2 `x` is not a number");
/// assert!(parse_numbers("1,NaN", "--joints").is_err());
/// ```
pub fn parse_numbers(text: &str, what: &str) -> Result<Vec<f64>, String> {
    text.split(',')
        .enumerate()
        .map(|(i, item)| {
            let item = item.trim();
            match item.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                Ok(_) => Err(format!("{what}: item {} `{item}` is not finite", i + 1)),
                Err(_) => Err(format!("{what}: item {} `{item}` is not a number", i + 1)),
            }
        })
        .collect()
}

/// Checks that `values` has exactly `expected` entries.
///
/// # Errors
/// `"{what}: expected {expected} values, got {n}"`.
///
/// ```
/// use dqk::pose::expect_len;
/// assert!(expect_len(&[1.0, 2.0], 2, "--seed").is_ok());
/// assert_eq!(expect_len(&[1.0], 2, "--seed").unwrap_err(), "--seed: expected 2 values, got 1");
/// ```
pub fn expect_len(values: &[f64], expected: usize, what: &str) -> Result<(), String> {
    if values.len() == expected {
        Ok(())
    } else {
        Err(format!(
            "{what}: expected {expected} values, got {}",
            values.len()
        ))
    }
}

/// The pose `translation` + quaternion `[w, x, y, z]`, validated (finite, norm within
/// [`QUATERNION_TOLERANCE`] of 1) and normalised.
///
/// # Errors
/// A message saying which part is wrong.
///
/// ```
/// use dqk::pose::pose_from_quaternion;
/// let p = pose_from_quaternion([1.0, 2.0, 3.0], [0.7071, 0.7071, 0.0, 0.0]).unwrap();
/// assert!((p.rotation().norm() - 1.0).abs() < 1e-15);
/// assert!(pose_from_quaternion([0.0; 3], [1.1, 0.0, 0.0, 0.0]).is_err());
/// ```
pub fn pose_from_quaternion(
    translation: [f64; 3],
    rotation: [f64; 4],
) -> Result<UnitDualQuaternion, String> {
    UnitDualQuaternion::try_from_rotation_translation(
        Quaternion::from_array(rotation),
        translation,
        QUATERNION_TOLERANCE,
    )
    .map_err(|e| match e {
        dq_core::DqError::NotUnit { norm, .. } => format!(
            "rotation: quaternion norm {norm} differs from 1 by more than {QUATERNION_TOLERANCE}"
        ),
        other => format!("pose: {other}"),
    })
}

/// The pose `translation` + rotation vector `[rx, ry, rz]` (axis × angle, as URScript's
/// `p[x, y, z, rx, ry, rz]`).
///
/// # Errors
/// A message when a number is NaN or infinite.
///
/// ```
/// use dqk::pose::pose_from_rotation_vector;
/// let p = pose_from_rotation_vector([0.0; 3], [0.0, 0.0, std::f64::consts::FRAC_PI_2]).unwrap();
/// let x = p.transform_vector([1.0, 0.0, 0.0]);
/// assert!(x[0].abs() < 1e-15 && (x[1] - 1.0).abs() < 1e-15);
/// ```
pub fn pose_from_rotation_vector(
    translation: [f64; 3],
    rotation_vector: [f64; 3],
) -> Result<UnitDualQuaternion, String> {
    if !rotation_vector.iter().all(|c| c.is_finite()) {
        return Err("pose_ur: the rotation vector has a NaN or infinite number".to_owned());
    }
    if !translation.iter().all(|c| c.is_finite()) {
        return Err("pose_ur: the translation has a NaN or infinite number".to_owned());
    }
    let [rx, ry, rz] = rotation_vector;
    let rotation = Quaternion::pure([0.5 * rx, 0.5 * ry, 0.5 * rz]).exp();
    Ok(UnitDualQuaternion::from_rotation_translation(
        rotation,
        translation,
    ))
}

/// The rotation vector (axis × angle, angle in `[0, π]`) of a pose's rotation.
///
/// ```
/// use dq_core::{Quaternion, UnitDualQuaternion};
/// let p = UnitDualQuaternion::from_rotation_translation(Quaternion::rot_y(-0.5), [0.0; 3]);
/// let r = dqk::pose::rotation_vector(&p);
/// assert!(r[0].abs() < 1e-16 && (r[1] + 0.5).abs() < 1e-15 && r[2].abs() < 1e-16);
/// ```
#[must_use]
pub fn rotation_vector(pose: &UnitDualQuaternion) -> [f64; 3] {
    let half = pose.rotation().canonical().log().vector();
    [2.0 * half[0], 2.0 * half[1], 2.0 * half[2]]
}

/// Parses `--pose x,y,z,qw,qx,qy,qz`.
///
/// # Errors
/// A message when there are not seven finite numbers or the quaternion is not unit.
///
/// ```
/// let p = dqk::pose::parse_pose("0.1,0.2,0.3,1,0,0,0").unwrap();
/// assert_eq!(p.translation(), [0.1, 0.2, 0.3]);
/// assert!(dqk::pose::parse_pose("0.1,0.2,0.3,1,0,0").is_err());
/// ```
pub fn parse_pose(text: &str) -> Result<UnitDualQuaternion, String> {
    let v = parse_numbers(text, "--pose")?;
    match v.as_slice() {
        &[x, y, z, qw, qx, qy, qz] => {
            pose_from_quaternion([x, y, z], [qw, qx, qy, qz]).map_err(|e| format!("--pose: {e}"))
        }
        _ => Err(format!(
            "--pose: expected 7 numbers x,y,z,qw,qx,qy,qz, got {}",
            v.len()
        )),
    }
}

/// Parses `--pose-ur x,y,z,rx,ry,rz`.
///
/// # Errors
/// A message when there are not six finite numbers.
///
/// ```
/// let p = dqk::pose::parse_pose_ur("0.1,0.2,0.3,0,0,0").unwrap();
/// assert_eq!(p.rotation().w, 1.0);
/// assert!(dqk::pose::parse_pose_ur("0.1,0.2,0.3,0,0,0,1").is_err());
/// ```
pub fn parse_pose_ur(text: &str) -> Result<UnitDualQuaternion, String> {
    let v = parse_numbers(text, "--pose-ur")?;
    match v.as_slice() {
        &[x, y, z, rx, ry, rz] => pose_from_rotation_vector([x, y, z], [rx, ry, rz])
            .map_err(|e| format!("--pose-ur: {e}")),
        _ => Err(format!(
            "--pose-ur: expected 6 numbers x,y,z,rx,ry,rz, got {}",
            v.len()
        )),
    }
}

/// The pose of an `ik` input line, in the first of these forms the line has (other keys
/// are ignored):
/// - `{"dual_quaternion":[rw,rx,ry,rz,dw,dx,dy,dz]}`: the eight coefficients of the unit dual
///   quaternion `r + ε d` (the thesis's record file), validated as a rigid transform by
///   [`pose_from_dual_quaternion`];
/// - with `ur_input`, `{"pose_ur":[x,y,z,rx,ry,rz]}`;
/// - `{"translation":[x,y,z],"rotation":[w,x,y,z]}`.
pub(crate) fn parse_pose_line(line: &str, ur_input: bool) -> Result<UnitDualQuaternion, String> {
    let parsed: PoseLine = serde_json::from_str(line).map_err(|e| e.to_string())?;
    if let Some(coefficients) = parsed.dual_quaternion {
        return pose_from_dual_quaternion(coefficients);
    }
    if ur_input {
        let [x, y, z, rx, ry, rz] = parsed
            .pose_ur
            .ok_or("missing `pose_ur` (or `dual_quaternion`) ([x,y,z,rx,ry,rz] with --ur)")?;
        return pose_from_rotation_vector([x, y, z], [rx, ry, rz]);
    }
    match (parsed.translation, parsed.rotation) {
        (Some(t), Some(r)) => pose_from_quaternion(t, r),
        (None, _) => Err(
            "missing `translation` (expected {\"translation\":[x,y,z],\"rotation\":[w,x,y,z]} or {\"dual_quaternion\":[8 numbers]})"
                .to_owned(),
        ),
        (Some(_), None) => Err("missing `rotation` ([w,x,y,z])".to_owned()),
    }
}

/// How far the eight coefficients of an input dual quaternion may be from a rigid transform
/// (`|r| − 1` and `r · d`) before they are rejected; within this they are projected onto
/// the nearest one. The same slack as [`QUATERNION_TOLERANCE`].
pub const DUAL_QUATERNION_TOLERANCE: f64 = QUATERNION_TOLERANCE;

/// The pose of the dual-quaternion coefficients `[rw, rx, ry, rz, dw, dx, dy, dz]`
/// (`r + ε d` with `d = ½ t r`), validated as a rigid transform: finite, `|r|` within
/// [`DUAL_QUATERNION_TOLERANCE`] of 1 and `r · d` within it of 0; then normalised.
///
/// # Errors
/// A message saying which condition fails and by how much.
///
/// ```
/// use dq_core::{Quaternion, UnitDualQuaternion};
/// use dqk::pose::pose_from_dual_quaternion;
/// let pose = UnitDualQuaternion::from_rotation_translation(Quaternion::rot_z(0.3), [0.1, 0.2, 0.3]);
/// let [r, d] = [pose.real().to_array(), pose.dual().to_array()];
/// let coefficients = [r[0], r[1], r[2], r[3], d[0], d[1], d[2], d[3]];
/// let back = pose_from_dual_quaternion(coefficients).unwrap();
/// assert!(back.distance(pose).within(1e-15, 1e-15));
/// // r · d = 0.5: not a rigid transform.
/// assert!(pose_from_dual_quaternion([1.0, 0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0]).is_err());
/// ```
pub fn pose_from_dual_quaternion(coefficients: [f64; 8]) -> Result<UnitDualQuaternion, String> {
    let [rw, rx, ry, rz, dw, dx, dy, dz] = coefficients;
    let dq = dq_core::DualQuaternion::new(
        Quaternion::new(rw, rx, ry, rz),
        Quaternion::new(dw, dx, dy, dz),
    );
    UnitDualQuaternion::try_from_dual(dq, DUAL_QUATERNION_TOLERANCE).map_err(|e| match e {
        dq_core::DqError::NotRigidDual {
            real_norm_error,
            real_dot_dual,
            tolerance,
        } => format!(
            "dual_quaternion: not a rigid transform (|real| - 1 = {real_norm_error:.3e}, real · dual = {real_dot_dual:.3e}; each must be within {tolerance:e})"
        ),
        other => format!("dual_quaternion: {other}"),
    })
}

/// An `ik` input line: any of the pose forms (other keys ignored).
#[derive(serde::Deserialize)]
pub(crate) struct PoseLine {
    #[serde(default, deserialize_with = "translation3")]
    pub(crate) translation: Option<[f64; 3]>,
    #[serde(default, deserialize_with = "rotation4")]
    pub(crate) rotation: Option<[f64; 4]>,
    #[serde(default, deserialize_with = "pose_ur6")]
    pub(crate) pose_ur: Option<[f64; 6]>,
    #[serde(default, deserialize_with = "dual_quaternion8")]
    pub(crate) dual_quaternion: Option<[f64; 8]>,
}

/// An input line `{"joints":[q1,...]}` (other keys ignored).
#[derive(serde::Deserialize)]
pub(crate) struct JointsLine {
    pub(crate) joints: Vec<f64>,
}

fn translation3<'de, D: Deserializer<'de>>(d: D) -> Result<Option<[f64; 3]>, D::Error> {
    d.deserialize_seq(FixedNumbers::<3>("translation"))
        .map(Some)
}
fn rotation4<'de, D: Deserializer<'de>>(d: D) -> Result<Option<[f64; 4]>, D::Error> {
    d.deserialize_seq(FixedNumbers::<4>("rotation")).map(Some)
}
fn pose_ur6<'de, D: Deserializer<'de>>(d: D) -> Result<Option<[f64; 6]>, D::Error> {
    d.deserialize_seq(FixedNumbers::<6>("pose_ur")).map(Some)
}
fn dual_quaternion8<'de, D: Deserializer<'de>>(d: D) -> Result<Option<[f64; 8]>, D::Error> {
    d.deserialize_seq(FixedNumbers::<8>("dual_quaternion"))
        .map(Some)
}

/// Reads a JSON array of exactly `N` numbers into a stack array, naming the key in errors.
struct FixedNumbers<const N: usize>(&'static str);

impl<'de, const N: usize> Visitor<'de> for FixedNumbers<N> {
    type Value = [f64; N];

    fn expecting(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        write!(f, "`{}` as an array of {N} numbers", self.0)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
        let mut out = [0.0; N];
        let mut count = 0;
        while let Some(v) = seq
            .next_element::<f64>()
            .map_err(|e| A::Error::custom(format!("`{}`: {e}", self.0)))?
        {
            if let Some(slot) = out.get_mut(count) {
                *slot = v;
            }
            count += 1;
        }
        if count != N {
            return Err(A::Error::custom(format!(
                "`{}`: expected {N} numbers, got {count}",
                self.0
            )));
        }
        Ok(out)
    }
}
