//! What a run did, watched frame by frame: flight (nothing on the ground), how far the feet
//! travelled and how high the COM rose, bad contacts, and whether the character ends
//! statically balanced (COM over the support polygon of the feet on the ground, slow); and
//! the steps: at each touchdown with the other foot down, how far apart the feet are across
//! and along the heading.

use rapier3d::prelude::Vector;
use serde::Serialize;

use super::support::{convex_hull, inside_margin};
use super::Simulation;
use crate::control::heading::HeadingFrame;

/// Slowest COM that counts as static (m/s), from the jump's objective.
pub const STATIC_SPEED: f32 = 0.05;
/// How long a foot's contact must stay changed before the foot counts as lifted or put
/// down (s): contact flickers while a foot rolls or scuffs, and a walking swing or stance
/// lasts several tenths.
pub const CONTACT_DEBOUNCE_S: f32 = 0.05;

/// The summary `mnet run --json` adds to its report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MotionSummary {
    /// The longest stretch with nothing on the ground (s).
    pub flight_time_s: f32,
    /// When that stretch began and ended (the landing), if there was one.
    pub takeoff_time_s: Option<f32>,
    pub landing_time_s: Option<f32>,
    /// Displacement of the feet midpoint along the starting heading, start to end (m).
    pub jump_distance_m: f32,
    /// Highest rise of the COM above its start (m).
    pub jump_height_m: f32,
    /// The first frame a body other than a foot touched the ground.
    pub bad_contact_time_s: Option<f32>,
    /// Statically balanced in the last frame: a foot down, no bad contact, the COM's floor
    /// point inside the support polygon and its speed below [`STATIC_SPEED`].
    pub balanced_at_end: bool,
    /// Start of the balanced stretch that lasts to the end.
    pub balanced_since_s: Option<f32>,
    /// COM speed in the last frame (m/s).
    pub com_speed_end: f32,
    /// How far the COM's floor point is inside the support polygon in the last frame (m;
    /// negative: outside).
    pub support_margin_end_m: f32,
    /// Touchdowns of one foot with the other down, contact debounced by
    /// [`CONTACT_DEBOUNCE_S`] both ways (a shuffle that never lifts a foot takes none).
    pub steps: u32,
    /// Mean distance between the feet's centres across the heading at those touchdowns (m).
    pub step_width_m: Option<f32>,
    /// Mean distance between them along the heading at those touchdowns (m).
    pub step_length_m: Option<f32>,
}

/// Watches a run. Call [`MotionTracker::observe`] after every frame.
#[derive(Debug, Clone)]
pub struct MotionTracker {
    forward: Vector,
    feet_start: Vector,
    com_y_start: f32,
    flight_start: Option<f32>,
    best_flight: (f32, Option<f32>, Option<f32>),
    height: f32,
    bad_contact: Option<f32>,
    balanced_since: Option<f32>,
    last: Option<(bool, f32, f32)>,
    /// Per foot: down (debounced), and since when the raw contact has said otherwise.
    feet: Vec<(bool, Option<f32>)>,
    steps: u32,
    width_sum: f64,
    length_sum: f64,
}

impl MotionTracker {
    /// Start watching `sim` as it is now.
    pub fn new(sim: &Simulation) -> Self {
        let root = sim.world().body(sim.root_index());
        let frame = HeadingFrame::from_root(*root.rotation(), root.translation());
        Self {
            forward: frame.to_world(Vector::Z),
            feet_start: feet_midpoint(sim),
            com_y_start: sim.sensors().com[1],
            flight_start: None,
            best_flight: (0.0, None, None),
            height: 0.0,
            bad_contact: None,
            balanced_since: None,
            last: None,
            // on the ground at the start (the reset's sensors may not feel it yet)
            feet: vec![(true, None); sim.sensors().feet.len()],
            steps: 0,
            width_sum: 0.0,
            length_sum: 0.0,
        }
    }

    /// Take in the frame just simulated.
    pub fn observe(&mut self, sim: &Simulation) {
        let s = sim.sensors();
        let t = sim.time();
        // In the air: nothing touches the ground (lying on it is not flying).
        let airborne = !s.feet.iter().any(|f| f.in_contact) && !s.bad_contact;
        match (airborne, self.flight_start) {
            (true, None) => self.flight_start = Some(t),
            (false, Some(t0)) => {
                self.end_flight(t0, t);
                self.flight_start = None;
            }
            _ => {}
        }
        self.height = self.height.max(s.com[1] - self.com_y_start);
        if s.bad_contact && self.bad_contact.is_none() {
            self.bad_contact = Some(t);
        }
        let v = s.com_velocity;
        let speed = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        let margin = support_margin(sim);
        let balanced = !airborne && !s.bad_contact && margin > 0.0 && speed < STATIC_SPEED;
        if !balanced {
            self.balanced_since = None;
        } else if self.balanced_since.is_none() {
            self.balanced_since = Some(t);
        }
        self.last = Some((balanced, speed, margin));
        self.observe_steps(sim, t);
    }

    fn observe_steps(&mut self, sim: &Simulation, t: f32) {
        let s = sim.sensors();
        for k in 0..self.feet.len().min(s.feet.len()) {
            let raw = s.feet[k].in_contact;
            let down = self.feet[k].0;
            if raw == down {
                self.feet[k].1 = None;
                continue;
            }
            let t0 = *self.feet[k].1.get_or_insert(t);
            if t - t0 + 1e-6 < CONTACT_DEBOUNCE_S {
                continue;
            }
            self.feet[k] = (raw, None);
            let other = self.feet.iter().enumerate().any(|(j, f)| j != k && f.0);
            if raw && other {
                if let Some((w, l)) = feet_apart(sim) {
                    self.steps += 1;
                    self.width_sum += w as f64;
                    self.length_sum += l as f64;
                }
            }
        }
    }

    fn end_flight(&mut self, t0: f32, t1: f32) {
        if t1 - t0 > self.best_flight.0 {
            self.best_flight = (t1 - t0, Some(t0), Some(t1));
        }
    }

    /// The summary up to the last observed frame.
    pub fn finish(&self, sim: &Simulation) -> MotionSummary {
        let mut flight = self.best_flight;
        if let Some(t0) = self.flight_start {
            // Still in the air at the end: a flight without a landing.
            if sim.time() - t0 > flight.0 {
                flight = (sim.time() - t0, Some(t0), None);
            }
        }
        let (balanced, speed, margin) = self.last.unwrap_or((false, 0.0, support_margin(sim)));
        MotionSummary {
            flight_time_s: flight.0,
            takeoff_time_s: flight.1,
            landing_time_s: flight.2,
            jump_distance_m: (feet_midpoint(sim) - self.feet_start).dot(self.forward),
            jump_height_m: self.height,
            bad_contact_time_s: self.bad_contact,
            balanced_at_end: balanced,
            balanced_since_s: self.balanced_since,
            com_speed_end: speed,
            support_margin_end_m: margin,
            steps: self.steps,
            step_width_m: (self.steps > 0).then(|| (self.width_sum / self.steps as f64) as f32),
            step_length_m: (self.steps > 0).then(|| (self.length_sum / self.steps as f64) as f32),
        }
    }
}

/// How far apart the first two feet are across and along the pelvis's heading (m).
fn feet_apart(sim: &Simulation) -> Option<(f32, f32)> {
    let def = sim.character();
    let mut feet = def.feet.iter().filter_map(|f| def.body_index(f));
    let (a, b) = (feet.next()?, feet.next()?);
    let root = sim.world().body(sim.root_index());
    let frame = HeadingFrame::from_root(*root.rotation(), root.translation());
    let d = sim.world().body(a).translation() - sim.world().body(b).translation();
    Some((
        d.dot(frame.to_world(Vector::X)).abs(),
        d.dot(frame.to_world(Vector::Z)).abs(),
    ))
}

/// Midpoint of the feet bodies on the floor (world).
fn feet_midpoint(sim: &Simulation) -> Vector {
    let def = sim.character();
    let feet: Vec<usize> = def.feet.iter().filter_map(|f| def.body_index(f)).collect();
    let mut p = Vector::ZERO;
    for &f in &feet {
        p += sim.world().body(f).translation();
    }
    p /= feet.len().max(1) as f32;
    p.y = 0.0;
    p
}

/// How far the COM's floor point is inside the hull of the soles of the feet on the ground.
fn support_margin(sim: &Simulation) -> f32 {
    let def = sim.character();
    let s = sim.sensors();
    let mut corners = Vec::new();
    for (k, name) in def.feet.iter().enumerate() {
        let (Some(b), Some(c)) = (def.body_index(name), s.feet.get(k)) else {
            continue;
        };
        if !c.in_contact {
            continue;
        }
        let h = def.bodies[b].size.map(|x| x * 0.5);
        let pose = sim.world().body(b).position();
        for (sx, sz) in [(-1.0, -1.0), (-1.0, 1.0), (1.0, 1.0), (1.0, -1.0)] {
            let p = pose.transform_point(Vector::new(sx * h[0], -h[1], sz * h[2]));
            corners.push([p.x, p.z]);
        }
    }
    inside_margin(&convex_hull(&corners), [s.com[0], s.com[2]])
}
