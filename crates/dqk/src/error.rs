//! The error type of the CLI and the exit codes it maps to.

/// What stopped a `dqk` command, and so which exit code it ends with.
///
/// Errors on single input lines of `--input` never become a `CliError`: they are answered
/// as `{"error":"..."}` on their own output line, and the run ends with exit code 1.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// The command line asks for something that cannot be done as written (a value that
    /// does not parse, an unknown robot or link, a joint count that does not fit the arm, a
    /// robot the solver cannot handle). Exit code 2.
    #[error("{0}")]
    Usage(String),
    /// A one-shot computation failed although its arguments were well-formed. Exit code 1.
    #[error("{0}")]
    Failed(String),
    /// Reading input or writing output failed. Exit code 1.
    #[error("{what}: {source}")]
    Io {
        /// What was being read or written.
        what: String,
        /// The operating system's error.
        source: std::io::Error,
    },
}

impl CliError {
    /// The process exit code: 2 for [`CliError::Usage`], 1 otherwise.
    #[must_use]
    pub fn exit_code(&self) -> u8 {
        match self {
            CliError::Usage(_) => 2,
            CliError::Failed(_) | CliError::Io { .. } => 1,
        }
    }

    /// Wraps an error of writing standard output.
    pub(crate) fn stdout(source: std::io::Error) -> Self {
        CliError::Io {
            what: "cannot write standard output".to_owned(),
            source,
        }
    }
}
