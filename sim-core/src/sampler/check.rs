//! Checks of single parts of the sampling section: names, port references, search settings.

use super::format::SearchDef;
use super::problem::PortRef;
use crate::error::Issue;
use crate::graph::{Plan, PortType};

fn issue(place: &str, msg: impl Into<String>) -> Issue {
    Issue::new(place, msg)
}

pub(super) fn valid_name(s: &str) -> bool {
    (1..=64).contains(&s.len()) && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// Check `"node.port"` names an output of type `want` (a bool is read as 0/1 where a
/// scalar is wanted).
pub(super) fn port_ref(
    plan: &Plan,
    place: &str,
    text: &str,
    want: PortType,
    issues: &mut Vec<Issue>,
) -> Option<PortRef> {
    let Some((node, port)) = text.rsplit_once('.') else {
        issues.push(issue(
            place,
            format!("must be \"node.port\", found \"{text}\""),
        ));
        return None;
    };
    let mut bad = |msg: String| {
        issues.push(Issue {
            node: Some(node.to_string()),
            port: Some(port.to_string()),
            ..issue(place, msg)
        });
    };
    match plan.port(node, port) {
        None => bad(format!(
            "no output \"{port}\" of a node \"{node}\" in the graph"
        )),
        Some(w) if !want.accepts(w.port_type) => bad(format!(
            "\"{text}\" is a {} output; a {} is needed",
            w.port_type.name(),
            want.name()
        )),
        Some(_) => {
            return Some(PortRef {
                node: node.into(),
                port: port.into(),
            })
        }
    }
    None
}

pub(super) fn check_search(s: &SearchDef, issues: &mut Vec<Issue>) {
    let mut need = |ok: bool, field: &str, msg: &str| {
        if !ok {
            issues.push(issue(&format!("sampling.search.{field}"), msg));
        }
    };
    need(
        s.tries_per_level >= 1,
        "tries_per_level",
        "must be at least 1",
    );
    need(
        s.start.is_finite() && s.start >= 0.0,
        "start",
        "must be a number >= 0",
    );
    need(
        s.step.is_finite() && s.step >= 0.0,
        "step",
        "must be a number >= 0",
    );
    need(
        s.max.is_finite() && s.max >= s.start && s.max <= 100.0,
        "max",
        "must be between start and 100",
    );
    need((1..=64).contains(&s.k), "k", "must be between 1 and 64");
    need(
        s.rbf_width.is_finite() && s.rbf_width >= 0.0,
        "rbf_width",
        "must be a number >= 0",
    );
    need(
        s.round_one_successes >= 1,
        "round_one_successes",
        "must be at least 1",
    );
    need(
        (1..=4096).contains(&s.batch),
        "batch",
        "must be between 1 and 4096",
    );
}
