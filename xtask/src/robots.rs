//! `cargo xtask robots [--check]`: the nine URDFs of `robots/`, written from the one typed DH
//! table (`ur_analytic::UrGeometry::MODELS`) and the physical tables below (masses, joint
//! effort and speed, collision cylinder sizes; their sources are in `robots/README.md`).
//!
//! Numbers are written the way the files have always spelled them: the shortest decimal that
//! reads back to the same `f64`, with `.0` on whole numbers and an exponent below 1e-4, and
//! derived lengths rounded to the micrometre (inertia to 1e-9) by correct decimal rounding.

use std::f64::consts::{FRAC_PI_2, PI};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use ur_analytic::UrGeometry;

use crate::ReportError;

/// What the robots task found wrong (in check mode) or could not do.
#[derive(Debug, thiserror::Error)]
pub enum RobotsError {
    /// A model of `UrGeometry::MODELS` has no row in the physical tables.
    #[error("model `{0}` has no masses, limits or collision sizes in xtask/src/robots.rs")]
    NoPhysicalData(String),
    /// Check mode: files differ from what the generator writes.
    #[error(
        "robots/ is not current ({}): run `cargo xtask robots`",
        .0.join(", ")
    )]
    Stale(Vec<String>),
    /// Reading or writing a file failed.
    #[error(transparent)]
    Io(#[from] ReportError),
}

/// Masses, joint limits and collision sizes of one model.
struct Physical {
    name: &'static str,
    /// Rated joint torque, N·m: pan, lift, elbow, wrist 1, 2, 3.
    effort: [f64; 6],
    /// Maximum joint speed, °/s, same order.
    velocity_deg: [f64; 6],
    /// Link masses, kg: shoulder, upper arm, forearm, wrist 1, 2, 3.
    link_mass: [f64; 6],
    /// The datasheet weight of the whole arm, kg (the base gets the rest).
    total_mass: f64,
    /// `wrist_3_joint` is `continuous` (no position limits).
    continuous_wrist_3: bool,
    sizes: Sizes,
}

/// Collision cylinder sizes, metres (meanings and sources: `robots/README.md`).
struct Sizes {
    base_r: f64,
    base_h: f64,
    s: f64,
    e: f64,
    r_sh: f64,
    r_el: f64,
    r_wr: f64,
    r_ua: f64,
    r_fa: f64,
}

#[allow(clippy::too_many_arguments)]
const fn sizes(
    base_r: f64,
    base_h: f64,
    s: f64,
    e: f64,
    r_sh: f64,
    r_el: f64,
    r_wr: f64,
    r_ua: f64,
    r_fa: f64,
) -> Sizes {
    Sizes {
        base_r,
        base_h,
        s,
        e,
        r_sh,
        r_el,
        r_wr,
        r_ua,
        r_fa,
    }
}

const SPEED_CB3_SMALL: [f64; 6] = [180.0, 180.0, 180.0, 360.0, 360.0, 360.0];
const SPEED_EVEN: [f64; 6] = [180.0; 6];
const SPEED_LARGE: [f64; 6] = [120.0, 120.0, 180.0, 180.0, 180.0, 180.0];
const SPEED_HEAVY: [f64; 6] = [120.0, 120.0, 150.0, 210.0, 210.0, 210.0];

/// Effort and speed: UR user manuals as collected in the official description's
/// `joint_limits.yaml`; link masses: UR's dynamics table (`physical_parameters.yaml`);
/// total weight: datasheets; sizes: see `robots/README.md`.
const PHYSICAL: [Physical; 9] = [
    Physical {
        name: "ur3",
        effort: [56.0, 56.0, 28.0, 12.0, 12.0, 12.0],
        velocity_deg: SPEED_CB3_SMALL,
        link_mass: [2.0, 3.42, 1.26, 0.8, 0.8, 0.35],
        total_mass: 11.0,
        continuous_wrist_3: true,
        sizes: sizes(
            0.064, 0.04, 0.1198, 0.0275, 0.045, 0.04, 0.032, 0.038, 0.032,
        ),
    },
    Physical {
        name: "ur5",
        effort: [150.0, 150.0, 150.0, 28.0, 28.0, 28.0],
        velocity_deg: SPEED_EVEN,
        link_mass: [3.7, 8.393, 2.33, 1.219, 1.219, 0.1879],
        total_mass: 18.4,
        continuous_wrist_3: false,
        sizes: sizes(
            0.0745, 0.03, 0.13585, 0.0165, 0.06, 0.06, 0.045, 0.054, 0.04,
        ),
    },
    Physical {
        name: "ur10",
        effort: [330.0, 330.0, 150.0, 56.0, 56.0, 56.0],
        velocity_deg: SPEED_LARGE,
        link_mass: [7.1, 12.7, 4.27, 2.0, 2.0, 0.365],
        total_mass: 28.9,
        continuous_wrist_3: false,
        sizes: sizes(
            0.095, 0.04, 0.220941, 0.049042, 0.075, 0.06, 0.05, 0.06, 0.045,
        ),
    },
    Physical {
        name: "ur3e",
        effort: [56.0, 56.0, 28.0, 12.0, 12.0, 12.0],
        velocity_deg: SPEED_CB3_SMALL,
        link_mass: [1.98, 3.4445, 1.437, 0.871, 0.805, 0.261],
        total_mass: 11.2,
        continuous_wrist_3: true,
        sizes: sizes(0.064, 0.045, 0.12, 0.027, 0.045, 0.04, 0.032, 0.038, 0.032),
    },
    Physical {
        name: "ur5e",
        effort: [150.0, 150.0, 150.0, 28.0, 28.0, 28.0],
        velocity_deg: SPEED_EVEN,
        link_mass: [3.761, 8.058, 2.846, 1.37, 1.3, 0.365],
        total_mass: 20.6,
        continuous_wrist_3: false,
        sizes: sizes(0.0745, 0.05, 0.138, 0.007, 0.06, 0.06, 0.045, 0.054, 0.04),
    },
    Physical {
        name: "ur10e",
        effort: [330.0, 330.0, 150.0, 56.0, 56.0, 56.0],
        velocity_deg: SPEED_LARGE,
        link_mass: [7.369, 13.051, 3.989, 2.1, 1.98, 0.615],
        total_mass: 33.5,
        continuous_wrist_3: false,
        sizes: sizes(0.095, 0.06, 0.1762, 0.0393, 0.075, 0.06, 0.05, 0.06, 0.045),
    },
    Physical {
        name: "ur16e",
        effort: [330.0, 330.0, 150.0, 54.0, 54.0, 54.0],
        velocity_deg: SPEED_LARGE,
        link_mass: [7.369, 10.45, 4.321, 2.18, 2.033, 0.907],
        total_mass: 33.1,
        continuous_wrist_3: false,
        sizes: sizes(0.095, 0.06, 0.176, 0.040, 0.075, 0.06, 0.05, 0.06, 0.045),
    },
    Physical {
        name: "ur20",
        effort: [738.0, 738.0, 433.0, 107.0, 107.0, 107.0],
        velocity_deg: SPEED_HEAVY,
        link_mass: [16.343, 29.632, 7.879, 3.054, 3.126, 0.926],
        total_mass: 64.0,
        continuous_wrist_3: false,
        sizes: sizes(0.1225, 0.08, 0.260, 0.043, 0.1, 0.085, 0.06, 0.08, 0.06),
    },
    Physical {
        name: "ur30",
        effort: [730.0, 730.0, 430.0, 100.0, 100.0, 100.0],
        velocity_deg: SPEED_HEAVY,
        link_mass: [16.343, 29.632, 7.879, 3.054, 3.126, 0.846],
        total_mass: 63.5,
        continuous_wrist_3: false,
        sizes: sizes(0.1225, 0.08, 0.260, 0.043, 0.1, 0.085, 0.06, 0.08, 0.06),
    },
];

const JOINTS: [&str; 6] = [
    "shoulder_pan_joint",
    "shoulder_lift_joint",
    "elbow_joint",
    "wrist_1_joint",
    "wrist_2_joint",
    "wrist_3_joint",
];
const ARM_LINKS: [&str; 6] = [
    "shoulder_link",
    "upper_arm_link",
    "forearm_link",
    "wrist_1_link",
    "wrist_2_link",
    "wrist_3_link",
];

/// The shortest decimal that reads back to `x`, spelled as the files spell numbers: `0` for
/// zero, `.0` on whole numbers, an exponent (`1.5e-05`) below 1e-4 and from 1e16 on.
fn num(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    let sci = format!("{x:e}");
    let (mantissa, exponent) = sci.split_once('e').unwrap_or((&sci, "0"));
    let exponent: i32 = exponent.parse().unwrap_or(0);
    if (-4..16).contains(&exponent) {
        let fixed = format!("{x}");
        if fixed.contains('.') {
            fixed
        } else {
            fixed + ".0"
        }
    } else {
        let sign = if exponent < 0 { '-' } else { '+' };
        format!("{mantissa}e{sign}{:02}", exponent.abs())
    }
}

/// `x` correctly rounded to `digits` decimals (the nearest `f64` to the rounded decimal).
fn round_to(x: f64, digits: usize) -> f64 {
    format!("{x:.digits$}").parse().unwrap_or(x)
}

/// A collision or inertia length rounded to the micrometre.
fn micro(x: f64) -> f64 {
    round_to(x, 6)
}

/// Axis of a cylinder in its link's frame.
#[derive(Clone, Copy, PartialEq)]
enum Axis {
    X,
    Y,
    Z,
}

impl Axis {
    /// The rpy that turns URDF's cylinder axis (z) onto this axis.
    fn rpy(self) -> [f64; 3] {
        match self {
            Axis::X => [0.0, FRAC_PI_2, 0.0],
            Axis::Y => [FRAC_PI_2, 0.0, 0.0],
            Axis::Z => [0.0; 3],
        }
    }

    fn index(self) -> usize {
        self as usize
    }
}

/// A solid cylinder: centre, axis, radius and length, lengths already rounded.
struct Cylinder {
    centre: [f64; 3],
    axis: Axis,
    radius: f64,
    length: f64,
}

/// A cylinder along `axis` spanning `[lo, hi]` on it; `across` gives the other two
/// coordinates of its axis (zero where not given).
fn cylinder(axis: Axis, across: [f64; 3], radius: f64, lo: f64, hi: f64) -> Cylinder {
    let mut centre = across;
    centre[axis.index()] = (lo + hi) / 2.0;
    Cylinder {
        centre: centre.map(micro),
        axis,
        radius: micro(radius),
        length: micro(hi - lo),
    }
}

/// The cylinders of the seven links that have geometry, in `robots/README.md`'s order.
fn collision_geometry(g: &UrGeometry, z: &Sizes) -> [Vec<Cylinder>; 7] {
    use Axis::{X, Y, Z};
    let o = [0.0; 3];
    [
        // base_link_inertia: z up from the mounting face.
        vec![cylinder(Z, o, z.base_r, 0.0, z.base_h)],
        // shoulder_link: origin on the joint-2 axis at height d1, the arm side is −y.
        vec![
            cylinder(Z, o, z.r_sh, z.base_h - g.d1, z.r_sh),
            cylinder(Y, o, z.r_sh, -(z.s - z.r_ua), 0.0),
        ],
        // upper_arm_link: x along the arm to the elbow at x = a2 (< 0), tube in the plane z = s.
        vec![
            cylinder(Z, o, z.r_sh, z.s - z.r_ua, z.s + z.r_ua),
            cylinder(X, [0.0, 0.0, z.s], z.r_ua, g.a2, 0.0),
            cylinder(Z, [g.a2, 0.0, 0.0], z.r_el, z.s - z.r_ua, z.s + z.r_ua),
        ],
        // forearm_link: tube in the plane z = e; the elbow housing bridges to the upper arm.
        vec![
            cylinder(Z, o, z.r_el, z.e - z.r_fa, z.s - z.r_ua),
            cylinder(X, [0.0, 0.0, z.e], z.r_fa, g.a3 + z.r_wr, 0.0),
        ],
        // wrist_1_link: the housing reaches back to the forearm tube.
        vec![cylinder(Z, o, z.r_wr, z.e - g.d4 - z.r_fa, 0.0)],
        // wrist_2_link: the wrist-1 axis is at z = −d5.
        vec![cylinder(Z, o, z.r_wr, -g.d5 - z.r_wr, z.r_wr)],
        // wrist_3_link: origin on the flange face; the wrist-2 axis is at z = −d6.
        vec![cylinder(Z, o, z.r_wr, -(g.d6 - z.r_wr), 0.0)],
    ]
}

/// Centre of mass and inertia about it of `mass` spread over `cylinders` by volume (uniform
/// density, overlaps counted twice). The order of every sum is part of the files' bytes.
fn inertial(mass: f64, cylinders: &[Cylinder]) -> ([f64; 3], [[f64; 3]; 3]) {
    let volumes: Vec<f64> = cylinders
        .iter()
        .map(|c| PI * c.radius * c.radius * c.length)
        .collect();
    let total = volumes.iter().fold(0.0, |acc, v| acc + v);
    let mut com = [0.0; 3];
    for (c, v) in cylinders.iter().zip(&volumes) {
        for (k, x) in com.iter_mut().enumerate() {
            *x += c.centre[k] * v / total;
        }
    }
    let mut inertia = [[0.0; 3]; 3];
    for (c, v) in cylinders.iter().zip(&volumes) {
        let m = mass * v / total;
        let (r, h) = (c.radius, c.length);
        let axial = m * r * r / 2.0;
        let transverse = m * (3.0 * r * r + h * h) / 12.0;
        let mut diag = [transverse; 3];
        diag[c.axis.index()] = axial;
        let off: [f64; 3] = std::array::from_fn(|k| c.centre[k] - com[k]);
        let off2 = off.iter().fold(0.0, |acc, o| acc + o * o);
        for (i, row) in inertia.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                let (d, o) = if i == j { (diag[i], off2) } else { (0.0, 0.0) };
                *x += d + m * (o - off[i] * off[j]);
            }
        }
    }
    (com.map(micro), inertia)
}

fn triple(v: [f64; 3]) -> String {
    format!("{} {} {}", num(v[0]), num(v[1]), num(v[2]))
}

fn link_xml(out: &mut String, name: &str, body: Option<(f64, &[Cylinder])>) {
    let Some((mass, cylinders)) = body else {
        let _ = writeln!(out, "  <link name=\"{name}\"/>");
        return;
    };
    let _ = writeln!(out, "  <link name=\"{name}\">");
    let (com, inertia) = inertial(mass, cylinders);
    let _ = writeln!(out, "    <inertial>");
    let _ = writeln!(out, "      <origin xyz=\"{}\" rpy=\"0 0 0\"/>", triple(com));
    let _ = writeln!(out, "      <mass value=\"{}\"/>", num(mass));
    let entries = [
        ("ixx", 0, 0),
        ("ixy", 0, 1),
        ("ixz", 0, 2),
        ("iyy", 1, 1),
        ("iyz", 1, 2),
        ("izz", 2, 2),
    ];
    let attrs: Vec<String> = entries
        .iter()
        .map(|&(n, i, j)| format!("{n}=\"{}\"", num(round_to(inertia[i][j], 9))))
        .collect();
    let _ = writeln!(out, "      <inertia {}/>", attrs.join(" "));
    let _ = writeln!(out, "    </inertial>");
    for tag in ["visual", "collision"] {
        for c in cylinders {
            let _ = writeln!(out, "    <{tag}>");
            let _ = writeln!(
                out,
                "      <origin xyz=\"{}\" rpy=\"{}\"/>",
                triple(c.centre),
                triple(c.axis.rpy())
            );
            let _ = writeln!(
                out,
                "      <geometry><cylinder radius=\"{}\" length=\"{}\"/></geometry>",
                num(c.radius),
                num(c.length)
            );
            if tag == "visual" {
                let _ = writeln!(out, "      <material name=\"LightGrey\"/>");
            }
            let _ = writeln!(out, "    </{tag}>");
        }
    }
    let _ = writeln!(out, "  </link>");
}

/// A joint's kind and its `<limit>` attributes (none for fixed joints).
enum Kind {
    Fixed,
    Moving { continuous: bool, limit: String },
}

fn joint_xml(
    out: &mut String,
    name: &str,
    kind: &Kind,
    parent: &str,
    child: &str,
    origin: [[f64; 3]; 2],
) {
    let type_name = match kind {
        Kind::Fixed => "fixed",
        Kind::Moving {
            continuous: true, ..
        } => "continuous",
        Kind::Moving { .. } => "revolute",
    };
    let _ = writeln!(out, "  <joint name=\"{name}\" type=\"{type_name}\">");
    let _ = writeln!(out, "    <parent link=\"{parent}\"/>");
    let _ = writeln!(out, "    <child link=\"{child}\"/>");
    let _ = writeln!(
        out,
        "    <origin xyz=\"{}\" rpy=\"{}\"/>",
        triple(origin[0]),
        triple(origin[1])
    );
    if let Kind::Moving { limit, .. } = kind {
        let _ = writeln!(out, "    <axis xyz=\"0 0 1\"/>");
        let _ = writeln!(out, "    <limit {limit}/>");
    }
    let _ = writeln!(out, "  </joint>");
}

/// The URDF of one model.
fn urdf(name: &str, g: &UrGeometry, p: &Physical) -> String {
    let geometry = collision_geometry(g, &p.sizes);
    let link_mass_sum = p.link_mass.iter().fold(0.0, |acc, m| acc + m);
    let base_mass = micro(p.total_mass - link_mass_sum);
    let mut out = String::new();
    out.push_str("<?xml version=\"1.0\"?>\n");
    let _ = writeln!(
        out,
        "<!-- {}: generated by `cargo xtask robots` from UR's published DH",
        name.to_uppercase()
    );
    out.push_str("     parameters; collision geometry is cylinders (see robots/README.md).\n");
    out.push_str("     Do not edit by hand: edit xtask/src/robots.rs and run it. -->\n");
    let _ = writeln!(out, "<robot name=\"{name}\">");
    out.push_str("  <material name=\"LightGrey\"><color rgba=\"0.7 0.7 0.7 1.0\"/></material>\n");
    link_xml(&mut out, "base_link", None);
    link_xml(
        &mut out,
        "base_link_inertia",
        Some((base_mass, &geometry[0])),
    );
    for ((link, mass), cylinders) in ARM_LINKS.iter().zip(p.link_mass).zip(&geometry[1..]) {
        link_xml(&mut out, link, Some((mass, cylinders)));
    }
    for frame in ["base", "flange", "tool0", "ft_frame"] {
        link_xml(&mut out, frame, None);
    }
    let o = [0.0; 3];
    let turn_z = [[0.0; 3], [0.0, 0.0, PI]];
    let fixed = |out: &mut String, name, parent, child, origin| {
        joint_xml(out, name, &Kind::Fixed, parent, child, origin);
    };
    fixed(
        &mut out,
        "base_link-base_link_inertia",
        "base_link",
        "base_link_inertia",
        turn_z,
    );
    let origins = [
        [[0.0, 0.0, g.d1], o],
        [o, [FRAC_PI_2, 0.0, 0.0]],
        [[g.a2, 0.0, 0.0], o],
        [[g.a3, 0.0, g.d4], o],
        [[0.0, -g.d5, 0.0], [FRAC_PI_2, 0.0, 0.0]],
        [[0.0, g.d6, 0.0], [FRAC_PI_2, PI, PI]],
    ];
    let parents = [
        "base_link_inertia",
        ARM_LINKS[0],
        ARM_LINKS[1],
        ARM_LINKS[2],
        ARM_LINKS[3],
        ARM_LINKS[4],
    ];
    for i in 0..6 {
        let effort = num(p.effort[i]);
        let velocity = num(p.velocity_deg[i] * (PI / 180.0));
        let continuous = i == 5 && p.continuous_wrist_3;
        let limit = if continuous {
            format!("effort=\"{effort}\" velocity=\"{velocity}\"")
        } else {
            // The ROS description halves the elbow's range to keep planners' space connected.
            let bound = if JOINTS[i] == "elbow_joint" {
                PI
            } else {
                2.0 * PI
            };
            format!(
                "lower=\"{}\" upper=\"{}\" effort=\"{effort}\" velocity=\"{velocity}\"",
                num(-bound),
                num(bound)
            )
        };
        let kind = Kind::Moving { continuous, limit };
        joint_xml(
            &mut out,
            JOINTS[i],
            &kind,
            parents[i],
            ARM_LINKS[i],
            origins[i],
        );
    }
    fixed(
        &mut out,
        "base_link-base_fixed_joint",
        "base_link",
        "base",
        turn_z,
    );
    fixed(
        &mut out,
        "wrist_3-flange",
        "wrist_3_link",
        "flange",
        [o, [0.0, -FRAC_PI_2, -FRAC_PI_2]],
    );
    fixed(
        &mut out,
        "flange-tool0",
        "flange",
        "tool0",
        [o, [FRAC_PI_2, 0.0, FRAC_PI_2]],
    );
    fixed(
        &mut out,
        "wrist_3_link-ft_frame",
        "wrist_3_link",
        "ft_frame",
        [o, [PI, 0.0, 0.0]],
    );
    out.push_str("</robot>\n");
    out
}

/// Every file of `robots/`: its name and its text, in `UrGeometry::MODELS` order.
pub fn files() -> Result<Vec<(String, String)>, RobotsError> {
    UrGeometry::MODELS
        .iter()
        .map(|(name, g)| {
            let p = PHYSICAL
                .iter()
                .find(|p| p.name == *name)
                .ok_or_else(|| RobotsError::NoPhysicalData((*name).to_string()))?;
            Ok((format!("{name}.urdf"), urdf(name, g, p)))
        })
        .collect()
}

/// Writes the nine files into `dir` (or, with `check`, compares them and writes nothing).
/// Returns the files written; in check mode an error names every file that differs.
pub fn run(dir: &Path, check: bool) -> Result<Vec<PathBuf>, RobotsError> {
    let mut stale = Vec::new();
    let mut written = Vec::new();
    for (name, text) in files()? {
        let path = dir.join(&name);
        if check {
            if std::fs::read(&path).ok().as_deref() != Some(text.as_bytes()) {
                stale.push(name);
            }
        } else {
            std::fs::write(&path, text).map_err(|source| ReportError::Io {
                path: path.clone(),
                source,
            })?;
            written.push(path);
        }
    }
    if stale.is_empty() {
        Ok(written)
    } else {
        Err(RobotsError::Stale(stale))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_are_spelled_as_in_the_files() {
        assert_eq!(num(0.0), "0");
        assert_eq!(num(-0.0), "0");
        assert_eq!(num(56.0), "56.0");
        assert_eq!(num(-0.09465), "-0.09465");
        assert_eq!(num(FRAC_PI_2), "1.5707963267948966");
        assert_eq!(num(-2.0 * PI), "-6.283185307179586");
        assert_eq!(num(0.0001), "0.0001");
        assert_eq!(num(1.5e-5), "1.5e-05");
        assert_eq!(num(-3e-9), "-3e-09");
        assert_eq!(num(1e16), "1e+16");
    }

    #[test]
    fn rounding_is_decimal_and_correct() {
        assert_eq!(micro(0.12345651), 0.123457);
        // 0.1234565 is stored just below the half: correct rounding goes down.
        assert_eq!(micro(0.1234565), 0.123456);
        assert_eq!(micro(-0.0000004), 0.0);
        assert_eq!(round_to(1.0000000005, 9), 1.000000001);
        // 0.1 + 0.2 is 0.30000000000000004 in binary: six decimals give back 0.3 exactly.
        assert_eq!(micro(0.1 + 0.2), 0.3);
    }

    #[test]
    fn every_model_has_physical_data_and_a_consistent_file() {
        let files = files().unwrap();
        assert_eq!(files.len(), UrGeometry::MODELS.len());
        for ((name, text), (model, g)) in files.iter().zip(UrGeometry::MODELS) {
            assert_eq!(name, &format!("{model}.urdf"));
            assert!(text.contains(&format!("<robot name=\"{model}\">")));
            // The joint origins carry the DH table's numbers verbatim.
            assert!(
                text.contains(&format!("xyz=\"0 0 {}\"", num(g.d1))),
                "{model} d1"
            );
            assert!(text.contains(&format!("xyz=\"{} 0 {}\"", num(g.a3), num(g.d4))));
            assert_eq!(text.matches("<joint ").count(), 11, "{model}");
            assert_eq!(text.matches("<link ").count(), 12, "{model}");
        }
    }

    #[test]
    fn check_mode_names_the_stale_files_and_writes_nothing() {
        let dir = std::env::temp_dir().join(format!("xtask-robots-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        run(&dir, false).unwrap();
        assert!(run(&dir, true).unwrap().is_empty());
        std::fs::write(dir.join("ur5.urdf"), "changed").unwrap();
        match run(&dir, true) {
            Err(RobotsError::Stale(names)) => assert_eq!(names, ["ur5.urdf"]),
            other => panic!("expected the stale ur5.urdf, got {other:?}"),
        }
        assert_eq!(
            std::fs::read_to_string(dir.join("ur5.urdf")).unwrap(),
            "changed"
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// The committed files are what the generator writes: `.ci/run` checks this too, the test
    /// makes `cargo test` say so as well.
    #[test]
    fn committed_robots_are_current() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots");
        run(&dir, true).unwrap();
    }
}
