//! Running a sequence: the active controller evaluated at its own clock, the one it left
//! blended out over the transition's length, and the transitions of the active controller
//! checked after each frame (a switch takes effect at the next frame, which is time 0 of
//! the new controller).

use super::blend::{blend, weight};
use super::{Condition, Sequence};
use crate::control::ControlTargets;
use crate::graph::plan::{read_bool, PlanState};
use crate::physics::Sensors;

/// What changes while a sequence runs. Every controller's state is made up front, so a
/// switch allocates nothing.
#[derive(Debug, Clone, PartialEq)]
pub struct SequenceState {
    active: usize,
    /// Controller time at which the active controller started (its time 0).
    since: f32,
    /// A switch found at the end of the last frame: (controller, blend seconds).
    pending: Option<(usize, f32)>,
    /// The controller being blended out.
    old: Option<Leaving>,
    states: Vec<PlanState>,
    /// The leaving controller's targets during a blend.
    scratch: ControlTargets,
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Leaving {
    controller: usize,
    since: f32,
    started: f32,
    length: f32,
}

/// Which controller runs, for the editor and the run report.
#[derive(Debug, Clone, PartialEq, serde::Serialize, ts_rs::TS)]
pub struct ActiveController {
    pub name: String,
    /// Seconds since it started.
    pub time: f32,
    /// The controller it is blending in from, while it does.
    #[ts(optional)]
    #[serde(skip_serializing_if = "Option::is_none")]
    pub from: Option<String>,
    /// The new controller's weight in the blend (1 when none).
    pub weight: f32,
}

impl Sequence {
    /// The state at time 0: the start controller active, every controller's inputs at
    /// the document's `inputs`.
    pub(in crate::graph) fn new_state(&self, inputs: &[f32]) -> SequenceState {
        let mut s = SequenceState {
            active: self.start,
            since: 0.0,
            pending: None,
            old: None,
            states: self
                .controllers
                .iter()
                .map(|c| c.plan.new_state())
                .collect(),
            scratch: ControlTargets::rest(0),
        };
        for c in 0..self.controllers.len() {
            self.copy_inputs(&mut s, c, inputs);
        }
        s
    }

    fn copy_inputs(&self, s: &mut SequenceState, c: usize, inputs: &[f32]) {
        for (j, &k) in self.controllers[c].inputs.iter().enumerate() {
            s.states[c].inputs[j] = inputs[k];
        }
    }

    /// Document input `k` set to `value` in every controller that has it.
    pub(in crate::graph) fn set_input(&self, s: &mut SequenceState, k: usize, value: f32) {
        for (c, ctrl) in self.controllers.iter().enumerate() {
            if let Some(j) = ctrl.inputs.iter().position(|&i| i == k) {
                s.states[c].inputs[j] = value;
            }
        }
    }

    /// One frame at controller time `time`, after the top-level graph wrote `targets`
    /// (the base) with its values `top`.
    pub(in crate::graph) fn evaluate(
        &self,
        s: &mut SequenceState,
        top: &[f32],
        inputs: &[f32],
        time: f32,
        sensors: &Sensors,
        targets: &mut ControlTargets,
    ) {
        if let Some((to, length)) = s.pending.take() {
            s.old = Some(Leaving {
                controller: s.active,
                since: s.since,
                started: time,
                length,
            });
            s.active = to;
            s.since = time;
            self.controllers[to].plan.reset_state(&mut s.states[to]);
            self.copy_inputs(s, to, inputs);
        }
        if let Some(o) = s.old {
            s.scratch.clone_from(targets);
            self.controllers[o.controller].plan.evaluate(
                &mut s.states[o.controller],
                time - o.since,
                sensors,
                &mut s.scratch,
            );
        }
        let a = s.active;
        self.controllers[a]
            .plan
            .evaluate(&mut s.states[a], time - s.since, sensors, targets);
        if let Some(o) = s.old {
            let w = weight(time - o.started, o.length);
            blend(targets, &s.scratch, w);
            if w >= 1.0 {
                s.old = None;
            }
        }
        s.pending = self
            .transitions
            .iter()
            .filter(|t| t.to != a && t.from.is_none_or(|f| f == a))
            .find(|t| match &t.when {
                Condition::Controller(p) => read_bool(&s.states[a].values, p),
                Condition::Top(p) => read_bool(top, p),
            })
            .map(|t| (t.to, t.blend));
    }

    /// The active controller at the last frame evaluated at `time`.
    pub(in crate::graph) fn active(&self, s: &SequenceState, time: f32) -> ActiveController {
        let (from, weight) = match s.old {
            Some(o) => (
                Some(self.controllers[o.controller].name.clone()),
                weight(time - o.started, o.length),
            ),
            None => (None, 1.0),
        };
        ActiveController {
            name: self.controllers[s.active].name.clone(),
            time: (time - s.since).max(0.0),
            from,
            weight,
        }
    }

    /// A state for this sequence carrying over what `old` had: each controller of the same
    /// name keeps its state (as a hot swap of its graph), the active one stays active.
    pub(in crate::graph) fn carry_over(
        &self,
        old: &Sequence,
        old_state: &SequenceState,
        inputs: &[f32],
    ) -> SequenceState {
        let mut s = self.new_state(inputs);
        for (c, ctrl) in self.controllers.iter().enumerate() {
            if let Some(k) = old.controllers.iter().position(|o| o.name == ctrl.name) {
                s.states[c] = ctrl
                    .plan
                    .carry_over(&old.controllers[k].plan, &old_state.states[k]);
                self.copy_inputs(&mut s, c, inputs);
                if k == old_state.active {
                    s.active = c;
                    s.since = old_state.since;
                }
            }
        }
        s
    }
}
