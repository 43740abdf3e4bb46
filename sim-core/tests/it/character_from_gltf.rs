//! Characters made from glTF skins (`mocap::gltf`, `mocap::character`): the fixtures written
//! by scripts/build-test-skins.mjs give person-sized humanoids (the mannequin stands in the
//! real rapier world), every hostile file is refused naming its place with nothing written,
//! `roles` re-pins the biped, and the summary's placement and bone bodies put the file's
//! joints on the character's.

use std::collections::BTreeMap;
use std::process::Command;

use sim_core::character::CharacterDef;
use sim_core::mocap::character::{
    character_from_bvh, character_from_gltf, Options, Placement, Summary,
};
use sim_core::sim::Simulation;

const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/gltf");
const MANNEQUIN: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../public/characters/skins/mannequin.glb"
);
const STAND: &str = include_str!("../../../graphs/stand.json");
const CMU: &str = include_str!("../../../public/mocap/cmu-131_01-start-walk-stop.bvh");

fn bytes(path: &str) -> Vec<u8> {
    std::fs::read(path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn fixture(name: &str) -> String {
    format!("{FIXTURES}/{name}")
}

/// The good files: the sample and the fixtures, and whether their arms hang at rest (a
/// T-pose's elbows are not where the character's hanging elbows are).
fn good() -> Vec<(String, bool)> {
    vec![
        (MANNEQUIN.to_string(), false),
        (fixture("blender.glb"), true),
        (fixture("blender-embedded.gltf"), true),
        (fixture("vrm.glb"), false),
    ]
}

fn make(path: &str, opts: &Options) -> Result<(CharacterDef, Summary), sim_core::Error> {
    character_from_gltf(&bytes(path), opts)
}

fn roles(pairs: &[(&str, &str)]) -> Options {
    Options {
        roles: pairs
            .iter()
            .map(|(r, j)| (r.to_string(), j.to_string()))
            .collect::<BTreeMap<_, _>>(),
        ..Options::default()
    }
}

#[test]
fn every_good_skin_gives_a_person_sized_humanoid_that_loads() {
    let humanoid = CharacterDef::humanoid();
    let names = |d: &CharacterDef| {
        let mut n: Vec<_> = d.bodies.iter().map(|b| b.name.clone()).collect();
        n.extend(
            d.joints
                .iter()
                .map(|j| format!("{}:{}>{}", j.name, j.parent, j.child)),
        );
        n
    };
    for (path, _) in good() {
        let (def, s) = make(&path, &Options::default()).unwrap_or_else(|e| panic!("{path}: {e}"));
        assert!(
            (1.5..=1.9).contains(&s.height),
            "{path}: height {}",
            s.height
        );
        assert!((45.0..=85.0).contains(&s.mass), "{path}: mass {}", s.mass);
        assert_eq!(s.units, "m (glTF)", "{path}");
        assert_eq!(s.scale, 1.0, "{path}");
        assert_eq!(names(&def), names(&humanoid), "{path}");
        CharacterDef::from_json(&serde_json::to_string(&def).unwrap())
            .unwrap_or_else(|e| panic!("{path}: {e}"));
    }
    // The embedded .gltf is the .glb's document: the same character.
    let glb = make(&fixture("blender.glb"), &Options::default()).unwrap();
    let gltf = make(&fixture("blender-embedded.gltf"), &Options::default()).unwrap();
    assert_eq!(glb, gltf);
    // --height still scales a glTF skin.
    let opts = Options {
        height: Some(1.9),
        ..Options::default()
    };
    let (_, s) = make(MANNEQUIN, &opts).unwrap();
    assert!(
        (s.height - 1.9).abs() < 1e-4 && s.units == "--height",
        "{s:?}"
    );
}

#[test]
fn the_mannequin_stands_20_s() {
    let (def, _) = make(MANNEQUIN, &Options::default()).unwrap();
    let mut g: serde_json::Value = serde_json::from_str(STAND).unwrap();
    g["character"] = serde_json::to_value(def).unwrap();
    let mut sim = Simulation::from_graph_json(&g.to_string()).unwrap();
    while sim.time() < 20.0 && sim.fall_time().is_none() {
        sim.step_frame().unwrap();
    }
    assert_eq!(sim.fall_time(), None);
}

/// `mnet character-from file --out out --json`: exit code, stdout, stderr.
fn mnet_character_from(file: &str, out: &str, extra: &[&str]) -> (i32, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_mnet"))
        .args(["character-from", file, "--out", out, "--json"])
        .args(extra)
        .output()
        .expect("run mnet");
    let text = |b: Vec<u8>| String::from_utf8(b).expect("UTF-8 output");
    (
        o.status.code().expect("an exit code"),
        text(o.stdout),
        text(o.stderr),
    )
}

#[test]
fn every_hostile_skin_is_refused_naming_its_place_and_nothing_is_written() {
    let dir = std::env::temp_dir().join(format!("mnet-gltf-hostile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for (file, says) in [
        (
            "no-skin.glb",
            vec!["no skin", "export it with its armature"],
        ),
        ("one-leg.glb", vec!["not a biped", "right leg"]),
        ("tail.glb", vec!["not a biped", "Tail.001"]),
        (
            "zero-length-shin.glb",
            vec!["\"thigh.L\" = \"shin.L\"", "zero-length"],
        ),
        ("hundred-times.glb", vec!["m (glTF)", "--height"]),
        (
            "external-buffer.gltf",
            vec!["buffer 0", "\"external-buffer.bin\""],
        ),
    ] {
        let e = make(&fixture(file), &Options::default())
            .unwrap_err()
            .to_string();
        for s in says {
            assert!(e.contains(s), "{file}: {e:?} lacks {s:?}");
        }
        let out = dir.join(format!("{file}.json"));
        let (code, stdout, _) = mnet_character_from(&fixture(file), out.to_str().unwrap(), &[]);
        assert_ne!(code, 0, "{file}: {stdout}");
        let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
        assert_eq!(v["file"], fixture(file), "{file}");
        assert!(!out.exists(), "{file}: a character was written");
    }
    // Bytes that are no glTF at all, and a truncated GLB.
    let e = character_from_gltf(b"hello", &Options::default()).unwrap_err();
    assert!(e.to_string().starts_with("glTF file: "), "{e}");
    let glb = bytes(MANNEQUIN);
    let e = character_from_gltf(&glb[..glb.len() / 2], &Options::default()).unwrap_err();
    assert!(e.to_string().starts_with("glTF file: "), "{e}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_cli_reads_glb_and_gltf_and_takes_roles() {
    let dir = std::env::temp_dir().join(format!("mnet-gltf-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for file in [MANNEQUIN.to_string(), fixture("blender-embedded.gltf")] {
        let out = dir.join("c.json");
        let (code, stdout, stderr) = mnet_character_from(
            &file,
            out.to_str().unwrap(),
            &["--role", "head=mixamorig:Head"],
        );
        if file.ends_with(".gltf") {
            // The Blender skin has no joint of that name: the role names it.
            assert_eq!(code, 1, "{stdout} {stderr}");
            assert!(
                stdout.contains("roles.head") && stdout.contains("mixamorig:Head"),
                "{stdout}"
            );
            continue;
        }
        assert_eq!(code, 0, "{stderr}");
        let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
        assert_eq!(v["units"], "m (glTF)");
        assert_eq!(v["name"], "mannequin");
        CharacterDef::from_json(&std::fs::read_to_string(&out).unwrap()).unwrap();
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn roles_override_the_names_for_glb_and_bvh() {
    let m = |s: &str| format!("mixamorig:{s}");
    // Feet swapped alone: the legs turn the body round, so its toes point back (and its
    // arms would cross).
    let opts = roles(&[
        ("left_foot", &m("RightFoot")),
        ("right_foot", &m("LeftFoot")),
    ]);
    let e = make(MANNEQUIN, &opts).unwrap_err().to_string();
    assert!(
        e.contains("mixamorig:RightFoot") && e.contains("roles swapped"),
        "{e}"
    );
    // Hands swapped alone: crossed arms.
    let opts = roles(&[
        ("left_hand", &m("RightHand")),
        ("right_hand", &m("LeftHand")),
    ]);
    let e = make(MANNEQUIN, &opts).unwrap_err().to_string();
    assert!(
        e.contains("shoulders") && e.contains("mixamorig:RightArm"),
        "{e}"
    );
    // Feet and hands swapped: a mirror image, which no turn makes: its toes point back.
    let opts = roles(&[
        ("left_foot", &m("RightFoot")),
        ("right_foot", &m("LeftFoot")),
        ("left_hand", &m("RightHand")),
        ("right_hand", &m("LeftHand")),
    ]);
    let e = make(MANNEQUIN, &opts).unwrap_err().to_string();
    assert!(
        e.contains("mixamorig:RightFoot") && e.contains("backwards"),
        "{e}"
    );
    let (_, plain) = make(MANNEQUIN, &Options::default()).unwrap();
    let to = |s: &Summary, bone: &str| {
        s.joints_mapped
            .iter()
            .find(|j| j.bvh == bone)
            .map(|j| j.to)
            .unwrap_or("none")
    };
    assert_eq!(to(&plain, &m("LeftUpLeg")), "left_hip");
    assert_eq!(plain.placement.rotation, [0.0, 0.0, 0.0, 1.0]);
    // Naming what the heuristics would find anyway changes nothing.
    let same = make(MANNEQUIN, &roles(&[("head", &m("Head"))])).unwrap();
    assert_eq!(same.1, plain);
    // Errors name the role or the joint.
    let e = make(MANNEQUIN, &roles(&[("left_toe", &m("LeftToeBase"))])).unwrap_err();
    assert!(
        e.to_string().contains("roles.left_toe") && e.to_string().contains("left_foot"),
        "{e}"
    );
    let e = make(MANNEQUIN, &roles(&[("head", "Kopf")])).unwrap_err();
    assert!(
        e.to_string().contains("roles.head") && e.to_string().contains("\"Kopf\""),
        "{e}"
    );
    let e = make(
        MANNEQUIN,
        &roles(&[("head", &m("Head")), ("left_hand", &m("Head"))]),
    )
    .unwrap_err();
    assert!(e.to_string().contains("already plays"), "{e}");
    // BVH too: the CMU skeleton's toes named as its feet make its ankles knees.
    let (_, cmu) = character_from_bvh(CMU, &Options::default()).unwrap();
    let toes = Options {
        height: Some(1.7),
        ..roles(&[("left_foot", "LeftToe"), ("right_foot", "RightToe")])
    };
    let (_, cmu_toes) = character_from_bvh(CMU, &toes).unwrap();
    let to_cmu = |s: &Summary, b: &str| s.joints_mapped.iter().find(|j| j.bvh == b).map(|j| j.to);
    assert_eq!(to_cmu(&cmu, "LeftAnkle"), Some("left_ankle"));
    assert_eq!(to_cmu(&cmu_toes, "LeftAnkle"), Some("left_knee"));
    assert_eq!(to_cmu(&cmu_toes, "LeftToe"), Some("left_ankle"));
}

/// The character's rest anchor of joint `name`.
fn anchor(def: &CharacterDef, name: &str) -> [f32; 3] {
    def.joints[def.joint_index(name).unwrap()].anchor
}

/// Where the placement puts a file joint's rest position.
fn placed(p: &Placement, at: [f32; 3]) -> [f32; 3] {
    let v = p.apply(at.into());
    [v.x, v.y, v.z]
}

fn dist(a: [f32; 3], b: [f32; 3]) -> f32 {
    (0..3).map(|i| (a[i] - b[i]).powi(2)).sum::<f32>().sqrt()
}

/// Rest world positions of the skin's joints by name, read back from the file with the
/// gltf crate on its own (the bind pose through the inverse bind matrices, or the nodes).
fn rest_positions(path: &str) -> BTreeMap<String, [f32; 3]> {
    let skel = sim_core::mocap::gltf::skeleton(&bytes(path)).unwrap();
    let rest = sim_core::mocap::skeleton::pose(&skel.bvh, None);
    skel.bvh
        .joints
        .iter()
        .zip(&rest.position)
        .map(|(j, p)| (j.name.clone(), [p.x, p.y, p.z]))
        .collect()
}

#[test]
fn placement_puts_the_files_joints_on_the_characters_anchors() {
    for (path, arms_hang) in good() {
        let (def, s) = make(&path, &Options::default()).unwrap();
        let at = rest_positions(&path);
        let mut checked = 0;
        for m in &s.joints_mapped {
            let part =
                m.to.trim_start_matches("left_")
                    .trim_start_matches("right_");
            let limb = ["hip", "knee", "ankle", "shoulder"].contains(&part)
                || (part == "elbow" && arms_hang);
            if !limb {
                continue;
            }
            let got = placed(&s.placement, at[&m.bvh]);
            let want = anchor(&def, m.to);
            assert!(
                dist(got, want) < 0.03,
                "{path}: {} at {got:?}, {} at {want:?}",
                m.bvh,
                m.to
            );
            checked += 1;
        }
        assert_eq!(checked, if arms_hang { 10 } else { 8 }, "{path}");
    }
}

#[test]
fn bone_bodies_name_a_body_for_every_joint_of_the_skin() {
    for (path, arms_hang) in good() {
        let (def, s) = make(&path, &Options::default()).unwrap();
        let at = rest_positions(&path);
        // One per joint of the skin, in its order.
        assert_eq!(s.bone_bodies.len(), at.len(), "{path}");
        for (k, b) in s.bone_bodies.iter().enumerate() {
            assert_eq!(b.joint, k, "{path}");
            let body = def
                .body_index(&b.body)
                .map(|i| &def.bodies[i])
                .unwrap_or_else(|| panic!("{path}: {} has no body {}", b.bone, b.body));
            // The joint lies in (or at the ends of) its body's box, a few cm grown; a T-pose's
            // arms are where the character's hanging arms are not.
            if !arms_hang && b.body.contains("_arm") {
                continue;
            }
            let p = placed(&s.placement, at[&b.bone]);
            let outside = (0..3)
                .map(|i| (p[i] - body.center[i]).abs() - 0.5 * body.size[i])
                .fold(0.0f32, f32::max);
            assert!(
                outside < 0.05,
                "{path}: {} at {p:?} is {outside} m outside {}",
                b.bone,
                b.body
            );
        }
    }
    let (_, s) = make(MANNEQUIN, &Options::default()).unwrap();
    let body = |bone: &str| {
        let b = format!("mixamorig:{bone}");
        s.bone_bodies
            .iter()
            .find(|x| x.bone == b)
            .map(|x| x.body.as_str())
            .unwrap()
    };
    for (bone, want) in [
        ("Hips", "pelvis"),
        ("LeftUpLeg", "left_upper_leg"),
        ("LeftLeg", "left_lower_leg"),
        ("LeftFoot", "left_foot"),
        ("LeftToeBase", "left_foot"),
        ("LeftToe_End", "left_foot"),
        ("RightUpLeg", "right_upper_leg"),
        ("LeftShoulder", "torso"),
        ("LeftArm", "left_upper_arm"),
        ("LeftForeArm", "left_lower_arm"),
        ("LeftHand", "left_lower_arm"),
        ("LeftHandIndex3", "left_lower_arm"),
        ("RightHandThumb1", "right_lower_arm"),
        ("Spine2", "torso"),
        ("Neck", "head"),
        ("Head", "head"),
        ("HeadTop_End", "head"),
    ] {
        assert_eq!(body(bone), want, "{bone}");
    }
    // The VRM hair follows the head.
    let (_, v) = make(&fixture("vrm.glb"), &Options::default()).unwrap();
    let hair = v
        .bone_bodies
        .iter()
        .find(|b| b.bone == "J_Sec_Hair1_01")
        .unwrap();
    assert_eq!(hair.body, "head");
}

/// Where a bone lands at rest once placed and fixed up by its body's `body_bind`.
fn bound(s: &Summary, body: &str, at: [f32; 3]) -> [f32; 3] {
    let c = s.body_bind.iter().find(|c| c.body == body).unwrap();
    let v = c.apply(s.placement.apply(at.into()));
    [v.x, v.y, v.z]
}

#[test]
fn body_bind_puts_the_arms_on_the_hanging_arm_boxes() {
    for (path, _) in good() {
        let (def, s) = make(&path, &Options::default()).unwrap();
        let at = rest_positions(&path);
        let names: Vec<_> = def.bodies.iter().map(|b| b.name.as_str()).collect();
        let bound_names: Vec<_> = s.body_bind.iter().map(|c| c.body.as_str()).collect();
        assert_eq!(bound_names, names, "{path}");
        let file = |to: &str| {
            let m = s.joints_mapped.iter().find(|m| m.to == to).unwrap();
            at[&m.bvh]
        };
        let (mut worst, mut before) = (0.0f32, 0.0f32);
        for side in ["left", "right"] {
            let (upper, lower) = (format!("{side}_upper_arm"), format!("{side}_lower_arm"));
            let shoulder = anchor(&def, &format!("{side}_shoulder"));
            let elbow = anchor(&def, &format!("{side}_elbow"));
            let (sh, el) = (
                file(&format!("{side}_shoulder")),
                file(&format!("{side}_elbow")),
            );
            let wrist = file(&format!("{side}_wrist (forearm)"));
            // The upper arm's fix-up takes the shoulder and the elbow onto the character's,
            // the forearm's the elbow onto it and the wrist down the forearm box's axis.
            let lo = &def.bodies[def.body_index(&lower).unwrap()];
            let w = bound(&s, &lower, wrist);
            let on_axis = ((w[0] - lo.center[0]).powi(2) + (w[2] - lo.center[2]).powi(2)).sqrt();
            let below = lo.center[1] - 0.5 * lo.size[1] - w[1];
            before = before.max(dist(placed(&s.placement, el), elbow));
            for (what, off) in [
                ("shoulder", dist(bound(&s, &upper, sh), shoulder)),
                ("elbow (upper arm)", dist(bound(&s, &upper, el), elbow)),
                ("elbow (forearm)", dist(bound(&s, &lower, el), elbow)),
                ("wrist off the forearm's axis", on_axis),
                ("wrist below the forearm box", below),
                ("wrist above the elbow", w[1] - elbow[1]),
            ] {
                assert!(off < 0.03, "{path}: {side} {what} {off} m off");
                worst = worst.max(off);
            }
        }
        // Every joint of the skin, arms too, lies in (or at the ends of) its body's box.
        for b in &s.bone_bodies {
            let body = &def.bodies[def.body_index(&b.body).unwrap()];
            let p = bound(&s, &b.body, at[&b.bone]);
            let outside = (0..3)
                .map(|i| (p[i] - body.center[i]).abs() - 0.5 * body.size[i])
                .fold(0.0f32, f32::max);
            assert!(
                outside < 0.05,
                "{path}: {} at {p:?} is {outside} m outside {}",
                b.bone,
                b.body
            );
        }
        println!(
            "{path}: arm places at most {worst:.5} m off the character's (elbows {before:.4} m off placed only)"
        );
    }
}
