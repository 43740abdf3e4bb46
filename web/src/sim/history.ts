/**
 * The worker's collection of the frames it steps between two posts, packed into the flat
 * arrays of a `FrameBatch` (transferable: one copy per post, none per frame). It is
 * the only copy of the poses and the values the page gets.
 */
import type { FrameBatch } from './protocol';

export class HistoryRecorder {
  private times: number[] = [];
  private poses: Float32Array[] = [];
  private values: Float32Array[] = [];
  private clocks: Float32Array[] = [];

  get empty(): boolean {
    return this.times.length === 0;
  }

  add(time: number, poses: Float32Array, values: Float32Array, clocks: Float32Array): void {
    this.times.push(time);
    this.poses.push(poses);
    this.values.push(values);
    this.clocks.push(clocks);
  }

  clear(): void {
    this.times = [];
    this.poses = [];
    this.values = [];
    this.clocks = [];
  }

  /** The frames so far as one batch; the recorder starts empty again. */
  take(): FrameBatch {
    const batch: FrameBatch = {
      times: Float64Array.from(this.times),
      poses: concat(this.poses),
      values: concat(this.values),
      clocks: concat(this.clocks),
    };
    this.clear();
    return batch;
  }
}

function concat(parts: Float32Array[]): Float32Array {
  const out = new Float32Array(parts.reduce((n, p) => n + p.length, 0));
  let o = 0;
  for (const p of parts) {
    out.set(p, o);
    o += p.length;
  }
  return out;
}
