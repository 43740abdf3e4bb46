//! The character file round-trips, and wrong files are rejected naming the body or joint.

use sim_core::character::{CharacterDef, HUMANOID_JSON};
use sim_core::Error;

fn edited(f: impl FnOnce(&mut serde_json::Value)) -> String {
    let mut v: serde_json::Value = serde_json::from_str(HUMANOID_JSON).unwrap();
    f(&mut v);
    v.to_string()
}

fn error_text(text: &str) -> String {
    match CharacterDef::from_json(text) {
        Ok(_) => panic!("accepted a bad character file"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn humanoid_round_trips() {
    let def = CharacterDef::humanoid();
    let text = serde_json::to_string(&def).unwrap();
    let back = CharacterDef::from_json(&text).unwrap();
    assert_eq!(def, back);
}

#[test]
fn humanoid_matches_the_spec() {
    let def = CharacterDef::humanoid();
    assert!(
        (def.total_mass() - 70.0).abs() < 0.5,
        "mass {}",
        def.total_mass()
    );
    assert!(def.bodies.len() >= 14);
    for name in ["pelvis", "torso", "head", "left_foot", "right_foot"] {
        assert!(def.body_index(name).is_some(), "missing {name}");
    }
    use sim_core::character::JointKind::*;
    let kind = |n: &str| def.joints[def.joint_index(n).unwrap()].kind;
    assert_eq!(kind("left_knee"), Hinge);
    assert_eq!(kind("right_elbow"), Hinge);
    assert_eq!(kind("left_ankle"), Universal);
    assert_eq!(kind("right_hip"), Ball);
    assert_eq!(kind("left_shoulder"), Ball);
    assert_eq!(kind("neck"), Ball);
}

#[test]
fn negative_mass_names_the_body() {
    let t = edited(|v| v["bodies"][3]["mass"] = (-1.0).into());
    let e = error_text(&t);
    assert!(e.contains("body \"head\"") && e.contains("mass"), "{e}");
}

#[test]
fn unknown_parent_names_the_joint() {
    let t = edited(|v| v["joints"][0]["parent"] = "hips".into());
    let e = error_text(&t);
    assert!(
        e.contains("joint \"waist\"") && e.contains("\"hips\""),
        "{e}"
    );
}

#[test]
fn limit_on_a_locked_axis_names_the_joint() {
    let t = edited(|v| {
        let knee = v["joints"]
            .as_array_mut()
            .unwrap()
            .iter_mut()
            .find(|j| j["name"] == "left_knee")
            .unwrap();
        knee["limits"]["y"] = serde_json::json!([-1.0, 1.0]);
    });
    let e = error_text(&t);
    assert!(
        e.contains("joint \"left_knee\"") && e.contains("\"y\""),
        "{e}"
    );
}

#[test]
fn duplicate_and_disconnected_bodies_are_named() {
    let t = edited(|v| v["bodies"][2]["name"] = "pelvis".into());
    let e = error_text(&t);
    assert!(
        e.contains("body \"pelvis\"") && e.contains("duplicate"),
        "{e}"
    );
    let t = edited(|v| {
        let joints = v["joints"].as_array_mut().unwrap();
        joints.retain(|j| j["name"] != "neck");
    });
    let e = error_text(&t);
    assert!(
        e.contains("body \"head\"") && e.contains("not connected"),
        "{e}"
    );
}

#[test]
fn unreadable_file_is_a_parse_error_with_line() {
    match CharacterDef::from_json("{\n \"format\": ") {
        Err(Error::Parse(m)) => assert!(m.contains("line 2"), "{m}"),
        other => panic!("{other:?}"),
    }
    let t = edited(|v| v["bodies"][0]["colour"] = "red".into());
    assert!(error_text(&t).contains("colour"));
}
