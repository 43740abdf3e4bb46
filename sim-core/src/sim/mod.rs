//! `Simulation`: one character in one world, driven by control targets at the animation rate
//! and stepped at the physics rate. The graph (T-DAG) plugs in as the source of targets.

mod fall;
mod kinematic;
pub mod motion;
pub mod record;
mod support;

use rapier3d::prelude::*;

use crate::character::{forward_kinematics, BodyPose, CharacterDef};
use crate::control::balance::Balance;
use crate::control::effectors::Effectors;
use crate::control::gravity::GravityComp;
use crate::control::heading::HeadingFrame;
use crate::control::{pd, ControlTargets};
use crate::error::Error;
use crate::graph::{self, GraphFile, Plan, PlanState};
use crate::math::Quat;
use crate::physics::anchor::FootAnchor;
use crate::physics::measure::{self, SensorLayout};
use crate::physics::{PhysicsSettings, Push, Sensors, World};

pub use fall::FallRule;

/// Rates and solver settings of a simulation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimSettings {
    pub physics: PhysicsSettings,
    /// Animation (graph evaluation) rate, Hz.
    pub anim_hz: f32,
    /// Pose by forward kinematics every frame instead of simulating (mocap playback).
    pub kinematic: bool,
}

impl Default for SimSettings {
    fn default() -> Self {
        Self {
            physics: PhysicsSettings::default(),
            anim_hz: 60.0,
            kinematic: false,
        }
    }
}

impl SimSettings {
    /// Physics steps per animation frame (at least one).
    pub fn steps_per_frame(&self) -> u32 {
        ((self.physics.hz / self.anim_hz).round() as u32).max(1)
    }
}

/// The character's pose at time 0 for a graph: its joint targets at t = 0 (heading-frame
/// ones relative to an upright root), by forward kinematics, standing on the ground.
fn initial_pose(
    def: &CharacterDef,
    plan: &Plan,
    rest: &ControlTargets,
    sensors: &Sensors,
) -> Vec<BodyPose> {
    let mut targets = rest.clone();
    let mut state = plan.new_state();
    plan.evaluate(&mut state, 0.0, sensors, &mut targets);
    let mut local: Vec<Quat> = (0..def.joints.len())
        .map(|j| pd::local_target(&targets, j, Quat::IDENTITY, Quat::IDENTITY))
        .collect();
    // Heading-frame joints are relative to the upright heading: undo their parents' rotation.
    for _ in 0..2 {
        let poses = forward_kinematics(def, &local);
        for (j, joint) in def.joints.iter().enumerate() {
            if targets.joints[j].frame == crate::control::TargetFrame::Heading {
                let p = def.body_index(&joint.parent).expect("validated");
                local[j] = pd::local_target(&targets, j, poses[p].rotation, Quat::IDENTITY);
            }
        }
    }
    forward_kinematics(def, &local)
}

/// Simulation settings from a graph file's settings.
pub fn sim_settings(s: &graph::Settings) -> SimSettings {
    SimSettings {
        physics: PhysicsSettings {
            hz: s.physics_hz,
            solver_iterations: s.solver_iterations,
            ..PhysicsSettings::default()
        },
        anim_hz: s.anim_hz,
        kinematic: s.kinematic,
    }
}

/// A push resolved to a body index.
#[derive(Debug, Clone)]
struct ActivePush {
    body: usize,
    push: Push,
}

/// One running simulation. Everything that changes while stepping lives here; the character
/// definition and settings do not change.
pub struct Simulation {
    def: CharacterDef,
    settings: SimSettings,
    layout: SensorLayout,
    balance: Balance,
    effectors: Effectors,
    gravity_comp: GravityComp,
    world: World,
    /// Targets before the graph writes anything this frame.
    rest: ControlTargets,
    targets: ControlTargets,
    sensors: Sensors,
    steps: u64,
    pushes: Vec<ActivePush>,
    drag: Option<(usize, Vector)>,
    fall_rule: FallRule,
    fall_time: Option<f32>,
    blown_up: Option<Error>,
    torque_sum: f64,
    /// The compiled graph driving the targets, and its changing values.
    plan: Option<(Plan, PlanState)>,
    /// Static-friction anchors of the feet, in `def.feet` order.
    anchors: Vec<FootAnchor>,
    /// Where the bodies start on reset (the graph's pose at time 0), or the rest pose.
    initial_pose: Option<Vec<BodyPose>>,
    /// Animation frames since reset.
    frames: u64,
    /// What kinematic playback remembers between frames.
    kinematic: kinematic::KinematicState,
}

impl Simulation {
    /// A simulation of `def` at rest, with rest targets.
    pub fn new(def: CharacterDef, settings: SimSettings) -> Self {
        let layout = SensorLayout::new(&def);
        let balance = Balance::new(&def, &layout);
        let effectors = Effectors::new(&def);
        let gravity_comp = GravityComp::new(&def, &layout);
        let world = World::new(&def, settings.physics, None);
        let rest = ControlTargets::rest(def.joints.len());
        let mut sim = Simulation {
            targets: rest.clone(),
            rest,
            sensors: Sensors::default(),
            balance,
            effectors,
            gravity_comp,
            layout,
            world,
            settings,
            def,
            steps: 0,
            pushes: Vec::new(),
            drag: None,
            fall_rule: FallRule::default(),
            fall_time: None,
            blown_up: None,
            torque_sum: 0.0,
            plan: None,
            frames: 0,
            initial_pose: None,
            anchors: Vec::new(),
            kinematic: Default::default(),
        };
        sim.anchors = vec![FootAnchor::default(); sim.layout.feet.len()];
        sim.sensors = measure::measure(&sim.world, &sim.layout, true, 0.0, 0.0);
        sim
    }

    /// Back to the rest pose at time 0, keeping the targets' source (the caller re-evaluates).
    pub fn reset(&mut self) {
        self.world = World::new(
            &self.def,
            self.settings.physics,
            self.initial_pose.as_deref(),
        );
        self.targets = self.rest.clone();
        self.steps = 0;
        self.pushes.clear();
        self.drag = None;
        self.fall_time = None;
        self.blown_up = None;
        self.torque_sum = 0.0;
        self.frames = 0;
        self.kinematic = Default::default();
        self.anchors = vec![FootAnchor::default(); self.layout.feet.len()];
        self.balance.last_target = None;
        self.balance.last_force = Vector::ZERO;
        if let Some((plan, state)) = &mut self.plan {
            *state = plan.new_state();
        }
        self.sensors = measure::measure(&self.world, &self.layout, true, 0.0, 0.0);
    }

    /// A simulation of the built-in humanoid driven by a graph file's text.
    pub fn from_graph_json(text: &str) -> Result<Self, Error> {
        let file = graph::load(text)?;
        Self::from_graph(&file, CharacterDef::humanoid())
    }

    /// A simulation of `def` driven by `file` (compiled against it).
    pub fn from_graph(file: &GraphFile, def: CharacterDef) -> Result<Self, Error> {
        let plan = graph::compile(file, &def)?;
        let settings = sim_settings(plan.settings());
        let mut sim = Simulation::new(def, settings);
        sim.initial_pose = Some(initial_pose(&sim.def, &plan, &sim.rest, &sim.sensors));
        let state = plan.new_state();
        sim.plan = Some((plan, state));
        // Start in the graph's pose at time 0.
        sim.reset();
        Ok(sim)
    }

    /// Hot swap: replace the graph between frames without resetting the character. Node
    /// values (clocks, memories) of nodes that still exist carry over. Rates stay as they are.
    pub fn load_graph_json(&mut self, text: &str) -> Result<(), Error> {
        let file = graph::load(text)?;
        let plan = graph::compile(&file, &self.def)?;
        let state = match &self.plan {
            Some((old, old_state)) => plan.carry_over(old, old_state),
            None => plan.new_state(),
        };
        self.plan = Some((plan, state));
        Ok(())
    }

    /// The compiled graph and its state, if a graph drives this simulation.
    pub fn plan(&self) -> Option<(&Plan, &PlanState)> {
        self.plan.as_ref().map(|(p, s)| (p, s))
    }

    /// Animation frames since reset.
    pub fn frames(&self) -> u64 {
        self.frames
    }

    /// One animation frame: evaluate the graph at the controller time (reading the sensors of
    /// the previous physics step), then hold its targets for the frame's physics steps.
    pub fn step_frame(&mut self) -> Result<(), Error> {
        if let Some(e) = &self.blown_up {
            return Err(e.clone());
        }
        if let Some((plan, state)) = &mut self.plan {
            let t = (self.frames as f64 / self.settings.anim_hz as f64) as f32;
            self.targets.clone_from(&self.rest);
            plan.evaluate(state, t, &self.sensors, &mut self.targets);
        }
        if self.settings.kinematic {
            self.step_frame_kinematic();
            return Ok(());
        }
        self.effectors.planted_feet_follow_goals = false;
        self.effectors
            .solve(&self.world, &self.def, &self.sensors, &mut self.targets);
        self.frames += 1;
        self.step_frame_physics()
    }

    pub fn character(&self) -> &CharacterDef {
        &self.def
    }
    pub fn settings(&self) -> &SimSettings {
        &self.settings
    }
    /// Switch between simulating and kinematic playback (`mnet run --kinematic`); takes
    /// effect from the next frame, the character stays where it is.
    pub fn set_kinematic(&mut self, on: bool) {
        self.settings.kinematic = on;
    }
    pub fn world(&self) -> &World {
        &self.world
    }
    pub fn sensors(&self) -> &Sensors {
        &self.sensors
    }
    /// The rest targets the graph starts from each frame.
    pub fn rest_targets(&self) -> &ControlTargets {
        &self.rest
    }
    /// Replace the targets held until the next frame.
    pub fn set_targets(&mut self, targets: ControlTargets) {
        self.targets = targets;
    }
    pub fn targets(&self) -> &ControlTargets {
        &self.targets
    }
    /// Physics steps taken since reset.
    pub fn steps(&self) -> u64 {
        self.steps
    }
    /// Sim time in seconds.
    pub fn time(&self) -> f32 {
        (self.steps as f64 / self.settings.physics.hz as f64) as f32
    }
    /// When the character first fell (pelvis too low or a bad contact), if it did.
    pub fn fall_time(&self) -> Option<f32> {
        self.fall_time
    }
    /// Mean total joint torque per step since reset (N m).
    pub fn mean_total_torque(&self) -> f32 {
        if self.steps == 0 {
            0.0
        } else {
            (self.torque_sum / self.steps as f64) as f32
        }
    }

    /// Schedule a push; an unknown body is an error naming it.
    pub fn push(&mut self, push: Push) -> Result<(), Error> {
        let body = self.body_index(&push.body)?;
        self.pushes.push(ActivePush { body, push });
        Ok(())
    }

    /// Hold a force on a body until `clear_drag` (mouse dragging in the viewer).
    pub fn set_drag(&mut self, body: &str, force: [f32; 3]) -> Result<(), Error> {
        let i = self.body_index(body)?;
        self.drag = Some((i, Vector::from(force)));
        Ok(())
    }
    pub fn clear_drag(&mut self) {
        self.drag = None;
    }

    fn body_index(&self, name: &str) -> Result<usize, Error> {
        self.def.body_index(name).ok_or_else(|| {
            let names: Vec<&str> = self.def.bodies.iter().map(|b| b.name.as_str()).collect();
            Error::invalid(
                format!("body \"{name}\""),
                format!("no such body; the character has {}", names.join(", ")),
            )
        })
    }

    /// Advance one physics step with the current targets. After a blow-up every call returns
    /// the same error and nothing moves.
    pub fn step(&mut self) -> Result<(), Error> {
        if let Some(e) = &self.blown_up {
            return Err(e.clone());
        }
        let t = self.time();
        self.world.reset_forces();
        for p in &self.pushes {
            if p.push.active_at(t) {
                self.world.add_force(p.body, Vector::from(p.push.force));
            }
        }
        self.pushes.retain(|p| t < p.push.at + p.push.duration);
        if let Some((i, f)) = self.drag {
            self.world.add_force(i, f);
        }
        let mu = self.settings.physics.ground_friction;
        for (k, anchor) in self.anchors.iter_mut().enumerate() {
            let body = self.layout.feet[k];
            let s = self.def.bodies[body].size;
            let normal = self.sensors.feet.get(k).map_or(0.0, |f| f.normal_force);
            anchor.apply(
                &mut self.world,
                body,
                [s[0] * 0.5, s[1] * 0.5, s[2] * 0.5],
                normal,
                mu,
            );
        }
        let root = self.world.body(self.layout.root);
        let frame = HeadingFrame::from_root(*root.rotation(), root.translation());
        pd::apply(&mut self.world, &self.def, &self.targets, frame.rotation);
        let com = Vector::from(self.sensors.com);
        let com_vel = Vector::from(self.sensors.com_velocity);
        let foot_force: Vec<f32> = self.sensors.feet.iter().map(|f| f.normal_force).collect();
        let mut vf_torque = self.balance.apply(
            &mut self.world,
            &self.def,
            &self.layout,
            &self.targets,
            com,
            com_vel,
            &foot_force,
        );
        vf_torque += self
            .effectors
            .apply_forces(&mut self.world, &self.def, &self.targets);
        vf_torque += crate::control::root_force::apply(
            &mut self.world,
            &self.def,
            &self.targets,
            &self.effectors,
            self.layout.root,
            self.layout.total_mass,
        );
        let g = self.world.rapier.gravity;
        vf_torque += self
            .gravity_comp
            .apply(&mut self.world, &self.def, &self.targets, g);
        if let Err(e) = self.world.step(&self.def) {
            self.blown_up = Some(e.clone());
            return Err(e);
        }
        self.steps += 1;
        let torque = pd::motor_torque(&self.world, &self.def) + vf_torque;
        self.torque_sum += torque as f64;
        self.sensors = measure::measure(
            &self.world,
            &self.layout,
            self.targets.stance_left,
            self.time(),
            torque,
        );
        if self.fall_time.is_none() && self.fall_rule.fell(&self.sensors) {
            self.fall_time = Some(self.time());
        }
        Ok(())
    }

    /// Advance the physics steps of one animation frame, holding the current targets.
    pub fn step_frame_physics(&mut self) -> Result<(), Error> {
        for _ in 0..self.settings.steps_per_frame() {
            self.step()?;
        }
        Ok(())
    }

    /// World pose of every body: 7 floats each (px, py, pz, qx, qy, qz, qw), in body order.
    pub fn poses_into(&self, out: &mut Vec<f32>) {
        out.clear();
        for i in 0..self.def.bodies.len() {
            let b = self.world.body(i);
            let p = b.translation();
            let q = b.rotation();
            out.extend_from_slice(&[p.x, p.y, p.z, q.x, q.y, q.z, q.w]);
        }
    }

    /// World goal of a limb's effector this frame and its current distance from it (m).
    pub fn effector_error(&self, limb: crate::control::Limb) -> Option<([f32; 3], f32)> {
        let goal = self.effectors.goal(limb)?;
        let p = self.effectors.point(&self.world, &self.def, limb)?;
        Some((goal.into(), (goal - p).length()))
    }

    /// The COM goal on the floor and the COM virtual force (N) of the last step, if active.
    pub fn com_goal(&self) -> Option<([f32; 3], [f32; 3])> {
        self.balance
            .last_target
            .map(|t| (t.into(), self.balance.last_force.into()))
    }

    /// Body index of the root (pelvis).
    pub fn root_index(&self) -> usize {
        self.layout.root
    }
}
