//! Resolving the `--robot` argument: a built-in UR model (its URDF embedded in the binary)
//! or the path of any URDF file, with optional `--base` / `--tip` links.

use chain::Chain;

use crate::error::CliError;

/// The built-in robots: name and URDF text (the files of `robots/`, embedded at build time).
pub const BUILT_IN: [(&str, &str); 9] = [
    ("ur3", include_str!("../robots/ur3.urdf")),
    ("ur3e", include_str!("../robots/ur3e.urdf")),
    ("ur5", include_str!("../robots/ur5.urdf")),
    ("ur5e", include_str!("../robots/ur5e.urdf")),
    ("ur10", include_str!("../robots/ur10.urdf")),
    ("ur10e", include_str!("../robots/ur10e.urdf")),
    ("ur16e", include_str!("../robots/ur16e.urdf")),
    ("ur20", include_str!("../robots/ur20.urdf")),
    ("ur30", include_str!("../robots/ur30.urdf")),
];

/// The built-in names separated by spaces, for messages and help.
///
/// ```
/// assert!(dqk::robot::built_in_names().starts_with("ur3 ur3e ur5"));
/// ```
#[must_use]
pub fn built_in_names() -> String {
    BUILT_IN.map(|(name, _)| name).join(" ")
}

/// Builds the chain `ROBOT` names: a built-in name (exact, lower case) first, else a URDF
/// file path. Without `base`/`tip` the chain runs `base` → `tool0` when the robot has those
/// links, else root → only leaf (the rule of [`Chain::from_urdf_str`]).
///
/// # Errors
/// [`CliError::Usage`] (exit 2) when the name is neither built in nor an existing file
/// (the message lists the built-ins), when the file is not a usable URDF, or when a link
/// does not exist.
///
/// ```
/// let arm = dqk::robot::load("ur5", None, None).unwrap();
/// assert_eq!((arm.base_link(), arm.tip_link(), arm.dof()), ("base", "tool0", 6));
/// let err = dqk::robot::load("ur7", None, None).unwrap_err();
/// assert!(err.to_string().contains("ur3 ur3e ur5"));
/// ```
pub fn load(robot: &str, base: Option<&str>, tip: Option<&str>) -> Result<Chain, CliError> {
    let built_in = BUILT_IN.iter().find(|(name, _)| *name == robot);
    let built = match built_in {
        Some((_, urdf)) => Chain::from_urdf_str(urdf, base, tip),
        None => {
            let path = std::path::Path::new(robot);
            if !path.is_file() {
                return Err(CliError::Usage(format!(
                    "--robot: unknown robot `{robot}`: expected a built-in name ({}) or the path of a URDF file",
                    built_in_names()
                )));
            }
            Chain::from_urdf_file(path, base, tip)
        }
    };
    built.map_err(|e| CliError::Usage(format!("--robot {robot}: {e}")))
}

/// The URDF text of `ROBOT` and the folder relative mesh paths start from (none for the
/// built-ins, whose collision geometry is primitives).
///
/// # Errors
/// [`CliError::Usage`] as [`load`] for unknown names, or when the file cannot be read.
///
/// ```
/// let (urdf, folder) = dqk::robot::urdf_source("ur5").unwrap();
/// assert!(urdf.contains("<robot") && folder.is_none());
/// ```
pub fn urdf_source(robot: &str) -> Result<(String, Option<std::path::PathBuf>), CliError> {
    if let Some((_, urdf)) = BUILT_IN.iter().find(|(name, _)| *name == robot) {
        return Ok(((*urdf).to_owned(), None));
    }
    let path = std::path::Path::new(robot);
    let text = std::fs::read_to_string(path).map_err(|e| {
        CliError::Usage(format!(
            "--robot: cannot read `{robot}` ({e}): expected a built-in name ({}) or the path of a URDF file",
            built_in_names()
        ))
    })?;
    Ok((text, path.parent().map(std::path::Path::to_path_buf)))
}
