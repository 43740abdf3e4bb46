//! The archive of successes (`mnet-archive/1`, JSON): the sampled values and descriptors of
//! every success, with the environment and the initial state they were found for, so that
//! an archive is only used with the controller and world it belongs to.

use serde::{Deserialize, Serialize};

use super::problem::Problem;
use crate::error::Error;

/// The format tag of archive files.
pub const ARCHIVE_FORMAT: &str = "mnet-archive/1";
/// Bytes of an archive file: about a million samples of a few dimensions (the shipped
/// archives are under 150 KB); bounds the parser's memory.
pub const MAX_ARCHIVE_BYTES: usize = 256 << 20;

/// Largest difference of an initial body coordinate that still counts as the same start.
const SAME_START: f32 = 1e-4;

/// The world a controller was found in.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Environment {
    pub physics_hz: f32,
    pub anim_hz: f32,
    pub solver_iterations: usize,
    /// World gravity along y (m/s^2).
    pub gravity: f32,
    /// The ground: a plane at y = 0 with this friction coefficient.
    pub ground_friction: f32,
    /// Simulated seconds per rollout.
    pub rollout_seconds: f64,
}

/// One sampled dimension, as the archive's values are ordered.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DimInfo {
    pub name: String,
    pub rest: f64,
    pub lo: f64,
    pub hi: f64,
}

/// One axis of the objective space.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ObjectiveInfo {
    pub name: String,
    pub min: f64,
    pub max: f64,
    pub tolerance: f64,
    pub spacing: f64,
}

/// One successful controller.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sample {
    /// Values of the dimensions, in `dims` order.
    pub params: Vec<f64>,
    /// Descriptors at the end of its rollout, in `descriptors` order.
    #[serde(deserialize_with = "super::rollout::nans_if_null")]
    pub descriptors: Vec<f64>,
    pub cost: f64,
    /// 1: found by uniform sampling around the rest values; 2: around an interpolation.
    pub round: u8,
    /// Bounds scale it was drawn at.
    pub level: f64,
    /// Which try of its run it was (0-based), and the shard of that run.
    pub index: u64,
    #[serde(default)]
    pub shard: u32,
}

/// Counts of one round.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct RoundStats {
    pub tried: u64,
    pub successes: u64,
}

/// What the runs that made the archive did.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Stats {
    pub tried: u64,
    pub fell: u64,
    /// Rollouts whose graph did not compile or that blew up.
    pub errors: u64,
    pub rounds: [RoundStats; 2],
    /// `[tries so far, best cost]` each time the best success cost improved.
    pub best_curve: Vec<[f64; 2]>,
    pub simulated_seconds: f64,
}

/// An archive file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Archive {
    pub format: String,
    /// Name of the graph it was made for.
    pub graph: String,
    pub seed: u64,
    /// `[i, n]` when made by one shard of a run of n; merged archives have none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shard: Option<[u32; 2]>,
    pub environment: Environment,
    /// Body poses at time 0 of the rest controller: `[px, py, pz, qx, qy, qz, qw]` each.
    pub initial_state: Vec<[f32; 7]>,
    pub dims: Vec<DimInfo>,
    pub descriptors: Vec<String>,
    pub objectives: Vec<ObjectiveInfo>,
    pub samples: Vec<Sample>,
    pub stats: Stats,
}

/// The environment and the initial state of a problem's rest controller.
pub fn world_of(problem: &Problem) -> Result<(Environment, Vec<[f32; 7]>), Error> {
    let sim = super::rollout::simulation(problem, &problem.rest())?;
    let s = sim.settings();
    let env = Environment {
        physics_hz: s.physics.hz,
        anim_hz: s.anim_hz,
        solver_iterations: s.physics.solver_iterations,
        gravity: sim.world().rapier.gravity.y,
        ground_friction: s.physics.ground_friction,
        rollout_seconds: problem.seconds,
    };
    let mut poses = Vec::new();
    sim.poses_into(&mut poses);
    let start = poses
        .chunks_exact(7)
        .map(|c| [c[0], c[1], c[2], c[3], c[4], c[5], c[6]])
        .collect();
    Ok((env, start))
}

impl Archive {
    /// An empty archive for `problem`.
    pub fn empty(problem: &Problem, seed: u64) -> Result<Archive, Error> {
        let (environment, initial_state) = world_of(problem)?;
        Ok(Archive {
            format: ARCHIVE_FORMAT.into(),
            graph: problem.file.name.clone(),
            seed,
            shard: None,
            environment,
            initial_state,
            dims: problem
                .dims
                .iter()
                .map(|d| DimInfo {
                    name: d.name.clone(),
                    rest: d.rest,
                    lo: d.lo,
                    hi: d.hi,
                })
                .collect(),
            descriptors: problem.descriptors.iter().map(|d| d.name.clone()).collect(),
            objectives: problem
                .objectives
                .iter()
                .map(|o| ObjectiveInfo {
                    name: o.name.clone(),
                    min: o.min,
                    max: o.max,
                    tolerance: o.tolerance,
                    spacing: o.spacing,
                })
                .collect(),
            samples: Vec::new(),
            stats: Stats::default(),
        })
    }

    /// Parse an archive file; `Error::Parse` names what is wrong.
    pub fn from_json(text: &str) -> Result<Archive, Error> {
        let text = crate::input::checked_text(text, "archive", MAX_ARCHIVE_BYTES)?;
        let a: Archive =
            serde_json::from_str(text).map_err(|e| Error::parse(format!("archive: {e}")))?;
        if a.format != ARCHIVE_FORMAT {
            return Err(Error::parse(format!(
                "archive: expected format \"{ARCHIVE_FORMAT}\", found \"{}\"",
                a.format
            )));
        }
        let (nd, ns) = (a.dims.len(), a.descriptors.len());
        if let Some(i) = a
            .samples
            .iter()
            .position(|s| s.params.len() != nd || s.descriptors.len() != ns)
        {
            return Err(Error::invalid(
                format!("archive samples[{i}]"),
                format!("needs {nd} params and {ns} descriptors"),
            ));
        }
        Ok(a)
    }

    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// Check that the archive was made for this problem: the same sampled dimensions,
    /// descriptors, environment and initial state. The error names the first difference.
    pub fn check_fits(&self, problem: &Problem) -> Result<(), Error> {
        let other = Archive::empty(problem, self.seed)?;
        self.check_same(&other, "the graph")
    }

    /// Check two archives describe the same search (for merging and resuming).
    pub fn check_same(&self, other: &Archive, what: &str) -> Result<(), Error> {
        let names = |a: &Archive| a.dims.iter().map(|d| d.name.clone()).collect::<Vec<_>>();
        let mismatch = |field: &str, msg: String| {
            Err(Error::invalid(
                format!("archive {field}"),
                format!("does not fit {what}: {msg}"),
            ))
        };
        if names(self) != names(other) {
            return mismatch(
                "dims",
                format!("sampled points {:?} vs {:?}", names(self), names(other)),
            );
        }
        if self.descriptors != other.descriptors {
            return mismatch(
                "descriptors",
                format!("{:?} vs {:?}", self.descriptors, other.descriptors),
            );
        }
        if self.environment != other.environment {
            return mismatch(
                "environment",
                format!("{:?} vs {:?}", self.environment, other.environment),
            );
        }
        let same_start = self.initial_state.len() == other.initial_state.len()
            && self
                .initial_state
                .iter()
                .flatten()
                .zip(other.initial_state.iter().flatten())
                .all(|(a, b)| (a - b).abs() <= SAME_START);
        if !same_start {
            return mismatch(
                "initial_state",
                "the character starts in another pose".into(),
            );
        }
        Ok(())
    }

    /// Best and median cost of the successes of round `round` (1 or 2).
    pub fn cost_summary(&self, round: u8) -> (Option<f64>, Option<f64>) {
        let mut c: Vec<f64> = self
            .samples
            .iter()
            .filter(|s| s.round == round)
            .map(|s| s.cost)
            .collect();
        c.sort_by(f64::total_cmp);
        (c.first().copied(), c.get(c.len() / 2).copied())
    }
}
