/**
 * One tracking run for the panel: starts the workers (one replica of the core's search
 * each), runs the loop (loop.ts) and keeps where it stands. Cancel ends the workers at once;
 * nothing of a cancelled run is kept. The result is only read, never loaded: the panel's
 * "Open the simulated result" does that.
 */
import { createStore } from 'zustand/vanilla';
import { errorMessage } from '../sim/protocol';
import { ChannelReplica, type Port } from './channel';
import { track, type Clip } from './loop';
import type { TrackProgress, TrackResult } from './protocol';

export type TrackStatus = 'idle' | 'running' | 'done' | 'cancelled' | 'failed';

export interface TrackState {
  status: TrackStatus;
  progress: TrackProgress | null;
  error: string | null;
  result: TrackResult | null;
  workers: number;
}

const IDLE: TrackState = { status: 'idle', progress: null, error: null, result: null, workers: 0 };

/** Workers for a run: one per core but one (left to the page), 1 to 4. */
export function trackWorkers(cores: number | undefined): number {
  return Math.min(4, Math.max(1, Math.floor(cores || 1) - 1));
}

const makeTrackWorker = (): Port => new Worker(new URL('./track.worker.ts', import.meta.url), { type: 'module', name: 'track' }) as Port;

export class TrackRun {
  readonly state = createStore<TrackState>(() => IDLE);
  private replicas: ChannelReplica[] = [];
  /** Which run the answers belong to: a cancelled run's late answers are dropped. */
  private generation = 0;

  constructor(private makePort: () => Port = makeTrackWorker) {}

  async start(clip: Clip, workers: number): Promise<void> {
    this.endWorkers();
    const gen = ++this.generation;
    const n = Math.max(1, Math.floor(workers));
    this.replicas = Array.from({ length: n }, () => new ChannelReplica(this.makePort()));
    this.state.setState({ ...IDLE, status: 'running', workers: n });
    const replicas = this.replicas;
    try {
      await track(replicas, clip, (s) => gen === this.generation && this.state.setState({ progress: s.progress }));
      const result = await replicas[0].result();
      if (gen === this.generation) this.state.setState({ status: 'done', result });
    } catch (err) {
      if (gen === this.generation) this.state.setState({ status: 'failed', error: errorMessage(err) });
    } finally {
      if (gen === this.generation) this.endWorkers();
    }
  }

  /** Ends the workers of a running search; what it found so far is dropped. */
  cancel(): void {
    if (this.state.getState().status !== 'running') return;
    this.generation++;
    this.endWorkers();
    this.state.setState({ status: 'cancelled', result: null });
  }

  /** Back to nothing (the panel closed or another clip came). */
  reset(): void {
    this.generation++;
    this.endWorkers();
    this.state.setState(IDLE);
  }

  private endWorkers(): void {
    for (const r of this.replicas) r.end();
    this.replicas = [];
  }
}
