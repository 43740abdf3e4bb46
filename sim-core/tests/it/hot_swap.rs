//! Hot swap in the running simulation: a new graph replaces the old one between frames,
//! the character is not reset, and node values (clocks) carry over.

use sim_core::graph::PortValue;
use sim_core::sim::Simulation;

/// The stand graph plus a looping clock and a knee bend that the swap changes.
fn graph(knee: f32) -> String {
    let mut g: serde_json::Value =
        serde_json::from_str(include_str!("../../../graphs/stand.json")).unwrap();
    for n in g["nodes"].as_array_mut().unwrap() {
        if n["id"] == "knee_bend" {
            n["params"]["value"] = knee.into();
        }
    }
    g["nodes"].as_array_mut().unwrap().push(serde_json::json!({
        "id": "gait_clock", "type": "clock", "params": { "period": 10.0 }
    }));
    g.to_string()
}

fn clock_time(sim: &Simulation) -> f32 {
    let (plan, state) = sim.plan().unwrap();
    let v = plan.output_values(state);
    let t = v
        .iter()
        .find(|v| v.node == "gait_clock" && v.port == "time")
        .expect("clock output");
    match t.value {
        PortValue::Scalar(x) => x,
        other => panic!("{other:?}"),
    }
}

#[test]
fn swap_keeps_the_character_and_the_clock() {
    let mut sim = Simulation::from_graph_json(&graph(0.08)).unwrap();
    for _ in 0..90 {
        sim.step_frame().unwrap();
    }
    let mut before = Vec::new();
    sim.poses_into(&mut before);
    let (t_before, clock_before) = (sim.time(), clock_time(&sim));
    assert!(clock_before > 1.0, "clock ran: {clock_before}");

    sim.load_graph_json(&graph(0.2)).unwrap();
    let mut after = Vec::new();
    sim.poses_into(&mut after);
    assert_eq!(before, after, "the swap itself moves nothing");
    assert_eq!(sim.time(), t_before, "sim time continues");
    sim.step_frame().unwrap();
    let step = 1.0 / 60.0;
    assert!(
        (clock_time(&sim) - (clock_before + step)).abs() < 1e-4,
        "clock carried over"
    );

    // The new knee bend takes effect: the pelvis sinks compared to not swapping.
    for _ in 0..120 {
        sim.step_frame().unwrap();
    }
    let mut unswapped = Simulation::from_graph_json(&graph(0.08)).unwrap();
    for _ in 0..211 {
        unswapped.step_frame().unwrap();
    }
    let dh = unswapped.sensors().root_height - sim.sensors().root_height;
    assert!(dh > 0.003, "deeper knee bend lowers the pelvis by {dh} m");
    assert!(sim.fall_time().is_none());
}

#[test]
fn a_bad_swap_is_refused_and_the_old_graph_keeps_running() {
    let mut sim = Simulation::from_graph_json(&graph(0.08)).unwrap();
    sim.step_frame().unwrap();
    let bad = graph(0.08).replace("\"constant_bool\"", "\"no_such_node\"");
    let e = sim.load_graph_json(&bad).unwrap_err().to_string();
    assert!(e.contains("both_feet"), "names the node: {e}");
    assert!(sim.plan().unwrap().0.node_count() > 0);
    sim.step_frame().unwrap();
}

fn run_poses(sim: &mut Simulation, frames: usize) -> Vec<f32> {
    for _ in 0..frames {
        sim.step_frame().unwrap();
    }
    let mut p = Vec::new();
    sim.poses_into(&mut p);
    p
}

/// Reset after live edits is opening the current graph afresh: the same bits as a new
/// simulation of it, although the running one started from another graph's pose.
#[test]
fn reset_after_a_swap_is_a_fresh_start_of_the_new_graph() {
    let mut live = Simulation::from_graph_json(&graph(0.08)).unwrap();
    run_poses(&mut live, 45);
    // A knee bend of 1.0 changes the pose at time 0 itself.
    live.load_graph_json(&graph(1.0)).unwrap();
    run_poses(&mut live, 30);
    live.reset();
    let after_reset = run_poses(&mut live, 120);
    let fresh = run_poses(&mut Simulation::from_graph_json(&graph(1.0)).unwrap(), 120);
    assert_eq!(after_reset, fresh);
    let mut old_graph = Simulation::from_graph_json(&graph(0.08)).unwrap();
    assert_ne!(
        run_poses(&mut old_graph, 120),
        fresh,
        "the test can tell the graphs apart"
    );
}

/// New rates cannot carry a running world over: the swap starts the new graph afresh.
#[test]
fn a_swap_that_changes_the_rates_restarts() {
    let mut sim = Simulation::from_graph_json(&graph(0.08)).unwrap();
    run_poses(&mut sim, 30);
    let mut g: serde_json::Value = serde_json::from_str(&graph(0.08)).unwrap();
    g["settings"]["physics_hz"] = 600.into();
    sim.load_graph_json(&g.to_string()).unwrap();
    assert_eq!(sim.time(), 0.0);
    assert_eq!(sim.settings().physics.hz, 600.0);
    let fresh = run_poses(
        &mut Simulation::from_graph_json(&g.to_string()).unwrap(),
        60,
    );
    assert_eq!(run_poses(&mut sim, 60), fresh);
}
