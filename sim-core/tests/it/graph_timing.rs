//! Timing rules of docs/graph-format.md, checked at exact frame times.

use serde_json::{json, Value};
use sim_core::character::CharacterDef;
use sim_core::control::ControlTargets;
use sim_core::graph::{compile, load, Plan, PlanState, PortValue};
use sim_core::physics::Sensors;

fn plan(nodes: Value, edges: Value) -> Plan {
    let text =
        json!({"format": "mnet-graph/1", "name": "t", "nodes": nodes, "edges": edges}).to_string();
    compile(&load(&text).unwrap(), &CharacterDef::humanoid()).unwrap_or_else(|e| panic!("{e}"))
}

fn value(plan: &Plan, state: &PlanState, node: &str, port: &str) -> PortValue {
    plan.output_values(state)
        .into_iter()
        .find(|v| v.node == node && v.port == port)
        .unwrap_or_else(|| panic!("no value {node}.{port}"))
        .value
}

fn scalar(plan: &Plan, state: &PlanState, node: &str, port: &str) -> f32 {
    match value(plan, state, node, port) {
        PortValue::Scalar(x) => x,
        other => panic!("{node}.{port} is {other:?}"),
    }
}

/// Run frames 0..=last at 60 Hz; call `check(frame, time, plan, state)` after each.
fn run(plan: &Plan, last: usize, mut check: impl FnMut(usize, f32, &PlanState)) {
    let mut state = plan.new_state();
    let mut targets = ControlTargets::rest(CharacterDef::humanoid().joints.len());
    let sensors = Sensors::default();
    for k in 0..=last {
        let t = k as f32 / 60.0;
        plan.evaluate(&mut state, t, &sensors, &mut targets);
        check(k, t, &state);
    }
}

/// A linear 1 s ramp 0 -> 1 (Hermite with matching tangents is exactly linear).
fn ramp(id: &str) -> Value {
    json!({"id": id, "type": "spline", "params": {"duration": 1.0, "mode": "hold",
        "points": [{"t": 0, "v": 0, "in": 1, "out": 1}, {"t": 1, "v": 1, "in": 1, "out": 1}]}})
}

#[test]
fn modulation_fills_each_step_interval_with_its_input() {
    // 0.6 s step: high [0, 0.3), low [0.3, 0.6), repeating. High input: a 1 s ramp;
    // low input: a 1 s ramp scaled by -1.
    let p = plan(
        json!([
            {"id": "step", "type": "step", "params": {"duration": 0.6, "points": [{"t": 0, "v": 1}, {"t": 0.3, "v": 0}]}},
            ramp("up"),
            ramp("down_src"),
            {"id": "down", "type": "negate"},
            {"id": "mod", "type": "modulation"}
        ]),
        json!([
            {"from": "step.out", "to": "mod.step"},
            {"from": "up.out", "to": "mod.high"},
            {"from": "down_src.out", "to": "down.in"},
            {"from": "down.out", "to": "mod.low"}
        ]),
    );
    run(&p, 120, |k, t, s| {
        let cycle_t = t - 0.6 * (t / 0.6).floor();
        let out = scalar(&p, s, "mod", "out");
        let phase = scalar(&p, s, "mod", "phase");
        // Exact expectations at frames: 0.3 s = 18 frames, 0.6 s = 36 frames.
        let f = k % 36;
        let (expect, expect_phase) = if f < 18 {
            (f as f32 / 18.0, f as f32 / 18.0)
        } else {
            (-((f - 18) as f32) / 18.0, (f - 18) as f32 / 18.0)
        };
        assert!(
            (out - expect).abs() < 1e-4,
            "frame {k} t {t} ({cycle_t}): out {out}, expected {expect}"
        );
        assert!(
            (phase - expect_phase).abs() < 1e-4,
            "frame {k}: phase {phase}"
        );
    });
}

#[test]
fn modulation_at_named_times() {
    let p = plan(
        json!([
            {"id": "step", "type": "step", "params": {"duration": 0.6, "points": [{"t": 0, "v": 1}, {"t": 0.3, "v": 0}]}},
            ramp("up"),
            {"id": "mod", "type": "modulation"}
        ]),
        json!([{"from": "step.out", "to": "mod.step"}, {"from": "up.out", "to": "mod.high"}]),
    );
    let mut seen = 0;
    run(&p, 60, |k, _t, s| {
        let out = scalar(&p, s, "mod", "out");
        match k {
            // t = 0.15 s: halfway through the first high step -> the ramp at 0.5 s.
            9 => {
                assert!((out - 0.5).abs() < 1e-5, "{out}");
                seen += 1;
            }
            // t = 0.3 s: the low step begins; no low input -> 0.
            18 => {
                assert_eq!(out, 0.0);
                seen += 1;
            }
            // t = 0.6667 s (frame 40): 0.0667 s into the second high step of 0.3 s -> 2/9.
            40 => {
                assert!((out - 2.0 / 9.0).abs() < 1e-4, "{out}");
                seen += 1;
            }
            // t = 0.675 s is no frame time; t = 0.75 s (frame 45) is halfway: 0.5.
            45 => {
                assert!((out - 0.5).abs() < 1e-4, "{out}");
                seen += 1;
            }
            _ => {}
        }
    });
    assert_eq!(seen, 4);
}

#[test]
fn inverted_step_modulates_the_other_side_exactly() {
    // The paper's arms: the same trajectory modulated by the step for one arm and by the
    // inverted step for the other.
    let p = plan(
        json!([
            {"id": "step", "type": "step", "params": {"duration": 1.0, "points": [{"t": 0, "v": 1}, {"t": 0.5, "v": 0}]}},
            {"id": "not", "type": "invert"},
            ramp("swing"),
            {"id": "left", "type": "modulation"},
            {"id": "right", "type": "modulation"}
        ]),
        json!([
            {"from": "step.out", "to": "left.step"},
            {"from": "step.out", "to": "not.in"},
            {"from": "not.out", "to": "right.step"},
            {"from": "swing.out", "to": "left.high"},
            {"from": "swing.out", "to": "right.high"}
        ]),
    );
    run(&p, 60, |k, _t, s| {
        let (l, r) = (scalar(&p, s, "left", "out"), scalar(&p, s, "right", "out"));
        let f = k % 60;
        if f < 30 {
            assert!(
                (l - f as f32 / 30.0).abs() < 1e-4 && r == 0.0,
                "frame {k}: {l} {r}"
            );
        } else {
            assert!(
                (r - (f - 30) as f32 / 30.0).abs() < 1e-4 && l == 0.0,
                "frame {k}: {l} {r}"
            );
        }
    });
}

#[test]
fn switch_follows_the_step_without_time_scaling() {
    let p = plan(
        json!([
            {"id": "step", "type": "step", "params": {"duration": 1.0, "points": [{"t": 0, "v": 1}, {"t": 0.5, "v": 0}]}},
            ramp("r"),
            {"id": "k", "type": "constant", "params": {"value": 7}},
            {"id": "sw", "type": "switch"}
        ]),
        json!([{"from": "step.out", "to": "sw.step"}, {"from": "r.out", "to": "sw.high"}, {"from": "k.out", "to": "sw.low"}]),
    );
    run(&p, 59, |k, t, s| {
        let out = scalar(&p, s, "sw", "out");
        if k < 30 {
            assert!((out - t).abs() < 1e-5, "frame {k}: {out}");
        } else {
            assert_eq!(out, 7.0);
        }
    });
}

#[test]
fn loop_once_hold_at_exact_times() {
    let p = plan(
        json!([
            {"id": "loop", "type": "samples", "params": {"duration": 0.5, "mode": "loop", "values": [0, 1]}},
            {"id": "once", "type": "samples", "params": {"duration": 0.5, "mode": "once", "values": [0, 1]}},
            {"id": "hold", "type": "samples", "params": {"duration": 0.5, "mode": "hold", "values": [0, 1]}}
        ]),
        json!([]),
    );
    run(&p, 45, |k, _t, s| {
        let (l, o, h) = (
            scalar(&p, s, "loop", "out"),
            scalar(&p, s, "once", "out"),
            scalar(&p, s, "hold", "out"),
        );
        match k {
            15 => {
                assert!((l - 0.5).abs() < 1e-6 && (o - 0.5).abs() < 1e-6 && (h - 0.5).abs() < 1e-6)
            }
            30 => assert!(l == 0.0 && o == 0.0 && h == 1.0, "{l} {o} {h}"),
            45 => assert!(
                (l - 0.5).abs() < 1e-5 && o == 0.0 && h == 1.0,
                "{l} {o} {h}"
            ),
            _ => {}
        }
    });
}

#[test]
fn modulation_by_feedback_measures_intervals() {
    // Foot contact as the step: no end is known, so the first interval assumes the high
    // input's duration (1 s), later ones the length measured last time.
    let p = plan(
        json!([
            {"id": "foot", "type": "foot_contact", "params": {"foot": "left_foot"}},
            ramp("r"),
            {"id": "mod", "type": "modulation"}
        ]),
        json!([{"from": "foot.contact", "to": "mod.step"}, {"from": "r.out", "to": "mod.high"}]),
    );
    let mut state = p.new_state();
    let mut targets = ControlTargets::rest(CharacterDef::humanoid().joints.len());
    let mut sensors = Sensors::default();
    sensors.feet = vec![Default::default(); 2];
    let mut outs = Vec::new();
    // Contact from frame 0 to 29 (0.5 s), off 30..59, on again from 60.
    for k in 0..=75 {
        sensors.feet[0].in_contact = (k < 30) || k >= 60;
        p.evaluate(&mut state, k as f32 / 60.0, &sensors, &mut targets);
        outs.push(scalar(&p, &state, "mod", "out"));
    }
    assert!(
        (outs[15] - 0.25).abs() < 1e-5,
        "first interval assumes 1 s: {}",
        outs[15]
    );
    // Second contact: 0.5 s measured -> frame 75 is 15 frames = 0.25 s in -> phase 0.5.
    assert!((outs[75] - 0.5).abs() < 1e-5, "{}", outs[75]);
}

#[test]
fn clock_phase_and_smooth() {
    let p = plan(
        json!([
            {"id": "c", "type": "clock", "params": {"period": 0.5}},
            {"id": "k", "type": "constant", "params": {"value": 1}},
            {"id": "s", "type": "smooth", "params": {"time_constant": 0.1}}
        ]),
        json!([{"from": "k.out", "to": "s.in"}]),
    );
    run(&p, 40, |k, t, s| {
        let phase = scalar(&p, s, "c", "phase");
        assert!((scalar(&p, s, "c", "time") - t).abs() < 1e-6);
        if k == 15 {
            assert!((phase - 0.5).abs() < 1e-5);
        }
        if k == 30 {
            assert!(phase.abs() < 1e-5, "{phase}");
        }
        // First frame takes the input as is.
        assert_eq!(scalar(&p, s, "s", "out"), 1.0);
    });
}
