//! `Simulation`: one character in one world, driven by control targets at the animation rate
//! and stepped at the physics rate. The graph (T-DAG) plugs in as the source of targets.
//! `Crowd`: many characters of one model in one world, stepped by the same phases.

#[cfg(not(target_arch = "wasm32"))]
pub mod bench;
pub mod crowd;
mod fall;
pub mod inputs;
mod kinematic;
mod model;
pub mod motion;
pub mod phases;
#[cfg(not(target_arch = "wasm32"))]
pub mod profile;
pub mod record;
pub mod run;
mod state;
mod support;

use rapier3d::prelude::*;

use crate::character::{BodyPose, CharacterDef};
use crate::control::ControlTargets;
use crate::error::Error;
use crate::graph::{self, GraphFile, Plan, PlanState};
use crate::physics::{PhysicsSettings, Push, Sensors, World};

pub use crowd::Crowd;
pub use fall::FallRule;
pub use inputs::{parse_input_keys, parse_input_setting, InputKey, InputSchedule, InputValue};
pub use model::Model;
pub use phases::{NoClock, Phase, PhaseClock};
#[cfg(not(target_arch = "wasm32"))]
pub use run::{simulate, simulate_recorded};
pub use run::{simulate_untimed, RunReport};
use state::ActivePush;
pub use state::State;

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

/// One running simulation: a [`Model`], the world with its character, and the [`State`]
/// made from them.
pub struct Simulation {
    model: Model,
    world: World,
    state: State,
}

/// One moment of a [`Simulation`] to go on from later: its world and state, without the
/// model (a snapshot is restored into the simulation it came from).
#[derive(Clone)]
pub struct Snapshot {
    world: World,
    state: State,
}

/// The world and state at time 0 of a model: its character built in its initial pose.
fn fresh(m: &Model) -> (World, State) {
    fresh_at(m, m.initial_pose.as_deref())
}

/// A new world and state with the character in `pose` (raised onto the terrain under it).
fn fresh_at(m: &Model, pose: Option<&[BodyPose]>) -> (World, State) {
    let world = World::new(&m.def, m.settings.physics, &m.terrain, pose);
    let state = State::new(m, world.character(0));
    (world, state)
}

impl Simulation {
    /// A simulation of `def` at rest, with rest targets.
    pub fn new(def: CharacterDef, settings: SimSettings) -> Self {
        Self::from_model(Model::new(def, settings))
    }

    /// A fresh simulation of a model.
    pub fn from_model(model: Model) -> Self {
        let (world, state) = fresh(&model);
        Simulation {
            model,
            world,
            state,
        }
    }

    /// Back to time 0 as if the current model had just been opened: a new state from it.
    pub fn reset(&mut self) {
        (self.world, self.state) = fresh(&self.model);
    }

    /// Back to time 0 where the character lies now: the start pose (heading as at the
    /// start) moved along the ground to the pelvis's place, then raised onto the terrain
    /// there. The controller starts over as after [`Simulation::reset`].
    pub fn reset_here(&mut self) {
        let def = &self.model.def;
        let root = def.body_index(&def.root).unwrap_or(0);
        let start: Vec<BodyPose> = match &self.model.initial_pose {
            Some(p) => p.clone(),
            None => def
                .bodies
                .iter()
                .map(|b| BodyPose {
                    position: b.center.into(),
                    rotation: Default::default(),
                })
                .collect(),
        };
        let mut now = Vec::new();
        self.poses_into(&mut now);
        let (x, z) = (now[root * 7], now[root * 7 + 2]);
        let (dx, dz) = (x - start[root].position.x, z - start[root].position.z);
        let moved: Vec<BodyPose> = start
            .into_iter()
            .map(|mut p| {
                p.position.x += dx;
                p.position.z += dz;
                p
            })
            .collect();
        (self.world, self.state) = fresh_at(&self.model, Some(&moved));
    }

    /// A simulation of the document's character (the humanoid unless it names or embeds
    /// another) driven by a graph file's text.
    pub fn from_graph_json(text: &str) -> Result<Self, Error> {
        let file = graph::load(text)?;
        Self::from_graph_file(&file)
    }

    /// A simulation of the file's own character driven by `file`.
    pub fn from_graph_file(file: &GraphFile) -> Result<Self, Error> {
        Self::from_graph(file, file.character_def()?)
    }

    /// A simulation of `def` driven by `file` (compiled against it).
    pub fn from_graph(file: &GraphFile, def: CharacterDef) -> Result<Self, Error> {
        Ok(Self::from_model(Model::from_graph(file, def)?))
    }

    /// Hot swap: replace the graph between frames without resetting the character. Node
    /// values (clocks, memories) of nodes that still exist carry over; a later reset starts
    /// from the new graph's own pose at time 0. New rates, solver settings or another world
    /// cannot carry a running world over, so they start the new graph afresh.
    pub fn load_graph_json(&mut self, text: &str) -> Result<(), Error> {
        let file = graph::load(text)?;
        let def = file.character_def()?;
        let plan = graph::compile(&file, &def)?;
        let same_character = def == self.model.def;
        let mut model = Model::with_plan(def, plan)?;
        model.settings.kinematic = self.model.settings.kinematic;
        // A running world cannot take other rates, solver settings, terrain or character.
        let same_rates = same_character
            && model.settings == self.model.settings
            && model.world == self.model.world;
        let carried = match (&self.model.plan, &self.state.plan_state, &model.plan) {
            (Some(old), Some(old_state), Some(new)) => Some(new.carry_over(old, old_state)),
            _ => None,
        };
        self.model = model;
        if same_rates {
            self.state.plan_state =
                carried.or_else(|| self.model.plan.as_ref().map(Plan::new_state));
        } else {
            self.reset();
        }
        Ok(())
    }

    /// This moment, to [`Self::restore`] later: going on from a restored snapshot gives the
    /// same motion as going on from here.
    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            world: self.world.clone(),
            state: self.state.clone(),
        }
    }

    /// Back to a moment taken by [`Self::snapshot`] of this simulation (the model is kept).
    pub fn restore(&mut self, snapshot: &Snapshot) {
        self.world.clone_from(&snapshot.world);
        self.state.clone_from(&snapshot.state);
    }

    /// The immutable part: character, settings, compiled graph.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The compiled graph and its state, if a graph drives this simulation.
    pub fn plan(&self) -> Option<(&Plan, &PlanState)> {
        match (&self.model.plan, &self.state.plan_state) {
            (Some(p), Some(s)) => Some((p, s)),
            _ => None,
        }
    }

    /// Set graph input `name` to `value` from the next frame on (until a reset, which
    /// restores the defaults). An unknown name, or NaN or a value out of the input's range,
    /// is an error naming the input and its range.
    pub fn set_input(&mut self, name: &str, value: f32) -> Result<(), Error> {
        match (&self.model.plan, &mut self.state.plan_state) {
            (Some(plan), Some(state)) => plan.set_input(state, name, value),
            _ => Err(Error::invalid(
                format!("input \"{}\"", name.escape_debug()),
                "no such input; the simulation runs no graph",
            )),
        }
    }

    /// The graph's inputs with their current values, in node order.
    pub fn inputs(&self) -> Vec<InputValue> {
        let Some((plan, state)) = self.plan() else {
            return Vec::new();
        };
        plan.inputs()
            .iter()
            .zip(plan.input_values(state))
            .map(|(def, value)| InputValue {
                def: def.clone(),
                value,
            })
            .collect()
    }

    /// Apply `keys` at the first frame at or after each key's time (replacing keys given
    /// before; a reset drops them). Every key is checked first: errors name the key.
    pub fn schedule_inputs(&mut self, keys: &[InputKey]) -> Result<(), Error> {
        let Some(plan) = &self.model.plan else {
            return Err(Error::invalid("inputs", "the simulation runs no graph"));
        };
        self.state.input_keys = InputSchedule::new(plan, keys)?;
        Ok(())
    }

    /// Animation frames since reset.
    pub fn frames(&self) -> u64 {
        self.state.frames
    }

    /// The controller running in the last frame, when the graph has a sequence of them.
    pub fn active_controller(&self) -> Option<graph::ActiveController> {
        let (plan, state) = self.plan()?;
        let t = self.state.frames.saturating_sub(1) as f64 / self.model.settings.anim_hz as f64;
        plan.active_controller(state, t as f32)
    }

    /// One animation frame: evaluate the graph at the controller time (reading the sensors of
    /// the previous physics step), then hold its targets for the frame's physics steps.
    /// A target the graph made non-finite stops the run with an error naming its channel.
    pub fn step_frame(&mut self) -> Result<(), Error> {
        self.step_frame_timed(&mut NoClock)
    }

    /// [`Self::step_frame`] with `adjust` changing the graph's targets before they are used
    /// (given the controller time the graph was evaluated at). A tracking search tries
    /// corrections this way without recompiling the graph; the graph it writes adds the
    /// same corrections at its outputs.
    pub fn step_frame_adjusted(
        &mut self,
        adjust: impl FnOnce(f32, &mut ControlTargets),
    ) -> Result<(), Error> {
        let t = self.state.controller_time(&self.model);
        self.state.evaluate_graph(&self.model)?;
        adjust(t, &mut self.state.targets);
        self.step_frame_after_graph(&mut NoClock)
    }

    /// [`Self::step_frame`], marking the end of each phase on `clock` (the profiler's).
    pub fn step_frame_timed(&mut self, clock: &mut impl PhaseClock) -> Result<(), Error> {
        self.state.evaluate_graph(&self.model)?;
        self.step_frame_after_graph(clock)
    }

    /// The rest of a frame once the graph has set the targets: IK, then the physics steps.
    fn step_frame_after_graph(&mut self, clock: &mut impl PhaseClock) -> Result<(), Error> {
        clock.lap(Phase::Graph);
        if self.model.settings.kinematic {
            return self.step_frame_kinematic();
        }
        self.state
            .solve_effectors(&self.model, self.world.character(0))?;
        clock.lap(Phase::Ik);
        for _ in 0..self.model.settings.steps_per_frame() {
            self.step_timed(clock)?;
        }
        Ok(())
    }

    /// Remember a blow-up: every later step returns it.
    fn blow_up(&mut self, message: String) -> Error {
        self.state.blow_up(message)
    }

    pub fn character(&self) -> &CharacterDef {
        &self.model.def
    }
    pub fn settings(&self) -> &SimSettings {
        &self.model.settings
    }
    /// Switch between simulating and kinematic playback (`mnet run --kinematic`); takes
    /// effect from the next frame, the character stays where it is.
    pub fn set_kinematic(&mut self, on: bool) {
        if on && !self.model.settings.kinematic {
            self.keep_heading_in_playback();
        }
        self.model.set_kinematic(on);
    }
    pub fn world(&self) -> &World {
        &self.world
    }
    pub fn sensors(&self) -> &Sensors {
        &self.state.sensors
    }
    /// The rest targets the graph starts from each frame.
    pub fn rest_targets(&self) -> &ControlTargets {
        &self.model.rest
    }
    /// Replace the targets held until the next frame.
    pub fn set_targets(&mut self, targets: ControlTargets) {
        self.state.targets = targets;
    }
    pub fn targets(&self) -> &ControlTargets {
        &self.state.targets
    }
    /// Physics steps taken since reset.
    pub fn steps(&self) -> u64 {
        self.state.steps
    }
    /// Sim time in seconds.
    pub fn time(&self) -> f32 {
        self.state.time(&self.model)
    }
    /// When the character first fell (pelvis too low or a bad contact), if it did.
    pub fn fall_time(&self) -> Option<f32> {
        self.state.fall_time
    }
    /// The blow-up that stopped this run, if one did.
    pub fn blown_up(&self) -> Option<&Error> {
        self.state.blown_up.as_ref()
    }
    /// Mean total joint torque per step since reset (N m).
    pub fn mean_total_torque(&self) -> f32 {
        if self.state.steps == 0 {
            0.0
        } else {
            (self.state.torque_sum / self.state.steps as f64) as f32
        }
    }

    /// Schedule a push; an unknown body or a non-finite force or time is an error naming it.
    pub fn push(&mut self, push: Push) -> Result<(), Error> {
        let body = self.body_index(&push.body)?;
        let finite = push.force.iter().all(|f| f.is_finite())
            && push.at.is_finite()
            && push.duration.is_finite();
        if !finite {
            return Err(Error::invalid(
                format!("push on \"{}\"", push.body),
                format!(
                    "force {:?}, time {} and duration {} must be finite numbers",
                    push.force, push.at, push.duration
                ),
            ));
        }
        self.state.pushes.push(ActivePush { body, push });
        Ok(())
    }

    /// Hold a force on a body until `clear_drag` (mouse dragging in the viewer).
    pub fn set_drag(&mut self, body: &str, force: [f32; 3]) -> Result<(), Error> {
        let i = self.body_index(body)?;
        if !force.iter().all(|f| f.is_finite()) {
            return Err(Error::invalid(
                format!("drag on \"{body}\""),
                format!("force {force:?} must be finite"),
            ));
        }
        self.state.drag = Some((i, Vector::from(force)));
        Ok(())
    }
    pub fn clear_drag(&mut self) {
        self.state.drag = None;
    }

    fn body_index(&self, name: &str) -> Result<usize, Error> {
        let def = &self.model.def;
        def.body_index(name).ok_or_else(|| {
            let names: Vec<&str> = def.bodies.iter().map(|b| b.name.as_str()).collect();
            Error::invalid(
                format!("body \"{name}\""),
                format!("no such body; the character has {}", names.join(", ")),
            )
        })
    }

    /// Advance one physics step with the current targets. After a blow-up every call returns
    /// the same error and nothing moves.
    pub fn step(&mut self) -> Result<(), Error> {
        self.step_timed(&mut NoClock)
    }

    /// [`Self::step`], marking the end of each phase on `clock` (the profiler's).
    pub fn step_timed(&mut self, clock: &mut impl PhaseClock) -> Result<(), Error> {
        let (m, world, s) = (&self.model, &mut self.world, &mut self.state);
        let vf_torque = s.apply_controls(m, &mut world.character_mut(0), clock)?;
        if let Err(e) = world.step(&m.def) {
            return Err(s.fail(e));
        }
        clock.lap(Phase::Rapier);
        clock.after_rapier(&world.rapier.physics_pipeline.counters);
        s.end_step(m, world.character(0), vf_torque);
        clock.lap(Phase::Sensors);
        Ok(())
    }

    /// Advance the physics steps of one animation frame, holding the current targets.
    pub fn step_frame_physics(&mut self) -> Result<(), Error> {
        for _ in 0..self.model.settings.steps_per_frame() {
            self.step()?;
        }
        Ok(())
    }

    /// World pose of every body: 7 floats each (px, py, pz, qx, qy, qz, qw), in body order.
    pub fn poses_into(&self, out: &mut Vec<f32>) {
        out.clear();
        self.world.character(0).append_poses(out);
    }

    /// World goal of a limb's effector this frame and its current distance from it (m).
    pub fn effector_error(&self, limb: crate::control::Limb) -> Option<([f32; 3], f32)> {
        let goal = self.state.effectors.goal(limb)?;
        let p = self
            .state
            .effectors
            .point(self.world.character(0), &self.model.def, limb)?;
        Some((goal.into(), (goal - p).length()))
    }

    /// The COM goal on the floor and the COM virtual force (N) of the last step, if active.
    pub fn com_goal(&self) -> Option<([f32; 3], [f32; 3])> {
        let b = &self.state.balance;
        b.last_target.map(|t| (t.into(), b.last_force.into()))
    }

    /// Body index of the root (pelvis).
    pub fn root_index(&self) -> usize {
        self.model.layout.root
    }
}
