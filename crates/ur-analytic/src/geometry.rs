//! The six DH lengths of a Universal Robots arm and the nine built-in models.

use chain::{Chain, DhConvention, DhJoint};

use crate::UrError;

/// The kinematic lengths of a UR-type arm in UR's standard-DH convention (metres):
/// `α = (π/2, 0, 0, π/2, −π/2, 0)`, `a = (0, a2, a3, 0, 0, 0)`, `d = (d1, 0, 0, d4, d5, d6)`.
///
/// Frame 0 is the URDF link `base`, frame 6 is `tool0`. The values of the built-in models are
/// UR's published DH tables (the `default_kinematics.yaml` of the official ROS 2 description).
///
/// ```
/// use ur_analytic::UrGeometry;
/// let ur5 = UrGeometry::UR5;
/// assert_eq!(ur5.a2, -0.425);
/// assert_eq!(UrGeometry::by_name("UR5"), Some(ur5));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UrGeometry {
    /// Height of the shoulder above the base (DH `d1`).
    pub d1: f64,
    /// Upper-arm length (DH `a2`, negative on UR arms).
    pub a2: f64,
    /// Forearm length (DH `a3`, negative on UR arms).
    pub a3: f64,
    /// Shoulder-to-wrist offset along the parallel axes (DH `d4`).
    pub d4: f64,
    /// Wrist-1 to wrist-2 offset (DH `d5`).
    pub d5: f64,
    /// Wrist-2 to flange offset (DH `d6`).
    pub d6: f64,
}

const fn geometry(d1: f64, a2: f64, a3: f64, d4: f64, d5: f64, d6: f64) -> UrGeometry {
    UrGeometry {
        d1,
        a2,
        a3,
        d4,
        d5,
        d6,
    }
}

impl UrGeometry {
    /// UR3 (CB-series).
    pub const UR3: Self = geometry(0.1519, -0.24365, -0.21325, 0.11235, 0.08535, 0.0819);
    /// UR5 (CB-series).
    pub const UR5: Self = geometry(0.089159, -0.425, -0.39225, 0.10915, 0.09465, 0.0823);
    /// UR10 (CB-series).
    pub const UR10: Self = geometry(0.1273, -0.612, -0.5723, 0.163941, 0.1157, 0.0922);
    /// UR3e.
    pub const UR3E: Self = geometry(0.15185, -0.24355, -0.2132, 0.13105, 0.08535, 0.0921);
    /// UR5e.
    pub const UR5E: Self = geometry(0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996);
    /// UR10e.
    pub const UR10E: Self = geometry(0.1807, -0.6127, -0.57155, 0.17415, 0.11985, 0.11655);
    /// UR16e.
    pub const UR16E: Self = geometry(0.1807, -0.4784, -0.36, 0.17415, 0.11985, 0.11655);
    /// UR20.
    pub const UR20: Self = geometry(0.2363, -0.862, -0.7287, 0.201, 0.1593, 0.1543);
    /// UR30.
    pub const UR30: Self = geometry(0.2363, -0.637, -0.5037, 0.201, 0.1593, 0.1543);

    /// The nine built-in models by their lower-case names.
    ///
    /// ```
    /// use ur_analytic::UrGeometry;
    /// assert_eq!(UrGeometry::MODELS.len(), 9);
    /// assert!(UrGeometry::MODELS.iter().any(|(name, _)| *name == "ur16e"));
    /// ```
    pub const MODELS: [(&'static str, Self); 9] = [
        ("ur3", Self::UR3),
        ("ur5", Self::UR5),
        ("ur10", Self::UR10),
        ("ur3e", Self::UR3E),
        ("ur5e", Self::UR5E),
        ("ur10e", Self::UR10E),
        ("ur16e", Self::UR16E),
        ("ur20", Self::UR20),
        ("ur30", Self::UR30),
    ];

    /// A built-in model by name, case-insensitively (`"ur5"`, `"UR10e"`, …).
    ///
    /// ```
    /// use ur_analytic::UrGeometry;
    /// assert_eq!(UrGeometry::by_name("ur10e"), Some(UrGeometry::UR10E));
    /// assert_eq!(UrGeometry::by_name("kuka"), None);
    /// ```
    #[must_use]
    pub fn by_name(name: &str) -> Option<Self> {
        Self::MODELS
            .iter()
            .find(|(n, _)| n.eq_ignore_ascii_case(name))
            .map(|(_, g)| *g)
    }

    /// The DH lengths as `[d1, a2, a3, d4, d5, d6]`.
    ///
    /// ```
    /// use ur_analytic::UrGeometry;
    /// assert_eq!(UrGeometry::UR3.to_array()[0], 0.1519);
    /// ```
    #[must_use]
    pub const fn to_array(self) -> [f64; 6] {
        [self.d1, self.a2, self.a3, self.d4, self.d5, self.d6]
    }

    /// Checks that the closed form applies: all lengths finite, and `a2`, `a3` non-zero (the
    /// planar elbow needs two links).
    ///
    /// # Errors
    /// [`UrError::InvalidGeometry`] naming the offending length.
    ///
    /// ```
    /// use ur_analytic::UrGeometry;
    /// assert!(UrGeometry::UR5.validate().is_ok());
    /// let bad = UrGeometry { a3: 0.0, ..UrGeometry::UR5 };
    /// assert!(bad.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<(), UrError> {
        let names = ["d1", "a2", "a3", "d4", "d5", "d6"];
        for (name, value) in names.iter().zip(self.to_array()) {
            if !value.is_finite() {
                return Err(UrError::InvalidGeometry {
                    length: name,
                    value,
                    reason: "not finite",
                });
            }
        }
        for (name, value) in [("a2", self.a2), ("a3", self.a3)] {
            if value == 0.0 {
                return Err(UrError::InvalidGeometry {
                    length: name,
                    value,
                    reason: "must be non-zero",
                });
            }
        }
        Ok(())
    }

    /// The standard-DH table of this geometry, `α = (π/2, 0, 0, π/2, −π/2, 0)`, joint limits
    /// ±2π (frame 0 = `base`, frame 6 = `tool0`).
    ///
    /// ```
    /// let rows = ur_analytic::UrGeometry::UR5.dh_joints();
    /// assert_eq!((rows[1].a, rows[3].d), (-0.425, 0.10915));
    /// ```
    #[must_use]
    pub fn dh_joints(&self) -> [DhJoint; 6] {
        let h = core::f64::consts::FRAC_PI_2;
        let tau = core::f64::consts::TAU;
        [
            DhJoint::revolute(self.d1, 0.0, h, 0.0),
            DhJoint::revolute(0.0, self.a2, 0.0, 0.0),
            DhJoint::revolute(0.0, self.a3, 0.0, 0.0),
            DhJoint::revolute(self.d4, 0.0, h, 0.0),
            DhJoint::revolute(self.d5, 0.0, -h, 0.0),
            DhJoint::revolute(self.d6, 0.0, 0.0, 0.0),
        ]
        .map(|j| j.with_limits(-tau, tau))
    }

    /// The chain of [`UrGeometry::dh_joints`] (DH frames; `link_0` … `link_6`).
    ///
    /// # Errors
    /// A [`UrError::Chain`] when a length is not finite.
    ///
    /// ```
    /// let arm = ur_analytic::UrGeometry::UR10.to_chain().unwrap();
    /// assert_eq!(arm.dof(), 6);
    /// ```
    pub fn to_chain(&self) -> Result<Chain, UrError> {
        Ok(Chain::from_dh(DhConvention::Standard, &self.dh_joints())?)
    }

    /// The joints with the elbow at `theta3` and the shoulder turned so that the planar arm
    /// points where it pointed before (same direction from the shoulder to the wrist-1
    /// centre), θ2 + θ3 + θ4 and every other joint unchanged. DH angles in, DH angles out.
    ///
    /// ```
    /// use ur_analytic::{UrGeometry, UrSolver};
    /// let g = UrGeometry::UR5;
    /// let q = [0.3, -1.0, 0.8, -0.5, 1.1, 0.2];
    /// // With θ3 → −θ3 it is the other elbow solution for the same wrist-1 centre.
    /// let m = g.with_elbow(&q, -0.8);
    /// let solver = UrSolver::new(g).unwrap();
    /// assert!(solver.fk(&q).distance(solver.fk(&m)).within(1e-12, 1e-12));
    /// ```
    #[must_use]
    pub fn with_elbow(&self, q: &[f64; 6], theta3: f64) -> [f64; 6] {
        use dq_core::SinCos;
        use dq_core::fast::{atan2, sin_cos};
        let SinCos { sin: s2, cos: c2 } = sin_cos(q[1]);
        let SinCos { sin: s23, cos: c23 } = sin_cos(q[1] + q[2]);
        let (x, y) = (self.a2 * c2 + self.a3 * c23, self.a2 * s2 + self.a3 * s23);
        let SinCos { sin: s3, cos: c3 } = sin_cos(theta3);
        let theta2 = atan2(y, x) - atan2(self.a3 * s3, self.a2 + self.a3 * c3);
        let theta4 = q[1] + q[2] + q[3] - theta2 - theta3;
        [q[0], theta2, theta3, theta4, q[4], q[5]].map(crate::wrap_angle)
    }
}
