//! When a character counts as fallen (the pelvis below 0.5 m, or the graph's
//! `settings.fall_height`, or a non-foot body on the ground, as in SIMBICON-style push tests).

use crate::physics::Sensors;

/// A fall: the pelvis below `min_root_height`, or any non-foot body touching the ground.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FallRule {
    pub min_root_height: f32,
}

impl Default for FallRule {
    fn default() -> Self {
        Self {
            min_root_height: crate::graph::DEFAULT_FALL_HEIGHT,
        }
    }
}

impl FallRule {
    pub fn fell(&self, s: &Sensors) -> bool {
        s.root_height < self.min_root_height || s.bad_contact
    }
}
