//! How much bigger and heavier a character is than the shipped humanoid, and what that does
//! to a graph's gains, so one graph can drive characters of many sizes (the `body_scale`
//! node).
//!
//! The rule is dynamic similarity (Froude scaling), the same rule the derived servo gains
//! follow (`gains.rs`): a character `l` times as long and `m` times as heavy makes the same
//! motion `sqrt(l)` times slower, so a length scales by `l`, a time by `sqrt(l)`, a torque by
//! `m l`, a force by `m`, and an acceleration not at all; gains follow from their units. The
//! length is the leg's (hip anchor to sole at rest): it sets how high a pelvis goes and how
//! far a foot reaches. Every factor is exactly 1 for the humanoid itself, so a graph
//! rewritten with them moves the humanoid bit for bit as before.

use super::model::CharacterDef;

/// Froude factors of a character relative to the humanoid (each 1 for the humanoid).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyScale {
    /// Leg length over the humanoid's (positions, offsets, reach).
    pub length: f32,
    /// Total mass over the humanoid's.
    pub mass: f32,
    /// `sqrt(length)`: durations.
    pub time: f32,
    /// `mass * length`: stiffness in N m/rad (torso and servo gains, torque limits).
    pub torque_gain: f32,
    /// `mass * length * time`: damping in N m s/rad.
    pub torque_damping: f32,
    /// `mass / length`: stiffness in N/m (hand and foot virtual forces).
    pub force_gain: f32,
    /// `mass / time`: damping in N s/m.
    pub force_damping: f32,
    /// `1 / length`: stiffness per kilogram, 1/s^2 (the M-scaled COM and root forces).
    pub accel_gain: f32,
    /// `1 / time`: damping per kilogram, 1/s.
    pub accel_damping: f32,
}

impl BodyScale {
    /// The factors of `def` (a valid character) relative to the shipped humanoid.
    pub fn of(def: &CharacterDef) -> Self {
        let reference = CharacterDef::humanoid();
        Self::relative(def, &reference)
    }

    fn relative(def: &CharacterDef, reference: &CharacterDef) -> Self {
        let length = leg_length(def) / leg_length(reference);
        let mass = def.total_mass() / reference.total_mass();
        let time = libm::sqrtf(length);
        Self {
            length,
            mass,
            time,
            torque_gain: mass * length,
            torque_damping: mass * length * time,
            force_gain: mass / length,
            force_damping: mass / time,
            accel_gain: 1.0 / length,
            accel_damping: 1.0 / time,
        }
    }
}

/// Height of the hip above the sole at rest (metres): from the first foot, up the joints to
/// the one hanging from the root; its anchor's height over the foot box's bottom. A
/// character without feet, or whose first foot does not hang from the root, measures its
/// root's centre over its lowest box instead.
pub fn leg_length(def: &CharacterDef) -> f32 {
    let lowest = def
        .bodies
        .iter()
        .map(|b| b.center[1] - 0.5 * b.size[1])
        .fold(f32::MAX, f32::min);
    let root_height = || {
        def.body_index(&def.root)
            .map_or(1.0, |r| def.bodies[r].center[1] - lowest)
    };
    let Some(foot) = def.feet.first().and_then(|f| def.body_index(f)) else {
        return root_height();
    };
    let sole = def.bodies[foot].center[1] - 0.5 * def.bodies[foot].size[1];
    let mut body = foot;
    // a valid character's joints form a tree, so this climbs at most once per body
    for _ in 0..def.bodies.len() {
        let Some(j) = def.parent_joint_of(body) else {
            break;
        };
        let joint = &def.joints[j];
        if joint.parent == def.root {
            return (joint.anchor[1] - sole).max(f32::EPSILON);
        }
        match def.body_index(&joint.parent) {
            Some(p) => body = p,
            None => break,
        }
    }
    root_height().max(f32::EPSILON)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_humanoid_is_exactly_one() {
        let s = BodyScale::of(&CharacterDef::humanoid());
        for v in [
            s.length,
            s.mass,
            s.time,
            s.torque_gain,
            s.torque_damping,
            s.force_gain,
            s.force_damping,
            s.accel_gain,
            s.accel_damping,
        ] {
            assert_eq!(v, 1.0);
        }
        assert!((leg_length(&CharacterDef::humanoid()) - 0.925).abs() < 1e-6);
    }

    #[test]
    fn a_humanoid_twice_as_long_and_eight_times_as_heavy() {
        let mut big = CharacterDef::humanoid();
        for b in big.bodies.iter_mut() {
            b.size = b.size.map(|x| 2.0 * x);
            b.center = b.center.map(|x| 2.0 * x);
            b.mass *= 8.0;
        }
        for j in big.joints.iter_mut() {
            j.anchor = j.anchor.map(|x| 2.0 * x);
        }
        let s = BodyScale::of(&big);
        let near = |a: f32, b: f32| (a - b).abs() < 1e-4 * b.abs().max(1.0);
        assert!(near(s.length, 2.0) && near(s.mass, 8.0), "{s:?}");
        assert!(near(s.time, 2f32.sqrt()));
        assert!(near(s.torque_gain, 16.0) && near(s.force_gain, 4.0));
        assert!(near(s.accel_gain, 0.5) && near(s.accel_damping, 1.0 / 2f32.sqrt()));
        // the same rule as the derived servo gains: kp scales as m l (s^4 for s^3 mass)
        assert!(near(s.torque_damping, 16.0 * 2f32.sqrt()));
    }
}
