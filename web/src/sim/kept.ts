/**
 * The UI side of the frames the worker sends for the timeline: kept 30 s (see timeline.ts)
 * under the port layout of the graph that made them, and handed once each to whoever
 * records them. Framework-free.
 */
import type { FrameLayout, HistoryBatch } from './protocol';
import { EMPTY_LAYOUT, makeLayout, Timeline, type Layout, type TimelineFrame } from './timeline';

export class KeptFrames {
  readonly timeline = new Timeline(30);
  private layout: Layout = EMPTY_LAYOUT;
  private listeners = new Set<(f: TimelineFrame) => void>();

  /** The ports and clocks of the graph now running (a load or a hot swap). */
  setLayout(l: FrameLayout | undefined): void {
    this.layout = makeLayout(l?.watch ?? [], l?.clocks ?? []);
  }

  add(batch: HistoryBatch): void {
    const added = this.timeline.addBatch(batch, this.layout);
    if (this.listeners.size) for (const f of added) this.listeners.forEach((l) => l(f));
  }

  /** Called with every simulated frame as it arrives (recording); a frame posted again
   *  (same time, after a pause or a swap) comes again, a reset starts over at 0. */
  subscribe = (fn: (f: TimelineFrame) => void): (() => void) => {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  };

  /** The kept frame nearest to `time`, or the latest when `time` is null. */
  frameAt(time: number | null): TimelineFrame | null {
    return time === null ? this.timeline.last : this.timeline.at(time);
  }
}
