//! External pushes: a force on a named body for a duration.

use serde::{Deserialize, Serialize};

use crate::error::Error;

/// A force (newtons, world frame) applied at a body's centre of mass from `at` seconds of sim
/// time for `duration` seconds.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Push {
    pub body: String,
    pub at: f32,
    pub force: [f32; 3],
    pub duration: f32,
}

impl Push {
    /// Parse the CLI form `body=torso,at=2.0,force=X,Y,Z,duration=0.2`.
    pub fn parse(spec: &str) -> Result<Self, Error> {
        let mut body = None;
        let mut at = None;
        let mut force = None;
        let mut duration = None;
        let place = format!("--push {spec}");
        // Split on commas, but the three numbers after `force=` belong together.
        let parts: Vec<&str> = spec.split(',').collect();
        let mut i = 0;
        while i < parts.len() {
            let (key, value) = parts[i].split_once('=').ok_or_else(|| {
                Error::invalid(
                    &place,
                    format!("expected key=value, found \"{}\"", parts[i]),
                )
            })?;
            let num = |s: &str, what: &str| -> Result<f32, Error> {
                s.trim()
                    .parse::<f32>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| {
                        Error::invalid(
                            &place,
                            format!("{what} must be a finite number, found \"{s}\""),
                        )
                    })
            };
            match key.trim() {
                "body" => body = Some(value.trim().to_string()),
                "at" => at = Some(num(value, "at")?),
                "duration" => duration = Some(num(value, "duration")?),
                "force" => {
                    if i + 2 >= parts.len() {
                        return Err(Error::invalid(
                            &place,
                            "force needs three numbers: force=X,Y,Z",
                        ));
                    }
                    force = Some([
                        num(value, "force x")?,
                        num(parts[i + 1], "force y")?,
                        num(parts[i + 2], "force z")?,
                    ]);
                    i += 2;
                }
                other => {
                    return Err(Error::invalid(
                        &place,
                        format!("unknown key \"{other}\" (expected body, at, force, duration)"),
                    ))
                }
            }
            i += 1;
        }
        let push = Push {
            body: body.unwrap_or_else(|| "torso".to_string()),
            at: at.unwrap_or(0.0),
            force: force.ok_or_else(|| Error::invalid(&place, "force=X,Y,Z is required"))?,
            duration: duration.unwrap_or(0.2),
        };
        if push.duration < 0.0 || push.at < 0.0 {
            return Err(Error::invalid(
                &place,
                "at and duration must not be negative",
            ));
        }
        Ok(push)
    }

    /// Whether the push acts at sim time `t` (start inclusive, end exclusive).
    pub fn active_at(&self, t: f32) -> bool {
        t >= self.at && t < self.at + self.duration
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_the_cli_form() {
        let p = Push::parse("body=torso,at=2.0,force=100,0,-50,duration=0.2").unwrap();
        assert_eq!(
            p,
            Push {
                body: "torso".into(),
                at: 2.0,
                force: [100.0, 0.0, -50.0],
                duration: 0.2
            }
        );
        assert!(p.active_at(2.0) && p.active_at(2.19) && !p.active_at(2.2));
    }

    #[test]
    fn rejects_bad_specs_with_the_reason() {
        for bad in [
            "body=torso",
            "force=1,2",
            "force=1,x,3",
            "wat=1,force=1,2,3",
            "force=1,2,3,at=-1",
        ] {
            let e = Push::parse(bad).unwrap_err().to_string();
            assert!(e.contains("--push"), "{bad}: {e}");
        }
    }
}
