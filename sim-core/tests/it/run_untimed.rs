//! The browser's run report (`simulate_untimed`, no clock in wasm) is the CLI's run of the
//! same graph less its wall-clock figures; a run length out of range is refused by name.

use sim_core::sim::{simulate, simulate_untimed, Simulation};

const STAND: &str = include_str!("../../../graphs/stand.json");

#[test]
fn untimed_run_is_the_timed_run_without_the_clock() {
    let mut a = Simulation::from_graph_json(STAND).unwrap();
    let mut b = Simulation::from_graph_json(STAND).unwrap();
    let timed = simulate(&mut a, 2.0, &[]).unwrap();
    let untimed = simulate_untimed(&mut b, 2.0, &[]).unwrap();
    assert!(timed.wall_seconds.is_some() && untimed.wall_seconds.is_none());
    assert!(untimed.steps_per_second.is_none());
    assert_eq!(timed.com_end, untimed.com_end);
    assert_eq!(timed.distance_m, untimed.distance_m);
    assert_eq!(timed.frames, untimed.frames);
    let json = serde_json::to_value(&untimed).unwrap();
    assert!(json.get("wall_seconds").is_none() && json["fell"] == false);
}

#[test]
fn run_length_out_of_range_is_refused_by_name() {
    for bad in [f32::NAN, f32::INFINITY, -1.0, 3601.0] {
        let mut sim = Simulation::from_graph_json(STAND).unwrap();
        let err = simulate_untimed(&mut sim, bad, &[])
            .unwrap_err()
            .to_string();
        assert!(err.contains("seconds"), "{bad}: {err}");
    }
}
