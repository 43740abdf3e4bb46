//! End-effector goals (section 8.1): feet and hands placed in the character frame, solved by
//! analytic IK into joint targets once per animation frame, and pulled towards their goals by
//! virtual forces (Jacobian transpose) every physics step: the swing foot through its leg up
//! to the pelvis, a hand through its arm up to the torso.
//!
//! A goal position is an offset from the limb's rest point in the character frame: the sole
//! point under the ankle for a foot, the end of the forearm for a hand. So (0, 0.1, 0.2) lifts
//! a foot 10 cm and moves it 20 cm forward of where it stands at rest. A foot's goal is only
//! solved while that foot swings; a planted (stance) foot ignores it.

use rapier3d::prelude::*;

use crate::anim::ik::solve_two_link;
use crate::character::CharacterDef;
use crate::control::chain::{apply_joint_torque, chain_to, joint_position};
use crate::control::heading::HeadingFrame;
use crate::control::targets::{ControlTargets, Limb, TargetFrame};
use crate::math::{angles_from_quat, quat_from_angles, Quat};
use crate::physics::{CharacterMut, CharacterRef, Sensors};

/// A planted foot: both feet in double support, else the stance foot.
fn is_stance_foot(targets: &ControlTargets, limb: Limb) -> bool {
    let foot = matches!(limb, Limb::LeftFoot | Limb::RightFoot);
    foot && (targets.double_support || targets.stance_left == (limb == Limb::LeftFoot))
}

/// One limb's joints and geometry, found by name (`<side>_hip`, `<side>_knee`, ...).
#[derive(Debug, Clone)]
struct LimbDef {
    upper_joint: usize,
    mid_joint: usize,
    /// The ankle, for feet (hands have no wrist).
    end_joint: Option<usize>,
    end_body: usize,
    /// Stationary body the virtual force chain stops at (pelvis or torso).
    stop_body: usize,
    l1: f32,
    l2: f32,
    /// Rest position of the effector point (world at rest = character frame at rest).
    rest_point: Vector,
    /// From the effector point to the chain's end joint (ankle) at rest; zero for hands.
    to_end_joint: Vector,
    bend_sign: f32,
}

/// The limbs of a character and the goals of the current frame.
#[derive(Debug, Clone)]
pub struct Effectors {
    limbs: [Option<LimbDef>; 4],
    /// World goal of each effector point this frame, when its position is driven.
    goals: [Option<Vector>; 4],
    /// Joints from each limb's end body up to its stationary body (ankle, knee, hip).
    chains: [Vec<usize>; 4],
    /// This frame's world root goal and the planted legs holding it, when driven.
    root_goal: Option<(Vector, Vec<Limb>)>,
    /// Kinematic playback poses planted feet by their goals too (nothing drifts there: the
    /// stance foot is pinned); the simulation leaves planted feet where they are.
    pub planted_feet_follow_goals: bool,
}

fn v(a: [f32; 3]) -> Vector {
    Vector::new(a[0], a[1], a[2])
}

impl Effectors {
    pub fn new(def: &CharacterDef) -> Self {
        let limb = |l: Limb| -> Option<LimbDef> {
            let side = if matches!(l, Limb::LeftFoot | Limb::LeftHand) {
                "left"
            } else {
                "right"
            };
            let foot = matches!(l, Limb::LeftFoot | Limb::RightFoot);
            let (u, m) = if foot {
                ("hip", "knee")
            } else {
                ("shoulder", "elbow")
            };
            let upper_joint = def.joint_index(&format!("{side}_{u}"))?;
            let mid_joint = def.joint_index(&format!("{side}_{m}"))?;
            let a0 = v(def.joints[upper_joint].anchor);
            let a1 = v(def.joints[mid_joint].anchor);
            let stop_body = def.body_index(&def.joints[upper_joint].parent)?;
            if foot {
                let end_joint = def.joint_index(&format!("{side}_ankle"))?;
                let end_body = def.body_index(&def.joints[end_joint].child)?;
                let a2 = v(def.joints[end_joint].anchor);
                let b = &def.bodies[end_body];
                let sole = Vector::new(a2.x, b.center[1] - b.size[1] * 0.5, a2.z);
                Some(LimbDef {
                    upper_joint,
                    mid_joint,
                    end_joint: Some(end_joint),
                    end_body,
                    stop_body,
                    l1: (a1 - a0).length(),
                    l2: (a2 - a1).length(),
                    rest_point: sole,
                    to_end_joint: a2 - sole,
                    bend_sign: 1.0,
                })
            } else {
                let end_body = def.body_index(&def.joints[mid_joint].child)?;
                let b = &def.bodies[end_body];
                let tip = Vector::new(b.center[0], b.center[1] - b.size[1] * 0.5, b.center[2]);
                Some(LimbDef {
                    upper_joint,
                    mid_joint,
                    end_joint: None,
                    end_body,
                    stop_body,
                    l1: (a1 - a0).length(),
                    l2: (tip - a1).length(),
                    rest_point: tip,
                    to_end_joint: Vector::ZERO,
                    bend_sign: -1.0,
                })
            }
        };
        let limbs = Limb::ALL.map(limb);
        let chains = std::array::from_fn(|i| {
            limbs[i]
                .as_ref()
                .map_or(Vec::new(), |l| chain_to(def, l.end_body, l.stop_body))
        });
        Effectors {
            limbs,
            goals: [None; 4],
            chains,
            root_goal: None,
            planted_feet_follow_goals: false,
        }
    }

    /// This frame's world goal of the root and the planted legs (IK-solved towards it).
    pub fn root_goal(&self) -> Option<(Vector, &[Limb])> {
        self.root_goal.as_ref().map(|(g, l)| (*g, l.as_slice()))
    }

    /// Joints from a limb's end body up to the body it hangs from, nearest first.
    pub fn chain(&self, limb: Limb) -> &[usize] {
        &self.chains[limb as usize]
    }

    /// World goal of a limb's effector point this frame.
    pub fn goal(&self, limb: Limb) -> Option<Vector> {
        self.goals[limb as usize]
    }

    /// Current world position of a limb's effector point.
    pub fn point(&self, world: CharacterRef<'_>, def: &CharacterDef, limb: Limb) -> Option<Vector> {
        let l = self.limbs[limb as usize].as_ref()?;
        let b = world.body(l.end_body);
        let c = v(def.bodies[l.end_body].center);
        Some(b.position().transform_point(l.rest_point - c))
    }

    /// Once per frame: solve IK for every limb with a position goal, writing its joint
    /// targets (upper joint in the heading frame, hinge and ankle local). `sensors` tells
    /// which feet are on the ground (for the root goal's legs).
    pub fn solve(
        &mut self,
        world: CharacterRef<'_>,
        def: &CharacterDef,
        sensors: &Sensors,
        targets: &mut ControlTargets,
    ) {
        let root = def.body_index(&def.root).expect("validated");
        let r = world.body(root);
        // Goals are relative to the ground under the root: on a step or a slope they rise with it.
        let frame = HeadingFrame::from_root(*r.rotation(), r.translation())
            .at_height(sensors.ground_height);
        self.root_goal = None;
        for limb in Limb::ALL {
            let i = limb as usize;
            self.goals[i] = None;
            let (Some(l), Some(offset)) = (self.limbs[i].as_ref(), targets.effectors[i].position)
            else {
                continue;
            };
            if is_stance_foot(targets, limb) && !self.planted_feet_follow_goals {
                // A planted foot stays where it is: its leg is driven by its joint targets,
                // the root position, the COM force and the torso torque (SIMBICON's stance
                // leg). Solving its goal relative to the moving root would walk it over the
                // ground after the body (a drift that feeds itself).
                continue;
            }
            let goal = frame.point_to_world(l.rest_point + v(offset));
            self.goals[i] = Some(goal);
            let end_rot = frame.rotation
                * quat_from_angles(targets.effectors[i].rotation.unwrap_or([0.0; 3]));
            let chain_goal = goal + end_rot * l.to_end_joint;
            let root_pos = joint_position(world, def, l.upper_joint);
            let lateral = frame.to_world(Vector::X);
            let s = solve_two_link(root_pos, chain_goal, l.l1, l.l2, l.bend_sign, lateral);
            let upper_heading = frame.rotation.inverse() * s.upper;
            let ju = &mut targets.joints[l.upper_joint];
            ju.angle = angles_from_quat(upper_heading);
            ju.frame = TargetFrame::Heading;
            targets.joints[l.mid_joint].angle = [s.hinge, 0.0, 0.0];
            if let Some(e) = l.end_joint {
                let lower = s.upper * Quat::from_rotation_x(s.hinge);
                let a = angles_from_quat(lower.inverse() * end_rot);
                targets.joints[e].angle = [a[0], 0.0, a[2]];
                targets.joints[e].frame = TargetFrame::Local;
            }
        }
        if let Some(offset) = targets.root_position {
            self.solve_root(world, def, root, sensors, &frame, targets, v(offset));
        }
    }

    /// Root position goal (section 8.1): an offset of the root from its rest placement above
    /// the stance foot (or the middle of both feet in double support), in the character
    /// frame. The planted stance legs are solved by IK from the root goal (with the root
    /// rotation goal) down to where their ankles are now, each foot at its effector rotation
    /// goal (flat without one: a rotation goal alone tilts a planted foot, e.g. for toe-off).
    /// The goal's height is taken from the feet's current height, so a raised heel lifts the
    /// root with it and in the air the goal sets the legs' shape rather than a height. A leg
    /// whose foot is on the ground is held relative to the root (it carries the root's
    /// orientation); one whose foot is off the ground is held in the heading frame, so it
    /// lands where the goal puts it however the body turns in the air.
    #[allow(clippy::too_many_arguments)]
    fn solve_root(
        &mut self,
        world: CharacterRef<'_>,
        def: &CharacterDef,
        root: usize,
        sensors: &Sensors,
        frame: &HeadingFrame,
        targets: &mut ControlTargets,
        offset: Vector,
    ) {
        let stance: Vec<Limb> = [Limb::LeftFoot, Limb::RightFoot]
            .into_iter()
            .filter(|&l| {
                // A planted foot already posed by its own goal is not solved again.
                is_stance_foot(targets, l)
                    && !(self.planted_feet_follow_goals
                        && targets.effectors[l as usize].position.is_some())
            })
            .filter(|&l| self.limbs[l as usize].is_some())
            .collect();
        if stance.is_empty() {
            return;
        }
        let n = stance.len() as f32;
        let mut now = Vector::ZERO;
        let mut rest = Vector::ZERO;
        for &l in &stance {
            now += self.point(world, def, l).unwrap_or(Vector::ZERO) / n;
            rest += self.limbs[l as usize]
                .as_ref()
                .map_or(Vector::ZERO, |d| d.rest_point)
                / n;
        }
        let root_rest = v(def.bodies[root].center);
        let root_rot = frame.rotation * quat_from_angles(targets.root_rotation.unwrap_or([0.0; 3]));
        let root_goal = now + frame.rotation * (root_rest - rest + offset);
        let lateral = frame.to_world(Vector::X);
        self.root_goal = Some((root_goal, stance.clone()));
        for l in stance {
            let Some(d) = self.limbs[l as usize].as_ref() else {
                continue;
            };
            let Some(ankle) = d.end_joint else { continue };
            let hip_world =
                root_goal + root_rot * (v(def.joints[d.upper_joint].anchor) - root_rest);
            let ankle_now = joint_position(world, def, ankle);
            let s = solve_two_link(hip_world, ankle_now, d.l1, d.l2, d.bend_sign, lateral);
            let down = def
                .feet
                .iter()
                .position(|f| f == l.name())
                .and_then(|k| sensors.feet.get(k))
                .is_none_or(|f| f.in_contact);
            let ju = &mut targets.joints[d.upper_joint];
            if down {
                ju.angle = angles_from_quat(root_rot.inverse() * s.upper);
                ju.frame = TargetFrame::Local;
            } else {
                ju.angle = angles_from_quat(frame.rotation.inverse() * s.upper);
                ju.frame = TargetFrame::Heading;
            }
            targets.joints[d.mid_joint].angle = [s.hinge, 0.0, 0.0];
            let lower = s.upper * Quat::from_rotation_x(s.hinge);
            let foot = targets.effectors[l as usize].rotation.unwrap_or([0.0; 3]);
            let a = angles_from_quat(lower.inverse() * frame.rotation * quat_from_angles(foot));
            targets.joints[ankle].angle = [a[0], 0.0, a[2]];
            targets.joints[ankle].frame = TargetFrame::Local;
        }
    }

    /// Every physics step: virtual forces pulling the swing foot and the hands to their goals.
    /// Returns the sum of joint torque magnitudes applied.
    pub fn apply_forces(
        &self,
        world: &mut CharacterMut<'_>,
        def: &CharacterDef,
        targets: &ControlTargets,
    ) -> f32 {
        let g = &targets.gains;
        let mut total = 0.0;
        for limb in Limb::ALL {
            let i = limb as usize;
            let foot = matches!(limb, Limb::LeftFoot | Limb::RightFoot);
            let (kp, kd) = if foot {
                (g.swing_kp, g.swing_kd)
            } else {
                (g.hand_kp, g.hand_kd)
            };
            if kp <= 0.0 && kd <= 0.0 {
                continue;
            }
            if foot {
                let is_stance =
                    targets.double_support || (targets.stance_left == (limb == Limb::LeftFoot));
                if is_stance {
                    continue;
                }
            }
            let (Some(l), Some(goal)) = (self.limbs[i].as_ref(), self.goals[i]) else {
                continue;
            };
            let Some(p) = self.point(world.view(), def, limb) else {
                continue;
            };
            let body = world.body(l.end_body);
            let vel = body.velocity_at_point(p);
            let f = (goal - p) * kp - vel * kd;
            for j in chain_to(def, l.end_body, l.stop_body) {
                let x = joint_position(world.view(), def, j);
                // Moves the effector (child side of every joint in the chain).
                let tau = (p - x).cross(f);
                total += apply_joint_torque(world, j, -tau);
            }
        }
        total
    }
}
