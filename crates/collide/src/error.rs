//! The error type of collision-model construction and queries.

use std::path::PathBuf;

/// What went wrong while building a [`CollisionModel`](crate::CollisionModel), reading an
/// SRDF or a mesh, or querying a configuration. Every variant names the offending link,
/// file, URI or value.
///
/// ```
/// use collide::{CollideError, PackageMap};
/// let err = PackageMap::new().resolve("package://nowhere/a.stl", None).unwrap_err();
/// assert!(matches!(err, CollideError::UnknownPackage { .. }));
/// assert!(err.to_string().contains("nowhere"));
/// ```
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CollideError {
    /// The kinematic chain rejected a query or the URDF (wrong joint count, bad URDF).
    #[error(transparent)]
    Chain(#[from] chain::ChainError),
    /// A URDF file could not be read.
    #[error("cannot read URDF file {path}: {message}")]
    UrdfFile {
        /// The path that was given.
        path: PathBuf,
        /// The operating system's message.
        message: String,
    },
    /// The URDF text is not a valid URDF document.
    #[error("malformed URDF: {message}")]
    Urdf {
        /// The parser's message.
        message: String,
    },
    /// A `<collision>` element's numbers are unusable (negative or non-finite size).
    #[error("link `{link}`, collision element {index}: {message}")]
    BadGeometry {
        /// The link the element belongs to (or the obstacle / attached object's name).
        link: String,
        /// Position of the element among the link's `<collision>` elements.
        index: usize,
        /// What is wrong.
        message: String,
    },
    /// A mesh file named by a link's collision element does not exist or cannot be read.
    #[error("link `{link}`: cannot read mesh file {path}: {message}")]
    MeshFile {
        /// The link whose collision element names the mesh.
        link: String,
        /// The resolved path.
        path: PathBuf,
        /// The operating system's message.
        message: String,
    },
    /// A mesh file was read but is not a valid mesh of a supported format.
    #[error("link `{link}`: mesh {path}: {message}")]
    MeshFormat {
        /// The link whose collision element names the mesh.
        link: String,
        /// The resolved path.
        path: PathBuf,
        /// What is wrong, with the line or byte offset where known.
        message: String,
    },
    /// A mesh URI could not be resolved to a file.
    #[error("bad mesh URI `{uri}`: {message}")]
    BadUri {
        /// The URI as written in the URDF.
        uri: String,
        /// What is wrong with it.
        message: String,
    },
    /// A `package://NAME/...` URI names a package the package map does not know.
    #[error(
        "mesh URI `{uri}` names package `{package}`, which is not in the package map (pass --package {package}=DIR or set ROS_PACKAGE_PATH)"
    )]
    UnknownPackage {
        /// The URI as written.
        uri: String,
        /// The package name.
        package: String,
    },
    /// A `--package NAME=DIR` argument is malformed.
    #[error("bad package mapping `{spec}`: expected NAME=DIR")]
    BadPackageSpec {
        /// The text that was given.
        spec: String,
    },
    /// An SRDF file could not be read.
    #[error("cannot read SRDF file {path}: {message}")]
    SrdfFile {
        /// The path that was given.
        path: PathBuf,
        /// The operating system's message.
        message: String,
    },
    /// The SRDF text is not well-formed or a `<disable_collisions>` element lacks an attribute.
    #[error("malformed SRDF at byte {position}: {message}")]
    Srdf {
        /// Byte offset in the SRDF text.
        position: u64,
        /// What is wrong.
        message: String,
    },
    /// A link or object name (in an SRDF or an API call) is not part of the model.
    #[error("unknown link or object `{name}` ({context})")]
    UnknownObject {
        /// The name that was given.
        name: String,
        /// Where it was given.
        context: String,
    },
    /// An obstacle or attached object would reuse a name already in the model.
    #[error("an object called `{name}` already exists in the collision model")]
    DuplicateName {
        /// The name.
        name: String,
    },
    /// A numeric argument is out of range (negative padding, NaN joint value, …).
    #[error("invalid {what}: {value}")]
    InvalidValue {
        /// What the value is.
        what: &'static str,
        /// The value given.
        value: f64,
    },
}
