//! Dense trajectories: evenly spaced samples, linearly interpolated (mocap-like data) or
//! each held around its own time.

use super::loop_mode::LoopMode;

/// How a dense trajectory reads between its samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Interpolation {
    /// Linearly between the two nearest samples.
    #[default]
    Linear,
    /// The nearest sample, exactly: a value recorded once per frame reads back bit for bit
    /// at that frame's time, which rounding in the time makes linear reading miss.
    Nearest,
}

impl Interpolation {
    /// All of them with their file names, in catalog order.
    pub const NAMES: [&'static str; 2] = ["linear", "nearest"];

    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "linear" => Some(Interpolation::Linear),
            "nearest" => Some(Interpolation::Nearest),
            _ => None,
        }
    }
}

/// `values[k]` sits at time `k * duration / (n - 1)`; values in between are interpolated
/// as `interpolation` says (linearly unless set). A single value is a constant.
#[derive(Debug, Clone, PartialEq)]
pub struct DenseSamples {
    duration: f32,
    mode: LoopMode,
    values: Vec<f32>,
    interpolation: Interpolation,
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
            interpolation: Interpolation::Linear,
        })
    }

    /// The same samples read with `interpolation`.
    pub fn with_interpolation(mut self, interpolation: Interpolation) -> Self {
        self.interpolation = interpolation;
        self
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
        if self.interpolation == Interpolation::Nearest {
            return self.values[(x.round() as usize).min(n - 1)];
        }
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
    fn nearest_reads_each_sample_exactly_around_its_time() {
        let v = vec![0.1, 0.7, -0.3];
        let d = DenseSamples::new(2.0, LoopMode::Hold, v.clone())
            .unwrap()
            .with_interpolation(Interpolation::Nearest);
        // Just before and after each sample's time it reads that sample, bit for bit.
        for (k, &x) in v.iter().enumerate() {
            let t = k as f32;
            assert_eq!(d.at_time(t - 1e-4), x);
            assert_eq!(d.at_time(t + 1e-4), x);
        }
        assert_eq!(d.at_time(0.6), 0.7);
        assert_eq!(d.at_time(9.0), -0.3);
    }

    #[test]
    fn loops() {
        let d = DenseSamples::new(1.0, LoopMode::Loop, vec![0.0, 1.0]).unwrap();
        assert_eq!(d.at_time(1.25), 0.25);
        assert!(DenseSamples::new(1.0, LoopMode::Loop, vec![]).is_err());
    }
}
