//! Every graph file in ../graphs (the example gallery) and tests/fixtures loads and compiles
//! against the humanoid (and evaluates a second of frames without a non-finite target).

use std::path::PathBuf;

use sim_core::character::CharacterDef;
use sim_core::control::ControlTargets;
use sim_core::graph::{compile, load};
use sim_core::graph::{validation_report, Verdict};
use sim_core::physics::Sensors;

fn graph_files() -> Vec<PathBuf> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut files: Vec<PathBuf> = Vec::new();
    // The gallery, the New menu's starter templates and the test fixtures.
    for dir in [
        root.join("../graphs"),
        root.join("../graphs/templates"),
        root.join("tests/fixtures"),
    ] {
        files.extend(
            std::fs::read_dir(&dir)
                .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|x| x == "json"))
                // Sampler archives travel beside their graphs; they are not graphs.
                .filter(|p| !p.to_string_lossy().ends_with(".archive.json")),
        );
    }
    files.sort();
    files
}

#[test]
fn every_graph_file_validates() {
    let files = graph_files();
    assert!(!files.is_empty(), "no graphs/*.json found");
    let h = CharacterDef::humanoid();
    let mut failures = Vec::new();
    for path in &files {
        let text = std::fs::read_to_string(path).unwrap();
        let plan = match load(&text).and_then(|f| compile(&f, &h)) {
            Ok(p) => p,
            Err(e) => {
                failures.push(format!("{}: {e}", path.display()));
                continue;
            }
        };
        let report = validation_report(&path.display().to_string(), text.as_bytes());
        assert_eq!(report.verdict, Verdict::Valid, "{}", report.json);
        let mut state = plan.new_state();
        let sensors = Sensors {
            feet: vec![Default::default(); h.feet.len()],
            ..Default::default()
        };
        let frames = plan.settings().anim_hz as usize;
        for k in 0..frames {
            let mut targets = ControlTargets::rest(h.joints.len());
            plan.evaluate(
                &mut state,
                k as f32 / plan.settings().anim_hz,
                &sensors,
                &mut targets,
            );
            let finite = targets
                .joints
                .iter()
                .all(|j| j.angle.iter().chain(&j.offset).all(|x| x.is_finite()))
                && targets.com_velocity.iter().all(|x| x.is_finite());
            assert!(finite, "{}: non-finite target at frame {k}", path.display());
        }
    }
    assert!(
        failures.is_empty(),
        "graphs that do not validate:\n{}",
        failures.join("\n")
    );
}

#[test]
fn schema_lists_exactly_the_catalog_node_types() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../docs/graph.schema.json");
    let schema: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let mut in_schema: Vec<String> = schema["$defs"]["node"]["properties"]["type"]["enum"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap().to_string())
        .collect();
    let mut in_catalog: Vec<String> = sim_core::graph::catalog()
        .nodes
        .iter()
        .map(|n| n.type_name.to_string())
        .collect();
    in_schema.sort();
    in_catalog.sort();
    assert_eq!(
        in_schema, in_catalog,
        "docs/graph.schema.json node types differ from the catalog"
    );
}
