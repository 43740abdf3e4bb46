//! `body_scale` multiplies a graph's heights and gains by factors that are exactly 1 for the
//! humanoid: the shipped graphs that use it move the humanoid bit for bit as the same graphs
//! without it would (jump.rs and balance_reach.rs run them on other characters).

use sim_core::sim::Simulation;

const JUMP: &str = include_str!("../../../graphs/jump.json");
const JUMP_FAR: &str = include_str!("../../../graphs/jump-far.json");
const REACH: &str = include_str!("../../../graphs/balance-reach.json");

/// The graph without its scaling: every `<id>_scaled` multiply node removed and its
/// consumers fed from `<id>` directly, the `body_scale` node dropped.
fn unscaled(text: &str) -> String {
    let mut g: serde_json::Value = serde_json::from_str(text).unwrap();
    let scaled: Vec<String> = g["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|n| n["id"].as_str())
        .filter(|id| id.ends_with("_scaled"))
        .map(String::from)
        .collect();
    assert!(!scaled.is_empty(), "the graph has no scaled values");
    let scale_ids: Vec<String> = g["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|n| n["type"] == "body_scale")
        .map(|n| n["id"].as_str().unwrap().to_string())
        .collect();
    let dropped = |id: &str| scaled.iter().any(|s| s == id) || scale_ids.iter().any(|s| s == id);
    let node_of = |port: &str| port.split('.').next().unwrap().to_string();
    let mut edges = Vec::new();
    for e in g["edges"].as_array().unwrap() {
        let (from, to) = (e["from"].as_str().unwrap(), e["to"].as_str().unwrap());
        if dropped(&node_of(to)) {
            continue;
        }
        let from = match from.strip_suffix("_scaled.out") {
            Some(base) => format!("{base}.out"),
            None => from.to_string(),
        };
        edges.push(serde_json::json!({"from": from, "to": to}));
    }
    g["edges"] = edges.into();
    let nodes: Vec<_> = g["nodes"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|n| !dropped(n["id"].as_str().unwrap()))
        .cloned()
        .collect();
    g["nodes"] = nodes.into();
    g.to_string()
}

fn poses_after(text: &str, frames: usize) -> Vec<f32> {
    let mut sim = Simulation::from_graph_json(text).expect("compiles");
    for _ in 0..frames {
        sim.step_frame().unwrap();
    }
    let mut out = Vec::new();
    sim.poses_into(&mut out);
    out
}

#[test]
fn the_humanoid_moves_bit_for_bit_as_without_the_scaling() {
    // 2 s: through the jump's crouch, push-off and flight; the reach's weight shift
    for (name, graph) in [
        ("jump", JUMP),
        ("jump-far", JUMP_FAR),
        ("balance-reach", REACH),
    ] {
        let a = poses_after(graph, 120);
        let b = poses_after(&unscaled(graph), 120);
        assert!(
            a == b,
            "{name}: the scaled graph moves the humanoid differently"
        );
    }
}
