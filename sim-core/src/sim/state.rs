//! `State`: what changes while one character is stepped (MuJoCo's `mjData`, less the world it
//! moves in), and the phases of a step that a [`super::Simulation`] (one character) and a
//! [`super::Crowd`] (many in one world) share: the frame's graph and IK, the forces before
//! the physics step, the sensors after it.

use rapier3d::prelude::*;

use crate::control::balance::Balance;
use crate::control::effectors::Effectors;
use crate::control::heading::HeadingFrame;
use crate::control::{pd, ControlTargets};
use crate::error::Error;
use crate::graph::{self, Plan, PlanState};
use crate::physics::anchor::FootAnchor;
use crate::physics::measure;
use crate::physics::{CharacterMut, CharacterRef, Push, Sensors};

use super::inputs::InputSchedule;
use super::kinematic::KinematicState;
use super::{Model, Phase, PhaseClock};

/// A push resolved to a body index.
#[derive(Debug, Clone)]
pub(super) struct ActivePush {
    pub(super) body: usize,
    pub(super) push: Push,
}

/// Everything that changes while one character is stepped, made from a [`Model`] and the
/// character's place in a world. Reset makes a new one: nothing is cleared by hand.
#[derive(Clone)]
pub struct State {
    pub(super) balance: Balance,
    pub(super) effectors: Effectors,
    pub(super) targets: ControlTargets,
    pub(super) sensors: Sensors,
    pub(super) steps: u64,
    pub(super) pushes: Vec<ActivePush>,
    pub(super) drag: Option<(usize, Vector)>,
    pub(super) fall_time: Option<f32>,
    pub(super) blown_up: Option<Error>,
    pub(super) torque_sum: f64,
    /// The graph's changing values (clocks, memories), when the model has a graph.
    pub(super) plan_state: Option<PlanState>,
    /// Static-friction anchors of the feet, in `def.feet` order.
    pub(super) anchors: Vec<FootAnchor>,
    /// Animation frames since reset.
    pub(super) frames: u64,
    /// What kinematic playback remembers between frames.
    pub(super) kinematic: KinematicState,
    /// Input keys still to apply (`mnet run --inputs`).
    pub(super) input_keys: InputSchedule,
}

impl State {
    /// The state at time 0 of a character just built into `world` (in the model's initial
    /// pose, at rest): rest targets, sensors read from the world.
    pub fn new(m: &Model, world: CharacterRef<'_>) -> Self {
        State {
            balance: Balance::new(&m.def, &m.layout),
            effectors: Effectors::new(&m.def),
            targets: m.rest.clone(),
            sensors: measure::measure(world, &m.layout, true, 0.0, 0.0),
            steps: 0,
            pushes: Vec::new(),
            drag: None,
            fall_time: None,
            blown_up: None,
            torque_sum: 0.0,
            plan_state: m.plan.as_ref().map(Plan::new_state),
            anchors: vec![FootAnchor::default(); m.layout.feet.len()],
            frames: 0,
            kinematic: Default::default(),
            input_keys: InputSchedule::default(),
        }
    }

    /// The time the graph is evaluated at in the next frame (s).
    pub(super) fn controller_time(&self, m: &Model) -> f32 {
        (self.frames as f64 / m.settings.anim_hz as f64) as f32
    }

    /// Sim time in seconds.
    pub fn time(&self, m: &Model) -> f32 {
        (self.steps as f64 / m.settings.physics.hz as f64) as f32
    }

    pub fn sensors(&self) -> &Sensors {
        &self.sensors
    }

    pub fn fall_time(&self) -> Option<f32> {
        self.fall_time
    }

    /// Remember a blow-up: every later step returns it.
    pub(super) fn blow_up(&mut self, message: String) -> Error {
        self.fail(Error::BlowUp(message))
    }

    /// Remember an error that stops this character: every later step returns it.
    pub(super) fn fail(&mut self, e: Error) -> Error {
        self.blown_up = Some(e.clone());
        e
    }

    /// The start of a frame: the graph evaluated at the controller time (reading the sensors
    /// of the previous physics step) into the targets. A target the graph made non-finite
    /// stops the run with an error naming its channel.
    pub(super) fn evaluate_graph(&mut self, m: &Model) -> Result<(), Error> {
        if let Some(e) = &self.blown_up {
            return Err(e.clone());
        }
        let t = self.controller_time(m);
        if let (Some(plan), Some(ps)) = (&m.plan, &mut self.plan_state) {
            let t64 = self.frames as f64 / m.settings.anim_hz as f64;
            self.input_keys.apply(plan, ps, t64);
            self.targets.clone_from(&m.rest);
            plan.evaluate(ps, t, &self.sensors, &mut self.targets);
            if let Some(channel) = graph::first_non_finite(&self.targets, &m.def) {
                return Err(self.blow_up(format!(
                    "the graph drives channel \"{channel}\" to a non-finite value at {t:.3} s"
                )));
            }
        }
        Ok(())
    }

    /// A simulated frame's start after the graph: the effector goals solved by IK into the
    /// targets held for the frame's physics steps.
    pub(super) fn solve_effectors(
        &mut self,
        m: &Model,
        world: CharacterRef<'_>,
    ) -> Result<(), Error> {
        self.effectors.planted_feet_follow_goals = false;
        self.effectors
            .solve(world, &m.def, &self.sensors, &mut self.targets);
        if let Some(channel) = graph::first_non_finite(&self.targets, &m.def) {
            return Err(self.blow_up(format!(
                "the IK of channel \"{channel}\" gave a non-finite target at {:.3} s",
                self.time(m)
            )));
        }
        self.frames += 1;
        Ok(())
    }

    /// Before a physics step: every force of this character for the step (pushes, drag,
    /// foot anchors, PD targets, virtual forces, gravity compensation), checked finite.
    /// Returns the virtual forces' total joint torque, which [`State::end_step`] adds to the
    /// motors'.
    /// Marks the end of each phase on `clock` (the profiler's).
    pub(super) fn apply_controls(
        &mut self,
        m: &Model,
        world: &mut CharacterMut<'_>,
        clock: &mut impl PhaseClock,
    ) -> Result<f32, Error> {
        if let Some(e) = &self.blown_up {
            return Err(e.clone());
        }
        let t = self.time(m);
        world.reset_forces();
        for p in &self.pushes {
            if p.push.active_at(t) {
                world.add_force(p.body, Vector::from(p.push.force));
            }
        }
        self.pushes.retain(|p| t < p.push.at + p.push.duration);
        if let Some((i, f)) = self.drag {
            world.add_force(i, f);
        }
        clock.lap(Phase::Pushes);
        for (k, anchor) in self.anchors.iter_mut().enumerate() {
            let body = m.layout.feet[k];
            let size = m.def.bodies[body].size;
            let contact = self.sensors.feet.get(k).copied().unwrap_or_default();
            // The friction of what the foot stands on: ice holds it less than the ground.
            let (normal, mu) = (contact.normal_force, contact.friction);
            anchor.apply(
                world,
                body,
                [size[0] * 0.5, size[1] * 0.5, size[2] * 0.5],
                normal,
                mu,
            );
        }
        clock.lap(Phase::Anchors);
        let root = world.body(m.layout.root);
        let frame = HeadingFrame::from_root(*root.rotation(), root.translation());
        pd::apply(world, &m.def, &self.targets, frame.rotation);
        clock.lap(Phase::Servos);
        let com = Vector::from(self.sensors.com);
        let com_vel = Vector::from(self.sensors.com_velocity);
        let foot_force: Vec<f32> = self.sensors.feet.iter().map(|f| f.normal_force).collect();
        let mut vf_torque = self.balance.apply(
            world,
            &m.def,
            &m.layout,
            &self.targets,
            com,
            com_vel,
            &foot_force,
        );
        vf_torque += self.effectors.apply_forces(world, &m.def, &self.targets);
        vf_torque += crate::control::root_force::apply(
            world,
            &m.def,
            &self.targets,
            &self.effectors,
            m.layout.root,
            m.layout.total_mass,
        );
        let g = world.rapier.gravity;
        vf_torque += m.gravity_comp.apply(world, &m.def, &self.targets, g);
        clock.lap(Phase::VirtualForces);
        let checked = world.view().check_forces(&m.def);
        clock.lap(Phase::Checks);
        if let Err(e) = checked {
            return Err(self.fail(e));
        }
        Ok(vf_torque)
    }

    /// After a physics step: the step counted, the sensors read, a fall noted.
    pub(super) fn end_step(&mut self, m: &Model, world: CharacterRef<'_>, vf_torque: f32) {
        self.steps += 1;
        let torque = pd::motor_torque(world, &m.def) + vf_torque;
        self.torque_sum += torque as f64;
        let time = self.time(m);
        self.sensors = measure::measure(world, &m.layout, self.targets.stance_left, time, torque);
        if self.fall_time.is_none() && m.fall_rule.fell(&self.sensors) {
            self.fall_time = Some(time);
        }
        self.sensors.fallen = self.fall_time.is_some();
    }
}
