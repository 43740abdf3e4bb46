//! BVH test files written by the tests: one synthetic biped with a known motion, written out
//! with different joint names, units, channel orders, frame rates and up axes.
// Shared by several test crates; each uses only part of it.
#![allow(dead_code)]

/// How to write the biped.
#[derive(Debug, Clone, Copy)]
pub struct Style {
    pub names: Names,
    /// File units per metre (1: metres, 100: centimetres).
    pub units: f32,
    /// Rotation channels in ZXY order instead of XYZ.
    pub zxy: bool,
    pub fps: f32,
    /// Z up (the skeleton turned +90 degrees about x) instead of Y up.
    pub z_up: bool,
}

#[derive(Debug, Clone, Copy)]
pub enum Names {
    Mixamo,
    Underscore,
    Camel,
}

impl Default for Style {
    fn default() -> Self {
        Style {
            names: Names::Mixamo,
            units: 1.0,
            zxy: false,
            fps: 120.0,
            z_up: false,
        }
    }
}

/// Joint angles of the synthetic walk at time t (radians): knee bend, hip flexion (swing
/// forward, positive), elbow bend, per side; a 1.2 s cycle, right half a cycle behind.
pub fn motion(t: f32, side: usize) -> (f32, f32, f32) {
    let ph = t / 1.2 * std::f32::consts::TAU + side as f32 * std::f32::consts::PI;
    let knee = 0.5 + 0.45 * ph.sin();
    let hip = 0.35 * ph.cos();
    let elbow = 0.6 + 0.3 * ph.sin();
    (knee, hip, elbow)
}

fn name(n: Names, side: &str, part: &str) -> String {
    let (l, r) = ("Left", "Right");
    let s = if side == "l" { l } else { r };
    match n {
        Names::Mixamo => format!("mixamorig:{s}{part}"),
        Names::Underscore => {
            let p = match part {
                "UpLeg" => "Thigh",
                "Leg" => "Calf",
                "ForeArm" => "Forearm",
                "Arm" => "UpperArm",
                "Shoulder" => "Clavicle",
                other => other,
            };
            format!("{}_{p}", side.to_uppercase())
        }
        Names::Camel => {
            let p = match part {
                "UpLeg" => "Thigh",
                "Leg" => "Shin",
                "ToeBase" => "Toe",
                other => other,
            };
            format!("{side}{p}")
        }
    }
}

fn spine_name(n: Names, part: &str) -> String {
    match n {
        Names::Mixamo => format!("mixamorig:{part}"),
        _ => part.to_string(),
    }
}

/// The text of the biped's BVH file, `seconds` long.
pub fn biped(style: Style, seconds: f32) -> String {
    let u = style.units;
    // A vector in the file's axes and units.
    let v = |x: f32, y: f32, z: f32| {
        let (x, y, z) = if style.z_up { (x, -z, y) } else { (x, y, z) };
        format!("{:.6} {:.6} {:.6}", x * u, y * u, z * u)
    };
    let rot = if style.zxy {
        "Zrotation Xrotation Yrotation"
    } else {
        "Xrotation Yrotation Zrotation"
    };
    let mut h = String::from("HIERARCHY\n");
    let n = style.names;
    h += &format!(
        "ROOT {}\n{{\n  OFFSET {}\n  CHANNELS 6 Xposition Yposition Zposition {rot}\n",
        spine_name(n, "Hips"),
        v(0.0, 0.0, 0.0)
    );
    let joint = |h: &mut String,
                 depth: usize,
                 name: &str,
                 off: String,
                 end: Option<String>,
                 open_only: bool| {
        let pad = "  ".repeat(depth);
        *h +=
            &format!("{pad}JOINT {name}\n{pad}{{\n{pad}  OFFSET {off}\n{pad}  CHANNELS 3 {rot}\n");
        if let Some(e) = end {
            *h += &format!("{pad}  End Site\n{pad}  {{\n{pad}    OFFSET {e}\n{pad}  }}\n");
        }
        if !open_only {
            *h += &format!("{pad}}}\n");
        }
    };
    let close = |h: &mut String, depth: usize| *h += &format!("{}}}\n", "  ".repeat(depth));
    for (side, sx) in [("l", 1.0f32), ("r", -1.0)] {
        joint(
            &mut h,
            1,
            &name(n, side, "UpLeg"),
            v(0.09 * sx, -0.055, 0.0),
            None,
            true,
        );
        joint(
            &mut h,
            2,
            &name(n, side, "Leg"),
            v(0.0, -0.42, 0.0),
            None,
            true,
        );
        joint(
            &mut h,
            3,
            &name(n, side, "Foot"),
            v(0.0, -0.43, 0.0),
            None,
            true,
        );
        joint(
            &mut h,
            4,
            &name(n, side, "ToeBase"),
            v(0.0, -0.06, 0.13),
            Some(v(0.0, 0.0, 0.05)),
            false,
        );
        close(&mut h, 3);
        close(&mut h, 2);
        close(&mut h, 1);
    }
    let spine = [
        ("Spine", 0.1),
        ("Spine1", 0.15),
        ("Spine2", 0.15),
        ("Neck", 0.15),
    ];
    for (depth, (part, up)) in spine.into_iter().enumerate() {
        joint(
            &mut h,
            depth + 1,
            &spine_name(n, part),
            v(0.0, up, 0.0),
            None,
            true,
        );
    }
    let head_end = Some(v(0.0, 0.2, 0.0));
    joint(
        &mut h,
        5,
        &spine_name(n, "Head"),
        v(0.0, 0.1, 0.0),
        head_end,
        false,
    );
    close(&mut h, 4);
    for (side, sx) in [("l", 1.0f32), ("r", -1.0)] {
        joint(
            &mut h,
            4,
            &name(n, side, "Shoulder"),
            v(0.05 * sx, 0.1, 0.0),
            None,
            true,
        );
        // T-pose arms.
        joint(
            &mut h,
            5,
            &name(n, side, "Arm"),
            v(0.12 * sx, 0.0, 0.0),
            None,
            true,
        );
        joint(
            &mut h,
            6,
            &name(n, side, "ForeArm"),
            v(0.28 * sx, 0.0, 0.0),
            None,
            true,
        );
        joint(
            &mut h,
            7,
            &name(n, side, "Hand"),
            v(0.25 * sx, 0.0, 0.0),
            Some(v(0.08 * sx, 0.0, 0.0)),
            false,
        );
        close(&mut h, 6);
        close(&mut h, 5);
        close(&mut h, 4);
    }
    close(&mut h, 3);
    close(&mut h, 2);
    close(&mut h, 1);
    h += "}\n";
    let frames = (seconds * style.fps).round() as usize + 1;
    h += &format!(
        "MOTION\nFrames: {frames}\nFrame Time: {:.7}\n",
        1.0 / style.fps
    );
    for f in 0..frames {
        let t = f as f32 / style.fps;
        // Hips: forward at 1 m/s, the soles a little above the ground.
        let mut vals = vec![v(0.0, 0.985, t)];
        let r3 = |x: f32, y: f32, z: f32| {
            // Angles about the skeleton's own x, y, z; in a z-up file y and z move.
            let (x, y, z) = if style.z_up { (x, -z, y) } else { (x, y, z) };
            let (x, y, z) = (x.to_degrees(), y.to_degrees(), z.to_degrees());
            if style.zxy {
                format!("{z:.5} {x:.5} {y:.5}")
            } else {
                format!("{x:.5} {y:.5} {z:.5}")
            }
        };
        let zero = r3(0.0, 0.0, 0.0);
        vals.push(zero.clone());
        for side in 0..2 {
            let (knee, hip, _) = motion(t, side);
            // The thigh swings forward with a negative x rotation; the knee bends back.
            vals.extend([
                r3(-hip, 0.0, 0.0),
                r3(knee, 0.0, 0.0),
                zero.clone(),
                zero.clone(),
            ]);
        }
        vals.extend(std::iter::repeat_n(zero.clone(), 5));
        for (side, sx) in [(0usize, 1.0f32), (1, -1.0)] {
            let (_, _, elbow) = motion(t, side);
            // The arm comes down from the T-pose; the forearm swings forward about the
            // upper arm's y axis.
            vals.extend([
                zero.clone(),
                r3(0.0, 0.0, -1.4 * sx),
                r3(0.0, -elbow * sx, 0.0),
                zero.clone(),
            ]);
        }
        h += &vals.join(" ");
        h += "\n";
    }
    h
}
