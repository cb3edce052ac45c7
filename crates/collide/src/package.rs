//! Resolution of mesh URIs: `package://NAME/...`, `file://...`, absolute and relative paths.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::CollideError;

/// Where ROS packages live: a map from package name to its directory, filled from
/// `--package NAME=DIR` arguments ([`PackageMap::insert_spec`]) and from
/// `ROS_PACKAGE_PATH` ([`PackageMap::add_search_path`]: every directory on the path whose
/// last component is the package name, or that contains it as a subdirectory).
///
/// ```
/// use collide::PackageMap;
/// let mut packages = PackageMap::new();
/// packages.insert_spec("ur_description=/opt/ur").unwrap();
/// let path = packages.resolve("package://ur_description/meshes/base.stl", None).unwrap();
/// assert_eq!(path, std::path::Path::new("/opt/ur/meshes/base.stl"));
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PackageMap {
    explicit: BTreeMap<String, PathBuf>,
    search_path: Vec<PathBuf>,
}

impl PackageMap {
    /// An empty map: only absolute, `file://` and relative paths resolve.
    ///
    /// ```
    /// assert!(collide::PackageMap::new().resolve("package://a/b.stl", None).is_err());
    /// ```
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// A map that searches the directories of the `ROS_PACKAGE_PATH` environment variable
    /// (if set).
    ///
    /// ```
    /// let packages = collide::PackageMap::from_env();
    /// assert!(packages.resolve("/abs/mesh.stl", None).is_ok());
    /// ```
    #[must_use]
    pub fn from_env() -> Self {
        let mut map = Self::new();
        if let Some(path) = std::env::var_os("ROS_PACKAGE_PATH") {
            map.add_search_path(&path.to_string_lossy());
        }
        map
    }

    /// Maps package `name` to directory `dir` (explicit entries win over the search path).
    ///
    /// ```
    /// let mut packages = collide::PackageMap::new();
    /// packages.insert("robot", "/data/robot");
    /// assert!(packages.resolve("package://robot/m.obj", None).is_ok());
    /// ```
    pub fn insert(&mut self, name: impl Into<String>, dir: impl Into<PathBuf>) {
        self.explicit.insert(name.into(), dir.into());
    }

    /// Adds a `NAME=DIR` mapping, as the CLI's `--package` takes it.
    ///
    /// # Errors
    /// [`CollideError::BadPackageSpec`] without `=` or with an empty side.
    ///
    /// ```
    /// let mut packages = collide::PackageMap::new();
    /// assert!(packages.insert_spec("a=/x").is_ok());
    /// assert!(packages.insert_spec("no-equals").is_err());
    /// ```
    pub fn insert_spec(&mut self, spec: &str) -> Result<(), CollideError> {
        match spec.split_once('=') {
            Some((name, dir)) if !name.is_empty() && !dir.is_empty() => {
                self.insert(name, dir);
                Ok(())
            }
            _ => Err(CollideError::BadPackageSpec {
                spec: spec.to_owned(),
            }),
        }
    }

    /// Adds the directories of a `ROS_PACKAGE_PATH`-style list (`:`-separated; `;` on
    /// Windows) to search.
    ///
    /// ```
    /// let mut packages = collide::PackageMap::new();
    /// packages.add_search_path("/opt/ros/share:/home/me/ws/src");
    /// ```
    pub fn add_search_path(&mut self, list: &str) {
        let sep = if cfg!(windows) { ';' } else { ':' };
        self.search_path
            .extend(list.split(sep).filter(|s| !s.is_empty()).map(PathBuf::from));
    }

    fn package_dir(&self, name: &str) -> Option<PathBuf> {
        if let Some(dir) = self.explicit.get(name) {
            return Some(dir.clone());
        }
        self.search_path.iter().find_map(|root| {
            if root.file_name().is_some_and(|n| n == name) && root.is_dir() {
                Some(root.clone())
            } else {
                let inside = root.join(name);
                inside.is_dir().then_some(inside)
            }
        })
    }

    /// The file a mesh URI names: `package://NAME/REST` through the map, `file://PATH`,
    /// an absolute path, or a path relative to `urdf_dir` (the URDF's folder; the current
    /// directory when `None`). The file need not exist.
    ///
    /// # Errors
    /// [`CollideError::UnknownPackage`] for a package not in the map,
    /// [`CollideError::BadUri`] for an empty URI, an empty package name or path, or an
    /// unsupported scheme (`http://`, …).
    ///
    /// ```
    /// use collide::{CollideError, PackageMap};
    /// let p = PackageMap::new();
    /// assert_eq!(p.resolve("m.stl", Some("/robots".as_ref())).unwrap(), std::path::Path::new("/robots/m.stl"));
    /// assert!(matches!(p.resolve("package:///m.stl", None), Err(CollideError::BadUri { .. })));
    /// assert!(matches!(p.resolve("http://x/m.stl", None), Err(CollideError::BadUri { .. })));
    /// ```
    pub fn resolve(&self, uri: &str, urdf_dir: Option<&Path>) -> Result<PathBuf, CollideError> {
        let bad = |message: &str| CollideError::BadUri {
            uri: uri.to_owned(),
            message: message.to_owned(),
        };
        if uri.trim().is_empty() {
            return Err(bad("empty mesh filename"));
        }
        if let Some(rest) = uri.strip_prefix("package://") {
            let (name, path) = rest.split_once('/').unwrap_or((rest, ""));
            if name.is_empty() {
                return Err(bad("no package name after `package://`"));
            }
            if path.is_empty() {
                return Err(bad("no file path after the package name"));
            }
            let dir = self
                .package_dir(name)
                .ok_or_else(|| CollideError::UnknownPackage {
                    uri: uri.to_owned(),
                    package: name.to_owned(),
                })?;
            return Ok(dir.join(path));
        }
        if let Some(path) = uri.strip_prefix("file://") {
            if path.is_empty() {
                return Err(bad("no path after `file://`"));
            }
            return Ok(PathBuf::from(path));
        }
        if let Some((scheme, _)) = uri.split_once("://") {
            return Err(bad(&format!(
                "unsupported URI scheme `{scheme}://` (use package://, file:// or a path)"
            )));
        }
        let path = Path::new(uri);
        Ok(match urdf_dir {
            Some(dir) if path.is_relative() => dir.join(path),
            _ => path.to_owned(),
        })
    }
}
