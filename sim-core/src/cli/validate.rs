//! `mnet validate <graph> --json`: check a graph file against the humanoid.

use serde_json::{json, Value};

use crate::character::CharacterDef;
use crate::error::{Error, Issue};
use crate::graph;

/// Exit code of a valid graph.
pub const VALID: i32 = 0;
/// Exit code of a graph with errors (the report lists them).
pub const INVALID: i32 = 1;
/// Exit code of a file that cannot be read or parsed at all.
pub const UNREADABLE: i32 = 2;

/// Validate the graph file at `path`. Returns the exit code and a JSON report:
/// valid: `{"ok": true, "file", "name", "format", "nodes", "expanded_nodes", "operations",
/// "templates", "channels": [...], "settings", "warnings": [...]}`;
/// invalid: `{"ok": false, "file", "errors": [{"place", "node"?, "port"?, "message"}]}`
/// (exit 1, or exit 2 with one error at place `"file"` when it cannot be read or parsed).
/// Never panics, whatever the bytes.
pub fn validate(path: &str) -> (i32, Value) {
    match super::read::read_bytes(path, graph::limits::MAX_FILE_BYTES) {
        Ok(bytes) => validate_bytes(path, &bytes),
        Err((_, e)) => unreadable(path, e["error"].as_str().unwrap_or_default().to_string()),
    }
}

/// [`validate`] on bytes already read (`path` only labels the report).
pub fn validate_bytes(path: &str, bytes: &[u8]) -> (i32, Value) {
    let Ok(text) = std::str::from_utf8(bytes) else {
        return unreadable(path, "the file is not UTF-8 text".to_string());
    };
    let file = match graph::load(text) {
        Ok(f) => f,
        Err(Error::TooLarge(issue)) => return (UNREADABLE, failed(path, "too_large", &[issue])),
        Err(e) => return unreadable(path, e.to_string()),
    };
    let character = CharacterDef::humanoid();
    let sampling = match file
        .sampling
        .as_ref()
        .map(|_| crate::sampler::Problem::new(&file))
    {
        None => Ok(Value::Null),
        Some(Ok(p)) => Ok(json!({
            "dims": p.dims.iter().map(|d| d.name.clone()).collect::<Vec<_>>(),
            "descriptors": p.descriptors.iter().map(|d| d.name.clone()).collect::<Vec<_>>(),
            "objectives": p.objectives.iter().map(|o| o.name.clone()).collect::<Vec<_>>(),
        })),
        Some(Err(e)) => Err(e),
    };
    match graph::compile(&file, &character).and_then(|plan| sampling.map(|s| (plan, s))) {
        Ok((plan, sampling)) => {
            let report = json!({
                "ok": true,
                "file": path,
                "name": file.name,
                "format": file.format,
                "nodes": file.nodes.len(),
                "templates": file.templates.len(),
                "expanded_nodes": plan.node_count(),
                "operations": plan.op_count(),
                "edges": file.edges.len(),
                "channels": plan.channels(),
                "settings": {
                    "physics_hz": file.settings.physics_hz,
                    "anim_hz": file.settings.anim_hz,
                    "solver_iterations": file.settings.solver_iterations,
                },
                "warnings": plan.warnings().iter().map(issue_json).collect::<Vec<_>>(),
                "sampling": sampling,
            });
            (VALID, report)
        }
        Err(Error::Invalid(issues)) => (INVALID, failed(path, "invalid", &issues)),
        Err(Error::TooLarge(issue)) => (INVALID, failed(path, "too_large", &[issue])),
        Err(e) => (
            INVALID,
            failed(path, e.kind(), &[Issue::new("graph", e.to_string())]),
        ),
    }
}

/// A failed report: every issue, and `"error"` (all of them in one line) as every failing
/// command prints it.
fn failed(path: &str, kind: &str, issues: &[Issue]) -> Value {
    let line: Vec<String> = issues.iter().map(Issue::to_string).collect();
    json!({"ok": false, "file": path, "error": line.join("; "), "kind": kind,
        "errors": issues.iter().map(issue_json).collect::<Vec<_>>()})
}

fn unreadable(path: &str, message: String) -> (i32, Value) {
    (UNREADABLE, failed(path, "parse", &[Issue::new("file", message)]))
}

fn issue_json(i: &Issue) -> Value {
    let mut v = json!({"place": i.place, "message": i.message});
    if let Some(n) = &i.node {
        v["node"] = json!(n);
    }
    if let Some(p) = &i.port {
        v["port"] = json!(p);
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exit_codes() {
        let ok = br#"{"format":"mnet-graph/1","nodes":[{"id":"k","type":"constant"},
            {"id":"o","type":"output","params":{"channels":["stiffness"]}}],"edges":[{"from":"k.out","to":"o.in"}]}"#;
        let (code, report) = validate_bytes("ok.json", ok);
        assert_eq!(code, 0, "{report}");
        assert_eq!(report["channels"][0], "stiffness");
        let (code, report) = validate_bytes(
            "bad.json",
            br#"{"format":"mnet-graph/1","nodes":[{"id":"g","type":"gain"}]}"#,
        );
        assert_eq!(code, 1);
        assert_eq!(report["errors"][0]["node"], "g");
        assert_eq!(report["errors"][0]["port"], "in");
        assert_eq!(validate_bytes("x", b"\xff\xfe").0, 2);
        assert_eq!(validate_bytes("x", b"{").0, 2);
        assert_eq!(validate("/nonexistent/graph.json").0, 2);
    }
}
