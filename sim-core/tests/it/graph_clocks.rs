//! The local time each trajectory reads its curve at (the curve editor's playhead), in
//! controller time and inside a modulation interval.

use serde_json::json;
use sim_core::character::CharacterDef;
use sim_core::control::ControlTargets;
use sim_core::graph::{compile, load, Plan, PlanState};
use sim_core::physics::Sensors;

fn plan(nodes: serde_json::Value, edges: serde_json::Value) -> Plan {
    let text = json!({"format": "mnet-graph/1", "nodes": nodes, "edges": edges}).to_string();
    compile(&load(&text).unwrap(), &CharacterDef::humanoid()).unwrap_or_else(|e| panic!("{e}"))
}

fn clocks(plan: &Plan, state: &PlanState) -> Vec<(String, f32)> {
    let mut v = Vec::new();
    plan.clock_values(state, &mut v);
    plan.clock_nodes().map(str::to_string).zip(v).collect()
}

fn eval_at(plan: &Plan, state: &mut PlanState, t: f32) {
    let mut targets = ControlTargets::rest(CharacterDef::humanoid().joints.len());
    plan.evaluate(state, t, &Sensors::default(), &mut targets);
}

#[test]
fn trajectories_report_their_local_time_by_loop_mode() {
    let p = plan(
        json!([
            {"id": "l", "type": "spline", "params": {"duration": 1.0, "mode": "loop"}},
            {"id": "h", "type": "samples", "params": {"duration": 0.5, "mode": "hold"}},
            {"id": "o", "type": "step", "params": {"duration": 1.0, "mode": "once"}},
            {"id": "k", "type": "constant"}
        ]),
        json!([]),
    );
    let mut s = p.new_state();
    // before the first frame nothing has been read
    assert!(clocks(&p, &s).iter().all(|(_, t)| t.is_nan()));
    eval_at(&p, &mut s, 1.25);
    let c = clocks(&p, &s);
    let names: Vec<&str> = c.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(names, ["l", "h", "o"]);
    assert!((c[0].1 - 0.25).abs() < 1e-5, "{c:?}");
    assert_eq!(c[1].1, 0.5);
    // a finished once trajectory rests: no playhead
    assert!(c[2].1.is_nan());
}

#[test]
fn inside_a_modulation_the_local_time_is_the_phase_times_the_duration() {
    // high [0, 0.3) of a 0.6 s loop, filled by a 2 s spline: at t = 0.15 it reads 1 s
    let p = plan(
        json!([
            {"id": "gait", "type": "step", "params": {"duration": 0.6, "points": [{"t": 0, "v": 1}, {"t": 0.3, "v": 0}]}},
            {"id": "swing", "type": "spline", "params": {"duration": 2.0, "mode": "hold"}},
            {"id": "mod", "type": "modulation"}
        ]),
        json!([{"from": "gait.out", "to": "mod.step"}, {"from": "swing.out", "to": "mod.high"}]),
    );
    let mut s = p.new_state();
    eval_at(&p, &mut s, 0.15);
    let c = clocks(&p, &s);
    let swing = c.iter().find(|(n, _)| n == "swing").unwrap().1;
    assert!((swing - 1.0).abs() < 1e-4, "{c:?}");
    let gait = c.iter().find(|(n, _)| n == "gait").unwrap().1;
    assert!((gait - 0.15).abs() < 1e-5, "{c:?}");
}
