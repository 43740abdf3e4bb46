//! How large a graph may be. Each limit is checked before the memory it bounds is allocated
//! (the file's bytes before parsing, the expanded size before expanding templates), and each
//! is far above what a hand-made or imported controller needs. See docs/graph-format.md,
//! "Limits".

/// Bytes of graph text. An imported 10-minute mocap clip is about 8 MiB; parsing keeps a
/// few copies of the tree, so this bounds the loader's memory to a few hundred MiB.
pub const MAX_FILE_BYTES: usize = 16 << 20;
/// Bytes of any one string in the file (ids, labels, descriptions, editor data). Ids are
/// further limited to 100 characters; this keeps a 10 MB label out of messages and memory.
pub const MAX_STRING_BYTES: usize = 64 << 10;
/// Template nesting (an instance inside a template inside a template...).
pub const MAX_DEPTH: usize = 8;
/// Nodes after expanding templates (instances included).
pub const MAX_NODES: usize = 10_000;
/// Edges after expanding templates: a template input that forwards to several inner ports
/// multiplies the edges into it, and nested templates multiply again.
pub const MAX_EDGES: usize = 100_000;
/// Points of one trajectory node: a spline's or step function's points, a samples node's
/// values (a 10-minute clip at 60 Hz is 36 001).
pub const MAX_POINTS: usize = 100_000;
/// Trajectory points of the whole expanded graph (a template copies its trajectories).
pub const MAX_TOTAL_POINTS: usize = 4_000_000;
/// Frames in the editor section: each is a box the editor draws (the walk has 6).
pub const MAX_FRAMES: usize = 1_000;
/// Notes in the editor section.
pub const MAX_NOTES: usize = 1_000;
/// Characters of one note's text: a long comment, not a document.
pub const MAX_NOTE_CHARS: usize = 10_000;
/// Characters of a frame's title.
pub const MAX_FRAME_LABEL_CHARS: usize = 200;
/// Width or height of a note, in canvas units (a 1280 px wide view at zoom 1 shows 1280).
pub const MAX_NOTE_SIZE: f64 = 20_000.0;
/// Reroute points of all wires together.
pub const MAX_REROUTE_POINTS: usize = 10_000;
