//! Lay out a checked graph as a [`Plan`]: instances per time context, value slots, kernels
//! and their evaluation order.
//!
//! A modulation time-scales its high and low inputs. Each input whose value depends on time
//! gets its own *context*: the time-dependent nodes upstream of it are instantiated again
//! in that context, where trajectories read the context's phase instead of controller time.
//! Time-free nodes (constants, feedback) are shared. Everything is resolved to slot indices
//! here, so evaluation is a flat loop over kernels.

use std::collections::{HashMap, VecDeque};

use super::catalog::NodeSpec;
use super::format::Settings;
use super::nodes::input::InputDef;
use super::nodes::timing::{MODULATION, MOD_HIGH, MOD_LOW, MOD_STEP};
use super::nodes::{Configured, Io, Kernel};
use super::plan::{InstanceInfo, Plan, WatchedPort};
use super::types::{PortType, Slot};
use crate::error::Issue;

/// Most node instances after giving modulation inputs their contexts.
pub(crate) const MAX_INSTANCES: usize = 50_000;

/// A graph that passed every check.
pub(crate) struct Checked<'a> {
    pub ids: Vec<String>,
    pub specs: Vec<Option<&'a NodeSpec>>,
    pub configs: Vec<Option<Configured>>,
    /// Per node, per input port: sources `(node, output port)`.
    pub inputs: Vec<Vec<Vec<(usize, usize)>>>,
    /// Per node, per input port: the resolved type.
    pub input_types: Vec<Vec<PortType>>,
    pub topo: Vec<usize>,
    /// Template instance outputs: (instance id, port, inner node, inner port).
    pub exposed: Vec<(String, String, usize, usize)>,
    pub settings: Settings,
    pub warnings: Vec<Issue>,
}

struct Context {
    /// `""` for controller time, else `@<mod id>.<side>` appended to the parent's key.
    key: String,
    /// Instance of the modulation that drives it.
    owner: usize,
    /// First of its three slots `[start, length, phase]`.
    slot: Slot,
}

struct Instance {
    node: usize,
    ctx: usize,
    /// Modulations: context per side (high, low).
    contexts: [Option<usize>; 2],
    natural: [f32; 2],
    outputs: Vec<Slot>,
    first_slot: Slot,
    value_len: usize,
    mem: Slot,
}

fn internal(msg: impl Into<String>) -> Vec<Issue> {
    vec![Issue::new(
        "graph",
        format!("internal compiler error: {}", msg.into()),
    )]
}

/// Build the plan.
pub(crate) fn build(c: Checked) -> Result<Plan, Vec<Issue>> {
    let n = c.ids.len();
    let spec = |i: usize| c.specs[i].ok_or_else(|| internal("node without spec"));
    let is_mod = |i: usize| c.specs[i].is_some_and(|s| s.type_name == MODULATION);
    // Time dependence, in topological order.
    let mut time_dep = vec![false; n];
    for &i in &c.topo {
        time_dep[i] =
            spec(i)?.time_dependent || c.inputs[i].iter().flatten().any(|&(s, _)| time_dep[s]);
    }
    // Which nodes need an instance in controller time.
    let mut consumers: Vec<Vec<(usize, usize)>> = vec![Vec::new(); n];
    for (to, ports) in c.inputs.iter().enumerate() {
        for (k, srcs) in ports.iter().enumerate() {
            for &(from, _) in srcs {
                consumers[from].push((to, k));
            }
        }
    }
    let mut needed_root = vec![false; n];
    for &i in c.topo.iter().rev() {
        needed_root[i] = !time_dep[i]
            || consumers[i].is_empty()
            || consumers[i]
                .iter()
                .any(|&(m, k)| needed_root[m] && !(is_mod(m) && (k == MOD_HIGH || k == MOD_LOW)));
    }
    // Instances and contexts.
    let mut contexts = vec![Context {
        key: String::new(),
        owner: usize::MAX,
        slot: 0,
    }];
    let mut instances: Vec<Instance> = Vec::new();
    let mut lookup: HashMap<(usize, usize), usize> = HashMap::new();
    let mut create = |node: usize,
                      ctx: usize,
                      instances: &mut Vec<Instance>|
     -> Result<usize, Vec<Issue>> {
        if instances.len() >= MAX_INSTANCES {
            return Err(vec![Issue::new("graph", format!(
                "modulation contexts expand the graph past {MAX_INSTANCES} node instances; share fewer trajectories between nested modulations"))]);
        }
        let id = instances.len();
        instances.push(Instance {
            node,
            ctx,
            contexts: [None; 2],
            natural: [1.0; 2],
            outputs: Vec::new(),
            first_slot: 0,
            value_len: 0,
            mem: 0,
        });
        lookup.insert((node, ctx), id);
        Ok(id)
    };
    for &i in &c.topo {
        if needed_root[i] {
            create(i, 0, &mut instances)?;
        }
    }
    let mut work: VecDeque<usize> = (0..instances.len())
        .filter(|&k| is_mod(instances[k].node))
        .collect();
    while let Some(mi) = work.pop_front() {
        let (m, parent) = (instances[mi].node, instances[mi].ctx);
        for (side, port) in [(0usize, MOD_HIGH), (1, MOD_LOW)] {
            let Some(&(src, _)) = c.inputs[m].get(port).and_then(|s| s.first()) else {
                continue;
            };
            if !time_dep[src] {
                continue;
            }
            // Time-dependent ancestors of the input, the input included.
            let mut in_cone = vec![false; n];
            let mut stack = vec![src];
            while let Some(x) = stack.pop() {
                if in_cone[x] || !time_dep[x] {
                    continue;
                }
                in_cone[x] = true;
                stack.extend(c.inputs[x].iter().flatten().map(|&(s, _)| s));
            }
            let natural = c
                .topo
                .iter()
                .filter(|&&x| in_cone[x])
                .filter_map(|&x| c.configs[x].as_ref().and_then(|cf| cf.duration))
                .fold(0.0f32, f32::max);
            let side_name = if side == 0 { "high" } else { "low" };
            let key = format!("{}@{}.{}", contexts[parent].key, c.ids[m], side_name);
            let ctx = contexts.len();
            contexts.push(Context {
                key,
                owner: mi,
                slot: 0,
            });
            instances[mi].contexts[side] = Some(ctx);
            instances[mi].natural[side] = if natural > 0.0 { natural } else { 1.0 };
            for &x in c.topo.iter().filter(|&&x| in_cone[x]) {
                let inst = create(x, ctx, &mut instances)?;
                if is_mod(x) {
                    work.push_back(inst);
                }
            }
        }
    }
    let source_instance = |inst: &Instance, port: usize, src: usize| -> Option<usize> {
        if is_mod(inst.node) && (port == MOD_HIGH || port == MOD_LOW) {
            if let Some(ctx) = inst.contexts[if port == MOD_HIGH { 0 } else { 1 }] {
                return lookup.get(&(src, ctx)).copied();
            }
        }
        let ctx = if time_dep[src] { inst.ctx } else { 0 };
        lookup.get(&(src, ctx)).copied()
    };
    // Slots: per instance, outputs, defaults of unconnected inputs, owned contexts.
    let mut initial: Vec<f32> = Vec::new();
    let mut memory_len = 0usize;
    let mut default_slots: Vec<Vec<Option<Slot>>> = Vec::with_capacity(instances.len());
    for inst in instances.iter_mut() {
        let s = spec(inst.node)?;
        let first = initial.len();
        for port in &s.outputs {
            inst.outputs.push(initial.len() as Slot);
            initial.extend(initial_value(port.port_type, 0.0));
        }
        let mut defaults = Vec::new();
        for (k, port) in s.inputs.iter().enumerate() {
            if c.inputs[inst.node][k].is_empty() {
                defaults.push(Some(initial.len() as Slot));
                initial.extend(initial_value(
                    c.input_types[inst.node][k],
                    port.default.unwrap_or(0.0),
                ));
            } else {
                defaults.push(None);
            }
        }
        default_slots.push(defaults);
        for ctx in inst.contexts.iter().flatten() {
            contexts[*ctx].slot = initial.len() as Slot;
            initial.extend([0.0, 1.0, 0.0]);
        }
        inst.first_slot = first as Slot;
        inst.value_len = initial.len() - first;
        inst.mem = memory_len as Slot;
        memory_len += c.configs[inst.node].as_ref().map_or(0, |cf| cf.memory);
    }
    if initial.len() > u32::MAX as usize / 2 {
        return Err(internal("too many slots"));
    }
    // Kernels, with dependencies between them.
    let mut kernels: Vec<Kernel> = Vec::new();
    let mut deps: Vec<Vec<usize>> = Vec::new();
    let mut first_op = vec![0usize; instances.len()];
    let mut last_op = vec![0usize; instances.len()];
    let mut source_inst: Vec<Vec<Vec<usize>>> = Vec::with_capacity(instances.len());
    // The graph's inputs, in node order (names are unique: compile checked them).
    let mut graph_inputs: Vec<InputDef> = Vec::new();
    for def in c
        .configs
        .iter()
        .flatten()
        .filter_map(|cf| cf.input.as_ref())
    {
        if !graph_inputs.iter().any(|d| d.name == def.name) {
            graph_inputs.push(def.clone());
        }
    }
    for (id, inst) in instances.iter().enumerate() {
        let s = spec(inst.node)?;
        let mut io = Io {
            mem: inst.mem,
            outputs: inst.outputs.clone(),
            ..Io::default()
        };
        let mut srcs_per_port = Vec::new();
        for k in 0..s.inputs.len() {
            let mut slots = Vec::new();
            let mut srcs = Vec::new();
            for &(src, port) in &c.inputs[inst.node][k] {
                let si = source_instance(inst, k, src).ok_or_else(|| {
                    internal(format!(
                        "no instance for an input of \"{}\"",
                        c.ids[inst.node]
                    ))
                })?;
                slots.push(instances[si].outputs[port]);
                srcs.push(si);
            }
            if let Some(d) = default_slots[id][k] {
                slots.push(d);
            }
            io.inputs.push(slots);
            srcs_per_port.push(srcs);
        }
        io.ctx = (inst.ctx != 0).then(|| contexts[inst.ctx].slot);
        io.contexts = inst.contexts.map(|o| o.map(|k| contexts[k].slot));
        io.natural = inst.natural;
        let cf = c.configs[inst.node]
            .as_ref()
            .ok_or_else(|| internal("node without config"))?;
        if let Some(def) = &cf.input {
            io.input = graph_inputs
                .iter()
                .position(|d| d.name == def.name)
                .unwrap_or(0) as u32;
        }
        let built = (cf.build)(&io);
        if built.is_empty() {
            return Err(internal("node without kernel"));
        }
        first_op[id] = kernels.len();
        for k in built {
            kernels.push(k);
            deps.push(Vec::new());
        }
        last_op[id] = kernels.len() - 1;
        source_inst.push(srcs_per_port);
    }
    for (id, inst) in instances.iter().enumerate() {
        let (first, last) = (first_op[id], last_op[id]);
        if inst.ctx != 0 {
            let owner = contexts[inst.ctx].owner;
            deps[first].push(first_op[owner]);
        }
        for (k, srcs) in source_inst[id].iter().enumerate() {
            let target = if is_mod(inst.node) && k != MOD_STEP {
                last
            } else {
                first
            };
            for &si in srcs {
                deps[target].push(last_op[si]);
            }
        }
        for op in first + 1..=last {
            deps[op].push(op - 1);
        }
    }
    let order = kernel_order(&deps).ok_or_else(|| internal("kernel dependencies form a cycle"))?;
    let mut slots_of_kernel: Vec<Option<Kernel>> = kernels.into_iter().map(Some).collect();
    let ops: Vec<Kernel> = order
        .iter()
        .filter_map(|&k| slots_of_kernel[k].take())
        .collect();
    // What the editor can watch: each node's primary instance (controller time if it has
    // one, else its first context), then template instance outputs.
    let mut primary: Vec<Option<usize>> = vec![None; n];
    for (id, inst) in instances.iter().enumerate() {
        let p = &mut primary[inst.node];
        if p.is_none() || inst.ctx == 0 && instances[p.unwrap_or(0)].ctx != 0 {
            *p = Some(id);
        }
    }
    let mut watch = Vec::new();
    for (node, p) in primary.iter().enumerate() {
        let Some(id) = p else { continue };
        let s = spec(node)?;
        for (k, port) in s.outputs.iter().enumerate() {
            watch.push(WatchedPort {
                node: c.ids[node].clone(),
                port: port.name.to_string(),
                port_type: port.port_type,
                slot: instances[*id].outputs[k],
            });
        }
    }
    for (inst_id, port, node, k) in &c.exposed {
        if let Some(id) = primary[*node] {
            let ty = spec(*node)?.outputs[*k].port_type;
            watch.push(WatchedPort {
                node: inst_id.clone(),
                port: port.clone(),
                port_type: ty,
                slot: instances[id].outputs[*k],
            });
        }
    }
    let infos = instances
        .iter()
        .map(|inst| InstanceInfo {
            key: format!("{}{}", c.ids[inst.node], contexts[inst.ctx].key),
            node_type: c.specs[inst.node].map_or("", |s| s.type_name).to_string(),
            values: inst.first_slot as usize..inst.first_slot as usize + inst.value_len,
            memory: inst.mem as usize
                ..inst.mem as usize + c.configs[inst.node].as_ref().map_or(0, |cf| cf.memory),
        })
        .collect();
    let channels = c
        .configs
        .iter()
        .flatten()
        .flat_map(|cf| cf.channels.iter().map(|ch| ch.name.clone()))
        .collect();
    Ok(Plan::new(
        c.settings, ops, initial, memory_len, infos, watch, channels, c.warnings, n,
    )
    .with_inputs(graph_inputs))
}

/// Initial slots of a value of type `t` (bool: value, start 0, end +inf).
fn initial_value(t: PortType, value: f32) -> Vec<f32> {
    match t {
        PortType::Bool => vec![if value > 0.5 { 1.0 } else { 0.0 }, 0.0, f32::INFINITY],
        PortType::Vec3 => vec![value; 3],
        PortType::Scalar | PortType::Any => vec![value],
    }
}

/// Kahn's order over kernel dependencies (stable: ready kernels run in creation order).
fn kernel_order(deps: &[Vec<usize>]) -> Option<Vec<usize>> {
    let n = deps.len();
    let mut pending: Vec<usize> = deps.iter().map(Vec::len).collect();
    let mut users: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (k, d) in deps.iter().enumerate() {
        for &x in d {
            users[x].push(k);
        }
    }
    let mut ready: std::collections::BinaryHeap<std::cmp::Reverse<usize>> = (0..n)
        .filter(|&k| pending[k] == 0)
        .map(std::cmp::Reverse)
        .collect();
    let mut order = Vec::with_capacity(n);
    while let Some(std::cmp::Reverse(k)) = ready.pop() {
        order.push(k);
        for &u in &users[k] {
            pending[u] -= 1;
            if pending[u] == 0 {
                ready.push(std::cmp::Reverse(u));
            }
        }
    }
    (order.len() == n).then_some(order)
}
