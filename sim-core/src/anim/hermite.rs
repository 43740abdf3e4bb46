//! Cubic Hermite splines over sparse control points (value + tangents).

use serde::{Deserialize, Serialize};

use super::loop_mode::LoopMode;

/// How a key's tangents are chosen (the curve editors' tangent modes).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum TangentMode {
    /// Catmull-Rom slopes from the neighbouring keys (or the given `in` / `out`).
    #[default]
    Auto,
    /// Each side points straight at the neighbouring key: segments between two linear keys
    /// are straight lines.
    Linear,
    /// Both slopes 0.
    Flat,
    /// The curve holds this key's value until the next key (a jump there); the incoming
    /// slope is automatic unless `in` is given.
    Step,
}

impl TangentMode {
    /// All modes with their file names.
    pub const NAMES: [&'static str; 4] = ["auto", "linear", "flat", "step"];

    /// Parse a file name.
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "auto" => Some(TangentMode::Auto),
            "linear" => Some(TangentMode::Linear),
            "flat" => Some(TangentMode::Flat),
            "step" => Some(TangentMode::Step),
            _ => None,
        }
    }
}

/// One control point as written in a graph file. Tangents are slopes in value per second;
/// a missing tangent is chosen by the point's [`TangentMode`] (see [`HermiteSpline::new`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControlPoint {
    /// Time of the point within the trajectory, `0 <= t <= duration` (seconds).
    pub t: f32,
    /// Value at `t`.
    pub v: f32,
    /// Incoming slope (value per second); `None` = automatic.
    #[serde(default, rename = "in", skip_serializing_if = "Option::is_none")]
    pub tangent_in: Option<f32>,
    /// Outgoing slope (value per second); `None` = automatic.
    #[serde(default, rename = "out", skip_serializing_if = "Option::is_none")]
    pub tangent_out: Option<f32>,
    /// How missing tangents are chosen; `None` = auto.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tangent: Option<TangentMode>,
}

impl ControlPoint {
    /// A point with automatic tangents.
    pub fn auto(t: f32, v: f32) -> Self {
        Self {
            t,
            v,
            tangent_in: None,
            tangent_out: None,
            tangent: None,
        }
    }
}

/// A point with both tangents resolved (what the curve editor draws as handles).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Knot {
    pub t: f32,
    pub v: f32,
    #[serde(rename = "in")]
    pub tan_in: f32,
    #[serde(rename = "out")]
    pub tan_out: f32,
    /// The curve holds `v` from this knot to the next.
    pub step: bool,
}

/// A cubic Hermite spline with a duration and a loop mode.
#[derive(Debug, Clone, PartialEq)]
pub struct HermiteSpline {
    duration: f32,
    mode: LoopMode,
    knots: Vec<Knot>,
}

impl HermiteSpline {
    /// Build a spline. Points must be finite, inside `[0, duration]` and strictly increasing
    /// in time; at least one point is needed. Automatic tangents are Catmull-Rom slopes
    /// `(v[i+1] - v[i-1]) / (t[i+1] - t[i-1])`; in `Loop` mode the neighbours wrap around
    /// (the curve is periodic), otherwise the end points get slope 0. `linear` slopes point
    /// at the neighbouring keys (an end key without a neighbour on one side uses the other
    /// side's slope); `flat` slopes are 0; a `step` key holds its value until the next key.
    /// `linear` and `flat` set both slopes, so they cannot be combined with `in` / `out`; a
    /// `step` key has no outgoing slope, so it cannot have `out`.
    pub fn new(duration: f32, mode: LoopMode, points: &[ControlPoint]) -> Result<Self, String> {
        if !(duration.is_finite() && duration > 0.0) {
            return Err(format!(
                "duration must be a positive number, found {duration}"
            ));
        }
        if points.is_empty() {
            return Err("a spline needs at least one point".into());
        }
        for (i, p) in points.iter().enumerate() {
            let finite = p.t.is_finite()
                && p.v.is_finite()
                && p.tangent_in.is_none_or(f32::is_finite)
                && p.tangent_out.is_none_or(f32::is_finite);
            if !finite {
                return Err(format!("point {i} has a non-finite number"));
            }
            if p.t < 0.0 || p.t > duration {
                return Err(format!(
                    "point {i} is at t = {}, outside [0, {duration}]",
                    p.t
                ));
            }
            let given = p.tangent_in.is_some() || p.tangent_out.is_some();
            match p.tangent.unwrap_or_default() {
                TangentMode::Linear | TangentMode::Flat if given => {
                    return Err(format!(
                        "point {i}: tangent \"{}\" sets both slopes; remove \"in\" / \"out\"",
                        if p.tangent == Some(TangentMode::Linear) { "linear" } else { "flat" }
                    ))
                }
                TangentMode::Step if p.tangent_out.is_some() => {
                    return Err(format!(
                        "point {i}: a step key holds its value and has no outgoing slope; remove \"out\""
                    ))
                }
                _ => {}
            }
            if i > 0 && p.t <= points[i - 1].t {
                return Err(format!(
                    "point {i} (t = {}) does not come after point {}",
                    p.t,
                    i - 1
                ));
            }
        }
        let n = points.len();
        let neighbour = |i: usize, step: isize| -> Option<(f32, f32)> {
            let j = i as isize + step;
            if (0..n as isize).contains(&j) {
                let p = points[j as usize];
                return Some((p.t, p.v));
            }
            if mode != LoopMode::Loop || n < 2 {
                return None;
            }
            // Periodic neighbour, skipping a point that coincides with `i` across the seam
            // (a point at 0 and one at `duration` are the same instant of the loop).
            let wrapped = |k: isize| -> (f32, f32) {
                let m = k.rem_euclid(n as isize) as usize;
                let shift = (k - m as isize) / n as isize;
                (points[m].t + shift as f32 * duration, points[m].v)
            };
            let mut k = j;
            let (ti, _) = (points[i].t, points[i].v);
            loop {
                let (tk, vk) = wrapped(k);
                if (tk - ti).abs() > 1e-6 || (k - i as isize).abs() > n as isize {
                    return Some((tk, vk));
                }
                k += step;
            }
        };
        let slope = |(t0, v0): (f32, f32), (t1, v1): (f32, f32)| {
            if t1 > t0 {
                (v1 - v0) / (t1 - t0)
            } else {
                0.0
            }
        };
        let knots = points
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let (prev, next) = (neighbour(i, -1), neighbour(i, 1));
                let here = (p.t, p.v);
                let auto = match (prev, next) {
                    (Some(a), Some(b)) => slope(a, b),
                    _ => 0.0,
                };
                let mode = p.tangent.unwrap_or_default();
                let (tan_in, tan_out) = match mode {
                    TangentMode::Flat => (0.0, 0.0),
                    TangentMode::Linear => {
                        let before = prev.map(|a| slope(a, here));
                        let after = next.map(|b| slope(here, b));
                        (
                            before.or(after).unwrap_or(0.0),
                            after.or(before).unwrap_or(0.0),
                        )
                    }
                    TangentMode::Auto | TangentMode::Step => (
                        p.tangent_in.or(p.tangent_out).unwrap_or(auto),
                        p.tangent_out.or(p.tangent_in).unwrap_or(auto),
                    ),
                };
                Knot {
                    t: p.t,
                    v: p.v,
                    tan_in,
                    tan_out,
                    step: mode == TangentMode::Step,
                }
            })
            .collect();
        Ok(Self {
            duration,
            mode,
            knots,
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

    /// The keys with their tangents resolved, in time order.
    pub fn knots(&self) -> &[Knot] {
        &self.knots
    }

    /// Value at controller time `t` (the loop mode applies; a finished `Once` spline is 0).
    pub fn at_time(&self, t: f32) -> f32 {
        super::loop_mode::read_at_time(self.mode, self.duration, t, |tau| self.shape(tau))
    }

    /// Value at `phase * duration` (phase clamped to `[0, 1]`), ignoring the loop mode.
    pub fn at_phase(&self, phase: f32) -> f32 {
        super::loop_mode::read_at_phase(self.duration, phase, |tau| self.shape(tau))
    }

    /// The curve itself at local time `tau` in `[0, duration]`.
    pub fn shape(&self, tau: f32) -> f32 {
        let k = &self.knots;
        let n = k.len();
        if n == 1 {
            return k[0].v;
        }
        let (first, last) = (k[0], k[n - 1]);
        if self.mode == LoopMode::Loop {
            let mut tau = tau;
            if tau < first.t {
                tau += self.duration;
            }
            if tau >= last.t {
                let next = Knot {
                    t: first.t + self.duration,
                    ..first
                };
                return segment(last, next, tau);
            }
        } else {
            if tau <= first.t {
                return first.v;
            }
            if tau >= last.t {
                return last.v;
            }
        }
        // Last knot with t <= tau (knots are sorted); tau < last.t here.
        let i = k
            .partition_point(|p| p.t <= tau)
            .saturating_sub(1)
            .min(n - 2);
        segment(k[i], k[i + 1], tau)
    }
}

/// Cubic Hermite interpolation between two knots (a step knot holds its value).
fn segment(a: Knot, b: Knot, tau: f32) -> f32 {
    let h = b.t - a.t;
    if h <= 0.0 || a.step {
        return a.v;
    }
    let s = ((tau - a.t) / h).clamp(0.0, 1.0);
    let s2 = s * s;
    let s3 = s2 * s;
    let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
    let h10 = s3 - 2.0 * s2 + s;
    let h01 = -2.0 * s3 + 3.0 * s2;
    let h11 = s3 - s2;
    h00 * a.v + h10 * h * a.tan_out + h01 * b.v + h11 * h * b.tan_in
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(t: f32, v: f32) -> ControlPoint {
        ControlPoint::auto(t, v)
    }

    fn pt(t: f32, v: f32, tan: f32) -> ControlPoint {
        ControlPoint {
            tangent_in: Some(tan),
            tangent_out: Some(tan),
            ..ControlPoint::auto(t, v)
        }
    }

    fn pm(t: f32, v: f32, mode: TangentMode) -> ControlPoint {
        ControlPoint {
            tangent: Some(mode),
            ..ControlPoint::auto(t, v)
        }
    }

    #[test]
    fn linear_keys_make_straight_segments() {
        let s = HermiteSpline::new(
            2.0,
            LoopMode::Hold,
            &[
                pm(0.0, 0.0, TangentMode::Linear),
                pm(1.0, 1.0, TangentMode::Linear),
                pm(2.0, 0.0, TangentMode::Linear),
            ],
        )
        .unwrap();
        for i in 0..=20 {
            let x = i as f32 / 10.0;
            let want = if x <= 1.0 { x } else { 2.0 - x };
            assert!((s.shape(x) - want).abs() < 1e-5, "{x}: {}", s.shape(x));
        }
        // the middle key points at each neighbour: its two slopes differ
        let k = s.knots()[1];
        assert_eq!((k.tan_in, k.tan_out), (1.0, -1.0));
    }

    #[test]
    fn flat_and_step_keys() {
        let s = HermiteSpline::new(
            1.0,
            LoopMode::Hold,
            &[
                pm(0.0, 0.0, TangentMode::Flat),
                pm(0.5, 1.0, TangentMode::Step),
                p(1.0, 3.0),
            ],
        )
        .unwrap();
        assert_eq!(s.knots()[0].tan_out, 0.0);
        // holds 1 from the step key to the next, then jumps
        assert_eq!(s.shape(0.5), 1.0);
        assert_eq!(s.shape(0.99), 1.0);
        assert_eq!(s.shape(1.0), 3.0);
        // in a loop the last step key holds across the seam
        let l = HermiteSpline::new(
            1.0,
            LoopMode::Loop,
            &[p(0.0, 0.0), pm(0.6, 2.0, TangentMode::Step)],
        )
        .unwrap();
        assert_eq!(l.at_time(0.9), 2.0);
        assert_eq!(l.at_time(1.0), 0.0);
    }

    #[test]
    fn modes_that_set_slopes_refuse_given_slopes() {
        let mut k = pm(0.0, 0.0, TangentMode::Flat);
        k.tangent_in = Some(1.0);
        let e = HermiteSpline::new(1.0, LoopMode::Hold, &[k]).unwrap_err();
        assert!(e.contains("point 0") && e.contains("flat"), "{e}");
        let mut s = pm(0.0, 0.0, TangentMode::Step);
        s.tangent_out = Some(1.0);
        assert!(HermiteSpline::new(1.0, LoopMode::Hold, &[s]).is_err());
        s.tangent_out = None;
        s.tangent_in = Some(1.0);
        assert!(HermiteSpline::new(1.0, LoopMode::Hold, &[s]).is_ok());
    }

    #[test]
    fn passes_through_points_and_is_linear_with_matching_tangents() {
        let s = HermiteSpline::new(1.0, LoopMode::Hold, &[pt(0.0, 0.0, 1.0), pt(1.0, 1.0, 1.0)])
            .unwrap();
        for i in 0..=10 {
            let x = i as f32 / 10.0;
            assert!((s.shape(x) - x).abs() < 1e-6, "{x}");
        }
        assert_eq!(s.at_time(5.0), 1.0);
    }

    #[test]
    fn loop_wraps_from_last_point_to_first() {
        let s = HermiteSpline::new(1.0, LoopMode::Loop, &[p(0.0, 0.0), p(0.5, 1.0)]).unwrap();
        assert!((s.at_time(0.5) - 1.0).abs() < 1e-6);
        assert!((s.at_time(1.0) - 0.0).abs() < 1e-6);
        assert!((s.at_time(1.25) - s.at_time(0.25)).abs() < 1e-6);
        // Symmetric periodic curve: the wrap segment mirrors the first.
        assert!((s.at_time(0.75) - s.at_time(0.25)).abs() < 1e-5);
    }

    #[test]
    fn once_rests_at_zero_after_the_end() {
        let s = HermiteSpline::new(1.0, LoopMode::Once, &[p(0.0, 2.0), p(1.0, 2.0)]).unwrap();
        assert_eq!(s.at_time(0.99), 2.0);
        assert_eq!(s.at_time(1.0), 0.0);
    }

    #[test]
    fn rejects_bad_points() {
        assert!(HermiteSpline::new(1.0, LoopMode::Loop, &[]).is_err());
        assert!(HermiteSpline::new(1.0, LoopMode::Loop, &[p(0.5, 0.0), p(0.5, 1.0)]).is_err());
        assert!(HermiteSpline::new(1.0, LoopMode::Loop, &[p(1.5, 0.0)]).is_err());
        assert!(HermiteSpline::new(0.0, LoopMode::Loop, &[p(0.0, 0.0)]).is_err());
        assert!(HermiteSpline::new(1.0, LoopMode::Loop, &[p(0.0, f32::NAN)]).is_err());
    }

    #[test]
    fn seam_points_are_one_instant() {
        let s = HermiteSpline::new(
            1.0,
            LoopMode::Loop,
            &[p(0.0, 0.0), p(0.5, 1.0), p(1.0, 0.0)],
        )
        .unwrap();
        assert!(s.at_time(0.25).is_finite());
        assert!((s.at_time(0.999) - s.at_time(-0.001 + 1.0)).abs() < 1e-6);
    }
}
