//! How far a simulated pose is from the clip's at the same frame: the joints' rotations, the
//! pelvis's place and orientation, and the feet. The search's cost is a weighted sum of them;
//! the report averages them over the clip.

use crate::character::CharacterDef;
use crate::math::{Quat, Vec3};

/// Joint groups the report gives the joint error of.
pub const GROUPS: [&str; 3] = ["legs", "spine", "arms"];

/// The group of a joint, by its role in the name.
pub fn group_of(joint: &str) -> usize {
    if ["hip", "knee", "ankle", "toe"]
        .iter()
        .any(|r| joint.contains(r))
    {
        0
    } else if ["shoulder", "elbow", "wrist", "hand"]
        .iter()
        .any(|r| joint.contains(r))
    {
        2
    } else {
        1
    }
}

/// Errors of one frame.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct FrameError {
    /// Mean joint rotation error (rad) per group ([`GROUPS`]), and over all joints.
    pub groups: [f32; 3],
    pub joints: f32,
    /// The pelvis: horizontal distance (m), height difference (m), orientation (rad).
    pub root_horizontal: f32,
    pub root_height: f32,
    pub root_rotation: f32,
    /// Mean distance of the feet from the clip's (m).
    pub feet: f32,
    /// Horizontal distance of the centre of mass from the clip's (m), and of its velocity
    /// (m/s): what says a fall is coming before the pose shows it.
    pub com: f32,
    pub com_velocity: f32,
    /// How much faster the feet the clip has planted slide than the clip's own do (m/s,
    /// horizontal, summed over the feet; 0 where the clip's foot is in the air).
    pub slip: f32,
    /// With the step-height edit: how far the feet in a lifted step are from the lifted
    /// clip's height (m, summed over them; 0 outside the lifted steps).
    pub lift: f32,
    /// With the step-height edit, from the second height on: how far the feet in a lifted
    /// step are below where the height before this one had them at the same frame (m, summed
    /// over them; 0 when at or above it).
    pub under: f32,
}

impl FrameError {
    /// The search's cost of a frame: radians and metres weighted so that 0.1 rad of joint
    /// error weighs like 2 cm at the pelvis or 3 cm at a foot (SAMCON weighs pose, root and
    /// end effectors the same way; the weights here were tuned on walking clips).
    pub fn cost(&self) -> f32 {
        self.joints
            + 2.0 * self.root_rotation
            + 5.0 * self.root_horizontal
            + 5.0 * self.root_height
            + 3.0 * self.feet
            + 5.0 * self.com
            + self.com_velocity
            + SLIP_WEIGHT * self.slip
            + LIFT_WEIGHT * self.lift
            + UNDER_WEIGHT * self.under
    }
}

/// Cost of a lifted swing foot's height off the lifted clip's, per m: 1 cm weighs like 4 cm
/// at the pelvis. The foot's place alone (`feet`, ×3) is too faint a call for the edit:
/// without this the CMU clip's lifted steps came out 2 to 5 mm lower at a higher step
/// height at two of three steps; with it (and each height searched around the one below), at
/// one step, by 5 mm (docs/mocap.md).
const LIFT_WEIGHT: f32 = 20.0;

/// Cost of a lifted foot below the lower height's at the same frame, per m: 1 cm weighs like
/// 0.1 rad on every joint. It holds the order of the heights, which the pull to the lifted
/// clip (above) alone did not: with only that, one step of the CMU clip peaked 5 mm lower at
/// 10 cm than at 5.
const UNDER_WEIGHT: f32 = 100.0;

/// Cost of a planted foot's slide per m/s beyond the clip's: a 0.2 m/s slide weighs like
/// 4 cm at the pelvis. Without it the search trades the feet's grip for the pelvis's place
/// (tracked walks slid 0.29 m/s where the clip's feet slide 0.07).
const SLIP_WEIGHT: f32 = 1.0;

/// Which bodies and joints the errors read, for one character.
#[derive(Debug, Clone, PartialEq)]
pub struct ErrorLayout {
    root: usize,
    feet: Vec<usize>,
    /// (parent body, child body, group) of each joint.
    joints: Vec<(usize, usize, usize)>,
    counts: [usize; 3],
}

impl ErrorLayout {
    pub fn new(def: &CharacterDef) -> Self {
        let body = |n: &str| def.body_index(n).unwrap_or(0);
        let joints: Vec<(usize, usize, usize)> = def
            .joints
            .iter()
            .map(|j| (body(&j.parent), body(&j.child), group_of(&j.name)))
            .collect();
        let mut counts = [0; 3];
        for j in &joints {
            counts[j.2] += 1;
        }
        ErrorLayout {
            root: body(&def.root),
            feet: def.feet.iter().filter_map(|f| def.body_index(f)).collect(),
            joints,
            counts,
        }
    }

    /// The errors of simulated poses `sim` against the clip's `clip` (7 floats per body),
    /// with both centres of mass and their velocities (`com`: simulated, then the clip's).
    pub fn frame_error(
        &self,
        sim: &[f32],
        clip: &[f32],
        com: [([f32; 3], [f32; 3]); 2],
    ) -> FrameError {
        let mut e = FrameError::default();
        let mut sums = [0.0f32; 3];
        for &(p, c, g) in &self.joints {
            let a = rot(sim, p).inverse() * rot(sim, c);
            let b = rot(clip, p).inverse() * rot(clip, c);
            sums[g] += angle_between(a, b);
        }
        for g in 0..3 {
            if self.counts[g] > 0 {
                e.groups[g] = sums[g] / self.counts[g] as f32;
            }
        }
        e.joints = sums.iter().sum::<f32>() / self.joints.len().max(1) as f32;
        let (ps, pc) = (pos(sim, self.root), pos(clip, self.root));
        e.root_horizontal = Vec3::new(ps.x - pc.x, 0.0, ps.z - pc.z).length();
        e.root_height = (ps.y - pc.y).abs();
        e.root_rotation = angle_between(rot(sim, self.root), rot(clip, self.root));
        let n = self.feet.len().max(1) as f32;
        e.feet = self
            .feet
            .iter()
            .map(|&f| (pos(sim, f) - pos(clip, f)).length())
            .sum::<f32>()
            / n;
        let horizontal = |a: [f32; 3], b: [f32; 3]| {
            ((a[0] - b[0]) * (a[0] - b[0]) + (a[2] - b[2]) * (a[2] - b[2])).sqrt()
        };
        e.com = horizontal(com[0].0, com[1].0);
        e.com_velocity = horizontal(com[0].1, com[1].1);
        e
    }

    /// Horizontal speed of each foot from poses `before` to `now`, `dt` apart (m/s).
    pub fn feet_speeds(&self, now: &[f32], before: &[f32], dt: f32) -> [f32; 2] {
        let mut v = [0.0; 2];
        for (side, &foot) in self.feet.iter().enumerate().take(2) {
            let d = pos(now, foot) - pos(before, foot);
            v[side] = (d.x * d.x + d.z * d.z).sqrt() / dt;
        }
        v
    }

    /// [`FrameError::slip`]: feet speeds of the simulation and of the clip, and which feet
    /// the clip has down (this frame and the one before).
    pub fn slip(sim: [f32; 2], clip: [f32; 2], down: [bool; 2]) -> f32 {
        (0..2)
            .filter(|&k| down[k])
            .map(|k| (sim[k] - clip[k]).max(0.0))
            .sum()
    }

    /// [`FrameError::lift`]: the height difference of the feet in a lifted step (`lifted`,
    /// in foot order) between simulated poses `sim` and the clip's `clip`.
    pub fn lift(&self, sim: &[f32], clip: &[f32], lifted: [bool; 2]) -> f32 {
        self.feet
            .iter()
            .zip(lifted)
            .filter(|(_, l)| *l)
            .map(|(&f, _)| (pos(sim, f).y - pos(clip, f).y).abs())
            .sum()
    }

    /// [`FrameError::under`]: how far the feet in a lifted step (`lifted`, in foot order) of
    /// simulated poses `sim` are below `floor` (each foot's height, m).
    pub fn under(&self, sim: &[f32], floor: [f32; 2], lifted: [bool; 2]) -> f32 {
        self.feet
            .iter()
            .zip(floor.iter().zip(lifted))
            .filter(|(_, (_, l))| *l)
            .map(|(&f, (&h, _))| (h - pos(sim, f).y).max(0.0))
            .sum()
    }

    /// The height of each foot (m, foot order) in poses `sim`.
    pub fn feet_heights(&self, sim: &[f32]) -> [f32; 2] {
        let mut h = [0.0; 2];
        for (side, &foot) in self.feet.iter().enumerate().take(2) {
            h[side] = pos(sim, foot).y;
        }
        h
    }

    /// Body index of the root and of each foot.
    pub fn root(&self) -> usize {
        self.root
    }
    pub fn feet(&self) -> &[usize] {
        &self.feet
    }
}

pub fn pos(poses: &[f32], i: usize) -> Vec3 {
    Vec3::new(poses[i * 7], poses[i * 7 + 1], poses[i * 7 + 2])
}

fn rot(poses: &[f32], i: usize) -> Quat {
    let o = i * 7 + 3;
    Quat::from_xyzw(poses[o], poses[o + 1], poses[o + 2], poses[o + 3])
}

/// The angle of the rotation taking `a` to `b` (rad, 0 to pi).
fn angle_between(a: Quat, b: Quat) -> f32 {
    let w = (a.inverse() * b).w.abs().min(1.0);
    2.0 * libm::acosf(w)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_a_planted_foot_sliding_faster_than_the_clips_costs() {
        // Left planted and 0.3 m/s faster than the clip's; right in the air, sliding anyway.
        assert!((ErrorLayout::slip([0.4, 2.0], [0.1, 0.0], [true, false]) - 0.3).abs() < 1e-6);
        // A foot that slides less than the clip's own costs nothing (the clip's roll).
        assert_eq!(
            ErrorLayout::slip([0.05, 0.0], [0.1, 0.0], [true, true]),
            0.0
        );
        let e = FrameError {
            slip: 0.2,
            ..FrameError::default()
        };
        assert!(e.cost() > 0.0, "a slide alone has a cost");
    }

    #[test]
    fn only_a_lifted_foot_below_its_floor_costs() {
        let def = CharacterDef::humanoid();
        let layout = ErrorLayout::new(&def);
        let mut poses = vec![0.0f32; def.bodies.len() * 7];
        let [left, right] = [layout.feet[0], layout.feet[1]];
        poses[left * 7 + 1] = 0.20;
        poses[right * 7 + 1] = 0.10;
        // Left 5 cm under its floor, right 5 cm over its own.
        let u = layout.under(&poses, [0.25, 0.05], [true, true]);
        assert!((u - 0.05).abs() < 1e-6, "{u}");
        // A foot not in a lifted step costs nothing, however low.
        assert_eq!(layout.under(&poses, [0.25, 0.5], [false, false]), 0.0);
        assert_eq!(layout.feet_heights(&poses), [0.20, 0.10]);
    }
}
