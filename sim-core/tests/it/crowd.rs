//! Many characters in one rapier world (`sim::Crowd`): a crowd of one is the single
//! simulation bit for bit, walkers in a crowd stay up and walk, overlapping characters push
//! apart, and contacts between characters are not ground contacts.

use sim_core::character::CharacterDef;
use sim_core::graph;
use sim_core::sim::crowd::{run_crowd, Crowd, CrowdRun, DEFAULT_SPACING, MAX_CHARACTERS};
use sim_core::sim::{Model, SimSettings, Simulation};

const WALK: &str = include_str!("../../../graphs/walk.json");
const STAND: &str = include_str!("../../../graphs/stand.json");

fn model(text: &str) -> Model {
    Model::from_graph(&graph::load(text).unwrap(), CharacterDef::humanoid()).unwrap()
}

fn bits(v: &[f32]) -> Vec<u32> {
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn a_crowd_of_one_moves_exactly_as_a_simulation() {
    let mut sim = Simulation::from_graph_json(WALK).unwrap();
    let mut crowd = Crowd::from_graph_json(WALK, 1).unwrap();
    let (mut a, mut b) = (Vec::new(), Vec::new());
    // 4 s of walking: several steps, each a foot landing and lifting.
    for frame in 0..240 {
        sim.step_frame().unwrap();
        crowd.step_frame().unwrap();
        sim.poses_into(&mut a);
        crowd.poses_into(&mut b);
        assert_eq!(bits(&a), bits(&b), "poses differ at frame {frame}");
        assert_eq!(
            sim.sensors(),
            crowd.sensors(0),
            "sensors differ at frame {frame}"
        );
    }
    assert_eq!(sim.steps(), crowd.steps());
    assert_eq!(sim.time(), crowd.time());
    assert!(
        sim.sensors().com[2] > 2.0,
        "it walked: {:?}",
        sim.sensors().com
    );
}

#[test]
fn three_walkers_stay_up_for_5_s_and_each_walks_forward() {
    let mut crowd = Crowd::new(model(WALK), 3, DEFAULT_SPACING).unwrap();
    // All in one world: the bodies of each and the ground's.
    let bodies = crowd.model().character().bodies.len();
    assert_eq!(crowd.world().characters.len(), 3);
    assert_eq!(crowd.world().rapier.bodies.len(), 3 * bodies + 1);
    let start: Vec<[f32; 3]> = (0..3).map(|k| crowd.sensors(k).com).collect();
    for _ in 0..300 {
        crowd.step_frame().unwrap();
    }
    assert_eq!(crowd.time(), 5.0);
    for (k, s) in start.iter().enumerate() {
        let now = crowd.sensors(k).com;
        assert_eq!(crowd.fall_time(k), None, "character {k} fell");
        let (forward, sideways) = (now[2] - s[2], now[0] - s[0]);
        assert!(
            forward > 3.0 && sideways.abs() < 0.5,
            "character {k}: {forward} m forward, {sideways} m sideways in 5 s"
        );
    }
    assert_eq!(crowd.fallen(), 0);
}

#[test]
fn two_characters_placed_overlapping_push_apart_without_blowing_up() {
    // The second pelvis 10 cm beside the first: every body of one is inside the other's.
    let mut crowd = Crowd::with_offsets(model(STAND), &[[0.0; 3], [0.1, 0.0, 0.0]]).unwrap();
    let root = crowd.model().character().body_index("pelvis").unwrap();
    let apart = |c: &Crowd| {
        let p: Vec<_> = (0..2)
            .map(|k| c.world().character(k).body(root).translation())
            .collect();
        let (dx, dz) = (p[1].x - p[0].x, p[1].z - p[0].z);
        (dx * dx + dz * dz).sqrt()
    };
    assert!(apart(&crowd) < 0.11);
    // Penetration is resolved at a bounded speed: no body is flung out.
    let mut fastest = 0.0f32;
    for _ in 0..120 {
        crowd.step_frame().unwrap();
        for b in crowd.world().rapier.bodies.iter().map(|(_, b)| b) {
            fastest = fastest.max(b.linvel().length());
        }
    }
    let d = apart(&crowd);
    assert!(
        d > 0.25,
        "the pelvises are {d} m apart after 2 s (0.1 at the start)"
    );
    assert!(fastest < 10.0, "a body reached {fastest} m/s");
    assert_eq!(crowd.fallen(), 0);
}

#[test]
fn a_foot_on_another_character_is_not_a_foot_on_the_ground() {
    // The second character stands on the first one's head: its feet touch a body, not the
    // ground, and the head touched by feet is not a body on the ground.
    let def = CharacterDef::humanoid();
    let top = (0..def.bodies.len())
        .map(|b| def.bodies[b].center[1] + def.bodies[b].size[1] * 0.5)
        .fold(0.0f32, f32::max);
    let model = Model::new(def, SimSettings::default());
    let mut crowd = Crowd::with_offsets(model, &[[0.0; 3], [0.0, top + 0.002, 0.0]]).unwrap();
    let world = crowd.world();
    let (upper, lower) = (&world.characters[1], &world.characters[0]);
    let feet: Vec<_> = crowd
        .model()
        .character()
        .feet
        .iter()
        .map(|f| upper.colliders[crowd.model().character().body_index(f).unwrap()])
        .collect();
    let lower_colliders = lower.colliders.clone();
    let mut touched = 0;
    for _ in 0..60 {
        crowd.step().unwrap();
        let np = &crowd.world().rapier.narrow_phase;
        let on_head = feet.iter().any(|&f| {
            lower_colliders.iter().any(|&c| {
                np.contact_pair(f, c)
                    .is_some_and(|p| p.has_any_active_contact())
            })
        });
        if on_head {
            touched += 1;
            let (up, low) = (crowd.sensors(1), crowd.sensors(0));
            assert!(
                up.feet
                    .iter()
                    .all(|f| !f.in_contact && f.normal_force == 0.0),
                "feet on a head read as on the ground: {:?}",
                up.feet
            );
            assert!(
                !low.bad_contact,
                "a foot on the head is not the head on the ground"
            );
            assert!(
                low.feet.iter().all(|f| f.in_contact),
                "the lower one stands"
            );
        }
    }
    assert!(
        touched > 10,
        "the feet touched the head in {touched} steps only"
    );
}

#[test]
fn bad_crowds_are_refused_naming_the_place() {
    let e = |r: Result<Crowd, sim_core::Error>| r.err().expect("refused").to_string();
    assert!(e(Crowd::new(model(STAND), 0, 1.5)).contains("crowd characters"));
    assert!(e(Crowd::new(model(STAND), MAX_CHARACTERS + 1, 1.5)).contains("crowd characters"));
    assert!(e(Crowd::new(model(STAND), 2, f32::NAN)).contains("crowd spacing"));
    let far = [[0.0; 3], [f32::INFINITY, 0.0, 0.0]];
    assert!(e(Crowd::with_offsets(model(STAND), &far)).contains("crowd character 1 offset"));
    let mut kinematic = model(STAND);
    kinematic.set_kinematic(true);
    assert!(e(Crowd::new(kinematic, 2, 1.5)).contains("settings.kinematic"));
}

#[test]
fn the_crowd_report_counts_characters_time_and_falls() {
    let run = CrowdRun {
        characters: 4,
        seconds: 1.0,
        spacing: DEFAULT_SPACING,
        poses: true,
    };
    let r = run_crowd(STAND, &run).unwrap();
    assert_eq!((r.characters, r.frames, r.steps), (4, 60, 1200));
    assert_eq!(r.sim_seconds, 1.0);
    assert_eq!(r.fell, 0);
    assert_eq!(r.fall_times, vec![None; 4]);
    assert!(r.wall_seconds > 0.0);
    let x_real_time = 4.0 * r.sim_seconds as f64 / r.wall_seconds;
    assert!((r.characters_x_real_time - x_real_time).abs() < 1e-9 * x_real_time);
    if cfg!(target_os = "linux") {
        // One thread steps: it cannot be on a CPU longer than the wall clock ran.
        let cpu = r.cpu_seconds.expect("Linux tells the thread's CPU time");
        assert!(
            cpu > 0.0 && cpu <= r.wall_seconds + 0.01,
            "{cpu} s on CPU, {} s wall",
            r.wall_seconds
        );
        let on_cpu = r.characters_x_real_time_on_cpu.unwrap();
        assert!(on_cpu >= r.characters_x_real_time * 0.99);
    }
    assert!(
        r.forward_m.iter().all(|z| z.abs() < 0.2),
        "{:?}",
        r.forward_m
    );
    let poses = r.poses_end.expect("asked for");
    let bodies = CharacterDef::humanoid().bodies.len();
    assert_eq!(poses.len(), 4 * bodies * 7);
    // The fourth character stands in the second row, 1.5 m behind the first (pelvis z).
    let pelvis_z = |k: usize| poses[k * bodies * 7 + 2];
    assert!((pelvis_z(0) - pelvis_z(3) - 1.5).abs() < 0.1);
}
