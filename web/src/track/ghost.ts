/**
 * The ghost of a tracked clip: the clip's kinematic playback (the core's reference poses)
 * drawn beside the simulated character, for the document that tracking made only. It goes
 * once the simulation runs another graph.
 */
import { createStore } from 'zustand/vanilla';
import type { GraphDoc } from '../document/types';
import { POSE_STRIDE } from '../sim/poses';

export interface Ghost {
  /** The graph it belongs to (the name the simulation runs it under). */
  graphName: string;
  /** frames x bodies x 7, bodies in the simulation's order. */
  poses: Float32Array;
  animHz: number;
  /** Whether the simulation has run that graph yet (until then another name is expected). */
  seen: boolean;
}

export const ghostStore = createStore<{ ghost: Ghost | null; show: boolean }>()(() => ({ ghost: null, show: true }));

/** The ghost's frames for `bodies` bodies, or 0 when its poses are not made of them. */
export function ghostFrames(poses: Float32Array, bodies: number): number {
  const per = bodies * POSE_STRIDE;
  return per > 0 && poses.length > 0 && poses.length % per === 0 ? poses.length / per : 0;
}

/** The clip's frame at simulation time `t`: round(t x hz), clamped to the clip. */
export function ghostFrame(t: number, animHz: number, frames: number): number {
  if (frames <= 0) return 0;
  const f = Math.round((Number.isFinite(t) ? t : 0) * animHz);
  return Math.min(frames - 1, Math.max(0, f));
}

/** After the simulation's graph name changed: the ghost is kept for its own graph, and
 *  dropped once another runs after it. */
export function followGraph(graphName: string): void {
  const { ghost } = ghostStore.getState();
  if (!ghost) return;
  if (graphName === ghost.graphName) {
    if (!ghost.seen) ghostStore.setState({ ghost: { ...ghost, seen: true } });
  } else if (ghost.seen) ghostStore.setState({ ghost: null });
}

/** Shows `ghost` for the document just opened over `before`; an undo back to `before`
 *  (which keeps the simulation's graph name) removes it too. */
export function showGhost(ghost: Ghost, store: { subscribe(fn: () => void): () => void; getDoc(): GraphDoc }, before: GraphDoc): void {
  ghostStore.setState({ ghost, show: true });
  const off = store.subscribe(() => {
    // gone already, or another tracked clip's: this one has nothing left to watch
    if (ghostStore.getState().ghost?.poses !== ghost.poses) return off();
    if (store.getDoc() === before) {
      ghostStore.setState({ ghost: null });
      off();
    }
  });
}
