//! # dqk — the command-line tool
//!
//! `dqk fk`, `ik`, `check`, `info` and `path` over the built-in UR models (their URDFs are
//! embedded) or any URDF file, one-shot or as JSON Lines streams; see docs/ARCHITECTURE.md §6 for the
//! contract and `crates/dqk/README.md` for the CLI reference. The binary's `main` only calls
//! [`run`]; everything else lives here so it can be tested:
//!
//! - [`robot`]: resolving `--robot` (built-in name or URDF path) into a [`chain::Chain`];
//! - [`pose`]: numbers and poses from arguments and input lines (quaternion and UR forms);
//! - [`fk`], [`ik`]: the tasks, each answering one pose or joint vector at a time;
//! - [`check`]: the collision model (the `collide` crate) and `check` / `ik --collision-free`;
//! - [`info`]: what a chain is and which IK solver applies, and why;
//! - [`path`]: ScLERP Cartesian moves solved on one continuous branch, URScript output;
//! - [`jsonl`]: the one JSON Lines driver every `--input` mode uses;
//! - [`error`]: the error type and its exit codes.
//!
//! ```
//! let mut out = Vec::new();
//! let code = dqk::run(
//!     ["dqk", "ik", "--robot", "ur5", "--pose", "0.3,0.2,0.4,0,1,0,0", "--nearest"],
//!     &mut std::io::empty(), &mut out, &mut std::io::sink());
//! assert_eq!(code, 0);
//! let answer: serde_json::Value = serde_json::from_slice(&out).unwrap();
//! assert_eq!(answer["solutions"].as_array().unwrap().len(), 1);
//! ```

pub mod check;
mod cli;
pub mod error;
pub mod fk;
pub mod ik;
pub mod info;
pub mod jsonl;
pub mod path;
pub mod pose;
pub mod robot;

pub use cli::run;
