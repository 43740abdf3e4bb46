//! The push-test harness on the real standing graph: the limit it finds is survived at every
//! phase and one step more is not at some phase; the answer does not depend on threads.

use sim_core::graph::{self, GraphFile};
use sim_core::robustness::{push_test, run_trial, PushTestConfig, Trial};

const STAND: &str = include_str!("../../../graphs/stand.json");

fn stand() -> GraphFile {
    graph::load(STAND).unwrap()
}

/// A small search: front and back, two phases, 50 N steps up to 300 N, 3 s to settle.
fn small() -> PushTestConfig {
    PushTestConfig {
        directions: 2,
        phases: 2,
        max_force: 300.0,
        step: 50.0,
        settle: 3.0,
        ..PushTestConfig::default()
    }
}

#[test]
fn limit_survives_and_one_step_more_falls() {
    let file = stand();
    let cfg = small();
    let one_thread = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let r = one_thread.install(|| push_test(&file, &cfg)).unwrap();
    assert_eq!(
        r.push_times_s,
        vec![2.0, 2.5],
        "phases over the 1 s default cycle"
    );
    assert_eq!(r.cycle.from_node, None);
    assert_eq!(r.directions.len(), 2);
    assert_eq!(r.directions[0].name, "front");
    assert_eq!(r.directions[1].name, "back");
    for d in &r.directions {
        let angle = d.angle_deg.to_radians();
        // The standing graph survives 100 N from every side (tests/stand.rs) and not 300 N.
        assert!(d.limit_n >= 50.0 && !d.reached_max, "{d:?}");
        let fails = d.fails_at_n.unwrap();
        assert_eq!(fails, d.limit_n + cfg.step);
        let mut fell_somewhere = false;
        for (p, &at) in r.push_times_s.iter().enumerate() {
            let at_limit = run_trial(
                &file,
                &cfg,
                Trial {
                    angle,
                    at,
                    force: d.limit_n,
                },
            )
            .unwrap();
            assert!(
                at_limit.survived,
                "{} at {} N, phase {p}: {at_limit:?}",
                d.name, d.limit_n
            );
            let over = run_trial(
                &file,
                &cfg,
                Trial {
                    angle,
                    at,
                    force: fails,
                },
            )
            .unwrap();
            assert_eq!(
                !over.survived,
                d.failed_phases.contains(&p),
                "{d:?} phase {p}"
            );
            fell_somewhere |= !over.survived;
        }
        assert!(
            fell_somewhere,
            "{} N from {} fell at no phase",
            fails, d.name
        );
    }
    // Same answer on every core there is.
    let all_threads = push_test(&file, &cfg).unwrap();
    assert_eq!(all_threads, r);
}

#[test]
fn bad_settings_and_bodies_are_named() {
    let file = stand();
    let e = push_test(
        &file,
        &PushTestConfig {
            body: "tail".into(),
            ..small()
        },
    )
    .unwrap_err();
    assert!(e.to_string().contains("\"tail\""), "{e}");
    let e = push_test(
        &file,
        &PushTestConfig {
            directions: 0,
            ..small()
        },
    )
    .unwrap_err();
    assert!(e.to_string().contains("directions"), "{e}");
    let e = push_test(
        &file,
        &PushTestConfig {
            step: 0.0,
            ..small()
        },
    )
    .unwrap_err();
    assert!(e.to_string().contains("step"), "{e}");
}

#[test]
fn a_kinematic_graph_is_refused() {
    let mut file = stand();
    file.settings.kinematic = true;
    let e = push_test(&file, &small()).unwrap_err();
    assert!(e.to_string().contains("settings.kinematic"), "{e}");
}

#[test]
fn a_graph_that_falls_by_itself_is_refused() {
    // Limp joints: nothing holds the character up.
    let limp = r#"{"format":"mnet-graph/1","name":"limp","nodes":[
        {"id":"k","type":"constant","params":{"value":0.0}},
        {"id":"o","type":"output","params":{"channels":["stiffness"]}}],
        "edges":[{"from":"k.out","to":"o.in"}]}"#;
    let e = push_test(&graph::load(limp).unwrap(), &small()).unwrap_err();
    assert!(e.to_string().contains("without any push"), "{e}");
}

#[test]
fn phases_follow_the_stance_step_function() {
    // A step function on the stance channel sets the cycle the phases spread over.
    let mut g: serde_json::Value = serde_json::from_str(STAND).unwrap();
    g["nodes"].as_array_mut().unwrap().extend([
        serde_json::json!({"id": "gait", "type": "step", "params": {"duration": 0.8, "points": [{"t": 0, "v": 1}]}}),
        serde_json::json!({"id": "gait_out", "type": "output", "params": {"channels": ["stance"]}}),
    ]);
    g["edges"]
        .as_array_mut()
        .unwrap()
        .push(serde_json::json!({"from": "gait.out", "to": "gait_out.in"}));
    let file = graph::load(&g.to_string()).unwrap();
    let cfg = PushTestConfig {
        directions: 1,
        phases: 4,
        max_force: 50.0,
        step: 50.0,
        settle: 1.0,
        ..PushTestConfig::default()
    };
    let r = push_test(&file, &cfg).unwrap();
    assert_eq!(r.cycle.period_s, 0.8);
    assert_eq!(r.cycle.from_node.as_deref(), Some("gait"));
    assert_eq!(r.push_times_s, vec![2.0, 2.2, 2.4, 2.6]);
    assert_eq!(r.directions[0].limit_n, 50.0);
    assert!(r.directions[0].reached_max);
}

#[test]
fn config_from_json_keeps_defaults_and_names_bad_fields() {
    let cfg = PushTestConfig::from_json(r#"{"directions": 4, "phases": 2, "step": 50}"#).unwrap();
    assert_eq!(
        cfg,
        PushTestConfig {
            directions: 4,
            phases: 2,
            step: 50.0,
            ..PushTestConfig::default()
        }
    );
    let unknown = PushTestConfig::from_json(r#"{"direction": 4}"#)
        .unwrap_err()
        .to_string();
    assert!(
        unknown.contains("push-test config") && unknown.contains("direction"),
        "{unknown}"
    );
    let range = PushTestConfig::from_json(r#"{"phases": 0}"#)
        .unwrap_err()
        .to_string();
    assert!(range.contains("phases"), "{range}");
}
