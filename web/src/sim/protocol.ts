/**
 * Messages between the UI thread and the simulation worker.
 *
 * The worker is a thin facade over the wasm `Sim`: it forwards these intents and posts
 * frames back. Nothing here knows what a body or a graph node means beyond its name.
 */
import type { ActiveController, InputValue } from '../document/coreTypes';

/** One rigid body as the core reports it (`Sim.bodies_json()`), in pose order. */
export interface BodyInfo {
  name: string;
  /** Full box extents in metres. */
  size: [number, number, number];
  side: 'left' | 'right' | 'center';
}

export type Vec3 = [number, number, number];

/** One port the core reports each frame (`Sim.watch_json()`). */
export interface WatchedPort {
  node: string;
  port: string;
  type: 'scalar' | 'bool' | 'vec3' | 'any';
}

/** What the values of each frame mean: the watched ports (every node output) and the
 *  trajectory clocks. Sent once per graph, with `ready` and `graph-loaded`. */
export interface FrameLayout {
  watch: WatchedPort[];
  clocks: string[];
}

/**
 * Every frame stepped since the last post (or the current one when none was stepped): per
 * frame the sim time, the poses (7 floats per body), the watched port values
 * (`Sim.watch_values()`, in the order of the `FrameLayout` sent with the graph) and the
 * trajectories' local times (`Sim.clock_values()`). Flat arrays, frame after frame,
 * transferred. The last frame is the current one: the page takes the poses it draws and
 * the live values on the sockets from it, so each frame is sent once.
 */
export interface FrameBatch {
  times: Float64Array;
  poses: Float32Array;
  values: Float32Array;
  clocks: Float32Array;
}

/** One graph input (`Sim.inputs_json()`): its range, default and current value. */
export type InputInfo = InputValue;

/** Where a failure happened, so the page can say something useful. */
export type ErrorStage = 'load' | 'graph' | 'step' | 'intent' | 'crash';

export type ToWorker =
  | { type: 'init'; graph: string }
  /** Hot swap: the character keeps moving under the new graph. */
  | { type: 'load-graph'; graph: string }
  /** A fresh simulation of another graph, from its initial pose, playing. */
  | { type: 'open-graph'; graph: string }
  /** Advance by the wall time since the previous tick (when playing) and reply with a frame. */
  | { type: 'tick'; id: number }
  | { type: 'play' }
  | { type: 'pause' }
  | { type: 'step'; frames: number }
  | { type: 'reset' }
  | { type: 'speed'; speed: number }
  /** `at`: sim time to start (a time already past, or none, pushes now). */
  | { type: 'push'; body: string; force: Vec3; duration: number; at?: number }
  | { type: 'drag'; body: string; force: Vec3 }
  | { type: 'drag-clear' }
  /** Set a graph input from the next frame on (the core refuses unknown names and values
   *  out of range, naming the input). */
  | { type: 'set-input'; name: string; value: number }
  /** The core checks `graph` and answers with its report (`report`); with `swap`, a graph it
   *  accepts is hot-swapped in by the same compile (the page does not compile edits). */
  | { type: 'check'; id: number; graph: string; swap: boolean }
  /** Answered with a pong after every message sent before it: the page's watchdog. */
  | { type: 'ping'; id: number };

export interface FrameMsg {
  type: 'frame';
  /** Increases by one per posted frame. */
  seq: number;
  /** The tick this frame answers, or null for a frame posted after an intent. */
  reply: number | null;
  /** Controller/sim time in seconds (the last frame's). */
  time: number;
  /** `Sim.sensors_json()` as posted by the core, or null if it is unavailable. */
  sensors: string | null;
  fell: boolean;
  /** `Sim.active_controller_json()`: the controller of a sequence running in the last
   *  frame, or null when the graph has none. */
  controller: ActiveController | null;
  playing: boolean;
  /** Frames the pacer dropped on this tick because the machine could not keep up. */
  dropped: number;
  /** At least one frame; poses are 7 floats per body: px, py, pz, qx, qy, qz, qw (world frame, y up). */
  frames: FrameBatch;
}

export type FromWorker =
  /** The worker's script runs and the core's download has begun (see SimClient.started). */
  | { type: 'started' }
  /** `character`: `Sim.character_json()` (skeleton for exports); `world`: `Sim.world_json()`
   *  (the terrain the viewport draws). */
  | { type: 'ready'; bodies: BodyInfo[]; animHz: number; layout: FrameLayout; character: string; world?: string }
  | { type: 'graph-loaded'; bodies: BodyInfo[]; animHz: number; layout: FrameLayout; character: string; world?: string }
  | FrameMsg
  | { type: 'pong'; id: number }
  /** The graph's inputs with their values: after a graph loads, a reset and a set-input. */
  | { type: 'inputs'; inputs: InputInfo[] }
  /** The core's report on a `check` (the JSON of `validate_json`). */
  | { type: 'report'; id: number; report: string }
  /** `fatal`: the core trapped; the worker takes no more intents (the page restarts it). */
  | { type: 'error'; stage: ErrorStage; message: string; fatal?: boolean };

/** Speeds offered in the toolbar, as multiples of real time. */
export const SPEEDS: { value: number; label: string }[] = [
  { value: 1 / 16, label: '1/16x' },
  { value: 1 / 8, label: '1/8x' },
  { value: 1 / 4, label: '1/4x' },
  { value: 1 / 2, label: '1/2x' },
  { value: 1, label: '1x' },
  { value: 2, label: '2x' },
  { value: 4, label: '4x' },
];

/** Turns whatever was thrown (Error, string from wasm-bindgen, anything) into a message. */
export function errorMessage(err: unknown): string {
  if (err instanceof Error) return err.message || err.name;
  if (typeof err === 'string') return err;
  try {
    const s = JSON.stringify(err);
    if (s && s !== '{}') return s;
  } catch {
    /* fall through */
  }
  return String(err);
}
