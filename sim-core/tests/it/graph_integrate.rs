//! The integrate node: a running integral over controller time, clamped or wrapped round.

use sim_core::character::CharacterDef;
use sim_core::control::ControlTargets;
use sim_core::graph::{compile, load};
use sim_core::physics::Sensors;

fn knee_after(frames: usize, rate: f32, max: f32) -> f32 {
    knee_with(frames, rate, serde_json::json!({"min": -1.0, "max": max}))
}

fn knee_with(frames: usize, rate: f32, params: serde_json::Value) -> f32 {
    let text = serde_json::json!({
        "format": "mnet-graph/1",
        "nodes": [
            {"id": "rate", "type": "constant", "params": {"value": rate}},
            {"id": "sum", "type": "integrate", "params": params},
            {"id": "out", "type": "output", "params": {"channels": ["joint/left_knee/angle/x"]}}
        ],
        "edges": [{"from": "rate.out", "to": "sum.in"}, {"from": "sum.out", "to": "out.in"}]
    })
    .to_string();
    let h = CharacterDef::humanoid();
    let plan = compile(&load(&text).unwrap(), &h).unwrap();
    let mut state = plan.new_state();
    let sensors = Sensors {
        feet: vec![Default::default(); 2],
        ..Default::default()
    };
    let mut t = ControlTargets::rest(h.joints.len());
    for k in 0..frames {
        t = ControlTargets::rest(h.joints.len());
        plan.evaluate(&mut state, k as f32 / 60.0, &sensors, &mut t);
    }
    t.joints[h.joint_index("left_knee").unwrap()].angle[0]
}

#[test]
fn integrates_over_controller_time() {
    // 61 frames span exactly 1 s (the first frame adds nothing).
    assert!((knee_after(61, 0.5, 10.0) - 0.5).abs() < 1e-4);
    assert!((knee_after(121, -0.25, 10.0) + 0.5).abs() < 1e-4);
}

#[test]
fn clamps_to_its_bounds() {
    assert!((knee_after(600, 1.0, 2.0) - 2.0).abs() < 1e-6);
    assert!((knee_after(600, -1.0, 2.0) + 1.0).abs() < 1e-6);
}

#[test]
fn wraps_round_like_an_angle() {
    use std::f32::consts::PI;
    let angle = serde_json::json!({"min": -PI, "max": PI, "wrap": true});
    // 1 rad/s for 4 s: 4 rad is 4 - 2 pi, past the half turn
    let a = knee_with(241, 1.0, angle.clone());
    assert!((a - (4.0 - 2.0 * PI)).abs() < 1e-3, "{a}");
    let b = knee_with(241, -1.0, angle);
    assert!((b - (2.0 * PI - 4.0)).abs() < 1e-3, "{b}");
    let e = compile(
        &load(r#"{"format": "mnet-graph/1", "nodes": [{"id": "h", "type": "integrate", "params": {"min": 1, "max": 1, "wrap": true}}]}"#).unwrap(),
        &CharacterDef::humanoid(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("node \"h\"") && e.contains("wrap"), "{e}");
}

#[test]
fn min_above_max_is_an_error_at_the_node() {
    let text = r#"{"format": "mnet-graph/1", "nodes": [{"id": "sum", "type": "integrate", "params": {"min": 2, "max": 1}}]}"#;
    let e = compile(&load(text).unwrap(), &CharacterDef::humanoid())
        .unwrap_err()
        .to_string();
    assert!(e.contains("node \"sum\"") && e.contains("min"), "{e}");
}
