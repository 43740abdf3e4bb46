/**
 * The last seconds of simulated frames (poses, every watched port, every trajectory's
 * local time), kept on the UI thread so the viewport can show any of them (scrubbing), the
 * scope can plot any port over them and a recording can be exported. Framework-free.
 *
 * The worker sends every frame it steps (not only the displayed ones), in batches; the
 * port layout changes with a hot swap, so each frame points at the layout it was made with.
 */
import { POSE_STRIDE } from './poses';
import type { FrameBatch, WatchedPort } from './protocol';

/** Where each port and trajectory clock sits in a frame's flat arrays. */
export interface Layout {
  ports: Map<string, { offset: number; size: number; type: WatchedPort['type'] }>;
  clocks: Map<string, number>;
}

export interface TimelineFrame {
  time: number;
  poses: Float32Array;
  values: Float32Array;
  clocks: Float32Array;
  layout: Layout;
}

export type PortSample = number | boolean | [number, number, number];

/** Builds a layout from the core's watch list and clock node list. */
export function makeLayout(watch: WatchedPort[], clockNodes: string[]): Layout {
  const ports = new Map<string, { offset: number; size: number; type: WatchedPort['type'] }>();
  let offset = 0;
  for (const w of watch) {
    const size = w.type === 'vec3' ? 3 : 1;
    ports.set(`${w.node}.${w.port}`, { offset, size, type: w.type });
    offset += size;
  }
  return { ports, clocks: new Map(clockNodes.map((n, i) => [n, i])) };
}

export const EMPTY_LAYOUT: Layout = makeLayout([], []);

/** A port's value in a frame (bool as a boolean, vec3 as three numbers), or undefined. */
export function portValue(f: TimelineFrame, ref: string): PortSample | undefined {
  const p = f.layout.ports.get(ref);
  if (!p) return undefined;
  if (p.size === 3) return [f.values[p.offset], f.values[p.offset + 1], f.values[p.offset + 2]];
  const v = f.values[p.offset];
  return p.type === 'bool' ? v > 0.5 : v;
}

/** The local time a trajectory read its curve at in a frame (null: resting or unknown). */
export function clockValue(f: TimelineFrame, node: string): number | null {
  const i = f.layout.clocks.get(node);
  if (i === undefined) return null;
  const t = f.clocks[i];
  return Number.isFinite(t) ? t : null;
}

/** Frames closer than this (s) are the same frame (a re-post after pause or a swap). */
const SAME_TIME = 1e-6;

export class Timeline {
  private frames: TimelineFrame[] = [];
  private head = 0;
  /** Bumped on every change, so views redraw only when something is new. */
  version = 0;

  constructor(readonly keepSeconds = 30) {}

  get length(): number {
    return this.frames.length - this.head;
  }
  get first(): TimelineFrame | null {
    return this.length ? this.frames[this.head] : null;
  }
  get last(): TimelineFrame | null {
    return this.length ? this.frames[this.frames.length - 1] : null;
  }
  frame(i: number): TimelineFrame {
    return this.frames[this.head + i];
  }

  clear(): void {
    this.frames = [];
    this.head = 0;
    this.version++;
  }

  /** Adds one frame: a time before the last one starts over (a reset), the same time
   *  replaces the last frame, and frames older than `keepSeconds` are let go. */
  add(f: TimelineFrame): void {
    const last = this.last;
    if (last && f.time < last.time - SAME_TIME) this.clear();
    if (last && Math.abs(f.time - last.time) <= SAME_TIME && this.length) this.frames[this.frames.length - 1] = f;
    else this.frames.push(f);
    const oldest = f.time - this.keepSeconds;
    while (this.head < this.frames.length - 1 && this.frames[this.head].time < oldest - SAME_TIME) this.head++;
    // compact now and then, so the array does not grow without bound
    if (this.head > 1024 && this.head > this.frames.length / 2) {
      this.frames = this.frames.slice(this.head);
      this.head = 0;
    }
    this.version++;
  }

  /** Splits a batch from the worker into frames of `layout`; returns them. */
  addBatch(b: FrameBatch, layout: Layout): TimelineFrame[] {
    const n = b.times.length;
    const added: TimelineFrame[] = [];
    if (!n) return added;
    const vs = b.values.length / n;
    const cs = b.clocks.length / n;
    const ps = b.poses.length / n;
    for (let k = 0; k < n; k++) {
      const f: TimelineFrame = {
        time: b.times[k],
        poses: b.poses.subarray(k * ps, (k + 1) * ps),
        values: b.values.subarray(k * vs, (k + 1) * vs),
        clocks: b.clocks.subarray(k * cs, (k + 1) * cs),
        layout,
      };
      this.add(f);
      added.push(f);
    }
    return added;
  }

  /** Index of the frame nearest to `time` (clamped to the kept range), or -1 when empty. */
  indexAt(time: number): number {
    const n = this.length;
    if (!n) return -1;
    let lo = 0;
    let hi = n - 1;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (this.frame(mid).time < time) lo = mid + 1;
      else hi = mid;
    }
    if (lo > 0 && Math.abs(this.frame(lo - 1).time - time) <= Math.abs(this.frame(lo).time - time)) return lo - 1;
    return lo;
  }

  at(time: number): TimelineFrame | null {
    const i = this.indexAt(time);
    return i < 0 ? null : this.frame(i);
  }

  /** Frames with `t0 <= time <= t1`, in order. */
  *range(t0: number, t1: number): Generator<TimelineFrame> {
    const n = this.length;
    let i = Math.max(0, this.indexAt(t0));
    if (i < n && this.frame(i).time < t0 - SAME_TIME) i++;
    for (; i < n; i++) {
      const f = this.frame(i);
      if (f.time > t1 + SAME_TIME) return;
      yield f;
    }
  }
}

/** Body count of a frame's pose buffer. */
export const bodyCount = (f: TimelineFrame): number => f.poses.length / POSE_STRIDE;
