//! Recording a run frame by frame (`mnet run --record`): body poses, the main sensors, the
//! effector goals and chosen graph ports, so a graph's behaviour can be inspected and plotted.

use serde::Serialize;
use std::collections::BTreeMap;

use crate::control::Limb;
use crate::error::Error;
use crate::graph::PortValue;

use super::Simulation;

/// One recorded animation frame.
#[derive(Debug, Clone, Serialize)]
pub struct FrameRecord {
    pub time: f32,
    /// 7 floats per body (px, py, pz, qx, qy, qz, qw), in `Recording::bodies` order.
    pub poses: Vec<f32>,
    pub com: [f32; 3],
    pub com_velocity: [f32; 3],
    pub root_height: f32,
    pub feet_contact: Vec<bool>,
    pub feet_force: Vec<f32>,
    pub bad_contact: bool,
    pub total_torque: f32,
    /// The COM goal on the floor and the COM virtual force, while balance is active.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub com_goal: Option<([f32; 3], [f32; 3])>,
    /// Distance of each driven effector from its goal (m), by limb name.
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub effector_error: BTreeMap<&'static str, f32>,
    /// Watched graph ports (`node.port`) and their values this frame.
    #[serde(skip_serializing_if = "BTreeMap::is_empty")]
    pub ports: BTreeMap<String, PortValue>,
}

/// A whole recording.
#[derive(Debug, Clone, Serialize)]
pub struct Recording {
    pub format: &'static str,
    pub anim_hz: f32,
    pub bodies: Vec<String>,
    pub frames: Vec<FrameRecord>,
}

/// Records frames of a simulation; `watch` lists graph ports as `node.port`.
pub struct Recorder {
    watch: Vec<String>,
    recording: Recording,
}

impl Recorder {
    /// A recorder for `sim`; an unknown watched port is an error naming it.
    pub fn new(sim: &Simulation, watch: &[String]) -> Result<Self, Error> {
        if let Some((plan, state)) = sim.plan() {
            let known: Vec<String> = plan
                .output_values(state)
                .iter()
                .map(|v| format!("{}.{}", v.node, v.port))
                .collect();
            for w in watch {
                if !known.contains(w) {
                    return Err(Error::invalid(
                        format!("--watch {w}"),
                        "no such node output in the graph",
                    ));
                }
            }
        } else if let Some(w) = watch.first() {
            return Err(Error::invalid(
                format!("--watch {w}"),
                "the simulation has no graph",
            ));
        }
        Ok(Recorder {
            watch: watch.to_vec(),
            recording: Recording {
                format: "mnet-record/1",
                anim_hz: sim.settings().anim_hz,
                bodies: sim
                    .character()
                    .bodies
                    .iter()
                    .map(|b| b.name.clone())
                    .collect(),
                frames: Vec::new(),
            },
        })
    }

    /// Append the simulation's current frame.
    pub fn capture(&mut self, sim: &Simulation) {
        let s = sim.sensors();
        let mut poses = Vec::new();
        sim.poses_into(&mut poses);
        let mut effector_error = BTreeMap::new();
        for limb in Limb::ALL {
            if let Some((_, e)) = sim.effector_error(limb) {
                effector_error.insert(limb.name(), e);
            }
        }
        let mut ports = BTreeMap::new();
        if let (false, Some((plan, state))) = (self.watch.is_empty(), sim.plan()) {
            for v in plan.output_values(state) {
                let key = format!("{}.{}", v.node, v.port);
                if self.watch.contains(&key) {
                    ports.insert(key, v.value);
                }
            }
        }
        self.recording.frames.push(FrameRecord {
            time: s.time,
            poses,
            com: s.com,
            com_velocity: s.com_velocity,
            root_height: s.root_height,
            feet_contact: s.feet.iter().map(|f| f.in_contact).collect(),
            feet_force: s.feet.iter().map(|f| f.normal_force).collect(),
            bad_contact: s.bad_contact,
            total_torque: s.total_torque,
            com_goal: sim.com_goal(),
            effector_error,
            ports,
        });
    }

    pub fn finish(self) -> Recording {
        self.recording
    }
}
