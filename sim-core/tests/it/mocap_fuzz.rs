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
    fn random_text(s in "\\PC{0,400}") {
        exercise(&s);
        exercise(&format!("HIERARCHY\n{s}"));
    }
}
