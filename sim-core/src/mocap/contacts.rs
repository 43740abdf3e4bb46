//! Foot contacts from the motion: a foot is on the ground while one of its points (ankle,
//! toe) is near its own standing level and nearly still. Short flickers are removed. The
//! stance state follows from the contacts: the stance foot is the one that touched down last
//! (at the start, the one that stays down longer), until it lifts while the other is down.

use crate::math::Vec3;

/// Thresholds of the contact test.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactRule {
    /// Largest height above the point's standing level (m).
    pub height: f32,
    /// Largest speed of the point (m/s).
    pub speed: f32,
    /// Runs of contact or no contact shorter than this are flickers (s).
    pub min_run: f32,
}

impl Default for ContactRule {
    fn default() -> Self {
        Self {
            height: 0.05,
            speed: 0.45,
            min_run: 0.08,
        }
    }
}

/// The `q`-quantile (0..1) of `values` (not empty).
pub fn quantile(values: &[f32], q: f32) -> f32 {
    let mut v: Vec<f32> = values.to_vec();
    v.sort_by(f32::total_cmp);
    let i = ((v.len() - 1) as f32 * q.clamp(0.0, 1.0)).round() as usize;
    v[i]
}

/// Standing level of a point: its height during stance, the low end of its heights.
pub fn standing_level(heights: &[f32]) -> f32 {
    quantile(heights, 0.05)
}

/// Contact of one foot in every frame. `points[f]` are the foot's points in frame `f`; `dt`
/// is the frame time.
pub fn foot_contacts(points: &[Vec<Vec3>], dt: f32, rule: &ContactRule) -> Vec<bool> {
    let n = points.len();
    let count = points.iter().map(Vec::len).min().unwrap_or(0);
    let mut contact = vec![false; n];
    for k in 0..count {
        let heights: Vec<f32> = points.iter().map(|p| p[k].y).collect();
        let level = standing_level(&heights);
        for f in 0..n {
            // Central difference over +-2 frames: mocap noise is about a millimetre a frame.
            let (a, b) = (f.saturating_sub(2), (f + 2).min(n - 1));
            let speed = if b > a {
                (points[b][k] - points[a][k]).length() / ((b - a) as f32 * dt)
            } else {
                0.0
            };
            if heights[f] - level < rule.height && speed < rule.speed {
                contact[f] = true;
            }
        }
    }
    let min_frames = (rule.min_run / dt).round() as usize;
    remove_flickers(&mut contact, false, min_frames);
    remove_flickers(&mut contact, true, min_frames);
    contact
}

/// Flip inner runs of `value` shorter than `min` frames (the first and last run stay).
fn remove_flickers(v: &mut [bool], value: bool, min: usize) {
    let mut i = 0;
    while i < v.len() {
        let start = i;
        while i < v.len() && v[i] == v[start] {
            i += 1;
        }
        let inner = start > 0 && i < v.len();
        if v[start] == value && inner && i - start < min {
            for x in &mut v[start..i] {
                *x = !value;
            }
        }
    }
}

/// Stance state per frame (true: left is the stance foot) from both feet's contacts.
pub fn stance(left: &[bool], right: &[bool]) -> Vec<bool> {
    let n = left.len().min(right.len());
    let first_lift = |c: &[bool]| c.iter().position(|&x| !x).unwrap_or(usize::MAX);
    let mut current = match (left.first(), right.first()) {
        (Some(true), Some(false)) => true,
        (Some(false), Some(true)) => false,
        // Both down (or both up): the foot that stays down longer carries the first step.
        _ => first_lift(left) >= first_lift(right),
    };
    let mut out = Vec::with_capacity(n);
    for f in 0..n {
        if f > 0 {
            let left_down = left[f] && !left[f - 1];
            let right_down = right[f] && !right[f - 1];
            if left_down && !right_down {
                current = true;
            } else if right_down && !left_down {
                current = false;
            }
            // A stance foot that lifts while the other stays down hands the stance over (a
            // shuffle or a pivot: the foot still on the ground carries the body).
            let (stance_down, other_down) = if current {
                (left[f], right[f])
            } else {
                (right[f], left[f])
            };
            if !stance_down && other_down {
                current = !current;
            }
        }
        out.push(current);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stance_switches_at_touchdown() {
        // Left lifts first, so right carries the first step; left touches down at 4.
        let l = [true, true, false, false, true, true, true, true];
        let r = [true, true, true, true, true, false, false, true];
        assert_eq!(
            stance(&l, &r),
            vec![false, false, false, false, true, true, true, false]
        );
    }

    #[test]
    fn a_stance_foot_that_lifts_hands_over_to_the_foot_still_down() {
        // Left stays down; right touches down at 2 (its stance) and lifts at 5: left carries
        // the body until right touches down again at 7.
        let l = [true; 8];
        let r = [true, false, true, true, true, false, false, true];
        assert_eq!(
            stance(&l, &r),
            vec![true, true, false, false, false, true, true, false]
        );
    }

    #[test]
    fn flickers_are_removed() {
        let mut v = vec![
            true, true, true, false, true, true, true, false, false, false,
        ];
        remove_flickers(&mut v, false, 2);
        assert_eq!(
            v,
            vec![true, true, true, true, true, true, true, false, false, false]
        );
    }

    #[test]
    fn a_lifted_moving_foot_is_not_in_contact() {
        let dt = 1.0 / 60.0;
        // 1 s standing, 0.5 s swinging forward at 1 m/s and 10 cm up, 1 s standing.
        let mut pts = Vec::new();
        for f in 0..150 {
            let t = f as f32 * dt;
            let (z, y) = if t < 1.0 {
                (0.0, 0.08)
            } else if t < 1.5 {
                (
                    t - 1.0,
                    0.08 + 0.1 * libm::sinf((t - 1.0) * std::f32::consts::TAU).abs(),
                )
            } else {
                (0.5, 0.08)
            };
            pts.push(vec![Vec3::new(0.0, y, z)]);
        }
        let c = foot_contacts(&pts, dt, &ContactRule::default());
        assert!(c[30] && c[140]);
        assert!(!c[75], "mid-swing");
    }
}
