//! BVH import: the real CMU clip, synthetic bipeds written in different styles (names,
//! units, channel orders, frame rates, up axes) with a known motion, and refused files.

use crate::mocap_fixtures;

use mocap_fixtures::{biped, motion, Names, Style};
use sim_core::character::CharacterDef;
use sim_core::graph::{compile, load};
use sim_core::mocap::{self, graph::GraphOptions, Import};
use sim_core::sim::Simulation;

const CMU: &str = "../public/mocap/cmu-131_01-start-walk-stop.bvh";

fn import(text: &str) -> Result<Import, sim_core::Error> {
    mocap::import(text, &CharacterDef::humanoid(), 60.0)
}

fn track<'a>(imp: &'a Import, channel: &str) -> &'a [f32] {
    &imp.clip
        .joints
        .iter()
        .find(|t| t.channel == channel)
        .unwrap_or_else(|| panic!("no track {channel}"))
        .values
}

fn max_diff(a: &[f32], b: &[f32]) -> f32 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f32::max)
}

#[test]
fn a_known_motion_comes_back_as_our_joint_angles() {
    let imp = import(&biped(Style::default(), 2.4)).unwrap();
    let s = &imp.summary;
    assert_eq!((s.frames, s.frame_rate), (145, 60.0));
    assert!((s.scale - 1.0).abs() < 1e-3, "metres: scale {}", s.scale);
    assert_eq!(s.units, "m");
    for (k, side) in ["left", "right"].into_iter().enumerate() {
        let knee = track(&imp, &format!("joint/{side}_knee/angle/x"));
        let hip = track(&imp, &format!("joint/{side}_hip/angle/x"));
        let elbow = track(&imp, &format!("joint/{side}_elbow/angle/x"));
        for f in 0..s.frames {
            let (kn, hp, el) = motion(f as f32 / 60.0, k);
            assert!(
                (knee[f] - kn).abs() < 0.01,
                "{side} knee at {f}: {} vs {kn}",
                knee[f]
            );
            // Hip flexion (knee forward) is a negative x rotation for us too.
            assert!(
                (hip[f] + hp).abs() < 0.01,
                "{side} hip at {f}: {} vs {}",
                hip[f],
                -hp
            );
            assert!(
                (elbow[f] + el).abs() < 0.01,
                "{side} elbow at {f}: {} vs {}",
                elbow[f],
                -el
            );
        }
        // Arms hang: the T-pose was taken out, the shoulder carries only the 1.4 rad drop
        // less the 90 degrees between the two rest poses.
        let sz = track(&imp, &format!("joint/{side}_shoulder/angle/z"));
        let want = (1.4 - std::f32::consts::FRAC_PI_2) * if k == 0 { -1.0 } else { 1.0 };
        assert!(
            (sz[0] - want).abs() < 0.01,
            "{side} shoulder z {} vs {want}",
            sz[0]
        );
    }
}

#[test]
fn names_units_channel_orders_frame_rates_and_axes_do_not_change_the_result() {
    let base = import(&biped(Style::default(), 2.4)).unwrap();
    let styles = [
        Style {
            names: Names::Underscore,
            units: 100.0,
            zxy: true,
            fps: 30.0,
            z_up: false,
        },
        Style {
            names: Names::Camel,
            units: 1.0,
            zxy: false,
            fps: 60.0,
            z_up: true,
        },
        Style {
            names: Names::Mixamo,
            units: 100.0,
            zxy: true,
            fps: 120.0,
            z_up: true,
        },
    ];
    for style in styles {
        let imp = import(&biped(style, 2.4)).unwrap_or_else(|e| panic!("{style:?}: {e}"));
        assert_eq!(imp.summary.frames, base.summary.frames, "{style:?}");
        let units = if style.units == 100.0 { "cm" } else { "m" };
        assert_eq!(imp.summary.units, units);
        assert!((imp.summary.scale * style.units - 1.0).abs() < 1e-3);
        for t in &base.clip.joints {
            let d = max_diff(&t.values, track(&imp, &t.channel));
            assert!(d < 0.01, "{style:?} {}: differs by {d}", t.channel);
        }
        for k in 0..2 {
            for a in 0..3 {
                let d = max_diff(
                    &base.clip.feet[k].position[a],
                    &imp.clip.feet[k].position[a],
                );
                assert!(d < 0.005, "{style:?} foot {k} axis {a}: {d} m");
            }
        }
        assert!(imp.summary.joints_mapped.iter().any(|m| m.to == "pelvis"));
    }
}

#[test]
fn the_cmu_clip_imports_and_plays_kinematically() {
    let text = std::fs::read_to_string(CMU).unwrap();
    let imp = import(&text).unwrap();
    let s = &imp.summary;
    assert_eq!((s.source_frames, s.frames), (994, 497));
    assert!((s.source_frame_rate - 120.0).abs() < 0.01);
    assert!((s.duration_s - 8.2667).abs() < 1e-3);
    assert_eq!(s.units, "CMU units (about 0.056 m)");
    assert!((0.055..0.065).contains(&s.scale), "scale {}", s.scale);
    let mapped = |bvh: &str| s.joints_mapped.iter().find(|m| m.bvh == bvh).map(|m| m.to);
    assert_eq!(mapped("Hips"), Some("pelvis"));
    assert_eq!(mapped("LeftHip"), Some("left_hip"));
    assert_eq!(mapped("RightKnee"), Some("right_knee"));
    assert_eq!(mapped("LeftShoulder"), Some("left_shoulder"));
    assert_eq!(mapped("Head"), Some("head"));
    assert!(s.joints_ignored.contains(&"LFingers".to_string()));
    // The actor steps several times with each foot.
    assert!(s.steps[0] >= 4 && s.steps[1] >= 4, "steps {:?}", s.steps);

    let graph = mocap::graph::graph_json(&imp.clip, "cmu", &GraphOptions::default());
    let file = load(&graph).unwrap();
    compile(&file, &CharacterDef::humanoid()).unwrap();
    let mut sim = Simulation::from_graph(&file, CharacterDef::humanoid()).unwrap();
    let z0 = sim.sensors().com[2];
    let mut lowest = f32::MAX;
    for _ in 0..490 {
        sim.step_frame().unwrap();
        assert!(!sim.sensors().bad_contact, "only the feet touch the ground");
        lowest = lowest.min(sim.sensors().root_height);
    }
    // The actor squats deeply after 3 s (which the fall rule, pelvis below 0.5 m, counts as
    // a fall); the pelvis comes down to about 0.49 m and no lower.
    assert!((0.45..0.55).contains(&lowest), "pelvis down to {lowest} m");
    // The walk in the middle of the clip covers about 2.3 m.
    let dz = sim.sensors().com[2] - z0;
    assert!(dz > 2.0, "walked {dz} m forward");
}

/// The text without its last five lines.
fn truncated(text: &str) -> String {
    let lines: Vec<&str> = text.lines().collect();
    lines[..lines.len() - 5].join("\n")
}

#[test]
fn non_bipeds_and_broken_files_are_refused_with_the_reason() {
    let read = |f: &str| std::fs::read_to_string(format!("tests/fixtures/mocap/{f}")).unwrap();
    let e = import(&read("snake.bvh")).unwrap_err().to_string();
    assert!(
        e.contains("not a biped") && e.contains("found 0 of the two legs"),
        "{e}"
    );
    let e = import(&read("one-leg.bvh")).unwrap_err().to_string();
    assert!(e.contains("not a biped") && e.contains("right leg"), "{e}");
    let e = import(&read("truncated.bvh")).unwrap_err().to_string();
    assert!(
        e.contains("line 21") && e.contains("frame 3 has 6 values"),
        "{e}"
    );
    let good = biped(Style::default(), 0.5);
    for (bad, want) in [
        (
            good.replace("Xrotation", "Wrotation"),
            "unknown channel \"Wrotation\"",
        ),
        (good.replace("MOTION", "MOTON"), "unexpected \"MOTON\""),
        (good.replacen("OFFSET", "OFFSET x", 2), "is not a number"),
        (truncated(&good), "frames (truncated?)"),
        (String::new(), "empty file"),
    ] {
        let e = import(&bad).unwrap_err().to_string();
        assert!(
            e.contains(want) && e.starts_with("BVH line"),
            "want {want}: {e}"
        );
    }
}

#[test]
fn import_bvh_command_writes_a_graph_and_exits_nonzero_on_bad_files() {
    let dir = std::env::temp_dir().join(format!("mnet-import-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("g.json").to_string_lossy().into_owned();
    let args = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    let (code, v) = sim_core::cli::dispatch(&args(&["import-bvh", CMU, "--out", &out, "--json"]));
    assert_eq!(code, 0, "{v}");
    for key in [
        "frames",
        "frame_rate",
        "duration_s",
        "joints_mapped",
        "joints_ignored",
        "scale",
    ] {
        assert!(v.get(key).is_some(), "summary lacks {key}: {v}");
    }
    let (code, v) = sim_core::cli::dispatch(&args(&["validate", &out, "--json"]));
    assert_eq!(code, 0, "{v}");
    let (code, v) = sim_core::cli::dispatch(&args(&[
        "import-bvh",
        "tests/fixtures/mocap/snake.bvh",
        "--out",
        &out,
    ]));
    assert_eq!(code, 1);
    assert!(v["error"].as_str().unwrap().contains("not a biped"), "{v}");
    let (code, _) = sim_core::cli::dispatch(&args(&["import-bvh", "nope.bvh", "--out", &out]));
    assert_eq!(code, 2);
    std::fs::remove_dir_all(&dir).ok();
}
