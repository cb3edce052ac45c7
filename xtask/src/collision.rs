//! Section 6 of the report: self-collision of IK branches. It needs the `collide` crate's
//! model; until that crate's API is part of this build, the section says so.

/// The outcome of the self-collision section.
#[derive(Clone, Debug, PartialEq)]
pub enum Collision {
    /// This build has no collision model.
    Unavailable,
}

/// Runs the section.
pub fn run() -> Collision {
    Collision::Unavailable
}
