//! A glTF 2.0 file's skeleton (`.glb`, or `.gltf` with embedded buffers) as the skeleton
//! `character-from` reads from BVH: joint names, parents and rest offsets, no channels.
//!
//! The skin read is the one with the most joints (the first of those). Its rest pose is
//! the bind pose (glTF 2.0 spec, 3.7.3 "Skins"): a joint's world matrix is the skinned mesh
//! node's world matrix times the inverse of the joint's inverse bind matrix; a skin without
//! inverse bind matrices stands in its nodes' own transforms (the whole node hierarchy, an
//! armature's 0.01 scale included). glTF is metres, y up.

mod affine;
mod buffers;

use std::collections::HashMap;

use super::character::Skeleton;
use super::parse::{Bvh, BvhJoint};
use crate::error::Error;
use affine::Mat;

/// Bytes of a `.glb` or `.gltf` file.
pub const MAX_FILE_BYTES: usize = 64 << 20;
/// Joints of the skin read (a Mixamo rig with fingers has 65, a VRM with hair and skirt a
/// few hundred).
pub const MAX_JOINTS: usize = 512;
/// Largest magnitude of a joint's rest position (metres): beyond it nothing is a body.
const MAX_ABS_POSITION: f64 = 1e7;

/// What every message about the file starts with.
const FILE: &str = "glTF file";

/// Whether `bytes` start like a GLB file (the magic `glTF`).
pub fn is_glb(bytes: &[u8]) -> bool {
    bytes.starts_with(b"glTF")
}

fn node_name(node: &::gltf::Node) -> String {
    match node.name() {
        Some(n) if !n.is_empty() => n.to_string(),
        _ => format!("node{}", node.index()),
    }
}

/// The skeleton of the file's skin (see the module comment), or an error naming the file,
/// skin, node or buffer at fault.
pub fn skeleton(bytes: &[u8]) -> Result<Skeleton, Error> {
    if bytes.len() > MAX_FILE_BYTES {
        return Err(Error::too_large(
            FILE,
            format!(
                "{} bytes is more than the limit of {MAX_FILE_BYTES} ({} MiB)",
                bytes.len(),
                MAX_FILE_BYTES >> 20
            ),
        ));
    }
    let g = ::gltf::Gltf::from_slice(bytes).map_err(|e| Error::parse(format!("{FILE}: {e}")))?;
    let doc = &g.document;
    let skins: Vec<::gltf::Skin> = doc.skins().collect();
    let Some(skin) = skins
        .iter()
        .max_by_key(|s| (s.joints().len(), std::cmp::Reverse(s.index())))
    else {
        return Err(Error::parse(format!(
            "{FILE}: the file has no skin (no skinned mesh): export it with its armature"
        )));
    };
    let skin_name = match skin.name() {
        Some(n) => format!("skin {} (\"{n}\")", skin.index()),
        None => format!("skin {}", skin.index()),
    };
    let n = skin.joints().len();
    if n > MAX_JOINTS {
        return Err(Error::too_large(
            &skin_name,
            format!("{n} joints are more than the limit of {MAX_JOINTS}"),
        ));
    }
    if n == 0 {
        return Err(Error::invalid(&skin_name, "has no joints"));
    }
    let mut notes = Vec::new();
    if skins.len() > 1 {
        notes.push(format!(
            "the file has {} skins: read {skin_name}, the one with the most joints ({n})",
            skins.len()
        ));
    }
    let buffers = buffers::load(doc, g.blob.as_deref(), FILE)?;
    let nodes: Vec<::gltf::Node> = doc.nodes().collect();
    let parent = parents(&nodes)?;
    let mut worlds: HashMap<usize, Mat> = HashMap::new();
    let mut world = |i: usize| world_of(&nodes, &parent, i, &mut worlds);
    let joints: Vec<::gltf::Node> = skin.joints().collect();
    let names: Vec<String> = joints.iter().map(node_name).collect();
    let rest: Vec<Mat> = match skin.inverse_bind_matrices() {
        Some(accessor) => {
            let ibms = inverse_bind_matrices(skin, &accessor, &buffers, &skin_name, n)?;
            // The mesh the skin deforms: the first node that uses it.
            let mesh = nodes
                .iter()
                .find(|node| node.skin().is_some_and(|s| s.index() == skin.index()));
            let mesh_world = match mesh {
                Some(node) => world(node.index())?,
                None => affine::IDENTITY,
            };
            ibms.iter()
                .zip(&names)
                .map(|(ibm, name)| {
                    affine::inverse(ibm)
                        .map(|m| affine::mul(&mesh_world, &m))
                        .ok_or_else(|| {
                            Error::invalid(
                                format!("{skin_name}: joint \"{name}\""),
                                "its inverse bind matrix is singular (a zero scale)",
                            )
                        })
                })
                .collect::<Result<_, _>>()?
        }
        None => {
            notes.push(format!(
                "{skin_name} has no inverseBindMatrices: its rest pose is the nodes' own transforms"
            ));
            joints
                .iter()
                .map(|j| world(j.index()))
                .collect::<Result<_, _>>()?
        }
    };
    let mut position: Vec<[f64; 3]> = rest.iter().map(affine::translation).collect();
    for (p, name) in position.iter().zip(&names) {
        if !p
            .iter()
            .all(|v| v.is_finite() && v.abs() <= MAX_ABS_POSITION)
        {
            return Err(Error::invalid(
                format!("{skin_name}: joint \"{name}\""),
                format!(
                    "its rest position {p:?} is not a finite point within {MAX_ABS_POSITION} m"
                ),
            ));
        }
    }
    // Each joint's parent: its nearest ancestor node that is a joint of the skin.
    let index_of: HashMap<usize, usize> = joints
        .iter()
        .enumerate()
        .map(|(k, j)| (j.index(), k))
        .collect();
    let mut joint_parent: Vec<Option<usize>> = vec![None; n];
    for (k, j) in joints.iter().enumerate() {
        if index_of.get(&j.index()) != Some(&k) {
            return Err(Error::invalid(
                &skin_name,
                format!("lists joint \"{}\" twice", names[k]),
            ));
        }
        let mut cur = parent[j.index()];
        while let Some(p) = cur {
            if let Some(&q) = index_of.get(&p) {
                joint_parent[k] = Some(q);
                break;
            }
            cur = parent[p];
        }
    }
    let roots: Vec<usize> = (0..n).filter(|&k| joint_parent[k].is_none()).collect();
    // Joints under several roots (a skin without its armature node): joined at the nearest
    // node above them all, added as the skeleton's root.
    let mut file_joint: Vec<Option<usize>> = (0..n).map(Some).collect();
    let mut all_names = names.clone();
    if roots.len() > 1 {
        let above = |node: usize| {
            let mut out = Vec::new();
            let mut cur = parent[node];
            while let Some(p) = cur {
                out.push(p);
                cur = parent[p];
            }
            out
        };
        let firsts = above(joints[roots[0]].index());
        let common = firsts.into_iter().find(|&a| {
            roots[1..]
                .iter()
                .all(|&r| above(joints[r].index()).contains(&a))
        });
        let Some(common) = common else {
            let listed: Vec<_> = roots
                .iter()
                .take(8)
                .map(|&r| format!("\"{}\"", names[r]))
                .collect();
            return Err(Error::invalid(
                &skin_name,
                format!(
                    "its joints form {} separate trees (roots {}) with no node above them all: export the armature with its root",
                    roots.len(),
                    listed.join(", ")
                ),
            ));
        };
        let k = all_names.len();
        all_names.push(node_name(&nodes[common]));
        position.push(affine::translation(&world(common)?));
        file_joint.push(None);
        joint_parent.push(None);
        for &r in &roots {
            joint_parent[r] = Some(k);
        }
    }
    let bvh = as_bvh(&all_names, &joint_parent, &position);
    // `as_bvh` orders parents first: carry the file's joint indices along.
    let file_joint = bvh.1.iter().map(|&k| file_joint[k]).collect();
    Ok(Skeleton {
        bvh: bvh.0,
        file_joint,
        unit: Some((1.0, "m (glTF)")),
        notes,
        default_name: "from-gltf",
    })
}

/// Every node's parent; an error for a node that is the child of two (or of itself).
fn parents(nodes: &[::gltf::Node]) -> Result<Vec<Option<usize>>, Error> {
    let mut parent = vec![None; nodes.len()];
    for node in nodes {
        for c in node.children() {
            if parent[c.index()].is_some() || c.index() == node.index() {
                return Err(Error::invalid(
                    format!("{FILE}: node \"{}\"", node_name(&c)),
                    "has more than one parent: the node hierarchy must be a tree",
                ));
            }
            parent[c.index()] = Some(node.index());
        }
    }
    Ok(parent)
}

/// World matrix of node `i` (memoized); an error when its ancestors loop.
fn world_of(
    nodes: &[::gltf::Node],
    parent: &[Option<usize>],
    i: usize,
    memo: &mut HashMap<usize, Mat>,
) -> Result<Mat, Error> {
    let mut chain = vec![i];
    let mut cur = parent[i];
    while let Some(p) = cur {
        if memo.contains_key(&p) {
            break;
        }
        if chain.len() > nodes.len() {
            return Err(Error::invalid(
                format!("{FILE}: node \"{}\"", node_name(&nodes[i])),
                "is its own ancestor: the node hierarchy loops",
            ));
        }
        chain.push(p);
        cur = parent[p];
    }
    let mut m = match cur {
        Some(p) => memo[&p],
        None => affine::IDENTITY,
    };
    for &k in chain.iter().rev() {
        m = affine::mul(&m, &affine::from_f32(nodes[k].transform().matrix()));
        memo.insert(k, m);
    }
    Ok(m)
}

/// The skin's inverse bind matrices, checked to be `n` f32 4x4 matrices inside their buffer.
fn inverse_bind_matrices(
    skin: &::gltf::Skin,
    accessor: &::gltf::Accessor,
    buffers: &[Vec<u8>],
    skin_name: &str,
    n: usize,
) -> Result<Vec<Mat>, Error> {
    let place = format!(
        "{skin_name}: inverseBindMatrices (accessor {})",
        accessor.index()
    );
    if accessor.data_type() != ::gltf::accessor::DataType::F32
        || accessor.dimensions() != ::gltf::accessor::Dimensions::Mat4
    {
        return Err(Error::invalid(&place, "must be FLOAT MAT4"));
    }
    if accessor.count() != n {
        return Err(Error::invalid(
            &place,
            format!("holds {} matrices for {n} joints", accessor.count()),
        ));
    }
    if accessor.sparse().is_some() || accessor.view().is_none() {
        return Err(Error::invalid(
            &place,
            "sparse or view-less matrices are not read",
        ));
    }
    let reader = skin.reader(|b| buffers.get(b.index()).map(|d| d.as_slice()));
    let out: Vec<Mat> = reader
        .read_inverse_bind_matrices()
        .map(|it| it.map(affine::from_f32).collect())
        .unwrap_or_default();
    if out.len() != n {
        return Err(Error::invalid(
            &place,
            "its matrices lie outside its buffer",
        ));
    }
    Ok(out)
}

/// Joints as a BVH hierarchy, parents before children (children in the skin's order), with
/// rest offsets and no channels; and for each, its index in the input.
fn as_bvh(names: &[String], parent: &[Option<usize>], position: &[[f64; 3]]) -> (Bvh, Vec<usize>) {
    let root = (0..names.len()).find(|&k| parent[k].is_none()).unwrap_or(0);
    let mut order = Vec::with_capacity(names.len());
    let mut stack = vec![root];
    while let Some(k) = stack.pop() {
        order.push(k);
        let kids: Vec<usize> = (0..names.len()).filter(|&c| parent[c] == Some(k)).collect();
        stack.extend(kids.into_iter().rev());
    }
    let new_index: HashMap<usize, usize> = order.iter().enumerate().map(|(i, &k)| (k, i)).collect();
    let joints = order
        .iter()
        .map(|&k| {
            let from = parent[k].map_or([0.0; 3], |p| position[p]);
            BvhJoint {
                name: names[k].clone(),
                parent: parent[k].map(|p| new_index[&p]),
                offset: [0, 1, 2].map(|a| (position[k][a] - from[a]) as f32),
                channels: Vec::new(),
                first_channel: 0,
                end_site: None,
                line: 0,
            }
        })
        .collect();
    let bvh = Bvh {
        joints,
        frame_time: 1.0 / 30.0,
        frames: 0,
        values: Vec::new(),
        channel_count: 0,
    };
    (bvh, order)
}
