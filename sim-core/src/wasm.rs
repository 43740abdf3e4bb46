//! wasm-bindgen facade for the Web Worker. Thin: every method forwards to `Simulation` or
//! the graph module; errors become JS exceptions carrying the core's message.

use wasm_bindgen::prelude::*;

use crate::error::Error;
use crate::physics::Push;
use crate::sim::crowd::Crowd as CoreCrowd;
use crate::sim::Simulation;

fn js_err(e: Error) -> JsValue {
    JsValue::from(JsError::new(&e.to_string()))
}

/// A running simulation of the humanoid driven by a graph.
#[wasm_bindgen]
pub struct Sim {
    inner: Simulation,
    poses: Vec<f32>,
}

#[wasm_bindgen]
impl Sim {
    /// Compile `graph_json` and build the world; throws with the core's message on bad input.
    #[wasm_bindgen(constructor)]
    pub fn new(graph_json: &str) -> Result<Sim, JsValue> {
        let inner = Simulation::from_graph_json(graph_json).map_err(js_err)?;
        Ok(Sim {
            inner,
            poses: Vec::new(),
        })
    }

    /// Bodies as JSON: `[{name, size, side}]`, in pose order.
    pub fn bodies_json(&self) -> String {
        let bodies: Vec<serde_json::Value> = self
            .inner
            .character()
            .bodies
            .iter()
            .map(|b| serde_json::json!({ "name": b.name, "size": b.size, "side": b.side, "mass": b.mass }))
            .collect();
        serde_json::Value::Array(bodies).to_string()
    }

    /// Advance `n` animation frames; throws if the simulation blew up.
    pub fn step_frames(&mut self, n: u32) -> Result<(), JsValue> {
        for _ in 0..n {
            self.inner.step_frame().map_err(js_err)?;
        }
        Ok(())
    }

    /// 7 floats per body: position xyz, quaternion xyzw (world frame).
    pub fn poses(&mut self) -> Vec<f32> {
        self.inner.poses_into(&mut self.poses);
        self.poses.clone()
    }

    pub fn time(&self) -> f64 {
        self.inner.time() as f64
    }

    pub fn anim_hz(&self) -> f64 {
        self.inner.settings().anim_hz as f64
    }

    pub fn physics_hz(&self) -> f64 {
        self.inner.settings().physics.hz as f64
    }

    pub fn reset(&mut self) {
        self.inner.reset();
    }

    /// Back to time 0 where the character lies now (see `Simulation::reset_here`).
    pub fn reset_here(&mut self) {
        self.inner.reset_here();
    }

    /// A force (N, world frame) on a named body from now for `duration` seconds.
    pub fn push(
        &mut self,
        body: &str,
        fx: f32,
        fy: f32,
        fz: f32,
        duration: f32,
    ) -> Result<(), JsValue> {
        let at = self.inner.time();
        self.inner
            .push(Push {
                body: body.to_string(),
                at,
                force: [fx, fy, fz],
                duration,
            })
            .map_err(js_err)
    }

    /// Hold a force on a body until `clear_drag` (mouse dragging).
    pub fn set_drag(&mut self, body: &str, fx: f32, fy: f32, fz: f32) -> Result<(), JsValue> {
        self.inner.set_drag(body, [fx, fy, fz]).map_err(js_err)
    }

    pub fn clear_drag(&mut self) {
        self.inner.clear_drag();
    }

    /// The latest sensor readings as JSON.
    pub fn sensors_json(&self) -> String {
        serde_json::to_string(self.inner.sensors()).unwrap_or_default()
    }

    pub fn fell(&self) -> bool {
        self.inner.fall_time().is_some()
    }

    /// Current value of every node output as JSON `[{node, port, value}]` (live values).
    pub fn output_values_json(&self) -> String {
        match self.inner.plan() {
            Some((plan, state)) => {
                serde_json::to_string(&plan.output_values(state)).unwrap_or_default()
            }
            None => "[]".to_string(),
        }
    }

    /// The world the character is in as JSON (`mnet-world/1`, every default filled in: the
    /// boxes and heightfields the viewport draws; no boxes on the flat ground).
    pub fn world_json(&self) -> String {
        self.inner.model().world().to_json()
    }

    /// The character as JSON (`mnet-character/1`: bodies with rest centres, joints with
    /// parents, children and anchors): what a BVH export needs for its skeleton.
    pub fn character_json(&self) -> String {
        serde_json::to_string(self.inner.character()).unwrap_or_default()
    }

    /// The ports [`Sim::watch_values`] reports, as JSON `[{node, port, type}]`.
    pub fn watch_json(&self) -> String {
        match self.inner.plan() {
            Some((plan, _)) => serde_json::to_string(plan.watch_list()).unwrap_or_default(),
            None => "[]".to_string(),
        }
    }

    /// Every watched port's value this frame, flat (bool 0/1, vec3 three numbers).
    pub fn watch_values(&self) -> Vec<f32> {
        let mut out = Vec::new();
        if let Some((plan, state)) = self.inner.plan() {
            plan.watch_values(state, &mut out);
        }
        out
    }

    /// The trajectory nodes [`Sim::clock_values`] reports, as a JSON list of ids.
    pub fn clock_nodes_json(&self) -> String {
        match self.inner.plan() {
            Some((plan, _)) => {
                serde_json::to_string(&plan.clock_nodes().collect::<Vec<_>>()).unwrap_or_default()
            }
            None => "[]".to_string(),
        }
    }

    /// The local time each trajectory read its curve at this frame (NaN: resting).
    pub fn clock_values(&self) -> Vec<f32> {
        let mut out = Vec::new();
        if let Some((plan, state)) = self.inner.plan() {
            plan.clock_values(state, &mut out);
        }
        out
    }

    /// A force (N, world frame) on a named body from sim time `at` for `duration` seconds
    /// (a push scheduled for a repeatable test; a time already past pushes now).
    pub fn push_at(
        &mut self,
        body: &str,
        fx: f32,
        fy: f32,
        fz: f32,
        at: f32,
        duration: f32,
    ) -> Result<(), JsValue> {
        self.inner
            .push(Push {
                body: body.to_string(),
                at: at.max(self.inner.time()),
                force: [fx, fy, fz],
                duration,
            })
            .map_err(js_err)
    }

    /// Hot swap the graph without resetting the character; throws with the core's message.
    pub fn load_graph(&mut self, graph_json: &str) -> Result<(), JsValue> {
        self.inner.load_graph_json(graph_json).map_err(js_err)
    }

    /// Set a graph input from the next frame on; throws naming the input (and its range)
    /// for an unknown name, NaN or a value out of range.
    pub fn set_input(&mut self, name: &str, value: f32) -> Result<(), JsValue> {
        self.inner.set_input(name, value).map_err(js_err)
    }

    /// The graph's inputs as JSON: `[{name, min, max, default, value}]`, in node order.
    pub fn inputs_json(&self) -> String {
        serde_json::to_string(&self.inner.inputs()).unwrap_or_default()
    }

    /// The controller running in the last frame as JSON, `{name, time, from?, weight}`, or
    /// `null` when the graph has no sequence of controllers.
    pub fn active_controller_json(&self) -> String {
        serde_json::to_string(&self.inner.active_controller()).unwrap_or_default()
    }
}

/// The node catalog as JSON (the editor renders whatever it says).
/// Many humanoids running one graph in one world (the crowd benchmark and view).
#[wasm_bindgen]
pub struct Crowd {
    inner: CoreCrowd,
    poses: Vec<f32>,
}

#[wasm_bindgen]
impl Crowd {
    /// `n` characters driven by `graph_json` on the default grid; throws with the core's
    /// message on bad input.
    #[wasm_bindgen(constructor)]
    pub fn new(graph_json: &str, n: usize) -> Result<Crowd, JsValue> {
        let inner = CoreCrowd::from_graph_json(graph_json, n).map_err(js_err)?;
        Ok(Crowd {
            inner,
            poses: Vec::new(),
        })
    }

    /// Advance `k` animation frames; throws if the crowd blew up.
    pub fn step_frames(&mut self, k: u32) -> Result<(), JsValue> {
        for _ in 0..k {
            self.inner.step_frame().map_err(js_err)?;
        }
        Ok(())
    }

    /// 7 floats per body (position xyz, quaternion xyzw), character after character.
    pub fn poses(&mut self) -> Vec<f32> {
        self.inner.poses_into(&mut self.poses);
        self.poses.clone()
    }

    /// How many characters.
    pub fn count(&self) -> usize {
        self.inner.len()
    }

    /// How many have fallen.
    pub fn fallen(&self) -> usize {
        self.inner.fallen()
    }

    pub fn time(&self) -> f64 {
        self.inner.time() as f64
    }

    pub fn anim_hz(&self) -> f64 {
        self.inner.model().settings().anim_hz as f64
    }

    pub fn physics_hz(&self) -> f64 {
        self.inner.model().settings().physics.hz as f64
    }
}

/// The shipped worlds a graph may name, as JSON `[{"name", "description"}]`.
#[wasm_bindgen]
pub fn shipped_worlds_json() -> String {
    crate::world::shipped_list_json()
}

/// The shipped characters a graph may name, as JSON `[{"name", "notes", "mass", "height"}]`.
#[wasm_bindgen]
pub fn shipped_characters_json() -> String {
    crate::character::shipped_list_json()
}

/// The pickers' lists (joints with axes, feet, channel names) for the document's own
/// character: JSON `{"ok": true, "character": name, ...}` or `{"ok": false, "error": "..."}`.
#[wasm_bindgen]
pub fn character_summary_json(graph_json: &str) -> String {
    let summary = crate::graph::load(graph_json).and_then(|f| f.character_def());
    match summary {
        Ok(def) => {
            let mut v =
                serde_json::to_value(crate::graph::character_summary(&def)).unwrap_or_default();
            v["ok"] = true.into();
            v["character"] = def.name.clone().into();
            v.to_string()
        }
        Err(e) => serde_json::json!({ "ok": false, "error": e.to_string() }).to_string(),
    }
}

#[wasm_bindgen]
pub fn catalog_json() -> String {
    crate::graph::catalog_json().to_string()
}

/// Would the core accept a wire `from` -> `to` ("node.port") in this graph? JSON
/// `{"ok": true}` or `{"ok": false, "reason": "..."}` (the compiler's own reason).
#[wasm_bindgen]
pub fn check_edge_json(graph_json: &str, from: &str, to: &str) -> String {
    let verdict = crate::graph::load(graph_json)
        .map_err(|e| e.to_string())
        .and_then(|file| {
            let character = file.character_def().map_err(|e| e.to_string())?;
            crate::graph::check_edge(&file, &character, from, to)
        });
    match verdict {
        Ok(()) => serde_json::json!({ "ok": true }).to_string(),
        Err(reason) => serde_json::json!({ "ok": false, "reason": reason }).to_string(),
    }
}

/// The curve editor's samples of a trajectory node (see `graph::sample_trajectory`): JSON
/// `{"ok": true, ...samples}` or `{"ok": false, "error": "..."}`.
#[wasm_bindgen]
pub fn sample_node_json(graph_json: &str, node_id: &str, t0: f32, t1: f32, n: u32) -> String {
    let sampled = crate::graph::load(graph_json)
        .map_err(|e| e.to_string())
        .and_then(|file| crate::graph::sample_trajectory(&file, node_id, t0, t1, n as usize));
    match sampled {
        Ok(mut v) => {
            v["ok"] = serde_json::Value::Bool(true);
            v.to_string()
        }
        Err(error) => serde_json::json!({ "ok": false, "error": error }).to_string(),
    }
}

/// A graph file read the way the core reads it (older formats migrated): JSON
/// `{"ok": true, "json": "<the file in the current format>"}` or `{"ok": false, "error"}`
/// (not JSON, not a graph, a newer format...). Node types and params are not checked here.
#[wasm_bindgen]
pub fn load_graph_json(text: &str) -> String {
    match crate::graph::load(text) {
        Ok(file) => serde_json::json!({ "ok": true, "json": file.to_json() }).to_string(),
        Err(e) => serde_json::json!({ "ok": false, "error": e.to_string() }).to_string(),
    }
}

/// Validate a graph: the same JSON report as `mnet validate --json`.
#[wasm_bindgen]
pub fn validate_json(graph_json: &str) -> String {
    crate::graph::validation_report("graph", graph_json.as_bytes())
        .json
        .to_string()
}

/// Import a BVH clip (its text) as a graph playing it on the humanoid: JSON
/// `{"graph": "<graph file text>", "summary": {frames, frame_rate, duration_s, ...}}`, the
/// same as `mnet import-bvh`; throws with the reason for a broken or non-biped file.
#[wasm_bindgen]
pub fn import_bvh_json(
    bvh_text: &str,
    name: &str,
    feet_ik: bool,
    swing_peak: f32,
    kinematic: bool,
) -> Result<String, JsValue> {
    let opts = crate::mocap::graph::GraphOptions {
        feet_ik,
        swing_peak,
        kinematic,
    };
    let (graph, summary) = crate::mocap::import_graph(bvh_text, name, &opts).map_err(js_err)?;
    Ok(serde_json::json!({ "graph": graph, "summary": summary }).to_string())
}

/// A character (`mnet-character/1`) from a BVH skeleton's rest pose, as `mnet
/// character-from` makes it: options `{"height", "mass", "name", "roles": {"left_foot":
/// "LeftToeBase", ...}}` (each optional), answer
/// `{"character", "summary"}`; throws with the reason for a skeleton that makes none.
#[wasm_bindgen]
pub fn character_from_bvh(bvh_text: &str, options_json: &str) -> Result<String, JsValue> {
    crate::mocap::character::character_from_bvh_json(bvh_text, options_json).map_err(js_err)
}

/// A character (`mnet-character/1`) from a glTF 2.0 file's skin (the bytes of a `.glb`, or
/// of a `.gltf` with embedded buffers), as `mnet character-from` makes it: options and
/// answer as [`character_from_bvh`]; throws with the reason for a file that makes none.
#[wasm_bindgen]
pub fn character_from_gltf(bytes: &[u8], options_json: &str) -> Result<String, JsValue> {
    crate::mocap::character::character_from_gltf_json(bytes, options_json).map_err(js_err)
}

/// The joint names of a skeleton file (BVH text bytes, or a glTF skin's when `gltf`), as
/// the `roles` option of [`character_from_bvh`] / [`character_from_gltf`] takes them: a JSON
/// array; throws with the reason for a file that cannot be read.
#[wasm_bindgen]
pub fn skeleton_joints(bytes: &[u8], gltf: bool) -> Result<String, JsValue> {
    crate::mocap::character::skeleton_joints_json(bytes, gltf).map_err(js_err)
}

/// The sampler's search (docs/sampler.md) for a browser pool of Web Workers: it draws
/// candidates and reads their outcomes; the workers run them with [`Rollouts`].
#[wasm_bindgen]
pub struct SamplerSearch {
    inner: crate::sampler::Search,
}

#[wasm_bindgen]
impl SamplerSearch {
    /// A search of a graph with a `sampling` section, continuing `archive_json` if given.
    #[wasm_bindgen(constructor)]
    pub fn new(
        graph_json: &str,
        seed: u32,
        archive_json: Option<String>,
    ) -> Result<SamplerSearch, JsValue> {
        Self::with_strategy(graph_json, seed, archive_json, "random", None)
    }

    /// [`SamplerSearch::new`] with a strategy: `"random"` or `"cmaes"`, and for CMA-ES the
    /// requested objective values as `{"name": value}` (default: the middle of each range).
    pub fn with_strategy(
        graph_json: &str,
        seed: u32,
        archive_json: Option<String>,
        strategy: &str,
        target_json: Option<String>,
    ) -> Result<SamplerSearch, JsValue> {
        let problem = crate::sampler::Problem::from_json(graph_json).map_err(js_err)?;
        let from = archive_json
            .map(|a| crate::sampler::Archive::from_json(&a))
            .transpose()
            .map_err(js_err)?;
        let target = target_json
            .map(|t| crate::sampler::parse_objective_object(&problem, &t))
            .transpose()
            .map_err(js_err)?;
        let options = crate::sampler::CmaesOptions {
            target,
            ..Default::default()
        };
        let strategy = crate::sampler::Strategy::parse(strategy, options).map_err(js_err)?;
        let inner =
            crate::sampler::Search::with_strategy(problem, seed as u64, None, from, &strategy)
                .map_err(js_err)?;
        Ok(SamplerSearch { inner })
    }

    /// Candidates drawn before their outcomes are read (the graph's `search.batch`, or one
    /// CMA-ES generation).
    pub fn batch_size(&self) -> usize {
        self.inner.batch_size()
    }

    /// The next `n` candidates as JSON `[{index, params, round, level, epoch}]`.
    pub fn next_batch_json(&mut self, n: usize) -> String {
        serde_json::to_string(&self.inner.next_batch(n)).unwrap_or_default()
    }

    /// Read outcomes (JSON list, as `Rollouts.run_json` gives them) of candidates (JSON list,
    /// as drawn), in the order they were drawn.
    pub fn report_json(
        &mut self,
        candidates_json: &str,
        outcomes_json: &str,
    ) -> Result<(), JsValue> {
        let parse =
            |e: serde_json::Error| JsValue::from(JsError::new(&format!("sampler report: {e}")));
        let cs: Vec<crate::sampler::Candidate> =
            serde_json::from_str(candidates_json).map_err(parse)?;
        let os: Vec<crate::sampler::Outcome> =
            serde_json::from_str(outcomes_json).map_err(parse)?;
        for (c, o) in cs.iter().zip(&os) {
            self.inner.report(c, o);
        }
        Ok(())
    }

    pub fn progress_json(&self) -> String {
        serde_json::to_string(&self.inner.progress()).unwrap_or_default()
    }

    pub fn archive_json(&self) -> String {
        self.inner.archive().to_json()
    }

    pub fn covered(&self) -> bool {
        self.inner.covered()
    }
}

/// Runs rollouts of one graph's sampling problem (one per Web Worker of the pool).
#[wasm_bindgen]
pub struct Rollouts {
    problem: crate::sampler::Problem,
}

#[wasm_bindgen]
impl Rollouts {
    #[wasm_bindgen(constructor)]
    pub fn new(graph_json: &str) -> Result<Rollouts, JsValue> {
        let problem = crate::sampler::Problem::from_json(graph_json).map_err(js_err)?;
        Ok(Rollouts { problem })
    }

    /// Run the rollout of `params_json` (a list of numbers, one per sampled dimension);
    /// the outcome as JSON.
    pub fn run_json(&self, params_json: &str) -> Result<String, JsValue> {
        let params: Vec<f64> = serde_json::from_str(params_json)
            .map_err(|e| JsValue::from(JsError::new(&format!("rollout params: {e}"))))?;
        let o = crate::sampler::rollout(&self.problem, &params);
        Ok(serde_json::to_string(&o).unwrap_or_default())
    }
}

/// The graph with the archive's interpolation at `objectives_json` (`{"name": value}`)
/// written in, as JSON: the parameterized controller, for a hot swap.
#[wasm_bindgen]
pub fn interpolate_graph_json(
    graph_json: &str,
    archive_json: &str,
    objectives_json: &str,
) -> Result<String, JsValue> {
    let problem = crate::sampler::Problem::from_json(graph_json).map_err(js_err)?;
    let archive = crate::sampler::Archive::from_json(archive_json).map_err(js_err)?;
    let target =
        crate::sampler::parse_objective_object(&problem, objectives_json).map_err(js_err)?;
    let file = crate::sampler::interpolated_graph(&problem, &archive, &target).map_err(js_err)?;
    Ok(file.to_json())
}

/// A BVH file's hierarchy and motion header as JSON:
/// `{"frame_time", "frames", "joints": [{"name", "parent"}]}` (`parent` null for the root);
/// throws the core's line-numbered message for a broken file.
#[wasm_bindgen]
pub fn bvh_joints_json(text: &str) -> Result<String, JsValue> {
    Ok(crate::mocap::skeleton::world_poses(text)
        .map_err(js_err)?
        .header_json())
}

/// The world pose of every joint at every frame of a BVH file (the core's forward
/// kinematics): `frames * joints * 7` floats, position in file units then quaternion x, y, z, w.
#[wasm_bindgen]
pub fn bvh_world_poses(text: &str) -> Result<Vec<f32>, JsValue> {
    Ok(crate::mocap::skeleton::world_poses(text)
        .map_err(js_err)?
        .poses)
}

/// What `seconds` of sim time of the graph do, unpushed, from its initial pose: the report
/// of `mnet run --json` (`sim::simulate_untimed`: distance, fall, pelvis heights, motion)
/// without its wall-clock figures; throws with the core's message on bad input.
#[wasm_bindgen]
pub fn run_summary_json(graph_json: &str, seconds: f32) -> Result<String, JsValue> {
    let mut sim = Simulation::from_graph_json(graph_json).map_err(js_err)?;
    let report = crate::sim::simulate_untimed(&mut sim, seconds, &[]).map_err(js_err)?;
    Ok(serde_json::to_string(&report).unwrap_or_default())
}

/// The push test (`robustness::push_test`, as `mnet push-test --json` prints it) with the
/// config `config_json` (`PushTestConfig` fields; those left out keep their defaults);
/// throws with the core's message for a bad graph or config.
#[wasm_bindgen]
pub fn push_test_json(graph_json: &str, config_json: &str) -> Result<String, JsValue> {
    let file = crate::graph::load(graph_json).map_err(js_err)?;
    let cfg = crate::robustness::PushTestConfig::from_json(config_json).map_err(js_err)?;
    let report = crate::robustness::push_test(&file, &cfg).map_err(js_err)?;
    Ok(serde_json::to_string(&report).unwrap_or_default())
}

/// One replica of a mocap tracking search (a pool worker holds one; see
/// `track::session`): every replica made from the same clip and options and given the same
/// costs stays in step.
#[wasm_bindgen]
pub struct Tracker {
    inner: crate::track::TrackSession,
}

#[wasm_bindgen]
impl Tracker {
    /// Import `bvh` and prepare its search; `options_json` as `track::TrackOptions`
    /// (`{"seed", "samples", "keep", "window_s", "lookahead_s", "budget", "spread",
    /// "step_heights"}`, each optional). Throws with the core's message for a clip it cannot track.
    #[wasm_bindgen(constructor)]
    pub fn new(bvh: &str, name: &str, options_json: &str) -> Result<Tracker, JsValue> {
        let inner = crate::track::TrackSession::new(bvh, name, options_json).map_err(js_err)?;
        Ok(Tracker { inner })
    }

    /// Samples in the current window (0 once the search is over).
    pub fn sample_count(&self) -> usize {
        self.inner.sample_count()
    }

    /// Costs of samples `from..to` of the current window.
    pub fn costs(&mut self, from: usize, to: usize) -> Vec<f64> {
        self.inner.costs(from, to)
    }

    /// Take every cost of the window (in sample order) and go on; returns the progress as
    /// JSON (`track::TrackProgress`).
    pub fn advance(&mut self, costs: &[f64]) -> Result<String, JsValue> {
        let p = self.inner.advance(costs).map_err(js_err)?;
        Ok(serde_json::to_string(&p).expect("serializable"))
    }

    /// The progress as JSON (`track::TrackProgress`).
    pub fn progress_json(&self) -> String {
        serde_json::to_string(&self.inner.progress()).expect("serializable")
    }

    /// The tracked graph (of the best state kept so far).
    pub fn graph_json(&self) -> Result<String, JsValue> {
        self.inner.graph_json().map_err(js_err)
    }

    /// The clip's kinematic playback, 7 floats per body per frame, for the ghost.
    pub fn reference_poses(&self) -> Vec<f32> {
        self.inner.reference_poses()
    }

    pub fn anim_hz(&self) -> f64 {
        self.inner.anim_hz() as f64
    }
}
