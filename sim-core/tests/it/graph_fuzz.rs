//! Never panic on any input: random bytes and random mutations of valid graphs through
//! `load` + `compile` + a few frames of `evaluate` (bounded: 256 cases each).

use proptest::prelude::*;
use serde_json::{json, Value};
use sim_core::character::CharacterDef;
use sim_core::control::ControlTargets;
use sim_core::graph::validation_report;
use sim_core::graph::{compile, load};
use sim_core::physics::Sensors;

/// A valid graph that uses most node families, a template and modulation.
fn seed() -> Value {
    json!({
        "format": "mnet-graph/1", "name": "seed", "settings": {"physics_hz": 1200, "anim_hz": 60},
        "templates": [{"id": "arm", "inputs": [{"name": "step", "to": ["mod.step"]}], "outputs": [{"name": "out", "from": "mod.out"}],
            "nodes": [{"id": "s", "type": "spline", "params": {"points": [{"t": 0, "v": 0}, {"t": 0.5, "v": 1}]}},
                      {"id": "mod", "type": "modulation"}],
            "edges": [{"from": "s.out", "to": "mod.high"}]}],
        "nodes": [
            {"id": "step", "type": "step", "params": {"duration": 0.8, "points": [{"t": 0, "v": 1}, {"t": 0.4, "v": 0}]}},
            {"id": "arm", "type": "template", "params": {"template": "arm"}},
            {"id": "k", "type": "constant", "params": {"value": 0.2}},
            {"id": "sum", "type": "add"},
            {"id": "fb", "type": "com_velocity"},
            {"id": "g", "type": "gain", "params": {"gain": 0.3}},
            {"id": "c", "type": "clamp", "params": {"min": -1, "max": 1}},
            {"id": "not", "type": "invert"},
            {"id": "sw", "type": "switch"},
            {"id": "foot", "type": "foot_contact"},
            {"id": "d", "type": "samples", "params": {"values": [0, 1, 0], "mode": "once"}},
            {"id": "o", "type": "output", "params": {"channels": ["joint/left_hip/angle/x", "~joint/right_hip/angle/x"]}},
            {"id": "o2", "type": "output", "params": {"channels": ["stance"]}}
        ],
        "edges": [
            {"from": "step.out", "to": "arm.step"}, {"from": "arm.out", "to": "sum.in"}, {"from": "k.out", "to": "sum.in"},
            {"from": "fb.sagittal", "to": "g.in"}, {"from": "g.out", "to": "sum.in"}, {"from": "sum.out", "to": "c.in"},
            {"from": "step.out", "to": "not.in"}, {"from": "not.out", "to": "sw.step"}, {"from": "c.out", "to": "sw.high"},
            {"from": "d.out", "to": "sw.low"}, {"from": "sw.out", "to": "o.in"}, {"from": "foot.contact", "to": "o2.in"}
        ]
    })
}

fn exercise(text: &str) {
    let _ = validation_report("fuzz", text.as_bytes());
    if let Ok(file) = load(text) {
        let h = CharacterDef::humanoid();
        if let Ok(plan) = compile(&file, &h) {
            let mut state = plan.new_state();
            let mut t = ControlTargets::rest(h.joints.len());
            let mut s = Sensors::default();
            s.com_velocity_local = [f32::NAN, 1e30, -1.0];
            for k in 0..5 {
                plan.evaluate(&mut state, k as f32 * 0.37, &s, &mut t);
            }
            let _ = plan.output_values(&state);
            let _ = plan.carry_over(&plan, &state);
        }
    }
}

/// Values a mutation may put somewhere.
fn wild_value() -> impl Strategy<Value = Value> {
    prop_oneof![
        Just(Value::Null),
        any::<bool>().prop_map(Value::from),
        any::<f64>()
            .prop_filter("finite", |x| x.is_finite())
            .prop_map(Value::from),
        prop_oneof![Just(-1e39), Just(0.0), Just(1.0), Just(1e-45), Just(3.5e38)]
            .prop_map(Value::from),
        "[a-z_./~-]{0,12}".prop_map(Value::from),
        prop_oneof![
            Just("k.out"),
            Just("sum.in"),
            Just("step.out"),
            Just("o.in"),
            Just("arm.step"),
            Just("modulation"),
            Just("template"),
            Just("joint/left_knee/angle/x"),
            Just("-~stance"),
            Just("mnet-graph/0")
        ]
        .prop_map(Value::from),
        Just(json!([])),
        Just(json!({})),
        Just(json!([{"t": 0, "v": 1}])),
    ]
}

/// Replace, delete or duplicate something at a pseudo-random path of `v`.
fn mutate(v: &mut Value, path: &[usize], op: u8, new: Value) {
    let Some((&p, rest)) = path.split_first() else {
        *v = new;
        return;
    };
    match v {
        Value::Object(m) if !m.is_empty() => {
            let key = m.keys().nth(p % m.len()).cloned().unwrap_or_default();
            if rest.is_empty() {
                match op % 3 {
                    0 => {
                        m.insert(key, new);
                    }
                    1 => {
                        m.remove(&key);
                    }
                    _ => {
                        let dup = m[&key].clone();
                        m.insert(format!("{key}_"), dup);
                    }
                }
            } else if let Some(child) = m.get_mut(&key) {
                mutate(child, rest, op, new);
            }
        }
        Value::Array(a) if !a.is_empty() => {
            let i = p % a.len();
            if rest.is_empty() {
                match op % 3 {
                    0 => a[i] = new,
                    1 => {
                        a.remove(i);
                    }
                    _ => {
                        let dup = a[i].clone();
                        a.push(dup);
                    }
                }
            } else {
                mutate(&mut a[i], rest, op, new);
            }
        }
        _ => *v = new,
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..512)) {
        let text = String::from_utf8_lossy(&bytes);
        exercise(&text);
        let _ = validation_report("fuzz", &bytes);
    }

    #[test]
    fn mutated_graphs_never_panic(
        mutations in proptest::collection::vec((proptest::collection::vec(0usize..64, 1..6), any::<u8>(), wild_value()), 1..6)
    ) {
        let mut g = seed();
        for (path, op, new) in mutations {
            mutate(&mut g, &path, op, new);
        }
        exercise(&g.to_string());
    }

    #[test]
    fn truncated_graphs_never_panic(cut in 0usize..2000) {
        let text = seed().to_string();
        let cut = cut.min(text.len());
        exercise(&text[..cut]);
    }
}

#[test]
fn the_seed_is_valid() {
    let file = load(&seed().to_string()).unwrap();
    compile(&file, &CharacterDef::humanoid()).unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn hostile_shapes_do_not_panic() {
    // Deep nesting, huge chains, self-edges, templates instantiating each other.
    exercise(&"[".repeat(10_000));
    let mut nodes = vec![json!({"id": "n0", "type": "constant"})];
    let mut edges = Vec::new();
    for i in 1..3000 {
        nodes.push(json!({"id": format!("n{i}"), "type": "negate"}));
        edges.push(json!({"from": format!("n{}.out", i - 1), "to": format!("n{i}.in")}));
    }
    exercise(&json!({"format": "mnet-graph/1", "nodes": nodes, "edges": edges}).to_string());
    exercise(&json!({"format": "mnet-graph/1", "nodes": [{"id": "a", "type": "add"}], "edges": [{"from": "a.out", "to": "a.in"}]}).to_string());
    exercise(&json!({"format": "mnet-graph/1",
        "templates": [{"id": "a", "nodes": [{"id": "x", "type": "template", "params": {"template": "b"}}, {"id": "y", "type": "template", "params": {"template": "b"}}]},
                      {"id": "b", "nodes": [{"id": "x", "type": "template", "params": {"template": "a"}}]}],
        "nodes": [{"id": "i", "type": "template", "params": {"template": "a"}}]}).to_string());
    // Exponential template fan-out is capped.
    let mut templates = vec![json!({"id": "t0", "nodes": [{"id": "k", "type": "constant"}]})];
    for d in 1..8 {
        let inner: Vec<Value> = (0..10).map(|i| json!({"id": format!("i{i}"), "type": "template", "params": {"template": format!("t{}", d - 1)}})).collect();
        templates.push(json!({"id": format!("t{d}"), "nodes": inner}));
    }
    exercise(&json!({"format": "mnet-graph/1", "templates": templates, "nodes": [{"id": "top", "type": "template", "params": {"template": "t7"}}]}).to_string());
    // Nested modulations sharing trajectories.
    let mut nodes = vec![
        json!({"id": "st", "type": "step"}),
        json!({"id": "s", "type": "spline"}),
    ];
    let mut edges = vec![];
    let mut prev = "s".to_string();
    for i in 0..30 {
        nodes.push(json!({"id": format!("m{i}"), "type": "modulation"}));
        edges.push(json!({"from": "st.out", "to": format!("m{i}.step")}));
        edges.push(json!({"from": format!("{prev}.out"), "to": format!("m{i}.high")}));
        edges.push(json!({"from": format!("{prev}.out"), "to": format!("m{i}.low")}));
        prev = format!("m{i}");
    }
    exercise(&json!({"format": "mnet-graph/1", "nodes": nodes, "edges": edges}).to_string());
}

/// Nested templates of random depth, fan-out and width: whatever the shape, `compile`
/// answers (no panic, no runaway memory: the size is checked before expanding), and a
/// refusal for size names a limit.
fn template_tower(depth: usize, fan: usize, width: usize, bad_target: bool) -> String {
    let mut templates = vec![
        json!({"id": "t0", "inputs": [{"name": "x", "to": vec!["a.in"; fan]}],
        "outputs": [{"name": "y", "from": "a.out"}],
        "nodes": [{"id": "a", "type": "add"}, {"id": "s", "type": "samples", "params": {"values": [0, 1, 0]}}]}),
    ];
    for d in 1..depth {
        let inner: Vec<Value> = (0..width)
            .map(|i| json!({"id": format!("i{i}"), "type": "template", "params": {"template": format!("t{}", d - 1)}}))
            .collect();
        let to: Vec<String> = (0..fan)
            .map(|k| {
                if bad_target && k == 0 {
                    "ghost.x".into()
                } else {
                    format!("i{}.x", k % width)
                }
            })
            .collect();
        templates.push(
            json!({"id": format!("t{d}"), "inputs": [{"name": "x", "to": to}],
            "outputs": [{"name": "y", "from": "i0.y"}], "nodes": inner}),
        );
    }
    json!({"format": "mnet-graph/1", "templates": templates,
        "nodes": [{"id": "k", "type": "constant"}, {"id": "top", "type": "template", "params": {"template": format!("t{}", depth - 1)}},
                  {"id": "o", "type": "output", "params": {"channels": ["stiffness"]}}],
        "edges": [{"from": "k.out", "to": "top.x"}, {"from": "top.y", "to": "o.in"}]})
    .to_string()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn template_towers_never_blow_up(depth in 1usize..12, fan in 1usize..16, width in 1usize..12, bad in any::<bool>()) {
        let text = template_tower(depth, fan, width, bad);
        let file = load(&text).unwrap();
        match compile(&file, &CharacterDef::humanoid()) {
            Ok(plan) => prop_assert!(plan.node_count() <= sim_core::graph::limits::MAX_NODES),
            Err(e @ sim_core::Error::TooLarge(_)) => prop_assert!(e.to_string().contains("limit"), "{}", e),
            Err(_) => {}
        }
        exercise(&text);
    }
}
