//! Step functions: 0/1 control points, a piecewise-constant boolean.
//!
//! Besides its value, a step function knows the exact interval it is in (when the current
//! high or low step began and when it will end). Modulation nodes use that to time-scale
//! their inputs so that they fill each interval.

use super::loop_mode::{loop_cycle, loop_time, LoopMode, TIME_EPSILON};

/// The step the function is in at some time: its value and its `[start, end)` in the same
/// time base as the query. `end` is `f32::INFINITY` when the step never ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepInterval {
    pub value: bool,
    pub start: f32,
    pub end: f32,
}

/// A step function: value `points[i].1` from `points[i].0` until the next point. Before the
/// first point the value is the last point's in `Loop` mode (the pattern repeats) and the
/// first point's otherwise.
#[derive(Debug, Clone, PartialEq)]
pub struct StepFunction {
    duration: f32,
    mode: LoopMode,
    /// Points after merging neighbours with equal values (cyclically in `Loop` mode).
    points: Vec<(f32, bool)>,
}

impl StepFunction {
    /// Build from `(time, value)` points, inside `[0, duration]`, strictly increasing, at
    /// least one.
    pub fn new(duration: f32, mode: LoopMode, points: &[(f32, bool)]) -> Result<Self, String> {
        if !(duration.is_finite() && duration > 0.0) {
            return Err(format!(
                "duration must be a positive number, found {duration}"
            ));
        }
        if points.is_empty() {
            return Err("a step function needs at least one point".into());
        }
        for (i, &(t, _)) in points.iter().enumerate() {
            if !t.is_finite() || t < 0.0 || t > duration {
                return Err(format!("point {i} is at t = {t}, outside [0, {duration}]"));
            }
            if i > 0 && t <= points[i - 1].0 {
                return Err(format!(
                    "point {i} (t = {t}) does not come after point {}",
                    i - 1
                ));
            }
        }
        let mut merged: Vec<(f32, bool)> = Vec::with_capacity(points.len());
        for &p in points {
            if merged.last().is_none_or(|q| q.1 != p.1) {
                merged.push(p);
            }
        }
        // A point at `duration` only matters for `Hold` (and only at the very end).
        if mode == LoopMode::Loop {
            merged.retain(|p| p.0 < duration);
            if merged.is_empty() {
                merged.push((0.0, points[points.len() - 1].1));
            }
            if merged.len() > 1 && merged[0].1 == merged[merged.len() - 1].1 {
                merged.remove(0);
            }
        }
        Ok(Self {
            duration,
            mode,
            points: merged,
        })
    }

    /// Loop mode.
    pub fn mode(&self) -> LoopMode {
        self.mode
    }

    /// Duration in seconds.
    pub fn duration(&self) -> f32 {
        self.duration
    }

    /// Value at controller time `t`.
    pub fn at_time(&self, t: f32) -> bool {
        self.interval_at_time(t).value
    }

    /// The step at controller time `t` (loop mode applies), with its start and end in
    /// controller time. A finished `Once` function is low forever.
    pub fn interval_at_time(&self, t: f32) -> StepInterval {
        let t = if t.is_finite() { t.max(0.0) } else { 0.0 };
        let d = self.duration;
        match self.mode {
            LoopMode::Loop => {
                if self.points.len() == 1 {
                    return StepInterval {
                        value: self.points[0].1,
                        start: 0.0,
                        end: f32::INFINITY,
                    };
                }
                let base = loop_cycle(t, d) * d as f64;
                let local = self.local(loop_time(t, d), true, d);
                let start = (base + local.start as f64).max(0.0) as f32;
                let end = (base + local.end as f64) as f32;
                StepInterval {
                    value: local.value,
                    start,
                    end,
                }
            }
            LoopMode::Hold => {
                let mut s = self.local(t.min(d), false, f32::INFINITY);
                if t + TIME_EPSILON >= d {
                    s.end = f32::INFINITY;
                }
                s
            }
            LoopMode::Once => {
                if t + TIME_EPSILON < d {
                    let s = self.local(t, false, d);
                    if !s.value && s.end >= d {
                        return StepInterval {
                            end: f32::INFINITY,
                            ..s
                        };
                    }
                    return s;
                }
                let last = self.points[self.points.len() - 1];
                let start = if last.1 { d } else { last.0.min(d) };
                StepInterval {
                    value: false,
                    start,
                    end: f32::INFINITY,
                }
            }
        }
    }

    /// The step at local time `phase * duration`, ignoring the loop mode: intervals are cut
    /// at 0 and at `duration` (start and end are local times).
    pub fn interval_at_phase(&self, phase: f32) -> StepInterval {
        let p = if phase.is_finite() {
            phase.clamp(0.0, 1.0)
        } else {
            0.0
        };
        let mut s = self.local(
            p * self.duration,
            self.mode == LoopMode::Loop,
            self.duration,
        );
        s.start = s.start.max(0.0);
        s.end = s.end.min(self.duration);
        s
    }

    /// Step containing local time `tau`; `wrap`: the value before the first point is the
    /// last point's (and starts before 0); `last_end`: end of the last step.
    fn local(&self, tau: f32, wrap: bool, last_end: f32) -> StepInterval {
        let pts = &self.points;
        let n = pts.len();
        let i = pts.partition_point(|p| p.0 <= tau + TIME_EPSILON);
        if i == 0 {
            // Before the first point.
            if wrap {
                let last = pts[n - 1];
                return StepInterval {
                    value: last.1,
                    start: last.0 - self.duration,
                    end: pts[0].0,
                };
            }
            let end = if n > 1 { pts[1].0 } else { last_end };
            return StepInterval {
                value: pts[0].1,
                start: 0.0,
                end,
            };
        }
        let (start, value) = pts[i - 1];
        let end = if i < n {
            pts[i].0
        } else if wrap {
            pts[0].0 + self.duration
        } else {
            last_end
        };
        let start = if i == 1 && !wrap { 0.0 } else { start };
        StepInterval { value, start, end }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn iv(value: bool, start: f32, end: f32) -> StepInterval {
        StepInterval { value, start, end }
    }

    #[test]
    fn half_duty_loop() {
        let s = StepFunction::new(0.6, LoopMode::Loop, &[(0.0, true), (0.3, false)]).unwrap();
        assert_eq!(s.interval_at_time(0.1), iv(true, 0.0, 0.3));
        assert_eq!(s.interval_at_time(0.3), iv(false, 0.3, 0.6));
        let i = s.interval_at_time(0.7);
        assert!(i.value && (i.start - 0.6).abs() < 1e-6 && (i.end - 0.9).abs() < 1e-6);
    }

    #[test]
    fn loop_merges_across_the_seam() {
        // high [0, 0.2), low [0.2, 0.5), high [0.5, 1) + next [0, 0.2) => one high step.
        let s = StepFunction::new(
            1.0,
            LoopMode::Loop,
            &[(0.0, true), (0.2, false), (0.5, true)],
        )
        .unwrap();
        let i = s.interval_at_time(1.1);
        assert!(
            i.value && (i.start - 0.5).abs() < 1e-6 && (i.end - 1.2).abs() < 1e-6,
            "{i:?}"
        );
        // At the very start the step began before 0; it is cut at 0.
        assert_eq!(s.interval_at_time(0.0), iv(true, 0.0, 0.2));
    }

    #[test]
    fn hold_and_once() {
        let pts = [(0.0, false), (0.5, true)];
        let h = StepFunction::new(1.0, LoopMode::Hold, &pts).unwrap();
        assert_eq!(h.interval_at_time(0.7), iv(true, 0.5, f32::INFINITY));
        let o = StepFunction::new(1.0, LoopMode::Once, &pts).unwrap();
        assert_eq!(o.interval_at_time(0.7), iv(true, 0.5, 1.0));
        assert_eq!(o.interval_at_time(1.0), iv(false, 1.0, f32::INFINITY));
    }

    #[test]
    fn phase_intervals_are_local() {
        let s = StepFunction::new(2.0, LoopMode::Loop, &[(0.0, true), (0.5, false)]).unwrap();
        assert_eq!(s.interval_at_phase(0.5), iv(false, 0.5, 2.0));
        assert_eq!(s.interval_at_phase(0.1), iv(true, 0.0, 0.5));
    }

    #[test]
    fn constant_step_never_ends() {
        let s = StepFunction::new(1.0, LoopMode::Loop, &[(0.0, true), (0.5, true)]).unwrap();
        assert_eq!(s.interval_at_time(3.0), iv(true, 0.0, f32::INFINITY));
    }
}
