//! # collide — self-collision and obstacle checks of kinematic chains
//!
//! Of the up to 8 (or, with all turns, dozens of) IK solutions of a pose, many put the arm
//! through itself or through the table. This crate says which, fast enough to filter every
//! branch of every pose a planner asks about.
//!
//! - [`CollisionModel`]: built from a [`chain::Chain`] and its URDF `<collision>` elements
//!   (box, cylinder, sphere, capsule, STL/OBJ meshes through a [`PackageMap`]), in
//!   [`MeshMode::Exact`] (meshes as solids) or [`MeshMode::Hull`] (convex hulls:
//!   conservative and faster);
//! - an [`AllowedCollisionMatrix`]: adjacent links skipped by default, SRDF
//!   `<disable_collisions>` read and written, and a sampling generator
//!   ([`CollisionModel::generate_acm`]);
//! - queries with a reusable [`Scratch`] (no allocation per query): [`CollisionModel::collides`]
//!   (early-out), [`CollisionModel::colliding_pairs`], [`CollisionModel::distance`],
//!   [`CollisionModel::check`]; a padding; bounding-box broad phase;
//! - an environment: [`CollisionModel::add_obstacle`] and [`CollisionModel::attach`];
//! - filtering of IK branches: [`CollisionModel::filter`],
//!   [`CollisionModel::free_solutions`], and [`CollisionModel::verdict_batch`] (rayon).
//!
//! ```
//! use collide::{CollisionModel, Geometry, MeshMode, PackageMap};
//! use dq_core::UnitDualQuaternion;
//! let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../robots/ur5.urdf");
//! let chain = chain::Chain::from_urdf_file(path, Some("base"), Some("tool0")).unwrap();
//! let mut model = CollisionModel::from_urdf_file(path, &chain, &PackageMap::new(), MeshMode::Exact).unwrap();
//! model.add_obstacle("table", Geometry::HalfSpace { normal: [0.0, 0.0, 1.0] }, UnitDualQuaternion::IDENTITY).unwrap();
//! let mut scratch = model.scratch();
//! let home = [0.0, -std::f64::consts::FRAC_PI_2, 0.0, -std::f64::consts::FRAC_PI_2, 0.0, 0.0];
//! assert!(model.collides(&home, &mut scratch).unwrap().is_none());
//! // Shoulder lifted the wrong way: the arm goes through the table.
//! let pair = model.collides(&[0.0, 0.5, 0.0, 0.0, 0.0, 0.0], &mut scratch).unwrap().unwrap();
//! assert_eq!(model.object_name(pair.second), "table");
//! ```

mod acm;
mod convert;
mod error;
mod filter;
mod generate;
mod mesh;
mod model;
mod package;
mod query;
mod shape;

pub use acm::{AllowedCollisionMatrix, DisableReason};
pub use error::{CollideError, MeshError, MeshPlace};
pub use filter::Verdict;
pub use generate::AcmReport;
pub use mesh::TriangleMesh;
pub use model::{CollisionModel, MeshMode, ObjectId, ObjectKind, ObjectPair};
pub use package::PackageMap;
pub use query::{CheckResult, DistanceReport, Scratch};
pub use shape::Geometry;
