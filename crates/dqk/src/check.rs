//! `dqk check`: the per-configuration collision check of a robot's model, one-shot or per
//! JSON line.

use std::io::Write;
use std::sync::Arc;

use collide::{CollisionModel, MeshMode, ObjectPair, Scratch};

use crate::fk::{write_columns, write_titles};
use crate::jsonl::LineTask;
use crate::pose::JointsLine;

/// The names of a pair, as the JSON `["a","b"]` they are printed as.
pub(crate) fn pair_names(model: &CollisionModel, pair: ObjectPair) -> [&str; 2] {
    let (a, b) = model.pair_names(pair);
    [a, b]
}

/// The collision check task: the model (shared between parallel workers), a scratch of
/// its own, and the last answer.
#[derive(Clone)]
pub struct CheckTask {
    model: Arc<CollisionModel>,
    scratch: Scratch,
    pairs: Vec<[String; 2]>,
    min_distance: f64,
    closest: Option<[String; 2]>,
}

impl CheckTask {
    /// A task checking configurations against `model`.
    #[must_use]
    pub fn new(model: Arc<CollisionModel>) -> Self {
        let scratch = model.scratch();
        Self {
            model,
            scratch,
            pairs: Vec::new(),
            min_distance: f64::INFINITY,
            closest: None,
        }
    }

    /// Checks one configuration: every colliding pair, the minimum distance, the closest
    /// pair.
    ///
    /// # Errors
    /// A message when the joint count is wrong or a value is not finite.
    pub fn check(&mut self, joints: &[f64]) -> Result<(), String> {
        crate::pose::expect_len(joints, self.model.chain().dof(), "joints")?;
        if let Some(i) = joints.iter().position(|v| !v.is_finite()) {
            return Err(format!("joints: value {} is not finite", i + 1));
        }
        let model = Arc::clone(&self.model);
        let result = model
            .check(joints, &mut self.scratch)
            .map_err(|e| e.to_string())?;
        let name = |p: ObjectPair| pair_names(&model, p).map(str::to_owned);
        self.pairs.clear();
        self.pairs.extend(result.pairs.iter().map(|&p| name(p)));
        self.min_distance = result.min_distance;
        self.closest = result.closest.map(name);
        Ok(())
    }

    /// Whether the last configuration collides.
    #[must_use]
    pub fn collides(&self) -> bool {
        !self.pairs.is_empty()
    }
}

/// The answer object of `check`.
#[derive(serde::Serialize)]
struct CheckJson<'a> {
    collides: bool,
    pairs: &'a [[String; 2]],
    /// `null` when no pair is tested (infinite).
    min_distance: Option<f64>,
    closest: Option<&'a [String; 2]>,
}

impl LineTask for CheckTask {
    fn answer_line(&mut self, line: &str) -> Result<(), String> {
        let parsed: JointsLine = serde_json::from_str(line).map_err(|e| e.to_string())?;
        self.check(&parsed.joints)
    }

    fn write_json(&self, out: &mut Vec<u8>) -> std::io::Result<()> {
        let json = CheckJson {
            collides: self.collides(),
            pairs: &self.pairs,
            min_distance: self.min_distance.is_finite().then_some(self.min_distance),
            closest: self.closest.as_ref(),
        };
        serde_json::to_writer(out, &json)?;
        Ok(())
    }

    fn write_text_header(&self, out: &mut Vec<u8>, with_line: bool) -> std::io::Result<()> {
        writeln!(
            out,
            "# check {} -> {} ({} mesh mode; metres)",
            self.model.chain().base_link(),
            self.model.chain().tip_link(),
            match self.model.mesh_mode() {
                MeshMode::Exact => "exact",
                MeshMode::Hull => "hull",
            }
        )?;
        if with_line {
            write!(out, "{:>8}", "line")?;
        }
        write!(out, " {:>8}", "collides")?;
        write_titles(out, &["min distance"])?;
        writeln!(out, "  pairs")
    }

    fn write_text(&self, out: &mut Vec<u8>, line: Option<usize>) -> std::io::Result<()> {
        if let Some(n) = line {
            write!(out, "{n:>8}")?;
        }
        write!(out, " {:>8}", if self.collides() { "yes" } else { "no" })?;
        write_columns(out, &[self.min_distance])?;
        let pairs: Vec<String> = self.pairs.iter().map(|[a, b]| format!("{a}-{b}")).collect();
        writeln!(out, "  {}", pairs.join(" "))
    }
}
