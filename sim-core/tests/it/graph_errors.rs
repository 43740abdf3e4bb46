//! Every validation error names its node and port (or field).

use serde_json::{json, Value};
use sim_core::character::CharacterDef;
use sim_core::graph::{compile, load};
use sim_core::{Error, Issue};

fn issues(file: Value) -> Vec<Issue> {
    let f = load(&file.to_string()).unwrap_or_else(|e| panic!("load: {e}"));
    match compile(&f, &CharacterDef::humanoid()) {
        Err(Error::Invalid(i)) => i,
        Ok(_) => panic!("compiled"),
        Err(e) => panic!("{e}"),
    }
}

fn graph(nodes: Value, edges: Value) -> Value {
    json!({"format": "mnet-graph/1", "name": "t", "nodes": nodes, "edges": edges})
}

fn has(issues: &[Issue], node: &str, port: Option<&str>, text: &str) -> bool {
    issues.iter().any(|i| {
        i.node.as_deref() == Some(node) && i.port.as_deref() == port && i.message.contains(text)
    })
}

fn out(id: &str, channel: &str) -> Value {
    json!({"id": id, "type": "output", "params": {"channels": [channel]}})
}

#[test]
fn cycle_lists_its_nodes() {
    let i = issues(graph(
        json!([{"id": "a", "type": "add"}, {"id": "b", "type": "gain"}, {"id": "c", "type": "negate"}]),
        json!([{"from": "a.out", "to": "b.in"}, {"from": "b.out", "to": "c.in"}, {"from": "c.out", "to": "a.in"}]),
    ));
    let c = i
        .iter()
        .find(|i| i.message.starts_with("cycle"))
        .expect("cycle issue");
    for n in ["a", "b", "c"] {
        assert!(c.message.contains(n), "{}", c.message);
    }
    assert!(c.node.is_some());
}

#[test]
fn type_mismatch_names_the_input() {
    let i = issues(graph(
        json!([{"id": "k", "type": "constant"}, {"id": "m", "type": "modulation"}, {"id": "s", "type": "spline"}]),
        json!([{"from": "k.out", "to": "m.step"}, {"from": "s.out", "to": "m.high"}]),
    ));
    assert!(has(&i, "m", Some("step"), "type mismatch"), "{i:?}");
    let i = issues(graph(
        json!([{"id": "v", "type": "com_velocity"}, out("o", "joint/left_knee/angle/x")]),
        json!([{"from": "v.out", "to": "o.in"}]),
    ));
    assert!(has(&i, "o", Some("in"), "vec3"), "{i:?}");
}

#[test]
fn bool_feeds_scalar_but_not_the_reverse() {
    let f = graph(
        json!([{"id": "s", "type": "step"}, {"id": "g", "type": "gain"}, out("o", "stance")]),
        json!([{"from": "s.out", "to": "g.in"}, {"from": "g.out", "to": "o.in"}]),
    );
    let i = issues(f);
    assert!(has(&i, "o", Some("in"), "type mismatch"), "{i:?}");
}

#[test]
fn missing_required_input() {
    let i = issues(graph(
        json!([{"id": "g", "type": "gain"}, {"id": "a", "type": "add"}]),
        json!([]),
    ));
    assert!(has(&i, "g", Some("in"), "not connected"));
    assert!(has(&i, "a", Some("in"), "not connected"));
}

#[test]
fn unknown_type_channel_joint_param_port() {
    let i = issues(graph(
        json!([
            {"id": "x", "type": "flux_capacitor"},
            {"id": "k", "type": "constant", "params": {"value": 1, "colour": "red"}},
            out("o1", "joint/left_tail/angle/x"),
            out("o2", "warp_speed"),
            out("o3", "joint/left_knee/angle/z")
        ]),
        json!([{"from": "k.out", "to": "o1.in"}, {"from": "k.out", "to": "o2.in"}, {"from": "k.out", "to": "o3.in"},
               {"from": "k.value", "to": "o1.in"}, {"from": "nobody.out", "to": "o2.in"}]),
    ));
    assert!(has(&i, "x", Some("type"), "unknown node type"), "{i:?}");
    assert!(has(&i, "k", Some("colour"), "unknown parameter"));
    assert!(has(&i, "o1", Some("channels"), "no joint \"left_tail\""));
    assert!(has(&i, "o2", Some("channels"), "unknown channel"));
    assert!(has(&i, "o3", Some("channels"), "does not rotate about z"));
    assert!(has(&i, "k", Some("value"), "no output"));
    assert!(has(&i, "nobody", Some("out"), "no node"));
}

#[test]
fn out_of_range_and_non_finite_numbers() {
    let i = issues(graph(
        json!([
            {"id": "k", "type": "constant", "params": {"value": 1e300}},
            {"id": "s", "type": "spline", "params": {"duration": -1}},
            {"id": "p", "type": "spline", "params": {"points": [{"t": 0, "v": "high"}]}},
            {"id": "q", "type": "step", "params": {"points": [{"t": 0, "v": 0.5}]}}
        ]),
        json!([]),
    ));
    assert!(has(&i, "k", Some("value"), ""), "{i:?}");
    assert!(has(&i, "s", Some("duration"), "outside"));
    assert!(has(&i, "p", Some("points"), "point 0"));
    assert!(has(&i, "q", Some("points"), "0, 1, true or false"));
}

#[test]
fn duplicate_ids_and_bad_ids() {
    let i = issues(graph(
        json!([{"id": "a", "type": "constant"}, {"id": "a", "type": "constant"}, {"id": "b.c", "type": "constant"}]),
        json!([]),
    ));
    assert!(has(&i, "a", Some("id"), "duplicate"));
    assert!(has(&i, "b.c", Some("id"), "letters"));
}

#[test]
fn a_channel_is_driven_once() {
    let i = issues(graph(
        json!([{"id": "k", "type": "constant"}, out("o1", "joint/left_hip/angle/x"), out("o2", "-joint/left_hip/angle")]),
        json!([{"from": "k.out", "to": "o1.in"}]),
    ));
    assert!(
        i.iter().any(|i| i.message.contains("already driven")),
        "{i:?}"
    );
}

#[test]
fn settings_are_checked() {
    let mut f = graph(json!([]), json!([]));
    f["settings"] = json!({"physics_hz": 1000, "anim_hz": 60});
    let i = issues(f);
    assert!(i.iter().any(|i| i.place == "settings.physics_hz"));
}

#[test]
fn parse_errors_have_line_and_column() {
    let e = load("{\n  \"format\": \"mnet-graph/1\",\n  \"nodes\": [1,]\n}").unwrap_err();
    let Error::Parse(m) = e else { panic!() };
    assert!(m.contains("line 3"), "{m}");
    let Error::Parse(m) =
        load(r#"{"format":"mnet-graph/1","nodes":[{"id":"a","type":"constant","parms":{}}]}"#)
            .unwrap_err()
    else {
        panic!()
    };
    assert!(m.contains("parms") && m.contains("line 1"), "{m}");
    assert!(matches!(load("[1, 2]"), Err(Error::Parse(_))));
    assert!(
        matches!(load(r#"{"format":"mnet-graph/99"}"#), Err(Error::Parse(m)) if m.contains("unsupported"))
    );
    assert!(matches!(load(""), Err(Error::Parse(_))));
}
