//! Which node types have control points the sampler can move, and which fields.

/// The sampled fields each node type has; `true`: the fields belong to a point.
pub(crate) fn fields_of(node_type: &str) -> Option<(&'static [&'static str], bool)> {
    Some(match node_type {
        "constant" => (&["value"], false),
        "constant_vec3" => (&["x", "y", "z"], false),
        "spline" => (&["t", "v", "in", "out"], true),
        "step" => (&["t"], true),
        "samples" => (&["v"], true),
        _ => return None,
    })
}

/// The node types that have control points to sample, for the catalog and messages.
pub const EXPOSABLE: [&str; 5] = ["constant", "constant_vec3", "spline", "step", "samples"];

/// What the catalog says about one exposable node type.
#[derive(Debug, Clone, serde::Serialize, ts_rs::TS)]
pub struct ExposableSpec {
    #[serde(rename = "type")]
    pub type_name: &'static str,
    /// Fields an exposed point of this type may bound.
    pub fields: &'static [&'static str],
    /// An exposed point names the index of a point (`point`).
    pub points: bool,
}

/// Every exposable node type with its fields.
pub fn exposable() -> Vec<ExposableSpec> {
    EXPOSABLE
        .iter()
        .filter_map(|t| {
            fields_of(t).map(|(fields, points)| ExposableSpec {
                type_name: t,
                fields,
                points,
            })
        })
        .collect()
}
