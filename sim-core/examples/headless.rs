//! The smallest embedding of sim-core in a native program (a game engine's update loop,
//! a Bevy system, a Godot GDExtension): load a graph document, step it in whole animation
//! frames, read the bodies' poses.
//!
//!     cargo run --release --example headless                  # graphs/walk.json, 5 s
//!     cargo run --release --example headless -- my.json 10    # another graph, 10 s

use sim_core::sim::Simulation;

fn main() {
    let mut args = std::env::args();
    args.next(); // the program's own name
    let path = args
        .next()
        .unwrap_or_else(|| concat!(env!("CARGO_MANIFEST_DIR"), "/../graphs/walk.json").into());
    let seconds: f32 = match args.next().map(|s| s.parse()) {
        None => 5.0,
        Some(Ok(s)) if s >= 0.0 => s,
        Some(_) => exit("the second argument must be seconds of simulated time (a number >= 0)"),
    };
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| exit(&format!("{path}: {e}")));
    // Bad documents come back as the core's message, never a panic.
    let mut sim =
        Simulation::from_graph_json(&text).unwrap_or_else(|e| exit(&format!("{path}: {e}")));

    let hz = sim.settings().anim_hz;
    let pelvis = sim.root_index();
    let mut poses = Vec::new(); // 7 floats a body: position xyz, quaternion xyzw
    let frames = (seconds * hz).round() as u64;
    for frame in 1..=frames {
        if let Err(e) = sim.step_frame() {
            exit(&format!("{path}: at {:.2} s: {e}", sim.time()));
        }
        if frame % hz as u64 == 0 || frame == frames {
            sim.poses_into(&mut poses);
            let p = &poses[pelvis * 7..pelvis * 7 + 3];
            println!(
                "t = {:5.2} s  pelvis = ({:+.3}, {:.3}, {:+.3}) m{}",
                sim.time(),
                p[0],
                p[1],
                p[2],
                if sim.fall_time().is_some() {
                    "  (fell)"
                } else {
                    ""
                }
            );
        }
    }
}

fn exit(msg: &str) -> ! {
    eprintln!("error: {msg}");
    std::process::exit(1)
}
