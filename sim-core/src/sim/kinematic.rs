//! Kinematic playback (graph setting `kinematic`, `mnet run --kinematic`): every frame the
//! bodies are posed by forward kinematics from the frame's targets, with no dynamics.
//!
//! * Joints take their targets as the servos would reach them: heading-frame targets relative
//!   to the heading, each free axis clamped to its limit, locked axes straight.
//! * Effector goals are solved by the same analytic IK as in the simulation.
//! * The root takes the root rotation goal's tilt (x, z) and turns by its y from the heading
//!   it has, as the simulated torso servo reads it (so a graph that feeds it the turn still
//!   to make, desired heading less `root_state.heading`, faces the desired heading); its
//!   height is its rest height plus the root position goal's y, when one is set.
//! * The stance foot stays where it is on the ground (horizontally), so the character walks
//!   by its legs; then the whole body is lifted or lowered so its lowest corner touches the
//!   ground. A foot counts as in contact while its lowest corner is within 1 cm of it.
//! * Velocities are the frame-to-frame differences (the COM velocity sensor works); forces
//!   (foot pressure, torques) are not measured and read 0.

use rapier3d::prelude::*;

use crate::character::{lowest_corner, lowest_point, pose_tree, BodyPose};
use crate::control::pd;
use crate::error::Error;
use crate::math::{heading_of, motor_coordinates, quat_from_angles, Quat, Vec3};
use crate::physics::measure;

use super::Simulation;

/// A foot within this of the ground counts as in contact (m).
const CONTACT_HEIGHT: f32 = 0.01;

/// What kinematic playback remembers between frames.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct KinematicState {
    /// The stance foot (index in `def.feet`) and where its sole point is held (x, z).
    pin: Option<(usize, [f32; 2])>,
    /// The heading angle the root was given last frame (rad about +y; 0 at the start). Kept,
    /// not read back from the pose: a tilted pelvis reads a heading of its own (the CMU
    /// clip's, held at 0, reads -0.005 rad on average), which read back would add up.
    heading: f32,
}

/// `q` as the joint's servos can reach it: free axes clamped to their limits, others zero.
fn reachable(def: &crate::character::CharacterDef, j: usize, q: Quat) -> Quat {
    let joint = &def.joints[j];
    let c = motor_coordinates(q);
    let mut imag = [0.0f32; 3];
    for &axis in joint.kind.free_axes() {
        let mut a = c[axis];
        if let Some(l) = joint.limit(axis) {
            a = a.clamp(l[0], l[1]);
        }
        imag[axis] = libm::sinf(a * 0.5);
    }
    let w = (1.0 - imag.iter().map(|x| x * x).sum::<f32>())
        .max(0.0)
        .sqrt();
    Quat::from_xyzw(imag[0], imag[1], imag[2], w).normalize()
}

impl Simulation {
    /// Where the bodies go for the current targets, with the root at `root`.
    fn kinematic_poses(&self, root: BodyPose) -> Vec<BodyPose> {
        let def = &self.model.def;
        let heading = heading_of(root.rotation);
        pose_tree(def, root, |j, parent_rot| {
            reachable(
                def,
                j,
                pd::local_target(&self.state.targets, j, parent_rot, heading),
            )
        })
    }

    /// The sole point under the ankle of foot `k` in pose `p` (world).
    fn sole_point(&self, k: usize, p: &BodyPose) -> Vec3 {
        let body = self.model.layout.feet[k];
        let b = &self.model.def.bodies[body];
        let c = Vec3::from(b.center);
        let ankle = self
            .model
            .def
            .parent_joint_of(body)
            .map_or(c, |j| Vec3::from(self.model.def.joints[j].anchor));
        let local = Vec3::new(ankle.x - c.x, -b.size[1] * 0.5, ankle.z - c.z);
        p.position + p.rotation * local
    }

    fn write_poses(&mut self, poses: &[BodyPose], dt: f32) {
        for (i, p) in poses.iter().enumerate() {
            let h = self.world.characters[0].bodies[i];
            let b = &mut self.world.rapier.bodies[h];
            let (p0, q0) = (b.translation(), *b.rotation());
            let dq = crate::math::canonical(p.rotation * q0.inverse());
            b.set_position(Pose::from_parts(p.position, p.rotation), false);
            b.set_linvel((p.position - p0) / dt, false);
            b.set_angvel(dq.to_scaled_axis() / dt, false);
        }
    }

    /// Playback taking over from the simulation goes on from the heading the root has. At
    /// the start (no frame run yet) it is the start heading, 0: a start pose that tilts
    /// about two axes reads a heading of a few milliradians (the CMU clip's 0.005), which is
    /// tilt, not a turn.
    pub(super) fn keep_heading_in_playback(&mut self) {
        let root = self.world.body(self.model.layout.root).rotation();
        self.state.kinematic.heading = match self.state.frames {
            0 => 0.0,
            _ => crate::math::heading_angle(*root),
        };
    }

    /// One animation frame of kinematic playback (the graph has been evaluated).
    pub(super) fn step_frame_kinematic(&mut self) -> Result<(), Error> {
        let dt = 1.0 / self.model.settings.anim_hz;
        let root_index = self.model.layout.root;
        let rest_y = self.model.def.bodies[root_index].center[1];
        let now = self.world.body(root_index).translation();
        let [rx, turn, rz] = self.state.targets.root_rotation.unwrap_or([0.0; 3]);
        let heading = self.state.kinematic.heading + turn;
        self.state.kinematic.heading = heading;
        // As the torso servo's goal: the heading, then the tilt in its frame.
        let rotation = Quat::from_rotation_y(heading) * quat_from_angles([rx, 0.0, rz]);
        let y = self
            .state
            .targets
            .root_position
            .map_or(now.y, |p| rest_y + p[1]);
        let root = BodyPose {
            position: Vec3::new(now.x, y, now.z),
            rotation,
        };
        // Place the limbs first so IK measures from this frame's root, then solve and repose.
        let first = self.kinematic_poses(root);
        self.write_poses(&first, dt);
        self.state.effectors.planted_feet_follow_goals = true;
        self.state.effectors.solve(
            self.world.character(0),
            &self.model.def,
            &self.state.sensors,
            &mut self.state.targets,
        );
        let mut poses = self.kinematic_poses(root);
        let stance = if self.state.targets.stance_left { 0 } else { 1 };
        let stance = stance.min(self.model.layout.feet.len().saturating_sub(1));
        if !self.model.layout.feet.is_empty() {
            let sole = self.sole_point(stance, &poses[self.model.layout.feet[stance]]);
            let pin = match self.state.kinematic.pin {
                Some((k, at)) if k == stance => at,
                _ => [sole.x, sole.z],
            };
            self.state.kinematic.pin = Some((stance, pin));
            let shift = Vec3::new(pin[0] - sole.x, 0.0, pin[1] - sole.z);
            for p in &mut poses {
                p.position += shift;
            }
        }
        let lowest = lowest_point(&self.model.def, &poses);
        for p in &mut poses {
            p.position.y -= lowest;
        }
        if let Some((b, _)) = poses
            .iter()
            .enumerate()
            .find(|(_, p)| !(p.position.is_finite() && p.rotation.is_finite()))
        {
            return Err(self.blow_up(format!(
                "kinematic playback posed body \"{}\" at a non-finite place at {:.3} s",
                self.model.def.bodies[b].name,
                self.time()
            )));
        }
        self.write_poses(&poses, dt);
        self.state.steps += self.model.settings.steps_per_frame() as u64;
        self.state.frames += 1;
        let mut s = measure::measure(
            self.world.character(0),
            &self.model.layout,
            self.state.targets.stance_left,
            self.time(),
            0.0,
        );
        s.bad_contact = false;
        for (b, p) in poses.iter().enumerate() {
            let low = lowest_corner(&self.model.def, b, p);
            match self.model.layout.feet.iter().position(|&f| f == b) {
                Some(k) => {
                    let c = self.sole_point(k, p);
                    s.feet[k].in_contact = low < CONTACT_HEIGHT;
                    s.feet[k].center_of_pressure = [c.x, c.y, c.z];
                }
                None => s.bad_contact |= low < CONTACT_HEIGHT * 0.1,
            }
        }
        self.state.sensors = s;
        if self.state.fall_time.is_none() && self.model.fall_rule.fell(&self.state.sensors) {
            self.state.fall_time = Some(self.time());
        }
        self.state.sensors.fallen = self.state.fall_time.is_some();
        Ok(())
    }
}
