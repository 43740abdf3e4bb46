//! The retargeted clip at the animation rate: one track of values per channel, the feet's
//! positions and contacts, the stance state.
//!
//! The root is described relative to a smoothed heading of the mocap's pelvis (a moving
//! average over 1 s), so the character walks along its own +z whatever direction the actor
//! walked in; the pelvis's sway about that heading is dropped (a heading-frame root goal
//! that turns would chase itself in the simulation).

use super::contacts::{foot_contacts, quantile, stance, standing_level, ContactRule};
use super::retarget::{
    ankle_angles, channel_axes, joint_name, toe_pitch, FrameSample, JOINT_COUNT,
};
use crate::math::{angles_from_quat, heading_angle, Quat, Vec3};

/// One channel's values at the clip's rate.
#[derive(Debug, Clone, PartialEq)]
pub struct Track {
    pub channel: String,
    pub values: Vec<f32>,
}

/// A foot's tracks.
#[derive(Debug, Clone, PartialEq)]
pub struct FootTrack {
    /// Effector goal offsets (x lateral, y height above standing, z forward) in the
    /// character frame, from the foot's rest place (see `control::effectors`).
    pub position: [Vec<f32>; 3],
    pub contact: Vec<bool>,
}

/// A retargeted clip.
#[derive(Debug, Clone, PartialEq)]
pub struct Clip {
    /// Samples per second (the graph's animation rate).
    pub rate: f32,
    pub frames: usize,
    /// Joint angle tracks (`joint/<joint>/angle/<axis>`).
    pub joints: Vec<Track>,
    /// Root rotation about x and z relative to the heading (`root/rotation/x`, `/z`).
    pub root_rotation: [Vec<f32>; 2],
    /// Pelvis height above its standing height (`root/position/y`).
    pub root_height: Vec<f32>,
    /// Left, right.
    pub feet: [FootTrack; 2],
    /// true: the left foot is the stance foot.
    pub stance_left: Vec<bool>,
    pub double_support: Vec<bool>,
}

impl Clip {
    /// Seconds from the first sample to the last.
    pub fn duration(&self) -> f32 {
        (self.frames.saturating_sub(1)) as f32 / self.rate
    }
}

/// Rest geometry the clip is measured against (our axes, metres).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RestGeometry {
    /// Pelvis height above the ankles when standing straight.
    pub pelvis_over_ankle: f32,
    /// Each hip's place relative to the pelvis (horizontal): a foot's rest place is under it.
    pub hip_from_pelvis: [Vec3; 2],
}

/// Unwrap an angle track in place (no jump larger than pi between neighbours).
fn unwrap(v: &mut [f32]) {
    use std::f32::consts::TAU;
    for i in 1..v.len() {
        let d = v[i] - v[i - 1];
        v[i] -= (d / TAU).round() * TAU;
    }
}

/// Linear resampling of `v` (spaced `src_dt`) at `n` points spaced `dt`.
fn resample(v: &[f32], src_dt: f32, n: usize, dt: f32) -> Vec<f32> {
    (0..n)
        .map(|k| {
            let x = (k as f32 * dt / src_dt).min((v.len() - 1) as f32);
            let i = (x.floor() as usize).min(v.len().saturating_sub(2));
            let f = x - i as f32;
            match v.get(i + 1) {
                Some(b) => v[i] + (b - v[i]) * f,
                None => v[i],
            }
        })
        .collect()
}

/// Booleans at the new rate: each output frame takes the nearest source frame.
fn resample_bool(v: &[bool], src_dt: f32, n: usize, dt: f32) -> Vec<bool> {
    (0..n)
        .map(|k| v[((k as f32 * dt / src_dt).round() as usize).min(v.len() - 1)])
        .collect()
}

/// Centred moving average over `window` samples (shorter at the ends).
fn smooth(v: &[f32], window: usize) -> Vec<f32> {
    let h = window / 2;
    (0..v.len())
        .map(|i| {
            let (a, b) = (i.saturating_sub(h), (i + h + 1).min(v.len()));
            v[a..b].iter().sum::<f32>() / (b - a) as f32
        })
        .collect()
}

/// Build the clip from per-frame samples `src` spaced `src_dt`, at `rate` samples per second.
pub fn build(src: &[FrameSample], src_dt: f32, rate: f32, rest: &RestGeometry) -> Clip {
    let n_src = src.len();
    let duration = (n_src - 1) as f32 * src_dt;
    let n = (duration * rate + 1e-3).floor() as usize + 1;
    let dt = 1.0 / rate;
    let rs = |v: &[f32]| resample(v, src_dt, n, dt);

    let rule = ContactRule::default();
    let contacts: Vec<Vec<bool>> = (0..2)
        .map(|k| {
            let points: Vec<Vec<Vec3>> = src.iter().map(|s| s.feet[k].clone()).collect();
            foot_contacts(&points, src_dt, &rule)
        })
        .collect();
    // A standing foot is flat: its median pitch while in contact is taken off every frame.
    let mut angles: Vec<[[f32; 3]; JOINT_COUNT]> = src.iter().map(|s| s.angles).collect();
    for (k, contact) in contacts.iter().enumerate() {
        let pitches: Vec<f32> = src
            .iter()
            .zip(contact)
            .filter(|(_, &c)| c)
            .map(|(s, _)| toe_pitch(s.foot_rotations[k]))
            .collect();
        let flat = if pitches.is_empty() {
            0.0
        } else {
            quantile(&pitches, 0.5)
        };
        let ankle = (0..JOINT_COUNT)
            .find(|&j| joint_name(j) == ["left_ankle", "right_ankle"][k])
            .expect("the ankles are retargeted");
        for (a, s) in angles.iter_mut().zip(src) {
            a[ankle] = ankle_angles(s.shins[k], s.foot_rotations[k], flat);
        }
    }
    let mut joints = Vec::new();
    for k in 0..JOINT_COUNT {
        for &axis in channel_axes(k) {
            let mut v: Vec<f32> = angles.iter().map(|a| a[k][axis]).collect();
            unwrap(&mut v);
            joints.push(Track {
                channel: format!("joint/{}/angle/{}", joint_name(k), ["x", "y", "z"][axis]),
                values: rs(&v),
            });
        }
    }

    let mut yaw: Vec<f32> = src
        .iter()
        .map(|s| heading_angle(s.pelvis_rotation))
        .collect();
    unwrap(&mut yaw);
    let yaw = smooth(&yaw, (1.0 / src_dt).round() as usize);
    let heading: Vec<Quat> = yaw.iter().map(|&a| Quat::from_rotation_y(a)).collect();
    let mut rx = Vec::with_capacity(n_src);
    let mut rz = Vec::with_capacity(n_src);
    for (s, h) in src.iter().zip(&heading) {
        let a = angles_from_quat(h.inverse() * s.pelvis_rotation);
        rx.push(a[0]);
        rz.push(a[2]);
    }
    unwrap(&mut rx);
    unwrap(&mut rz);

    let mut feet_out = Vec::new();
    let mut ankle_levels = [0.0f32; 2];
    for k in 0..2 {
        let contact = &contacts[k];
        let ankle_y: Vec<f32> = src.iter().map(|s| s.feet[k][0].y).collect();
        let level = standing_level(&ankle_y);
        ankle_levels[k] = level;
        let mut pos: [Vec<f32>; 3] = [Vec::new(), Vec::new(), Vec::new()];
        for (s, h) in src.iter().zip(&heading) {
            let local = h.inverse() * (s.feet[k][0] - s.pelvis_position);
            let rest_local = rest.hip_from_pelvis[k];
            pos[0].push(local.x - rest_local.x);
            pos[1].push((s.feet[k][0].y - level).max(0.0));
            pos[2].push(local.z - rest_local.z);
        }
        feet_out.push(FootTrack {
            position: [rs(&pos[0]), rs(&pos[1]), rs(&pos[2])],
            contact: resample_bool(contact, src_dt, n, dt),
        });
    }
    let ground = 0.5 * (ankle_levels[0] + ankle_levels[1]);
    let height: Vec<f32> = src
        .iter()
        .map(|s| s.pelvis_position.y - ground - rest.pelvis_over_ankle)
        .collect();
    let right = feet_out.pop().expect("two feet");
    let left = feet_out.pop().expect("two feet");
    let stance_left = stance(&left.contact, &right.contact);
    let double_support = left
        .contact
        .iter()
        .zip(&right.contact)
        .map(|(a, b)| *a && *b)
        .collect();
    Clip {
        rate,
        frames: n,
        joints,
        root_rotation: [rs(&rx), rs(&rz)],
        root_height: rs(&height),
        feet: [left, right],
        stance_left,
        double_support,
    }
}
