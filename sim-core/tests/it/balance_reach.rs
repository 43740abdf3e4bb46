//! The paper's Figure 4 as a graph (graphs/balance-reach.json): the character shifts its
//! weight onto the left foot, lifts the right foot, reaches the right hand towards that
//! foot's toe and holds the left arm out, balanced for 20 s on one foot; on the humanoid, and
//! (its goals and gains scaled by `body_scale`) on the child and the tall character.

use sim_core::control::Limb;
use sim_core::sim::Simulation;

const GRAPH: &str = include_str!("../../../graphs/balance-reach.json");

#[test]
fn balances_on_one_foot_for_20_s_while_reaching() {
    balances(GRAPH);
}

#[test]
fn balances_on_the_child_and_the_tall_character_too() {
    for name in ["child", "tall"] {
        let mut g: serde_json::Value = serde_json::from_str(GRAPH).unwrap();
        g["character"] = name.into();
        balances(&g.to_string());
    }
}

fn balances(text: &str) {
    let mut sim = Simulation::from_graph_json(text).expect("balance-reach compiles");
    let name = sim.model().character().name.clone();
    let frames = (sim.settings().anim_hz * 25.0) as u32;
    let mut lifted_frames = 0;
    let mut checked = 0;
    for f in 0..frames {
        sim.step_frame().unwrap();
        // From 5 s on (the leg is up at 4 s) the right foot stays in the air.
        if sim.time() >= 5.0 {
            checked += 1;
            let feet = &sim.sensors().feet;
            assert!(
                feet[0].in_contact,
                "{name}: left foot left the ground at frame {f}"
            );
            if !feet[1].in_contact {
                lifted_frames += 1;
            }
        }
        assert!(
            sim.fall_time().is_none(),
            "{name}: fell at {:?}",
            sim.fall_time()
        );
    }
    assert_eq!(lifted_frames, checked, "{name}: right foot touched down");
    let (_, hand) = sim
        .effector_error(Limb::RightHand)
        .expect("hand goal driven");
    assert!(hand < 0.05, "{name}: hand {hand} m from its goal");
    let (_, foot) = sim
        .effector_error(Limb::RightFoot)
        .expect("foot goal driven");
    assert!(foot < 0.05, "{name}: lifted foot {foot} m from its goal");
    // Statically balanced: the COM is still, over the stance foot.
    let s = sim.sensors();
    let v = s.com_velocity;
    assert!(
        (v[0] * v[0] + v[2] * v[2]).sqrt() < 0.02,
        "{name}: COM moving: {v:?}"
    );
    let c = s.com_from_stance_local;
    assert!(
        c[0].abs() < 0.05 && c[2].abs() < 0.12,
        "{name}: COM off the stance foot: {c:?}"
    );
}
