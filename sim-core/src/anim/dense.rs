//! Dense trajectories: evenly spaced samples, linearly interpolated (mocap-like data).

use super::loop_mode::LoopMode;

/// `values[k]` sits at time `k * duration / (n - 1)`; values in between are interpolated
/// linearly. A single value is a constant.
#[derive(Debug, Clone, PartialEq)]
pub struct DenseSamples {
    duration: f32,
    mode: LoopMode,
    values: Vec<f32>,
}

impl DenseSamples {
    /// Build from at least one finite value and a positive duration.
    pub fn new(duration: f32, mode: LoopMode, values: Vec<f32>) -> Result<Self, String> {
        if !(duration.is_finite() && duration > 0.0) {
            return Err(format!(
                "duration must be a positive number, found {duration}"
            ));
        }
        if values.is_empty() {
            return Err("dense samples need at least one value".into());
        }
        if let Some(i) = values.iter().position(|v| !v.is_finite()) {
            return Err(format!("value {i} is not a finite number"));
        }
        Ok(Self {
            duration,
            mode,
            values,
        })
    }

    /// Duration in seconds.
    pub fn duration(&self) -> f32 {
        self.duration
    }

    /// Loop mode.
    pub fn mode(&self) -> LoopMode {
        self.mode
    }

    /// The samples, evenly spaced over `[0, duration]`.
    pub fn values(&self) -> &[f32] {
        &self.values
    }

    /// Value at controller time `t` (the loop mode applies; a finished `Once` is 0).
    pub fn at_time(&self, t: f32) -> f32 {
        super::loop_mode::read_at_time(self.mode, self.duration, t, |tau| self.shape(tau))
    }

    /// Value at `phase * duration` (phase clamped to `[0, 1]`).
    pub fn at_phase(&self, phase: f32) -> f32 {
        super::loop_mode::read_at_phase(self.duration, phase, |tau| self.shape(tau))
    }

    /// The samples at local time `tau` in `[0, duration]`.
    pub fn shape(&self, tau: f32) -> f32 {
        let n = self.values.len();
        if n == 1 {
            return self.values[0];
        }
        let x = (tau / self.duration).clamp(0.0, 1.0) * (n - 1) as f32;
        let i = (x.floor() as usize).min(n - 2);
        let f = x - i as f32;
        self.values[i] + (self.values[i + 1] - self.values[i]) * f
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_linearly() {
        let d = DenseSamples::new(2.0, LoopMode::Hold, vec![0.0, 1.0, 0.0]).unwrap();
        assert_eq!(d.at_time(0.5), 0.5);
        assert_eq!(d.at_time(1.0), 1.0);
        assert_eq!(d.at_time(1.5), 0.5);
        assert_eq!(d.at_time(9.0), 0.0);
        assert_eq!(d.at_phase(0.25), 0.5);
    }

    #[test]
    fn loops() {
        let d = DenseSamples::new(1.0, LoopMode::Loop, vec![0.0, 1.0]).unwrap();
        assert_eq!(d.at_time(1.25), 0.25);
        assert!(DenseSamples::new(1.0, LoopMode::Loop, vec![]).is_err());
    }
}
