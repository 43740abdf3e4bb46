// Generated from sim-core's Rust types by ts-rs (sim-core/tests/it/ts_types.rs): do not
// edit. Regenerate with: MNET_WRITE_TS=1 cargo test --release --test it -- ts_types

export type JsonValue = number | string | boolean | Array<JsonValue> | { [key in string]: JsonValue } | null;

export type PortType = "scalar" | "bool" | "vec3" | "any";

export type PortValue = number | boolean | [number, number, number];

export type Issue = { 
/**
 * Where, in words: e.g. `joint "left_knee"`, `node "n3" port "in"`, `settings.physics_hz`.
 */
place: string, message: string, 
/**
 * The graph node at fault, when there is one (the editor puts its badge there).
 */
node?: string, 
/**
 * The port or parameter of that node, when there is one.
 */
port?: string, };

export type PortSpec = { name: string, type: PortType, 
/**
 * Inputs only: the graph is invalid while it is unconnected.
 */
required: boolean, 
/**
 * Inputs only: accepts any number of edges (e.g. `add.in`).
 */
multiple: boolean, 
/**
 * Inputs only: value used while unconnected (0 or 1 for bool).
 */
default?: number, doc: string, };

export type ParamKind = "number" | "bool" | "choice" | "text" | "vec3" | "channels" | "spline_points" | "step_points" | "numbers";

export type ParamSpec = { name: string, kind: ParamKind, 
/**
 * Value used when the file leaves it out (`null`: must be given).
 */
default: JsonValue, min?: number, max?: number, choices?: Array<string>, doc: string, };

export type NodeSpec = { 
/**
 * The `type` written in graph files.
 */
type: string, 
/**
 * Palette group: source, trajectory, operation, logic, timing, vector, feedback,
 * descriptor, output.
 */
category: string, 
/**
 * One line.
 */
doc: string, inputs: Array<PortSpec>, outputs: Array<PortSpec>, params: Array<ParamSpec>, 
/**
 * The node's value depends on (controller or modulated) time; such nodes are
 * time-scaled when they feed a modulation.
 */
time_dependent: boolean, };

export type ChannelSpec = { 
/**
 * E.g. `joint/<joint>/angle/<x|y|z>`; without the last part it is a vec3 channel.
 */
pattern: string, type: PortType, 
/**
 * What `~` (mirror) does to the value.
 */
mirror: string, doc: string, };

export type PrefixSpec = { prefix: string, doc: string, };

export type ExposableSpec = { type: string, 
/**
 * Fields an exposed point of this type may bound.
 */
fields: Array<string>, 
/**
 * An exposed point names the index of a point (`point`).
 */
points: boolean, };

export type Catalog = { 
/**
 * The graph format these nodes belong to.
 */
format: string, 
/**
 * Every node type, grouped by `category`.
 */
nodes: Array<NodeSpec>, 
/**
 * Channel patterns an output node may drive.
 */
channels: Array<ChannelSpec>, 
/**
 * How channel names are prefixed for negation and mirroring.
 */
channel_prefixes: Array<PrefixSpec>, 
/**
 * Which output type may feed which input type: `[output, input]` pairs.
 */
wires: Array<[PortType, PortType]>, 
/**
 * Node types whose control points the sampler can move, and the fields it can bound
 * (docs/sampler.md).
 */
sampling: Array<ExposableSpec>, };

export type JointKind = "hinge" | "universal" | "ball";

export type JointSummary = { name: string, kind: JointKind, axes: Array<string>, };

export type CharacterSummary = { joints: Array<JointSummary>, feet: Array<string>, 
/**
 * Every concrete channel name (see [`super::channel_names`]).
 */
channels: Array<string>, };

export type EditorCatalog = { readable_formats: Array<string>, humanoid: CharacterSummary, 
/**
 * The graph format these nodes belong to.
 */
format: string, 
/**
 * Every node type, grouped by `category`.
 */
nodes: Array<NodeSpec>, 
/**
 * Channel patterns an output node may drive.
 */
channels: Array<ChannelSpec>, 
/**
 * How channel names are prefixed for negation and mirroring.
 */
channel_prefixes: Array<PrefixSpec>, 
/**
 * Which output type may feed which input type: `[output, input]` pairs.
 */
wires: Array<[PortType, PortType]>, 
/**
 * Node types whose control points the sampler can move, and the fields it can bound
 * (docs/sampler.md).
 */
sampling: Array<ExposableSpec>, };

export type WatchedPort = { 
/**
 * Node id (`instance/inner` inside templates; a template instance for its outputs).
 */
node: string, port: string, type: PortType, };

export type NodeValue = { node: string, port: string, value: PortValue, };

export type FootContact = { in_contact: boolean, 
/**
 * Total normal force from the ground (newtons).
 */
normal_force: number, 
/**
 * Centre of pressure in world coordinates (valid while in contact).
 */
center_of_pressure: [number, number, number], 
/**
 * Centre of the foot body in world coordinates (step height, jump distance).
 */
position: [number, number, number], 
/**
 * Friction coefficient of the surface it touches (rapier's combined one; 0 in the air).
 */
friction: number, 
/**
 * Height of the ground the foot stands on (m, world y; 0 on the ground plane): where its
 * sole touches while it is on the ground (on a step's edge its centre can be over the
 * lower tread), else the terrain under its centre.
 */
ground_height: number, 
/**
 * The terrain's upward normal under its centre, in the character frame.
 */
ground_normal: [number, number, number], };

export type Sensors = { 
/**
 * Controller time (seconds since reset).
 */
time: number, com: [number, number, number], com_velocity: [number, number, number], 
/**
 * COM velocity in the character (heading) frame: x lateral (left +), y up, z forward.
 */
com_velocity_local: [number, number, number], 
/**
 * COM minus the stance foot (ankle-projected) position, in the character frame.
 */
com_from_stance_local: [number, number, number], 
/**
 * Heading angle of the character (rotation about +y, radians; 0 faces +z).
 */
heading: number, 
/**
 * Feet in the character file's `feet` order (left, right for the humanoid).
 */
feet: Array<FootContact>, 
/**
 * A body that is not a foot touches the ground.
 */
bad_contact: boolean, 
/**
 * The character has fallen (the fall rule held at some step since the last reset: the
 * pelvis below 0.5 m or a bad contact). Stays true until a reset.
 */
fallen: boolean, 
/**
 * Sum of the magnitudes of all joint torques applied in the step (N m).
 */
total_torque: number, 
/**
 * Pelvis (root) height above the terrain under it (m).
 */
root_height: number, 
/**
 * The stance foot the controller named for the step: the left one when true.
 */
stance_left: boolean, 
/**
 * Height of the terrain under the pelvis (m, world y; 0 on the ground plane): the
 * height of the character frame's origin.
 */
ground_height: number, 
/**
 * The terrain's upward normal under the pelvis, in the character frame.
 */
ground_normal: [number, number, number], 
/**
 * Height of the terrain [`LOOK_AHEAD`] m along the heading ahead of the swing foot or of
 * the pelvis, whichever is further forward.
 */
ahead_height: number, 
/**
 * The terrain's upward normal there, in the character frame.
 */
ahead_normal: [number, number, number], };

export type FrameDef = { 
/**
 * Unique among the frames; the same characters as a node id.
 */
id: string, 
/**
 * The title.
 */
label: string, 
/**
 * `#rrggbb`; the editor's default colour when absent.
 */
color?: string, 
/**
 * The node ids it holds (a node is in one frame at most).
 */
nodes: Array<string>, 
/**
 * The note ids it holds.
 */
notes?: Array<string>, 
/**
 * Drawn as its header only, its members hidden; wires end at the header.
 */
collapsed?: boolean, };

export type NoteDef = { 
/**
 * Unique among the notes; the same characters as a node id.
 */
id: string, text: string, 
/**
 * Top-left corner, in canvas units.
 */
position: [number, number], 
/**
 * Width and height; the editor's default when absent.
 */
size?: [number, number], };

export type RerouteDef = { from: string, to: string, points: Array<[number, number]>, };

export type EditorData = { 
/**
 * Titled, coloured boxes around nodes (and notes) that move together.
 */
frames?: Array<FrameDef>, 
/**
 * Free text on the canvas.
 */
notes?: Array<NoteDef>, 
/**
 * Ids of the nodes drawn as their header only.
 */
collapsed?: Array<string>, 
/**
 * Points a wire is drawn through.
 */
reroutes?: Array<RerouteDef>, };

export type InputDef = { name: string, min: number, max: number, default: number, };

export type InputValue = { value: number, name: string, min: number, max: number, default: number, };

export type ActiveController = { name: string, 
/**
 * Seconds since it started.
 */
time: number, 
/**
 * The controller it is blending in from, while it does.
 */
from?: string, 
/**
 * The new controller's weight in the blend (1 when none).
 */
weight: number, };

export type MappedJoint = { bvh: string, to: string, };

export type Placement = { scale: number, 
/**
 * Quaternion `x, y, z, w`.
 */
rotation: [number, number, number, number], translation: [number, number, number], };

export type BoneBody = { bone: string, joint: number, body: string, };

export type BodyBind = { body: string, from: [number, number, number], to: [number, number, number], 
/**
 * Quaternion `x, y, z, w`.
 */
rotation: [number, number, number, number], };

export type CharacterFromBody = { name: string, size: [number, number, number], mass: number, };

export type CharacterFromSummary = { name: string, 
/**
 * Metres, the soles to the top of the head.
 */
height: number, mass: number, 
/**
 * Metres per file unit, and where it came from.
 */
scale: number, units: string, bodies: Array<CharacterFromBody>, 
/**
 * File joint → the part of the character it measures (`bvh`: the joint's name, for
 * glTF too).
 */
joints_mapped: Array<MappedJoint>, 
/**
 * Where the file's world space lies in the character at rest.
 */
placement: Placement, 
/**
 * Every joint of the file (of the skin read, for glTF), in the file's order, with the
 * body that carries it.
 */
bone_bodies: Array<BoneBody>, 
/**
 * Every body's rest fix-up, in the character's body order: a placed bone the body
 * carries is moved by it onto the body's rest pose (a T-pose's arms onto the hanging
 * arm boxes).
 */
body_bind: Array<BodyBind>, 
/**
 * What the reader chose (which of several skins), in words.
 */
notes: Array<string>, };

export type TrackProgress = { 
/**
 * Windows done, of `windows`.
 */
window: number, windows: number, 
/**
 * The clip's seconds tracked so far, of `clip_seconds`.
 */
tracked_seconds: number, clip_seconds: number, 
/**
 * Mean frame cost of the best kept state's last window (lower is closer to the clip).
 */
best_cost: number, rollouts: bigint, 
/**
 * Dead ends retried from an earlier window so far (all passes).
 */
backtracks: number, 
/**
 * The pass (0-based) of `passes`: one per step height tracked, else one.
 */
pass: number, passes: number, 
/**
 * The step height this pass tracks (m), with the step-height edit.
 */
step_height: number | null, done: boolean, 
/**
 * Why the search stopped before the clip's end, if it did (each pass that did).
 */
stopped: string | null, };

