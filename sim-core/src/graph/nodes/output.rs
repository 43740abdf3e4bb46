//! The output node: drives one or more channels (paper section 8.1) from its input.

use super::{spec, Configured, Frame, Kernel as Any};
use crate::character::CharacterDef;
use crate::graph::catalog::{NodeSpec, ParamKind, ParamSpec, PortSpec};
use crate::graph::channels::{self, component_axis, Channel, Target};
use crate::graph::params::Params;
use crate::graph::types::{PortType, Slot};

pub(crate) fn specs() -> Vec<NodeSpec> {
    vec![spec(
        "output",
        "output",
        "writes its input to channels; prefix a channel with - to negate or ~ to mirror it",
        vec![PortSpec::any("in", "value to write; its type is that of the channels (bool feeds scalar channels as 0/1)")],
        vec![],
        vec![ParamSpec::structured(
            "channels",
            ParamKind::Channels,
            serde_json::Value::Null,
            "channels driven by the input, e.g. [\"joint/left_hip/angle/x\", \"-joint/right_hip/angle/x\"]",
        )],
    )]
}

pub(crate) fn configure(
    type_name: &str,
    p: &mut Params,
    character: &CharacterDef,
) -> Option<Configured> {
    if type_name != "output" {
        return None;
    }
    let mut parsed: Vec<Channel> = Vec::new();
    for name in p.strings("channels") {
        match channels::parse(name, character) {
            Ok(c) => parsed.push(c),
            Err(e) => p.fail("channels", e),
        }
    }
    let input_type = match parsed.first() {
        None => PortType::Scalar,
        Some(first) => {
            let ty = first.channel_type;
            if let Some(other) = parsed.iter().find(|c| c.channel_type != ty) {
                p.fail(
                    "channels",
                    format!(
                        "one output drives channels of one type: \"{}\" is {} but \"{}\" is {}",
                        first.name,
                        ty.name(),
                        other.name,
                        other.channel_type.name()
                    ),
                );
            }
            ty
        }
    };
    let writes: Vec<(Target, bool, u8, bool)> = parsed
        .iter()
        .flat_map(|c| {
            let vec3 = c.channel_type == PortType::Vec3;
            let boolean = c.channel_type == PortType::Bool;
            c.writes.iter().map(move |&(t, flip)| {
                let comp = if vec3 {
                    component_axis(t).unwrap_or(0) as u8
                } else {
                    0
                };
                (t, flip, comp, boolean)
            })
        })
        .collect();
    let mut c = Configured::simple(move |io| {
        let src = io.one(0);
        let writes = writes
            .iter()
            .map(|&(target, flip, comp, boolean)| Write {
                target,
                src: src + comp as Slot,
                flip,
                boolean,
            })
            .collect();
        Any::Output(Kernel { writes })
    });
    c.input_type = Some(input_type);
    c.channels = parsed;
    Some(c)
}

/// One component write.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Write {
    target: Target,
    src: Slot,
    /// Scalars change sign; booleans flip.
    flip: bool,
    boolean: bool,
}

/// A compiled output node.
#[derive(Debug, Clone)]
pub(crate) struct Kernel {
    writes: Box<[Write]>,
}

impl Kernel {
    #[inline]
    pub fn eval(&self, f: &mut Frame) {
        for w in self.writes.iter() {
            let mut x = f.v[w.src as usize];
            if w.flip {
                x = if w.boolean {
                    if x > 0.5 {
                        0.0
                    } else {
                        1.0
                    }
                } else {
                    -x
                };
            }
            channels::write(f.targets, w.target, x);
        }
    }
}
