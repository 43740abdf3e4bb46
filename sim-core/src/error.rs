//! Errors of the core. Every user-facing error names its place (node id, field, body, joint, line).

use serde::Serialize;
use std::fmt;

/// One problem, with the place it was found.
#[derive(Debug, Clone, PartialEq, Serialize, ts_rs::TS)]
pub struct Issue {
    /// Where, in words: e.g. `joint "left_knee"`, `node "n3" port "in"`, `settings.physics_hz`.
    pub place: String,
    pub message: String,
    /// The graph node at fault, when there is one (the editor puts its badge there).
    #[serde(skip_serializing_if = "Option::is_none")]
    #[ts(optional)]
    pub node: Option<String>,
    /// The port or parameter of that node, when there is one.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[ts(optional)]
    pub port: Option<String>,
}

impl Issue {
    pub fn new(place: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            place: place.into(),
            message: message.into(),
            node: None,
            port: None,
        }
    }

    /// An issue at a graph node (and optionally one of its ports or parameters).
    pub fn at_node(node: &str, port: Option<&str>, message: impl Into<String>) -> Self {
        let place = match port {
            Some(p) => format!("node \"{node}\" port \"{p}\""),
            None => format!("node \"{node}\""),
        };
        Self {
            place,
            message: message.into(),
            node: Some(node.to_string()),
            port: port.map(str::to_string),
        }
    }
}

impl fmt::Display for Issue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.place, self.message)
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// The bytes could not be read as the expected file at all.
    Parse(String),
    /// The file was read but its content is wrong; each issue names its place.
    Invalid(Vec<Issue>),
    /// The simulation blew up (NaN or runaway velocity); it is stopped, not propagated.
    BlowUp(String),
    /// The input is larger than a documented limit (file size, expanded nodes or edges,
    /// frames, samples); the issue names the place and the limit. Checked before the
    /// memory is allocated.
    TooLarge(Issue),
}

impl Error {
    pub fn parse(msg: impl Into<String>) -> Self {
        Error::Parse(msg.into())
    }
    pub fn invalid(place: impl Into<String>, msg: impl Into<String>) -> Self {
        Error::Invalid(vec![Issue::new(place, msg)])
    }
    pub fn too_large(place: impl Into<String>, msg: impl Into<String>) -> Self {
        Error::TooLarge(Issue::new(place, msg))
    }

    /// The kind, for machines (`--json` prints it as `"kind"`).
    pub fn kind(&self) -> &'static str {
        match self {
            Error::Parse(_) => "parse",
            Error::Invalid(_) => "invalid",
            Error::BlowUp(_) => "blow_up",
            Error::TooLarge(_) => "too_large",
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Parse(m) => write!(f, "{m}"),
            Error::BlowUp(m) => write!(f, "simulation blew up: {m}"),
            Error::TooLarge(issue) => write!(f, "{issue}"),
            Error::Invalid(issues) => {
                let lines: Vec<String> = issues.iter().map(|i| i.to_string()).collect();
                write!(f, "{}", lines.join("; "))
            }
        }
    }
}

impl std::error::Error for Error {}
