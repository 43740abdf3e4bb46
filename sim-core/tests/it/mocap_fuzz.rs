//! Never panic on any bytes: truncated, mutated and random BVH text through the whole import
//! (parse, rig, retarget, clip, graph). Bounded: 256 cases each.

use crate::mocap_fixtures;

use mocap_fixtures::{biped, Style};
use proptest::prelude::*;
use sim_core::character::CharacterDef;
use sim_core::mocap::{self, graph::GraphOptions};

fn exercise(text: &str) {
    if let Ok(imp) = mocap::import(text, &CharacterDef::humanoid(), 60.0) {
        let g = mocap::graph::graph_json(&imp.clip, "fuzz", &GraphOptions::default());
        assert!(
            sim_core::graph::load(&g).is_ok(),
            "an imported clip is a readable graph"
        );
        // The import checks its own graph: it hands out one that compiles, or says why not.
        match mocap::import_graph(text, "fuzz", &GraphOptions::default()) {
            Ok((g, _)) => {
                let file = sim_core::graph::load(&g).expect("imported graph loads");
                sim_core::graph::compile(&file, &CharacterDef::humanoid()).expect("and compiles");
            }
            Err(e) => assert!(e.to_string().contains("imported graph"), "{e}"),
        }
    }
}

fn seed() -> String {
    biped(
        Style {
            fps: 30.0,
            ..Style::default()
        },
        0.4,
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn truncated_files(cut in 0usize..4000) {
        let s = seed();
        exercise(&s[..cut.min(s.len())]);
    }

    #[test]
    fn mutated_bytes(edits in prop::collection::vec((any::<usize>(), any::<u8>()), 1..8)) {
        let mut bytes = seed().into_bytes();
        for (at, b) in edits {
            let i = at % bytes.len();
            bytes[i] = b;
        }
        exercise(&String::from_utf8_lossy(&bytes));
    }

    #[test]
    fn mutated_words(edits in prop::collection::vec((any::<usize>(), "[-+.0-9eE]{0,6}|nan|inf|\\{|\\}|JOINT|End|CHANNELS 9|OFFSET|MOTION|Frames: 99999999999"), 1..6)) {
        let s = seed();
        let mut words: Vec<String> = s.split(' ').map(str::to_string).collect();
        for (at, w) in edits {
            let i = at % words.len();
            words[i] = w;
        }
        exercise(&words.join(" "));
    }

    #[test]
    fn hostile_headers_and_values(
        frames in "[0-9]{1,12}|-1|1e9|99999999999999999999",
        frame_time in "0|-0.01|1e-30|1e30|10|0.0001|0.00009|1|1.01|nan|inf|0.0333",
        value in "nan|inf|-inf|1e38|1e39|-1e7|1e7|10000001|0|1e-45",
    ) {
        // A one-joint skeleton: parse errors name their line, whatever the header says.
        let text = format!("HIERARCHY\nROOT a\n{{\nOFFSET 0 0 0\nCHANNELS 3 Zrotation Xrotation Yrotation\nEnd Site\n{{\nOFFSET 0 1 0\n}}\n}}\nMOTION\nFrames: {frames}\nFrame Time: {frame_time}\n0 0 0\n{value} 0 0\n");
        match mocap::parse::parse(&text) {
            Ok(b) => {
                prop_assert!(b.frames <= sim_core::mocap::limits::MAX_FRAMES);
                prop_assert!(b.values.iter().all(|v| v.is_finite()));
            }
            Err(e) => prop_assert!(e.to_string().starts_with("BVH line "), "{}", e),
        }
        exercise(&text);
        // The same header and values on the biped.
        let s = seed();
        let biped: Vec<String> = s
            .lines()
            .map(|l| if l.starts_with("Frame Time:") { format!("Frame Time: {frame_time}") } else { l.to_string() })
            .collect();
        exercise(&biped.join("\n"));
    }

    #[test]
    fn random_text(s in "\\PC{0,400}") {
        exercise(&s);
        exercise(&format!("HIERARCHY\n{s}"));
    }
}
