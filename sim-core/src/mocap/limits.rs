//! How large a BVH file and its clip may be. Checked while parsing, before the frames are
//! stored or resampled, so that a few kilobytes cannot ask for gigabytes. Real captures are
//! far inside: the shipped CMU clip is 120 Hz, 31 joints, 96 channels, 8 s. See
//! docs/mocap.md, "Limits".

/// Bytes of BVH text (a 10-minute 120 Hz capture of 100 channels is about 54 MB).
pub const MAX_FILE_BYTES: usize = 64 << 20;
/// Joints of the HIERARCHY (fingers and twist helpers included).
pub const MAX_JOINTS: usize = 1000;
/// Nesting of joint blocks: a real skeleton is 10 to 20 deep (hips to fingertips).
pub const MAX_DEPTH: usize = 64;
/// Channels of one frame.
pub const MAX_CHANNELS: usize = 2000;
/// Frames announced by `Frames:`.
pub const MAX_FRAMES: usize = 200_000;
/// Values of the whole clip (frames times channels): 80 MB of f32.
pub const MAX_VALUES: usize = 20_000_000;
/// Shortest `Frame Time` in seconds (10 000 frames per second).
pub const MIN_FRAME_TIME: f32 = 1e-4;
/// Longest `Frame Time` in seconds (one frame per second); longer is not motion capture.
pub const MAX_FRAME_TIME: f32 = 1.0;
/// Longest clip in seconds, `(Frames - 1) * Frame Time`: the import resamples it at 60 Hz
/// into a graph, which must stay within the graph limits (10 minutes is 36 001 samples per
/// channel, a graph of about 8 MiB).
pub const MAX_SECONDS: f32 = 600.0;
/// Largest magnitude of an OFFSET or channel value (degrees or file units): larger values
/// overflow the forward kinematics to infinity.
pub const MAX_ABS_VALUE: f32 = 1e7;
