//! Random URDF robots for property tests: joint specifications, their URDF text, and
//! strategies for arbitrary and for axis-aligned robots.

use proptest::prelude::*;

/// One URDF joint as the test generates it.
#[derive(Clone, Debug)]
pub struct Spec {
    pub kind: &'static str,
    pub xyz: [f64; 3],
    pub rpy: [f64; 3],
    pub axis: [f64; 3],
}

pub fn urdf_of(specs: &[Spec]) -> String {
    let mut s = String::from("<robot name=\"random\">\n<link name=\"l0\"/>\n");
    for (i, j) in specs.iter().enumerate() {
        let limit = match j.kind {
            "revolute" => r#"<limit lower="-3" upper="3" effort="1" velocity="1"/>"#,
            "prismatic" => r#"<limit lower="-0.5" upper="0.5" effort="1" velocity="1"/>"#,
            _ => "",
        };
        s += &format!(
            "<link name=\"l{c}\"/>\n<joint name=\"j{c}\" type=\"{k}\"><parent link=\"l{i}\"/><child link=\"l{c}\"/>\
             <origin xyz=\"{:?} {:?} {:?}\" rpy=\"{:?} {:?} {:?}\"/><axis xyz=\"{:?} {:?} {:?}\"/>{limit}</joint>\n",
            j.xyz[0],
            j.xyz[1],
            j.xyz[2],
            j.rpy[0],
            j.rpy[1],
            j.rpy[2],
            j.axis[0],
            j.axis[1],
            j.axis[2],
            c = i + 1,
            k = j.kind,
        );
    }
    s + "</robot>\n"
}

pub fn coordinate_or_general_axis() -> impl Strategy<Value = [f64; 3]> {
    prop_oneof![
        Just([1.0, 0.0, 0.0]),
        Just([0.0, -1.0, 0.0]),
        Just([0.0, 0.0, 1.0]),
        Just([0.0, 0.0, -2.5]),
        prop::array::uniform3(-1.0..1.0f64).prop_filter("non-zero", |a| a
            .iter()
            .map(|c| c * c)
            .sum::<f64>()
            > 0.01),
    ]
}

pub fn angle_triple() -> impl Strategy<Value = [f64; 3]> {
    let a = -3.2..3.2f64;
    prop_oneof![
        Just([0.0; 3]),
        a.clone().prop_map(|r| [r, 0.0, 0.0]),
        a.clone().prop_map(|p| [0.0, p, 0.0]),
        a.clone().prop_map(|y| [0.0, 0.0, y]),
        Just([
            std::f64::consts::FRAC_PI_2,
            std::f64::consts::PI,
            std::f64::consts::PI
        ]),
        // Quarter turns about each axis, both senses (the column-swap / no-multiply products).
        (0usize..3, prop_oneof![Just(1.0), Just(-1.0)]).prop_map(|(axis, sign)| {
            let mut rpy = [0.0; 3];
            rpy[axis] = sign * std::f64::consts::FRAC_PI_2;
            rpy
        }),
        prop::array::uniform3(a),
    ]
}

pub fn spec() -> impl Strategy<Value = Spec> {
    let kind = prop_oneof![
        Just("revolute"),
        Just("continuous"),
        Just("prismatic"),
        Just("fixed")
    ];
    let xyz = prop_oneof![Just([0.0; 3]), prop::array::uniform3(-1.0..1.0f64)];
    (kind, xyz, angle_triple(), coordinate_or_general_axis()).prop_map(|(kind, xyz, rpy, axis)| {
        Spec {
            kind,
            xyz,
            rpy,
            axis,
        }
    })
}

/// An origin rotation made of quarter turns (the octahedral rotations a DH table or a UR
/// URDF writes), mostly, and now and then any rotation about one axis.
pub fn quarter_turn_triple() -> impl Strategy<Value = [f64; 3]> {
    let quarter = (-2i32..=2).prop_map(|k| f64::from(k) * std::f64::consts::FRAC_PI_2);
    prop_oneof![
        4 => prop::array::uniform3(quarter),
        1 => (0usize..3, -3.2..3.2f64).prop_map(|(axis, angle)| {
            let mut rpy = [0.0; 3];
            rpy[axis] = angle;
            rpy
        }),
    ]
}

pub fn axis_aligned_spec() -> impl Strategy<Value = Spec> {
    let kind = prop_oneof![6 => Just("revolute"), 2 => Just("continuous"), 1 => Just("fixed")];
    let length = -0.8..0.8f64;
    let xyz = prop_oneof![
        Just([0.0; 3]),
        (0usize..3, length.clone()).prop_map(|(axis, l)| {
            let mut v = [0.0; 3];
            v[axis] = l;
            v
        }),
        prop::array::uniform3(length),
    ];
    let axis = prop_oneof![
        Just([1.0, 0.0, 0.0]),
        Just([-1.0, 0.0, 0.0]),
        Just([0.0, 1.0, 0.0]),
        Just([0.0, -1.0, 0.0]),
        Just([0.0, 0.0, 1.0]),
        Just([0.0, 0.0, -2.5]),
    ];
    (kind, xyz, quarter_turn_triple(), axis).prop_map(|(kind, xyz, rpy, axis)| Spec {
        kind,
        xyz,
        rpy,
        axis,
    })
}
