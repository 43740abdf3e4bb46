//! The push test's result as a table for people.

use std::fmt::Write;

use super::PushTestReport;

/// A plain-text table: one row per direction, then what was searched.
pub fn table(r: &PushTestReport) -> String {
    let c = &r.config;
    let mut s = String::new();
    let name = if r.graph.is_empty() {
        "(unnamed)"
    } else {
        &r.graph
    };
    let _ = writeln!(
        s,
        "push test of {name}: {} s pushes at the {}, survived = no fall in the {} s after",
        c.duration, c.body, c.settle
    );
    let cycle = match &r.cycle.from_node {
        Some(n) => format!("cycle {} s (step function \"{n}\")", r.cycle.period_s),
        None => format!("cycle {} s (no stance step function)", r.cycle.period_s),
    };
    let times: Vec<String> = r.push_times_s.iter().map(|t| format!("{t:.3}")).collect();
    let _ = writeln!(s, "{cycle}; push starts (s): {}", times.join(", "));
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "{:<12} {:>7} {:>10} {:>10}  phases that fell",
        "direction", "angle", "limit (N)", "fails (N)"
    );
    for d in &r.directions {
        let limit = if d.reached_max {
            format!(">= {}", d.limit_n)
        } else {
            format!("{}", d.limit_n)
        };
        let fails = d.fails_at_n.map_or("-".to_string(), |f| f.to_string());
        let phases: Vec<String> = d.failed_phases.iter().map(|p| p.to_string()).collect();
        let _ = writeln!(
            s,
            "{:<12} {:>7.1} {:>10} {:>10}  {}",
            d.name,
            d.angle_deg,
            limit,
            fails,
            phases.join(" ")
        );
    }
    let _ = writeln!(s);
    let _ = write!(
        s,
        "weakest direction: {} N; searched in {} N steps up to {} N; {} rollouts",
        r.weakest_n, c.step, c.max_force, r.rollouts
    );
    s
}
