//! graphs/walk-steer.json: the walk steered by its `speed` and `turn_rate` inputs. A 10 s
//! run with a quarter turn from 5 s (0.55 rad/s for pi/2 / 0.55 s), and the speed input
//! changing how fast it walks.

use sim_core::sim::{InputKey, Simulation};

const STEER: &str = include_str!("../../../graphs/walk-steer.json");

/// The pelvis heading (rad, left +, 0 faces +z).
fn heading(sim: &Simulation) -> f32 {
    let mut p = Vec::new();
    sim.poses_into(&mut p);
    let i = sim.root_index() * 7;
    let (x, y, z, w) = (p[i + 3], p[i + 4], p[i + 5], p[i + 6]);
    libm::atan2f(2.0 * (x * z + w * y), 1.0 - 2.0 * (x * x + y * y))
}

fn run_to(sim: &mut Simulation, seconds: f32) {
    while sim.time() < seconds - 1e-4 {
        sim.step_frame().unwrap();
    }
}

#[test]
fn it_turns_a_quarter_within_3_s_without_falling() {
    let mut sim = Simulation::from_graph_json(STEER).unwrap();
    let names: Vec<String> = sim.inputs().into_iter().map(|i| i.def.name).collect();
    assert_eq!(names, ["speed", "turn_rate"]);
    let rate = 0.55f32;
    let hold = std::f64::consts::FRAC_PI_2 / rate as f64;
    sim.schedule_inputs(&[
        InputKey {
            t: 5.0,
            name: "turn_rate".into(),
            value: rate,
        },
        InputKey {
            t: 5.0 + hold,
            name: "turn_rate".into(),
            value: 0.0,
        },
    ])
    .unwrap();
    run_to(&mut sim, 5.0);
    let h0 = heading(&sim);
    assert!(h0.abs() < 0.2, "straight before the turn: {h0} rad");
    run_to(&mut sim, 8.0);
    let turned = (heading(&sim) - h0).to_degrees();
    assert!(
        (80.0..=100.0).contains(&turned),
        "turned {turned} degrees in 3 s"
    );
    run_to(&mut sim, 10.0);
    assert!(sim.fall_time().is_none(), "fell at {:?}", sim.fall_time());
}

#[test]
fn the_speed_input_sets_how_fast_it_walks() {
    let mut distance = Vec::new();
    for speed in [0.5f32, 1.0] {
        let mut sim = Simulation::from_graph_json(STEER).unwrap();
        sim.set_input("speed", speed).unwrap();
        run_to(&mut sim, 4.0);
        let a = sim.sensors().com;
        run_to(&mut sim, 8.0);
        let b = sim.sensors().com;
        assert!(sim.fall_time().is_none());
        distance.push(((b[0] - a[0]).powi(2) + (b[2] - a[2]).powi(2)).sqrt() / 4.0);
    }
    // 4-8 s means; the 5-20 s means are in docs/physics.md.
    assert!(
        (distance[0] - 0.5).abs() < 0.1,
        "at 0.5 m/s it walks {} m/s",
        distance[0]
    );
    assert!(
        (distance[1] - 1.0).abs() < 0.1,
        "at 1.0 m/s it walks {} m/s",
        distance[1]
    );
}

#[test]
fn it_walks_a_figure_of_eight_and_comes_back_to_where_it_began() {
    // A full circle turning left from 5 s, then a full one turning right: past half a turn
    // the desired heading wraps round, and the walker must keep turning the short way.
    let mut sim = Simulation::from_graph_json(STEER).unwrap();
    let rate = 0.55f32;
    let circle = std::f64::consts::TAU / rate as f64;
    let key = |t: f64, value: f32| InputKey {
        t,
        name: "turn_rate".into(),
        value,
    };
    sim.schedule_inputs(&[
        key(5.0, rate),
        key(5.0 + circle, -rate),
        key(5.0 + 2.0 * circle, 0.0),
    ])
    .unwrap();
    run_to(&mut sim, 5.0);
    let start = sim.sensors().com;
    // halfway round the first circle it walks back the way it came
    run_to(&mut sim, 5.0 + 0.5 * circle as f32);
    let half = (heading(&sim).abs()).to_degrees();
    assert!(half > 150.0, "half a circle: heading {half} degrees");
    run_to(&mut sim, 5.0 + 2.0 * circle as f32);
    assert!(sim.fall_time().is_none(), "fell at {:?}", sim.fall_time());
    let end = sim.sensors().com;
    let gap = ((end[0] - start[0]).powi(2) + (end[2] - start[2]).powi(2)).sqrt();
    assert!(gap < 1.0, "the eight ends {gap} m from where it began");
}
