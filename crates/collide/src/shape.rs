//! Collision geometry: the public [`Geometry`] description and the parry shapes built
//! from it.

use parry3d_f64::bounding_volume::Aabb;
use parry3d_f64::math::{Pose, Vector};
use parry3d_f64::shape::{SharedShape, TriMeshFlags};

use crate::convert::{vector, y_to_z};
use crate::{GeometryError, MeshMode, TriangleMesh};

/// A solid shape in its own frame, with the URDF's conventions (cylinders and capsules
/// along z, boxes centred on the origin).
///
/// ```
/// use collide::Geometry;
/// let table = Geometry::HalfSpace { normal: [0.0, 0.0, 1.0] };
/// let tool = Geometry::Cylinder { radius: 0.03, length: 0.15 };
/// assert!(tool.validate().is_ok());
/// assert!(Geometry::Sphere { radius: -1.0 }.validate().is_err());
/// # let _ = table;
/// ```
#[derive(Clone, Debug, PartialEq)]
pub enum Geometry {
    /// A box with edge lengths `size`, centred on the origin.
    Box {
        /// Edge lengths along x, y, z.
        size: [f64; 3],
    },
    /// A solid cylinder along z, centred on the origin.
    Cylinder {
        /// Radius.
        radius: f64,
        /// Length along z.
        length: f64,
    },
    /// A capsule along z: a cylinder of `length` with hemispherical caps of `radius`.
    Capsule {
        /// Radius.
        radius: f64,
        /// Length of the cylindrical part.
        length: f64,
    },
    /// A ball centred on the origin.
    Sphere {
        /// Radius.
        radius: f64,
    },
    /// Everything behind the plane through the origin with outward unit `normal` (a table
    /// top at z = 0 is the normal `[0, 0, 1]`). Only for static obstacles.
    HalfSpace {
        /// Outward normal (normalised on use).
        normal: [f64; 3],
    },
    /// A triangle mesh: a solid if closed (exact mode), its convex hull in hull mode.
    Mesh(TriangleMesh),
}

impl Geometry {
    /// Checks that sizes are finite and positive (zero allowed for lengths) and that a
    /// half-space normal is not zero.
    ///
    /// # Errors
    /// A [`GeometryError`] saying which number is wrong.
    ///
    /// ```
    /// assert!(collide::Geometry::Box { size: [1.0, f64::NAN, 1.0] }.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<(), GeometryError> {
        let positive = |what: &'static str, value: f64| {
            if value.is_finite() && value > 0.0 {
                Ok(())
            } else {
                Err(GeometryError::NotPositive { what, value })
            }
        };
        let non_negative = |what: &'static str, value: f64| {
            if value.is_finite() && value >= 0.0 {
                Ok(())
            } else {
                Err(GeometryError::Negative { what, value })
            }
        };
        match self {
            Self::Box { size } => size.iter().try_for_each(|&s| non_negative("box size", s)),
            Self::Cylinder { radius, length } => {
                positive("cylinder radius", *radius)?;
                non_negative("cylinder length", *length)
            }
            Self::Capsule { radius, length } => {
                positive("capsule radius", *radius)?;
                non_negative("capsule length", *length)
            }
            Self::Sphere { radius } => positive("sphere radius", *radius),
            Self::HalfSpace { normal } => {
                let n =
                    (normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]).sqrt();
                if n.is_finite() && n > 1e-12 {
                    Ok(())
                } else {
                    Err(GeometryError::BadNormal { normal: *normal })
                }
            }
            Self::Mesh(m) => {
                if m.triangles.is_empty() {
                    return Err(GeometryError::EmptyMesh);
                }
                let vertices = m.vertices.len();
                for (triangle, t) in m.triangles.iter().enumerate() {
                    if let Some(&vertex) = t.iter().find(|&&i| i as usize >= vertices) {
                        return Err(GeometryError::VertexOutOfRange {
                            triangle,
                            vertex,
                            vertices,
                        });
                    }
                }
                if let Some(vertex) = m
                    .vertices
                    .iter()
                    .position(|v| !v.iter().all(|c| c.is_finite()))
                {
                    return Err(GeometryError::NonFiniteVertex { vertex });
                }
                Ok(())
            }
        }
    }
}

/// One parry shape placed in a frame of the model.
#[derive(Clone)]
pub(crate) struct Part {
    /// Index into the chain's links (`None`: the world frame).
    pub(crate) frame: Option<usize>,
    /// Frame → shape.
    pub(crate) local: Pose,
    pub(crate) shape: SharedShape,
    /// A closed triangle mesh treated as a solid: containment must be tested.
    pub(crate) solid_mesh: bool,
    /// A point of the shape (in shape coordinates) used for containment tests.
    pub(crate) probe: Vector,
    /// Unbounded (half-space): no bounding box.
    pub(crate) unbounded: bool,
    pub(crate) local_aabb: Aabb,
}

impl Part {
    /// Builds the parry shape of a validated geometry; `local` is frame → geometry.
    pub(crate) fn new(
        frame: Option<usize>,
        local: Pose,
        geometry: &Geometry,
        mode: MeshMode,
    ) -> Result<Self, GeometryError> {
        geometry.validate()?;
        let mut local = local;
        let mut solid_mesh = false;
        let mut probe = Vector::ZERO;
        let mut unbounded = false;
        let shape = match geometry {
            Geometry::Box { size } => {
                SharedShape::cuboid(size[0] / 2.0, size[1] / 2.0, size[2] / 2.0)
            }
            Geometry::Cylinder { radius, length } => {
                local *= y_to_z();
                SharedShape::cylinder(length / 2.0, *radius)
            }
            Geometry::Capsule { radius, length } => SharedShape::capsule_z(length / 2.0, *radius),
            Geometry::Sphere { radius } => SharedShape::ball(*radius),
            Geometry::HalfSpace { normal } => {
                unbounded = true;
                SharedShape::halfspace(vector(*normal).normalize())
            }
            Geometry::Mesh(mesh) => {
                let points: Vec<Vector> = mesh.vertices.iter().map(|&p| vector(p)).collect();
                probe = points.first().copied().unwrap_or(Vector::ZERO);
                let hull = match mode {
                    MeshMode::Hull => SharedShape::convex_hull(&points),
                    MeshMode::Exact => None,
                };
                match hull {
                    Some(h) => h,
                    None => {
                        // Exact mode, or a flat mesh without a hull: the triangles themselves.
                        let closed = mesh.is_closed();
                        let mut triangles = mesh.triangles.clone();
                        if closed && mesh.signed_volume_6() < 0.0 {
                            for t in &mut triangles {
                                t.swap(1, 2);
                            }
                        }
                        solid_mesh = closed;
                        let flags = if closed {
                            TriMeshFlags::ORIENTED
                        } else {
                            TriMeshFlags::empty()
                        };
                        SharedShape::trimesh_with_flags(points, triangles, flags).map_err(|e| {
                            GeometryError::Trimesh {
                                message: e.to_string(),
                            }
                        })?
                    }
                }
            }
        };
        let local_aabb = shape.compute_local_aabb();
        Ok(Self {
            frame,
            local,
            shape,
            solid_mesh,
            probe,
            unbounded,
            local_aabb,
        })
    }
}
