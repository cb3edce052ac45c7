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

/// The pose of an `ik` input line: `{"translation":[x,y,z],"rotation":[w,x,y,z]}`, or with
/// `ur_input` `{"pose_ur":[x,y,z,rx,ry,rz]}` (other keys ignored either way).
pub(crate) fn parse_pose_line(line: &str, ur_input: bool) -> Result<UnitDualQuaternion, String> {
    if ur_input {
        let parsed: UrPoseLine = serde_json::from_str(line).map_err(|e| e.to_string())?;
        let [x, y, z, rx, ry, rz] = parsed.pose_ur;
        pose_from_rotation_vector([x, y, z], [rx, ry, rz])
    } else {
        let parsed: QuaternionPoseLine = serde_json::from_str(line).map_err(|e| e.to_string())?;
        pose_from_quaternion(parsed.translation, parsed.rotation)
    }
}

/// An input line `{"translation":[x,y,z],"rotation":[w,x,y,z]}` (other keys ignored).
#[derive(serde::Deserialize)]
pub(crate) struct QuaternionPoseLine {
    #[serde(deserialize_with = "translation3")]
    pub(crate) translation: [f64; 3],
    #[serde(deserialize_with = "rotation4")]
    pub(crate) rotation: [f64; 4],
}

/// An input line `{"pose_ur":[x,y,z,rx,ry,rz]}` (other keys ignored).
#[derive(serde::Deserialize)]
pub(crate) struct UrPoseLine {
    #[serde(deserialize_with = "pose_ur6")]
    pub(crate) pose_ur: [f64; 6],
}

/// An input line `{"joints":[q1,...]}` (other keys ignored).
#[derive(serde::Deserialize)]
pub(crate) struct JointsLine {
    pub(crate) joints: Vec<f64>,
}

fn translation3<'de, D: Deserializer<'de>>(d: D) -> Result<[f64; 3], D::Error> {
    d.deserialize_seq(FixedNumbers::<3>("translation"))
}
fn rotation4<'de, D: Deserializer<'de>>(d: D) -> Result<[f64; 4], D::Error> {
    d.deserialize_seq(FixedNumbers::<4>("rotation"))
}
fn pose_ur6<'de, D: Deserializer<'de>>(d: D) -> Result<[f64; 6], D::Error> {
    d.deserialize_seq(FixedNumbers::<6>("pose_ur"))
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
