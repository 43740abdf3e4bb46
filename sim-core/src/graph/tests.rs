//! Unit tests of the graph module.

use super::*;
use crate::character::CharacterDef;
use crate::control::ControlTargets;
use crate::physics::Sensors;

fn humanoid() -> CharacterDef {
    CharacterDef::humanoid()
}

#[test]
fn constant_to_two_knees() {
    let text = r#"{"format":"mnet-graph/1","name":"Stand","settings":{"physics_hz":1200,"anim_hz":60},
      "nodes":[{"id":"knee_bend","type":"constant","params":{"value":0.1},"position":[100,40]},
               {"id":"out","type":"output","params":{"channels":["joint/left_knee/angle/x","joint/right_knee/angle/x"]}}],
      "edges":[{"from":"knee_bend.out","to":"out.in"}]}"#;
    let file = load(text).unwrap();
    let h = humanoid();
    let plan = compile(&file, &h).unwrap();
    let mut state = plan.new_state();
    let mut t = ControlTargets::rest(h.joints.len());
    plan.evaluate(&mut state, 0.0, &Sensors::default(), &mut t);
    assert_eq!(t.joints[h.joint_index("left_knee").unwrap()].angle[0], 0.1);
    assert_eq!(t.joints[h.joint_index("right_knee").unwrap()].angle[0], 0.1);
    assert_eq!(plan.settings().anim_hz, 60.0);
}
