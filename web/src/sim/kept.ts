/**
 * The UI side of the frames the worker sends for the timeline: kept 30 s (see timeline.ts)
 * under the port layout of the graph that made them, and handed once each to whoever
 * records them. Each frame is handed on through a zustand vanilla store (the last frame
 * added: every frame is a new state, so each one reaches the subscribers once).
 */
import { createStore } from 'zustand/vanilla';
import type { FrameBatch, FrameLayout } from './protocol';
import { EMPTY_LAYOUT, makeLayout, Timeline, type Layout, type TimelineFrame } from './timeline';

export class KeptFrames {
  readonly timeline = new Timeline(30);
  private layout: Layout = EMPTY_LAYOUT;
  private added = createStore<{ frame: TimelineFrame | null }>()(() => ({ frame: null }));

  /** The ports and clocks of the graph now running (a load or a hot swap). */
  setLayout(l: FrameLayout | undefined): void {
    this.layout = makeLayout(l?.watch ?? [], l?.clocks ?? []);
  }

  add(batch: FrameBatch): void {
    for (const frame of this.timeline.addBatch(batch, this.layout)) this.added.setState({ frame }, true);
  }

  /** Called with every simulated frame as it arrives (recording); a frame posted again
   *  (same time, after a pause or a swap) comes again, a reset starts over at 0. */
  subscribe = (fn: (f: TimelineFrame) => void): (() => void) =>
    this.added.subscribe(({ frame }) => {
      if (frame) fn(frame);
    });

  /** The kept frame nearest to `time`, or the latest when `time` is null. */
  frameAt(time: number | null): TimelineFrame | null {
    return time === null ? this.timeline.last : this.timeline.at(time);
  }
}
