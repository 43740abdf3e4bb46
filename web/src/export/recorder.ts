/**
 * Recording simulated motion for export: every frame the simulation steps while recording
 * is on (not only the displayed ones). A reset ends the take. Its state is a zustand
 * vanilla store.
 */
import { createStore } from 'zustand/vanilla';
import type { SimClient } from '../sim/SimClient';
import type { TimelineFrame } from '../sim/timeline';
import { parseCharacter, type Clip, type ClipFrame } from './clip';

/** Longest take kept (frames): 10 minutes at 60 Hz. */
const MAX_FRAMES = 36_000;

export interface RecorderState {
  recording: boolean;
  frames: number;
  seconds: number;
}

export class Recorder {
  private frames: ClipFrame[] = [];
  private off: (() => void) | null = null;
  readonly state = createStore<RecorderState>()(() => ({ recording: false, frames: 0, seconds: 0 }));

  constructor(private client: SimClient) {}

  getState = (): RecorderState => this.state.getState();
  private update(recording: boolean): void {
    const f = this.frames;
    const seconds = f.length > 1 ? f[f.length - 1].time - f[0].time : 0;
    const s = this.getState();
    if (recording === s.recording && f.length === s.frames) return;
    this.state.setState({ recording, frames: f.length, seconds }, true);
  }

  start(): void {
    if (this.off) return;
    this.frames = [];
    const now = this.client.timeline.last;
    if (now) this.frames.push({ time: now.time, poses: now.poses.slice() });
    this.off = this.client.subscribeFrames((f: TimelineFrame) => this.add(f));
    this.update(true);
  }

  private add(f: TimelineFrame): void {
    const last = this.frames[this.frames.length - 1];
    if (last && f.time < last.time - 1e-9) return this.stop(); // a reset: the take ends
    if (last && Math.abs(f.time - last.time) < 1e-9) return;
    this.frames.push({ time: f.time, poses: f.poses.slice() });
    if (this.frames.length >= MAX_FRAMES) this.stop();
    else this.update(true);
  }

  stop(): void {
    this.off?.();
    this.off = null;
    this.update(false);
  }

  /** The take (or, with none, the frames the timeline keeps) as a clip to export. */
  clip(): Clip | { error: string } {
    let frames = this.frames;
    if (!frames.length) frames = [...this.client.timeline.range(-Infinity, Infinity)].map((f) => ({ time: f.time, poses: f.poses }));
    if (frames.length < 2) return { error: 'nothing simulated yet: play (or record) some motion first' };
    try {
      const character = parseCharacter(this.client.character);
      return { character, frameTime: 1 / (this.client.getSnapshot().animHz || 60), frames };
    } catch (err) {
      return { error: (err as Error).message };
    }
  }
}
