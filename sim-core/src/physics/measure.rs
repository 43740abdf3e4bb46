//! Computes `Sensors` from the world after a step.

use rapier3d::prelude::*;

use crate::character::CharacterDef;
use crate::control::heading::HeadingFrame;
use crate::physics::sensors::{FootContact, Sensors};
use crate::physics::CharacterRef;

/// Index lookups computed once per character.
#[derive(Debug, Clone)]
pub struct SensorLayout {
    pub root: usize,
    /// Body index of each foot, in `def.feet` order.
    pub feet: Vec<usize>,
    pub masses: Vec<f32>,
    pub total_mass: f32,
}

impl SensorLayout {
    pub fn new(def: &CharacterDef) -> Self {
        let masses: Vec<f32> = def.bodies.iter().map(|b| b.mass).collect();
        Self {
            root: def.body_index(&def.root).expect("validated"),
            feet: def
                .feet
                .iter()
                .map(|f| def.body_index(f).expect("validated"))
                .collect(),
            total_mass: masses.iter().sum(),
            masses,
        }
    }
}

/// COM position and velocity of the whole character (world frame).
pub fn center_of_mass(world: CharacterRef<'_>, layout: &SensorLayout) -> (Vector, Vector) {
    let mut p = Vector::ZERO;
    let mut v = Vector::ZERO;
    for (i, &m) in layout.masses.iter().enumerate() {
        let b = world.body(i);
        p += b.center_of_mass() * m;
        v += b.linvel() * m;
    }
    (p / layout.total_mass, v / layout.total_mass)
}

/// Read every sensor. `stance_left` picks the stance foot; `torque` is the total joint torque
/// applied in the step just taken.
pub fn measure(
    world: CharacterRef<'_>,
    layout: &SensorLayout,
    stance_left: bool,
    time: f32,
    torque: f32,
) -> Sensors {
    let (com, com_vel) = center_of_mass(world, layout);
    let root = world.body(layout.root);
    let frame = HeadingFrame::from_root(*root.rotation(), root.translation());
    let mut feet = vec![FootContact::default(); layout.feet.len()];
    let mut cop_acc = vec![(Vector::ZERO, 0.0f32); layout.feet.len()];
    let mut bad_contact = false;
    let dt = world.dt();
    // Only this character's pairs with the ground: contacts with other characters (or
    // another's foot on this one) are not ground contacts. Looked up from the character's
    // colliders, whose few pairs are cheap to search, whereas the ground pairs with every
    // body of every character in a crowd. Each foot has one ground pair, so its sums do not
    // depend on the order the pairs are visited in.
    for (body, &collider) in world.character.colliders.iter().enumerate() {
        let Some(pair) = world
            .rapier
            .narrow_phase
            .contact_pair(collider, world.ground)
        else {
            continue;
        };
        if !pair.has_any_active_contact() {
            continue;
        }
        match layout.feet.iter().position(|&f| f == body) {
            Some(k) => {
                let force = pair.total_impulse().length() / dt;
                feet[k].in_contact = true;
                feet[k].normal_force += force;
                // Centre of pressure: contact points weighted by their normal impulses.
                let pos = world.rapier.colliders[collider].position();
                let is_first = pair.collider1 == collider;
                for m in pair.manifolds().iter() {
                    for c in &m.points {
                        let local = if is_first { c.local_p1 } else { c.local_p2 };
                        let w = c.data.impulse.abs();
                        cop_acc[k].0 += pos.transform_point(local) * w;
                        cop_acc[k].1 += w;
                    }
                }
            }
            None => bad_contact = true,
        }
    }
    for (k, foot) in feet.iter_mut().enumerate() {
        let (sum, w) = cop_acc[k];
        let centre = world.body(layout.feet[k]).translation();
        let p = if w > 0.0 { sum / w } else { centre };
        foot.center_of_pressure = [p.x, p.y, p.z];
        foot.position = centre.into();
    }
    let stance = if stance_left {
        0
    } else {
        layout.feet.len().min(2).saturating_sub(1)
    };
    let stance_pos = layout
        .feet
        .get(stance)
        .map(|&f| world.body(f).translation())
        .unwrap_or(Vector::ZERO);
    let from_stance = frame.to_local(Vector::new(
        com.x - stance_pos.x,
        com.y,
        com.z - stance_pos.z,
    ));
    let vel_local = frame.to_local(com_vel);
    Sensors {
        time,
        com: com.into(),
        com_velocity: com_vel.into(),
        com_velocity_local: vel_local.into(),
        com_from_stance_local: from_stance.into(),
        heading: crate::math::heading_angle(*root.rotation()),
        feet,
        bad_contact,
        total_torque: torque,
        root_height: root.translation().y,
    }
}
