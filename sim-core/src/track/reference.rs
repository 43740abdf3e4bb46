//! The clip played kinematically (the character posed by forward kinematics every frame,
//! the stance foot kept where it landed): the motion the simulated character must follow.

use crate::error::Error;
use crate::sim::Simulation;

/// Body poses after each frame: `poses[k]` holds 7 floats per body (px, py, pz, qx, qy, qz,
/// qw), in body order, after frame `k`.
#[derive(Debug, Clone, PartialEq)]
pub struct Reference {
    pub poses: Vec<Vec<f32>>,
    /// The centre of mass after each frame (m) and its velocity (m/s, from the frame
    /// before; 0 at the first frame).
    pub com: Vec<[f32; 3]>,
    pub com_velocity: Vec<[f32; 3]>,
    /// What the balance feedback reads before each frame (the sensors of the frame before):
    /// the COM from the stance foot and the COM velocity, both in the character frame.
    pub com_from_stance: Vec<[f32; 3]>,
    pub com_velocity_local: Vec<[f32; 3]>,
}

impl Reference {
    /// Play `frames` frames of `sim`'s graph kinematically from its start (the simulation is
    /// left kinematic; the caller drops it).
    pub fn record(sim: &mut Simulation, frames: usize) -> Result<Self, Error> {
        sim.set_kinematic(true);
        let mut poses = Vec::with_capacity(frames);
        let mut com: Vec<[f32; 3]> = Vec::with_capacity(frames);
        let mut com_velocity = Vec::with_capacity(frames);
        let hz = sim.settings().anim_hz;
        let (mut from_stance, mut velocity_local) = (Vec::new(), Vec::new());
        for k in 0..frames {
            from_stance.push(sim.sensors().com_from_stance_local);
            velocity_local.push(sim.sensors().com_velocity_local);
            sim.step_frame()?;
            let mut p = Vec::new();
            sim.poses_into(&mut p);
            poses.push(p);
            let c = sim.sensors().com;
            let v = match k {
                0 => [0.0; 3],
                _ => {
                    let b = com[k - 1];
                    [(c[0] - b[0]) * hz, (c[1] - b[1]) * hz, (c[2] - b[2]) * hz]
                }
            };
            com.push(c);
            com_velocity.push(v);
        }
        Ok(Reference {
            poses,
            com,
            com_velocity,
            com_from_stance: from_stance,
            com_velocity_local: velocity_local,
        })
    }

    /// The poses after frame `k` (the last frame's after the clip ends).
    pub fn at(&self, k: usize) -> &[f32] {
        &self.poses[k.min(self.poses.len() - 1)]
    }

    /// The centre of mass and its velocity after frame `k`.
    pub fn com_at(&self, k: usize) -> ([f32; 3], [f32; 3]) {
        let k = k.min(self.com.len() - 1);
        (self.com[k], self.com_velocity[k])
    }

    /// The lowest height body `body` comes down to over the clip (m).
    pub fn lowest(&self, body: usize) -> f32 {
        self.poses
            .iter()
            .filter_map(|p| p.get(body * 7 + 1).copied())
            .fold(f32::INFINITY, f32::min)
    }

    /// Flat poses of every frame (for the browser's ghost of the clip).
    pub fn flat(&self) -> Vec<f32> {
        self.poses.concat()
    }
}
