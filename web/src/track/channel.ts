/**
 * A replica over a message channel: a Web Worker running track.worker.ts, or (in tests)
 * the TrackHost itself. Each request gets its answer by id; ending the channel rejects what
 * is still waiting.
 */
import type { Replica } from './loop';
import type { FromTrackWorker, Step, ToTrackWorker, TrackResult } from './protocol';

/** What the replica needs of a worker. */
export interface Port {
  postMessage(msg: ToTrackWorker): void;
  onmessage: ((e: MessageEvent<FromTrackWorker>) => void) | null;
  onerror: ((e: ErrorEvent) => void) | null;
  terminate(): void;
}

type Waiting = { resolve: (m: FromTrackWorker) => void; reject: (e: Error) => void };

export class ChannelReplica implements Replica {
  private nextId = 1;
  private waiting = new Map<number, Waiting>();
  private ended: Error | null = null;

  constructor(private port: Port) {
    port.onmessage = (e) => {
      const w = this.waiting.get(e.data.id);
      if (!w) return;
      this.waiting.delete(e.data.id);
      if (e.data.type === 'error') w.reject(new Error(e.data.message));
      else w.resolve(e.data);
    };
    port.onerror = (e) => this.end(new Error(e.message || 'a tracking worker failed'));
  }

  async start(bvh: string, name: string, options: string): Promise<Step> {
    return this.stepOf(await this.ask({ type: 'start', id: 0, bvh, name, options }));
  }

  async costs(from: number, to: number): Promise<Float64Array> {
    const m = await this.ask({ type: 'costs', id: 0, from, to });
    if (m.type !== 'costs') throw new Error(`a tracking worker answered ${m.type} to costs`);
    return m.costs;
  }

  async advance(costs: Float64Array): Promise<Step> {
    return this.stepOf(await this.ask({ type: 'advance', id: 0, costs }));
  }

  async result(): Promise<TrackResult> {
    const m = await this.ask({ type: 'result', id: 0 });
    if (m.type !== 'result') throw new Error(`a tracking worker answered ${m.type} to result`);
    return m.result;
  }

  /** Ends the worker; what was asked and not answered is rejected with `why`. */
  end(why = new Error('the tracking was cancelled')): void {
    if (this.ended) return;
    this.ended = why;
    this.port.terminate();
    for (const w of this.waiting.values()) w.reject(why);
    this.waiting.clear();
  }

  private ask(msg: ToTrackWorker): Promise<FromTrackWorker> {
    if (this.ended) return Promise.reject(this.ended);
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.waiting.set(id, { resolve, reject });
      this.port.postMessage({ ...msg, id });
    });
  }

  private stepOf(m: FromTrackWorker): Step {
    if (m.type !== 'step') throw new Error(`a tracking worker answered ${m.type} where a step was expected`);
    return m.step;
  }
}
