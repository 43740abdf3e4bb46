/**
 * The pool's loop over the core's search, window by window: every replica is built from the
 * same clip and options, the window's samples are split into one contiguous range per
 * replica, the costs come back and are joined in sample order, and every replica advances
 * with all of them (so each stays in the same state). The core decides what a cost, a
 * window and "done" mean; this only moves the numbers.
 */
import type { Step, TrackResult } from './protocol';

/** One replica of the search (a worker, or the host itself in a test). */
export interface Replica {
  start(bvh: string, name: string, options: string): Promise<Step>;
  costs(from: number, to: number): Promise<Float64Array>;
  advance(costs: Float64Array): Promise<Step>;
  result(): Promise<TrackResult>;
}

export interface Clip {
  bvh: string;
  name: string;
  /** The core's tracking options as JSON. */
  options: string;
}

/** [from, to) ranges that cover 0..n in order, one per part, sizes differing by at most 1. */
export function splitRanges(n: number, parts: number): [number, number][] {
  const k = Math.max(1, Math.min(parts, n || 1));
  const out: [number, number][] = [];
  for (let i = 0, from = 0; i < k; i++) {
    const to = from + Math.floor(n / k) + (i < n % k ? 1 : 0);
    out.push([from, to]);
    from = to;
  }
  return out;
}

/** The costs of the ranges, in sample order. */
export function joinCosts(parts: Float64Array[]): Float64Array {
  const out = new Float64Array(parts.reduce((s, p) => s + p.length, 0));
  let at = 0;
  for (const p of parts) {
    out.set(p, at);
    at += p.length;
  }
  return out;
}

/** Every replica's answer must be the same; one that is not has fallen out of step. */
function agreed(steps: Step[]): Step {
  const first = JSON.stringify(steps[0]);
  const other = steps.findIndex((s) => JSON.stringify(s) !== first);
  if (other > 0) throw new Error(`tracking worker ${other + 1} fell out of step with worker 1 (${JSON.stringify(steps[other])} against ${first})`);
  return steps[0];
}

/** Runs the search to its end on `replicas`, calling `onStep` after each window; returns
 *  the last step. Rejects with the core's message when the clip cannot be tracked. */
export async function track(replicas: Replica[], clip: Clip, onStep: (s: Step) => void): Promise<Step> {
  if (!replicas.length) throw new Error('no tracking workers');
  let step = agreed(await Promise.all(replicas.map((r) => r.start(clip.bvh, clip.name, clip.options))));
  onStep(step);
  while (!step.progress.done) {
    if (step.samples === 0) throw new Error(`the search has no samples at window ${step.progress.window} of ${step.progress.windows} and is not done`);
    const ranges = splitRanges(step.samples, replicas.length);
    const costs = joinCosts(await Promise.all(ranges.map(([from, to], i) => replicas[i].costs(from, to))));
    if (costs.length !== step.samples) throw new Error(`the workers returned ${costs.length} costs for the window's ${step.samples} samples`);
    step = agreed(await Promise.all(replicas.map((r) => r.advance(costs))));
    onStep(step);
  }
  return step;
}
