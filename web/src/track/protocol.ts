/** Messages between the tracking pool and its workers, each holding one replica of the
 *  core's search (the wasm `Tracker`). */
import type { TrackProgress as CoreTrackProgress } from '../document/coreTypes';

/** The core's `TrackProgress` as JSON.parse reads it: its u64 `rollouts` (a bigint in the
 *  generated type) arrives as a number. */
export type TrackProgress = Omit<CoreTrackProgress, 'rollouts'> & { rollouts: number };

/** `options`: the core's tracking options as JSON (every field optional). */
export type ToTrackWorker =
  | { type: 'start'; id: number; bvh: string; name: string; options: string }
  | { type: 'costs'; id: number; from: number; to: number }
  | { type: 'advance'; id: number; costs: Float64Array }
  | { type: 'result'; id: number };

/** Where the replica stands: its progress and the samples of its current window. */
export interface Step {
  progress: TrackProgress;
  samples: number;
}

/** What "Open the simulated result" needs: the tracked graph and the clip's playback. */
export interface TrackResult {
  graph: string;
  /** frames x bodies x 7 (px, py, pz, qx, qy, qz, qw), bodies in the simulation's order. */
  poses: Float32Array;
  animHz: number;
}

export type FromTrackWorker =
  | { type: 'step'; id: number; step: Step }
  | { type: 'costs'; id: number; costs: Float64Array }
  | { type: 'result'; id: number; result: TrackResult }
  | { type: 'error'; id: number; message: string };
