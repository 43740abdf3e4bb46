//! `Model`: everything a run depends on that does not change while stepping (MuJoCo's
//! `mjModel`): the character, the rates and solver settings, the world, the compiled graph
//! and the pose it starts in. A [`super::State`] is made from it; reset makes a new one.

use std::sync::Arc;

use crate::character::{forward_kinematics, forward_kinematics_rooted, BodyPose, CharacterDef};
use crate::control::gravity::GravityComp;
use crate::control::{pd, ControlTargets, TargetFrame};
use crate::error::Error;
use crate::graph::{self, GraphFile, Plan};
use crate::math::{quat_from_angles, Quat};
use crate::physics::measure::{self, SensorLayout};
use crate::physics::{Sensors, Terrain, World};
use crate::world::WorldDef;

use super::{FallRule, SimSettings};

/// The immutable part of a simulation. Built once per document (and again on a hot swap).
pub struct Model {
    pub(super) def: CharacterDef,
    pub(super) settings: SimSettings,
    /// The world (the flat ground without a graph) and its terrain's shapes.
    pub(super) world: Arc<WorldDef>,
    pub(super) terrain: Arc<Terrain>,
    pub(super) layout: SensorLayout,
    pub(super) gravity_comp: GravityComp,
    /// Targets before the graph writes anything in a frame.
    pub(super) rest: ControlTargets,
    /// The compiled graph driving the targets, if any.
    pub(super) plan: Option<Plan>,
    /// Where the bodies start: the graph's pose at time 0 (or the rest pose without a graph).
    pub(super) initial_pose: Option<Vec<BodyPose>>,
    pub(super) fall_rule: FallRule,
}

impl Model {
    /// `def` at rest, driven by nothing but rest targets.
    pub fn new(def: CharacterDef, settings: SimSettings) -> Self {
        let layout = SensorLayout::new(&def);
        let gravity_comp = GravityComp::new(&def, &layout);
        let rest = ControlTargets::rest(def.joints.len());
        Model {
            def,
            settings,
            world: Arc::new(WorldDef::flat()),
            terrain: Terrain::flat(),
            layout,
            gravity_comp,
            rest,
            plan: None,
            initial_pose: None,
            fall_rule: FallRule::default(),
        }
    }

    /// `def` driven by `file` (compiled against it), with the file's rates and settings.
    pub fn from_graph(file: &GraphFile, def: CharacterDef) -> Result<Self, Error> {
        let plan = graph::compile(file, &def)?;
        Self::with_plan(def, plan)
    }

    /// `def` driven by a compiled plan; the plan's settings are the model's. A graph whose
    /// pose at time 0 is not finite is refused, naming the channel.
    pub fn with_plan(def: CharacterDef, plan: Plan) -> Result<Self, Error> {
        let mut model = Model::new(def, super::sim_settings(plan.settings()));
        model.world = plan.world().clone();
        model.settings.physics.ground_friction = model.world.ground_friction;
        model.terrain = Arc::new(Terrain::new(&model.world));
        let rest_world = World::new(&model.def, model.settings.physics, &model.terrain, None);
        let sensors = measure::measure(rest_world.character(0), &model.layout, true, 0.0, 0.0);
        let tilted = plan.settings().start_at_root_rotation;
        model.initial_pose = Some(initial_pose(
            &model.def,
            &plan,
            &model.rest,
            &sensors,
            tilted,
        )?);
        model.fall_rule = FallRule {
            min_root_height: plan.settings().fall_height,
        };
        model.plan = Some(plan);
        Ok(model)
    }

    /// The same model played kinematically (or simulated again).
    pub fn set_kinematic(&mut self, on: bool) {
        self.settings.kinematic = on;
    }

    pub fn character(&self) -> &CharacterDef {
        &self.def
    }
    pub fn settings(&self) -> &SimSettings {
        &self.settings
    }
    pub fn plan(&self) -> Option<&Plan> {
        self.plan.as_ref()
    }
    /// The world the character is in.
    pub fn world(&self) -> &WorldDef {
        &self.world
    }
    pub fn terrain(&self) -> &Arc<Terrain> {
        &self.terrain
    }
}

/// The character's pose at time 0 for a graph: its joint targets at t = 0 (heading-frame
/// ones relative to an upright root), by forward kinematics, standing on the ground. With
/// `tilted`, the root takes the graph's root rotation goal at t = 0 instead of upright.
fn initial_pose(
    def: &CharacterDef,
    plan: &Plan,
    rest: &ControlTargets,
    sensors: &Sensors,
    tilted: bool,
) -> Result<Vec<BodyPose>, Error> {
    let mut targets = rest.clone();
    let mut state = plan.new_state();
    plan.evaluate(&mut state, 0.0, sensors, &mut targets);
    if let Some(channel) = graph::first_non_finite(&targets, def) {
        return Err(Error::invalid(
            format!("channel \"{channel}\""),
            format!("the graph drives channel \"{channel}\" to a non-finite value (NaN or infinite) at time 0"),
        ));
    }
    let mut local: Vec<Quat> = (0..def.joints.len())
        .map(|j| pd::local_target(&targets, j, Quat::IDENTITY, Quat::IDENTITY))
        .collect();
    // Heading-frame joints are relative to the upright heading: undo their parents' rotation.
    for _ in 0..2 {
        let poses = forward_kinematics(def, &local);
        for (j, joint) in def.joints.iter().enumerate() {
            if targets.joints[j].frame == TargetFrame::Heading {
                let p = def.body_index(&joint.parent).expect("validated");
                local[j] = pd::local_target(&targets, j, poses[p].rotation, Quat::IDENTITY);
            }
        }
    }
    if tilted {
        if let Some(r) = targets.root_rotation {
            return Ok(forward_kinematics_rooted(def, quat_from_angles(r), &local));
        }
    }
    Ok(forward_kinematics(def, &local))
}
