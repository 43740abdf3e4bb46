//! How a trajectory maps controller time onto its own `[0, duration]`.

use serde::{Deserialize, Serialize};

/// What a trajectory does outside `[0, duration)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum LoopMode {
    /// Repeats with period `duration`: local time is `t mod duration`.
    #[default]
    Loop,
    /// Plays once; from `t >= duration` on the trajectory rests (0, or false for a step).
    Once,
    /// Plays once and then holds its value at `duration` forever.
    Hold,
}

impl LoopMode {
    /// All modes with their file names, in catalog order.
    pub const NAMES: [&'static str; 3] = ["loop", "once", "hold"];

    /// Parse a file name (`"loop"`, `"once"`, `"hold"`).
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "loop" => Some(LoopMode::Loop),
            "once" => Some(LoopMode::Once),
            "hold" => Some(LoopMode::Hold),
            _ => None,
        }
    }

    /// Local time in `[0, duration]` for controller time `t`, or `None` when the trajectory
    /// rests (`Once` after its end). Negative times read as 0. `duration` must be > 0.
    pub fn local_time(self, t: f32, duration: f32) -> Option<f32> {
        let t = if t.is_finite() { t.max(0.0) } else { 0.0 };
        match self {
            LoopMode::Loop => Some(loop_time(t, duration)),
            LoopMode::Hold => Some(t.min(duration)),
            LoopMode::Once => (t + TIME_EPSILON < duration).then_some(t),
        }
    }
}

/// Times closer than this (seconds) to a boundary (the end of a loop, a step point) count
/// as on it: frame times `k / anim_hz` that hit a boundary in exact arithmetic then do so
/// despite f32 rounding. Far below one physics step (1/1200 s).
pub const TIME_EPSILON: f32 = 1e-5;

/// `t mod duration` in `[0, duration)`; a time within [`TIME_EPSILON`] before the end of a
/// cycle is the start of the next.
pub(crate) fn loop_time(t: f32, duration: f32) -> f32 {
    let c = loop_cycle(t, duration);
    ((t as f64 - c * duration as f64).max(0.0) as f32).min(duration)
}

/// Index of the cycle `t` falls in (`floor(t / duration)`, with the same snapping as
/// [`loop_time`]), for a looping trajectory.
pub(crate) fn loop_cycle(t: f32, duration: f32) -> f64 {
    ((t.max(0.0) as f64 + TIME_EPSILON as f64) / duration as f64).floor()
}

/// A curve defined on `[0, duration]`, read at controller time `t` with loop mode `mode`
/// (a finished `Once` curve reads 0). Shared by every scalar trajectory kind.
pub fn read_at_time(mode: LoopMode, duration: f32, t: f32, shape: impl Fn(f32) -> f32) -> f32 {
    match mode.local_time(t, duration) {
        Some(local) => shape(local),
        None => 0.0,
    }
}

/// A curve defined on `[0, duration]`, read at `phase * duration` (phase clamped to `[0, 1]`,
/// the loop mode ignored): what a modulation does when it time-scales an input.
pub fn read_at_phase(duration: f32, phase: f32, shape: impl Fn(f32) -> f32) -> f32 {
    let p = if phase.is_finite() {
        phase.clamp(0.0, 1.0)
    } else {
        0.0
    };
    shape(p * duration)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn modes_map_time() {
        assert_eq!(LoopMode::Loop.local_time(2.5, 1.0), Some(0.5));
        assert_eq!(LoopMode::Loop.local_time(1.0, 1.0), Some(0.0));
        assert_eq!(LoopMode::Hold.local_time(2.5, 1.0), Some(1.0));
        assert_eq!(LoopMode::Once.local_time(0.5, 1.0), Some(0.5));
        assert_eq!(LoopMode::Once.local_time(1.0, 1.0), None);
        assert_eq!(LoopMode::Loop.local_time(-1.0, 1.0), Some(0.0));
        // 54 / 60 s in f32 is a hair below 0.9 = 1.5 cycles of 0.6 s.
        let t = 54.0f32 / 60.0;
        assert!((LoopMode::Loop.local_time(t, 0.6).unwrap() - 0.3).abs() < 1e-6);
        assert_eq!(
            LoopMode::Loop.local_time(60.0 / 60.0 - 1e-7, 1.0),
            Some(0.0)
        );
    }
}
