//! Compile: validate a graph file against a character, expand templates, check edges and
//! types, find cycles, resolve channels; then [`super::build`] lays out the [`Plan`].

use std::collections::HashMap;

use super::build::{self, Checked};
use super::catalog::{spec_of, NodeSpec};
use super::channels::{group_name, vector_group, Target};
use super::format::{GraphFile, Settings, FORMAT};
use super::nodes::{self, Configured};
use super::params::Params;
use super::plan::Plan;
use super::template::{self, valid_id, Flat};
use super::types::PortType;
use crate::character::CharacterDef;
use crate::error::{Error, Issue};
use crate::input::num;

/// Check `file` and compile it for `character`. `Error::Invalid` lists every issue found,
/// each naming its node and port or parameter (or its field).
pub fn compile(file: &GraphFile, character: &CharacterDef) -> Result<Plan, Error> {
    let mut issues = Vec::new();
    if file.format != FORMAT {
        issues.push(Issue::new(
            "format",
            format!("expected \"{FORMAT}\", found \"{}\"", file.format),
        ));
    }
    check_settings(&file.settings, &mut issues);
    let world = match crate::world::resolve(file.world.as_ref()) {
        Ok(w) => Some(w),
        Err(Error::Invalid(found)) => {
            issues.extend(found);
            None
        }
        Err(e) => return Err(e),
    };
    // Before expanding: a small file can describe a graph too large to hold.
    super::size::check(file)?;
    let flat = template::expand(file, &mut issues);
    let specs = nodes::specs();
    let checked = check(&flat, &specs, character, &mut issues);
    if !issues.is_empty() {
        return Err(Error::Invalid(issues));
    }
    let mut checked = checked;
    checked.settings = file.settings.clone();
    let mut plan = build::build(checked).map_err(Error::Invalid)?;
    if let Some(w) = world {
        plan.set_world(w);
    }
    if let Some(def) = &file.sequence {
        let (sequence, inputs) = super::sequence::compile(file, def, character, &plan)?;
        plan = plan.with_sequence(sequence, inputs);
    }
    Ok(plan)
}

fn check_settings(s: &Settings, issues: &mut Vec<Issue>) {
    if !(s.anim_hz.is_finite() && (1.0..=1000.0).contains(&s.anim_hz)) {
        issues.push(Issue::new(
            "settings.anim_hz",
            format!(
                "must be between 1 and 1000 frames per second, found {}",
                num(s.anim_hz)
            ),
        ));
        return;
    }
    if !(s.physics_hz.is_finite() && s.physics_hz >= s.anim_hz && s.physics_hz <= 100_000.0) {
        issues.push(Issue::new(
            "settings.physics_hz",
            format!(
                "must be between anim_hz ({}) and 100000 steps per second, found {}",
                s.anim_hz,
                num(s.physics_hz)
            ),
        ));
        return;
    }
    let ratio = s.physics_hz / s.anim_hz;
    if (ratio - ratio.round()).abs() > 1e-3 {
        issues.push(Issue::new(
            "settings.physics_hz",
            format!(
                "must be a whole multiple of anim_hz ({}); {} / {} = {ratio}",
                s.anim_hz, s.physics_hz, s.anim_hz
            ),
        ));
    }
    if !(1..=100).contains(&s.solver_iterations) {
        issues.push(Issue::new(
            "settings.solver_iterations",
            format!("must be between 1 and 100, found {}", s.solver_iterations),
        ));
    }
    if !(s.fall_height.is_finite() && (0.0..=10.0).contains(&s.fall_height)) {
        issues.push(Issue::new(
            "settings.fall_height",
            format!("must be between 0 and 10 m, found {}", s.fall_height),
        ));
    }
}

/// Node ids, params, edges, types, required inputs, cycles and channel conflicts.
fn check<'a>(
    flat: &Flat<'a>,
    specs: &'a [NodeSpec],
    character: &CharacterDef,
    issues: &mut Vec<Issue>,
) -> Checked<'a> {
    let n = flat.nodes.len();
    let mut index: HashMap<&str, usize> = HashMap::with_capacity(n);
    for (i, node) in flat.nodes.iter().enumerate() {
        if !valid_id(&node.def.id) {
            issues.push(Issue::at_node(
                &node.id,
                Some("id"),
                "a node id must be 1 to 100 letters, digits, _ or -",
            ));
        }
        if index.insert(node.id.as_str(), i).is_some() {
            issues.push(Issue::at_node(&node.id, Some("id"), "duplicate node id"));
        }
    }
    // Params.
    let mut spec_index = vec![usize::MAX; n];
    let mut configs: Vec<Option<Configured>> = Vec::with_capacity(n);
    for (i, node) in flat.nodes.iter().enumerate() {
        let Some(s) = spec_of(specs, &node.def.node_type) else {
            issues.push(Issue::at_node(
                &node.id,
                Some("type"),
                format!(
                    "unknown node type \"{}\"; see the catalog",
                    node.def.node_type
                ),
            ));
            configs.push(None);
            continue;
        };
        spec_index[i] = s;
        let mut p = Params::new(&node.id, &node.def.params, &specs[s]);
        let c = nodes::configure(&node.def.node_type, &mut p, character);
        for mut issue in p.issues {
            if let Some(t) = node.template {
                issue.place = format!("{} (template \"{t}\")", issue.place);
            }
            issues.push(issue);
        }
        configs.push(c);
    }
    let input_type = |node: usize, port: usize| -> PortType {
        let t = specs[spec_index[node]].inputs[port].port_type;
        match (t, configs[node].as_ref().and_then(|c| c.input_type)) {
            (PortType::Any, Some(over)) => over,
            (t, _) => t,
        }
    };
    // Edges.
    let mut inputs: Vec<Vec<Vec<(usize, usize)>>> = (0..n)
        .map(|i| {
            vec![
                Vec::new();
                if spec_index[i] == usize::MAX {
                    0
                } else {
                    specs[spec_index[i]].inputs.len()
                }
            ]
        })
        .collect();
    for e in &flat.edges {
        let Some((from_node, from_port)) = endpoint(&e.from, &e.place, "from", &index, issues)
        else {
            continue;
        };
        let Some((to_node, to_port)) = endpoint(&e.to, &e.place, "to", &index, issues) else {
            continue;
        };
        if spec_index[from_node] == usize::MAX || spec_index[to_node] == usize::MAX {
            continue;
        }
        let (fs, ts) = (&specs[spec_index[from_node]], &specs[spec_index[to_node]]);
        let from_id = &flat.nodes[from_node].id;
        let to_id = &flat.nodes[to_node].id;
        let Some(fp) = fs.outputs.iter().position(|p| p.name == from_port) else {
            let names: Vec<&str> = fs.outputs.iter().map(|p| p.name).collect();
            issues.push(Issue::at_node(
                from_id,
                Some(from_port),
                format!(
                    "{}: \"{}\" has no output \"{from_port}\" (outputs: {})",
                    e.place,
                    fs.type_name,
                    list(&names)
                ),
            ));
            continue;
        };
        let Some(tp) = ts.inputs.iter().position(|p| p.name == to_port) else {
            let names: Vec<&str> = ts.inputs.iter().map(|p| p.name).collect();
            issues.push(Issue::at_node(
                to_id,
                Some(to_port),
                format!(
                    "{}: \"{}\" has no input \"{to_port}\" (inputs: {})",
                    e.place,
                    ts.type_name,
                    list(&names)
                ),
            ));
            continue;
        };
        let (from_t, to_t) = (fs.outputs[fp].port_type, input_type(to_node, tp));
        if !to_t.accepts(from_t) {
            issues.push(Issue::at_node(
                to_id,
                Some(to_port),
                format!(
                "type mismatch: {} \"{from_id}.{from_port}\" cannot feed {} input \"{to_port}\"{}",
                from_t.name(), to_t.name(), conversion_hint(from_t, to_t)),
            ));
            continue;
        }
        let slot = &mut inputs[to_node][tp];
        if !ts.inputs[tp].multiple && !slot.is_empty() {
            let (other, op) = slot[0];
            issues.push(Issue::at_node(to_id, Some(to_port), format!(
                "input already connected from \"{}.{}\"; only \"multiple\" inputs take several edges",
                flat.nodes[other].id, specs[spec_index[other]].outputs[op].name)));
            continue;
        }
        slot.push((from_node, fp));
    }
    // Required inputs.
    for i in 0..n {
        if spec_index[i] == usize::MAX {
            continue;
        }
        for (k, port) in specs[spec_index[i]].inputs.iter().enumerate() {
            if port.required && inputs[i][k].is_empty() {
                let id = &flat.nodes[i].id;
                let key = format!("{id}.{}", port.name);
                issues.push(match flat.exposed_inputs.get(&key) {
                    Some((inst, p)) => Issue::at_node(inst, Some(p), format!(
                        "template input \"{p}\" is not connected (node \"{id}\" input \"{}\" needs it)", port.name)),
                    None => Issue::at_node(id, Some(port.name), format!("required {} input \"{}\" is not connected", port.port_type.name(), port.name)),
                });
            }
        }
    }
    let topo = topological_order(flat, &inputs, issues);
    check_channels(flat, &configs, issues);
    nodes::input::check_unique(
        flat.nodes
            .iter()
            .zip(&configs)
            .filter_map(|(f, c)| Some((f.id.as_str(), c.as_ref()?.input.as_ref()?))),
        issues,
    );
    let input_types: Vec<Vec<PortType>> = (0..n)
        .map(|i| {
            if spec_index[i] == usize::MAX {
                Vec::new()
            } else {
                (0..specs[spec_index[i]].inputs.len())
                    .map(|k| input_type(i, k))
                    .collect()
            }
        })
        .collect();
    let warnings = channel_warnings(flat, &configs);
    let exposed = flat
        .exposed_outputs
        .iter()
        .filter_map(|(inst, port, inner)| {
            let (node, p) = inner.rsplit_once('.')?;
            let ni = *index.get(node)?;
            let s = specs.get(spec_index[ni])?;
            let pi = s.outputs.iter().position(|o| o.name == p)?;
            Some((inst.clone(), port.clone(), ni, pi))
        })
        .collect();
    Checked {
        ids: flat.nodes.iter().map(|f| f.id.clone()).collect(),
        specs: spec_index.iter().map(|&s| specs.get(s)).collect(),
        configs,
        inputs,
        input_types,
        topo,
        exposed,
        settings: Settings::default(),
        warnings,
    }
}

fn list(names: &[&str]) -> String {
    if names.is_empty() {
        "none".into()
    } else {
        names.join(", ")
    }
}

fn conversion_hint(from: PortType, to: PortType) -> &'static str {
    match (from, to) {
        (PortType::Scalar, PortType::Bool) => " (use a threshold node to make a boolean)",
        (PortType::Vec3, _) => " (use a split node to take one component)",
        (_, PortType::Vec3) => " (use a compose node to build a vec3)",
        _ => "",
    }
}

/// Parse `node.port` and find the node.
fn endpoint<'s>(
    end: &'s str,
    place: &str,
    side: &str,
    index: &HashMap<&str, usize>,
    issues: &mut Vec<Issue>,
) -> Option<(usize, &'s str)> {
    let Some((node, port)) = end.rsplit_once('.') else {
        issues.push(Issue::new(
            format!("{place}.{side}"),
            format!("\"{end}\" must be written \"node.port\""),
        ));
        return None;
    };
    match index.get(node) {
        Some(&i) => Some((i, port)),
        None => {
            let mut issue = Issue::new(
                format!("{place}.{side}"),
                format!("no node \"{node}\" (in \"{end}\")"),
            );
            issue.node = Some(node.to_string());
            issue.port = Some(port.to_string());
            issues.push(issue);
            None
        }
    }
}

/// Kahn's algorithm; on a cycle, one issue listing the nodes of one cycle.
fn topological_order(
    flat: &Flat,
    inputs: &[Vec<Vec<(usize, usize)>>],
    issues: &mut Vec<Issue>,
) -> Vec<usize> {
    let n = flat.nodes.len();
    let mut consumers: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut pending = vec![0usize; n];
    for (to, ports) in inputs.iter().enumerate() {
        for &(from, _) in ports.iter().flatten() {
            consumers[from].push(to);
            pending[to] += 1;
        }
    }
    let mut ready: std::collections::VecDeque<usize> =
        (0..n).filter(|&i| pending[i] == 0).collect();
    let mut order = Vec::with_capacity(n);
    while let Some(i) = ready.pop_front() {
        order.push(i);
        for &c in &consumers[i] {
            pending[c] -= 1;
            if pending[c] == 0 {
                ready.push_back(c);
            }
        }
    }
    if order.len() < n {
        // Walk upstream inside the remaining nodes until one repeats: that is a cycle.
        let Some(start) = (0..n).find(|&i| pending[i] > 0) else {
            return order;
        };
        let mut path = vec![start];
        let mut cur = start;
        let cycle = loop {
            let Some(&(prev, _)) = inputs[cur].iter().flatten().find(|(f, _)| pending[*f] > 0)
            else {
                break vec![start];
            };
            if let Some(pos) = path.iter().position(|&p| p == prev) {
                let mut c: Vec<usize> = path[pos..].to_vec();
                c.reverse();
                break c;
            }
            path.push(prev);
            cur = prev;
        };
        let names: Vec<&str> = cycle.iter().map(|&i| flat.nodes[i].id.as_str()).collect();
        let mut msg = format!("cycle: {} -> {}", names.join(" -> "), names[0]);
        msg.push_str("; a graph must be acyclic");
        issues.push(Issue::at_node(names[0], None, msg));
    }
    order
}

/// Two outputs (or two channels of one output) may not drive the same component.
fn check_channels(flat: &Flat, configs: &[Option<Configured>], issues: &mut Vec<Issue>) {
    let mut driven: HashMap<Target, (usize, String)> = HashMap::new();
    for (i, c) in configs.iter().enumerate() {
        let Some(c) = c else { continue };
        for ch in &c.channels {
            for (t, _) in &ch.writes {
                if let Some((other, name)) = driven.get(t) {
                    let who = if *other == i {
                        "this node".to_string()
                    } else {
                        format!("node \"{}\"", flat.nodes[*other].id)
                    };
                    issues.push(Issue::at_node(&flat.nodes[i].id, Some("channels"), format!(
                        "channel \"{}\" is already driven by {who} (\"{name}\"); use an add or switch node to combine values", ch.name)));
                    break;
                }
                driven.insert(*t, (i, ch.name.clone()));
            }
        }
    }
}

/// Warnings: valid but likely unintended channel use (a vec3 joint channel on a joint with
/// fewer axes; a position or rotation goal with only some components driven, whose other
/// components then read 0).
fn channel_warnings(flat: &Flat, configs: &[Option<Configured>]) -> Vec<Issue> {
    let mut out = Vec::new();
    let mut groups: Vec<(Target, [bool; 3], usize)> = Vec::new();
    for (i, c) in configs.iter().enumerate() {
        let Some(c) = c else { continue };
        for ch in &c.channels {
            if let Some(w) = &ch.warning {
                out.push(Issue::at_node(
                    &flat.nodes[i].id,
                    Some("channels"),
                    w.clone(),
                ));
            }
            for (t, _) in &ch.writes {
                if let Some((g, axis)) = vector_group(*t) {
                    match groups.iter_mut().find(|e| e.0 == g) {
                        Some(e) => e.1[axis] = true,
                        None => {
                            let mut seen = [false; 3];
                            seen[axis] = true;
                            groups.push((g, seen, i));
                        }
                    }
                }
            }
        }
    }
    for (g, seen, node) in groups {
        if seen.iter().any(|s| !s) {
            let missing: Vec<&str> = ["x", "y", "z"]
                .iter()
                .zip(seen)
                .filter(|(_, s)| !s)
                .map(|(a, _)| *a)
                .collect();
            out.push(Issue::at_node(
                &flat.nodes[node].id,
                Some("channels"),
                format!(
                    "only some components of \"{}\" are driven; {} will be 0",
                    group_name(g),
                    missing.join(", ")
                ),
            ));
        }
    }
    out
}
