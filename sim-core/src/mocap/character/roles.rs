//! `roles`: the caller names the joint that plays a found-by-name role (the feet, the hands,
//! the head), overriding the name heuristics; everything else is still found by structure
//! from those five.

use std::collections::BTreeMap;

use super::super::parse::Bvh;
use super::super::rig::Pinned;
use crate::error::Error;

/// The roles a caller may pin, as `roles` spells them.
pub const ROLES: [&str; 5] = ["left_foot", "right_foot", "left_hand", "right_hand", "head"];

/// The joints `roles` (role -> joint name) pins; an error names an unknown role, a joint the
/// skeleton lacks or has twice, or one joint given two roles.
pub fn pinned(bvh: &Bvh, roles: &BTreeMap<String, String>) -> Result<Pinned, Error> {
    let mut out = Pinned::default();
    let mut taken: Vec<(usize, &str)> = Vec::new();
    for (role, joint) in roles {
        let place = format!("roles.{role}");
        let slot = match role.as_str() {
            "left_foot" => &mut out.feet[0],
            "right_foot" => &mut out.feet[1],
            "left_hand" => &mut out.hands[0],
            "right_hand" => &mut out.hands[1],
            "head" => &mut out.head,
            _ => {
                return Err(Error::invalid(
                    place,
                    format!("no such role; the roles are {}", ROLES.join(", ")),
                ))
            }
        };
        let found: Vec<usize> = (0..bvh.joints.len())
            .filter(|&j| bvh.joints[j].name == *joint)
            .collect();
        let j = match found.as_slice() {
            [j] => *j,
            [] => {
                return Err(Error::invalid(
                    place,
                    format!("the skeleton has no joint named \"{joint}\""),
                ))
            }
            _ => {
                return Err(Error::invalid(
                    place,
                    format!(
                        "{} joints are named \"{joint}\": the role needs one",
                        found.len()
                    ),
                ))
            }
        };
        if let Some((_, other)) = taken.iter().find(|t| t.0 == j) {
            return Err(Error::invalid(
                place,
                format!("joint \"{joint}\" already plays {other}"),
            ));
        }
        taken.push((j, role.as_str()));
        *slot = Some(j);
    }
    Ok(out)
}
