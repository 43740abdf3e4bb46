//! A scalar trajectory of any kind, as graph nodes hold them.

use super::{DenseSamples, HermiteSpline};

/// One scalar trajectory.
#[derive(Debug, Clone, PartialEq)]
pub enum Trajectory {
    /// Sparse control points with tangents.
    Hermite(HermiteSpline),
    /// Dense samples, linearly interpolated.
    Dense(DenseSamples),
    /// The same value at all times.
    Constant(f32),
}

impl Trajectory {
    /// Value at controller time `t` (loop mode applies).
    pub fn at_time(&self, t: f32) -> f32 {
        match self {
            Trajectory::Hermite(s) => s.at_time(t),
            Trajectory::Dense(d) => d.at_time(t),
            Trajectory::Constant(v) => *v,
        }
    }

    /// Value at `phase` in `[0, 1]` of the duration (used inside modulation intervals).
    pub fn at_phase(&self, phase: f32) -> f32 {
        match self {
            Trajectory::Hermite(s) => s.at_phase(phase),
            Trajectory::Dense(d) => d.at_phase(phase),
            Trajectory::Constant(v) => *v,
        }
    }

    /// The local time in `[0, duration]` read at controller time `t`, `None` when the
    /// trajectory rests (`once` after its end) or is a constant.
    pub fn local_time(&self, t: f32) -> Option<f32> {
        match self {
            Trajectory::Hermite(s) => s.mode().local_time(t, s.duration()),
            Trajectory::Dense(d) => d.mode().local_time(t, d.duration()),
            Trajectory::Constant(_) => None,
        }
    }

    /// The local time read at `phase` (clamped to `[0, 1]`) inside a modulation interval.
    pub fn phase_time(&self, phase: f32) -> Option<f32> {
        let p = if phase.is_finite() {
            phase.clamp(0.0, 1.0)
        } else {
            0.0
        };
        self.duration().map(|d| p * d)
    }

    /// Duration in seconds (`None` for a constant).
    pub fn duration(&self) -> Option<f32> {
        match self {
            Trajectory::Hermite(s) => Some(s.duration()),
            Trajectory::Dense(d) => Some(d.duration()),
            Trajectory::Constant(_) => None,
        }
    }
}
