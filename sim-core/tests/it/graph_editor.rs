//! The editor section of `mnet-graph/2` (frames, notes, collapsed nodes, reroutes): kept
//! through load and save, checked against its limits naming the frame or note, warned about
//! when it names what the graph lacks, migrated from `mnet-graph/1`, and never changing what
//! the graph computes.

use serde_json::{json, Value};
use sim_core::character::CharacterDef;
use sim_core::control::ControlTargets;
use sim_core::error::Error;
use sim_core::graph::{compile, load, validation_report, Verdict, FORMAT};
use sim_core::physics::Sensors;

fn small(format: &str, editor: Value) -> String {
    json!({"format": format, "name": "t",
        "nodes": [{"id": "k", "type": "constant", "params": {"value": 0.25}, "position": [0, 0]},
                  {"id": "o", "type": "output", "params": {"channels": ["joint/left_knee/angle/x"]}, "position": [300, 0]}],
        "edges": [{"from": "k.out", "to": "o.in"}],
        "editor": editor})
    .to_string()
}

fn framed() -> Value {
    json!({
        "frames": [{"id": "knee", "label": "Knee bend", "color": "#3a6ea5", "nodes": ["k", "o"], "notes": ["why"], "collapsed": true}],
        // floats, as the core writes every coordinate
        "notes": [{"id": "why", "text": "the knee bends a little\nso the leg is not locked", "position": [0.0, -120.0], "size": [240.0, 90.0]}],
        "collapsed": ["k"],
        "reroutes": [{"from": "k.out", "to": "o.in", "points": [[200.0, 40.0], [240.5, 60.0]]}],
        "zoom": 1.5
    })
}

fn too_large(text: &str) -> sim_core::error::Issue {
    match load(text) {
        Err(Error::TooLarge(issue)) => issue,
        other => panic!("expected too_large, got {other:?}"),
    }
}

#[test]
fn editor_data_round_trips_and_other_keys_are_kept() {
    let f = load(&small(FORMAT, framed())).unwrap();
    let e = f.editor.as_ref().unwrap();
    assert_eq!(e.frames[0].label, "Knee bend");
    assert_eq!(e.frames[0].nodes, ["k", "o"]);
    assert!(e.frames[0].collapsed);
    assert_eq!(e.notes[0].size, Some([240.0, 90.0]));
    assert_eq!(e.collapsed, ["k"]);
    assert_eq!(e.reroutes[0].points, [[200.0, 40.0], [240.5, 60.0]]);
    assert_eq!(e.other["zoom"], 1.5);
    let saved: Value = serde_json::from_str(&f.to_json()).unwrap();
    assert_eq!(saved["format"], FORMAT);
    assert_eq!(saved["editor"], framed(), "saved as it was read");
    assert_eq!(load(&f.to_json()).unwrap(), f);
}

#[test]
fn editor_data_changes_nothing_the_graph_computes() {
    let character = CharacterDef::humanoid();
    let with = compile(&load(&small(FORMAT, framed())).unwrap(), &character).unwrap();
    let without = compile(&load(&small(FORMAT, json!({}))).unwrap(), &character).unwrap();
    let run = |plan: &sim_core::graph::Plan| {
        let mut state = plan.new_state();
        let mut out = Vec::new();
        for k in 0..30 {
            let mut t = ControlTargets::rest(character.joints.len());
            plan.evaluate(&mut state, k as f32 / 60.0, &Sensors::default(), &mut t);
            out.push(t);
        }
        out
    };
    assert_eq!(run(&with), run(&without));
    // the shipped walk, organised in frames, compiles to the same frames as without them
    let walk = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../graphs/walk.json"))
        .unwrap();
    let mut file = load(&walk).unwrap();
    assert!(
        file.editor.as_ref().is_some_and(|e| e.frames.len() >= 5),
        "the walk is in frames"
    );
    let framed_walk = compile(&file, &character).unwrap();
    file.editor = None;
    assert_eq!(run(&framed_walk), run(&compile(&file, &character).unwrap()));
}

#[test]
fn version_1_files_migrate_to_version_2() {
    // the editor section of /1 was free: keys /2 reads are kept aside, not misread
    let v1 = small("mnet-graph/1", json!({"frames": "my own thing", "zoom": 2}));
    let f = load(&v1).unwrap();
    assert_eq!(f.format, FORMAT);
    assert_eq!(f.nodes.len(), 2);
    assert_eq!(f.edges[0].from, "k.out");
    let e = f.editor.as_ref().unwrap();
    assert!(e.frames.is_empty());
    assert_eq!(e.other["zoom"], 2);
    assert_eq!(e.other["v1"], json!({"frames": "my own thing"}));
    // an editor value that is not an object is kept whole
    let f = load(&small("mnet-graph/1", json!([1, 2, 3]))).unwrap();
    assert_eq!(f.editor.unwrap().other["v1"], json!([1, 2, 3]));
    // the common case: an empty section, or none
    assert_eq!(
        load(&small("mnet-graph/1", json!({}))).unwrap().editor,
        Some(Default::default())
    );
    // a /0 file goes through both migrations
    let v0 = r#"{"format": "mnet-graph/0", "nodes": [{"id": "k", "kind": "constant", "value": 1, "x": 1, "y": 2}]}"#;
    assert_eq!(load(v0).unwrap().format, FORMAT);
    // what the migration wrote loads again unchanged, and the /1 file compiles as before
    let f = load(&v1).unwrap();
    assert_eq!(load(&f.to_json()).unwrap(), f);
    compile(&f, &CharacterDef::humanoid()).unwrap();
}

#[test]
fn over_the_limits_the_error_names_the_frame_or_note() {
    let frames: Vec<Value> = (0..1001)
        .map(|i| json!({"id": format!("f{i}"), "nodes": []}))
        .collect();
    let i = too_large(&small(FORMAT, json!({ "frames": frames })));
    assert_eq!(i.place, "editor.frames");
    assert!(
        i.message
            .contains("1001 frames are more than the limit of 1000"),
        "{i}"
    );

    let text = "x".repeat(10_001);
    let i = too_large(&small(
        FORMAT,
        json!({"notes": [{"id": "ok", "text": "", "position": [0, 0]},
        {"id": "essay", "text": text, "position": [0, 0]}]}),
    ));
    assert_eq!(i.place, "editor.notes[1].text");
    assert!(
        i.message
            .contains("note \"essay\": 10001 characters are more than the limit of 10000"),
        "{i}"
    );

    let label = "y".repeat(201);
    let i = too_large(&small(
        FORMAT,
        json!({"frames": [{"id": "loud", "label": label, "nodes": []}]}),
    ));
    assert_eq!(i.place, "editor.frames[0].label");
    assert!(i.message.contains("frame \"loud\""), "{i}");

    let points: Vec<Value> = (0..10_001).map(|i| json!([i, 0])).collect();
    let i = too_large(&small(
        FORMAT,
        json!({"reroutes": [{"from": "k.out", "to": "o.in", "points": points}]}),
    ));
    assert_eq!(i.place, "editor.reroutes");
    // the same limits on a /1 file after its migration (its own keys are kept aside)
    let many: Vec<Value> = (0..1001).map(|i| json!({"id": format!("n{i}")})).collect();
    assert!(load(&small("mnet-graph/1", json!({"notes": many}))).is_ok());
}

#[test]
fn rules_the_shape_cannot_say_are_errors_naming_the_place() {
    let bad = json!({
        "frames": [{"id": "a", "nodes": ["k"]}, {"id": "a", "nodes": []}, {"id": "b", "color": "red", "nodes": ["k"]},
                   {"id": "no spaces", "nodes": []}],
        "notes": [{"id": "n", "text": "", "position": [0, 0], "size": [0, 50]}],
        "reroutes": [{"from": "k.out", "to": "o.in", "points": []}, {"from": "k.out", "to": "o.in", "points": []}]
    });
    let Err(Error::Invalid(issues)) = load(&small(FORMAT, bad)) else {
        panic!("expected invalid")
    };
    let lines: Vec<String> = issues.iter().map(ToString::to_string).collect();
    let has = |s: &str| assert!(lines.iter().any(|l| l.contains(s)), "{s} not in {lines:#?}");
    has("editor.frames[1]: frame \"a\" appears twice");
    has("editor.frames[2].color: frame \"b\": colour \"red\" is not #rrggbb");
    has("editor.frames[2]: frame \"b\": node \"k\" is already in frame \"a\"");
    has("editor.frames[3]: frame id \"no spaces\" must be");
    has("editor.notes[0].size: note \"n\"");
    has("editor.reroutes[1]: the wire k.out -> o.in has reroute points twice");
    // an unknown field in a frame is a parse error, like anywhere in the file
    let r = load(&small(
        FORMAT,
        json!({"frames": [{"id": "a", "nodes": [], "colour": "#000000"}]}),
    ));
    assert!(
        matches!(&r, Err(Error::Parse(m)) if m.contains("colour")),
        "{r:?}"
    );
    // the validation report lists them as errors of an invalid file
    let r = validation_report(
        "bad.json",
        small(
            FORMAT,
            json!({"frames": [{"id": "a", "nodes": []}, {"id": "a", "nodes": []}]}),
        )
        .as_bytes(),
    );
    assert_eq!(r.verdict, Verdict::Invalid);
    assert_eq!(r.json["errors"][0]["place"], "editor.frames[1]");
}

#[test]
fn editor_data_naming_what_the_graph_lacks_is_a_warning() {
    let stale = json!({
        "frames": [{"id": "f", "nodes": ["k", "gone"], "notes": ["lost"]}],
        "collapsed": ["ghost"],
        "reroutes": [{"from": "k.out", "to": "x.in", "points": [[0, 0]]}]
    });
    let r = validation_report("stale.json", small(FORMAT, stale).as_bytes());
    assert_eq!(r.verdict, Verdict::Valid, "{}", r.json);
    let warnings: Vec<String> = r.json["warnings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| {
            format!(
                "{}: {}",
                w["place"].as_str().unwrap(),
                w["message"].as_str().unwrap()
            )
        })
        .collect();
    let has = |s: &str| {
        assert!(
            warnings.iter().any(|l| l.contains(s)),
            "{s} not in {warnings:#?}"
        )
    };
    has("editor.frames[0].nodes[1]: frame \"f\" holds node \"gone\", which is not in the graph");
    has("editor.frames[0].notes[0]: frame \"f\" holds note \"lost\"");
    has("editor.collapsed[0]: node \"ghost\" is not in the graph");
    has("editor.reroutes[0]: the wire k.out -> x.in is not in the graph");
}
