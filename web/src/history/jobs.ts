/**
 * Measuring jobs for the history: each kind (run, push test) has its lane, one job at a
 * time in one worker, the rest queued. Cancelling a queued job drops it; cancelling the
 * running one ends its worker (a wasm call cannot be interrupted) and the next job gets a
 * fresh one, so a stale measurement never holds up the newest.
 */
import type { FromMeasureWorker, ToMeasureWorker } from './protocol';

export type JobKind = 'run' | 'push';

export interface Job {
  readonly result: Promise<string>;
  cancel(): void;
}

/** What the history needs from whatever measures. */
export interface Measurer {
  submit(kind: JobKind, graph: string, arg: number | string): Job;
  dispose(): void;
}

export class Cancelled extends Error {
  constructor() {
    super('cancelled');
  }
}

interface Pending {
  msg: ToMeasureWorker;
  resolve: (json: string) => void;
  reject: (err: Error) => void;
}

class Lane {
  private worker: Worker | null = null;
  private queue: Pending[] = [];
  private current: Pending | null = null;

  constructor(private make: () => Worker) {}

  add(p: Pending): void {
    this.queue.push(p);
    this.pump();
  }

  cancel(p: Pending): void {
    const i = this.queue.indexOf(p);
    if (i >= 0) this.queue.splice(i, 1);
    else if (this.current === p) {
      this.worker?.terminate();
      this.worker = null;
      this.current = null;
    } else return;
    p.reject(new Cancelled());
    this.pump();
  }

  private pump(): void {
    if (this.current || !this.queue.length) return;
    const p = this.queue.shift()!;
    this.current = p;
    if (!this.worker) {
      const w = this.make();
      w.onmessage = (e: MessageEvent<FromMeasureWorker>) => this.received(w, e.data);
      w.onerror = (e) => this.failed(w, new Error(e.message || 'the measuring worker failed'));
      this.worker = w;
    }
    this.worker.postMessage(p.msg);
  }

  private received(w: Worker, msg: FromMeasureWorker): void {
    const p = this.current;
    if (w !== this.worker || !p || p.msg.id !== msg.id) return;
    this.current = null;
    if (msg.type === 'done') p.resolve(msg.json);
    else p.reject(new Error(msg.message));
    this.pump();
  }

  private failed(w: Worker, err: Error): void {
    if (w !== this.worker) return;
    w.terminate();
    this.worker = null;
    const p = this.current;
    this.current = null;
    p?.reject(err);
    this.pump();
  }

  dispose(): void {
    this.worker?.terminate();
    this.worker = null;
    for (const p of [...this.queue.splice(0), ...(this.current ? [this.current] : [])]) p.reject(new Cancelled());
    this.current = null;
  }
}

const makeWorker = () => new Worker(new URL('./measure.worker.ts', import.meta.url), { type: 'module', name: 'measure' });

export class WorkerMeasurer implements Measurer {
  private lanes: Record<JobKind, Lane>;
  private nextId = 1;

  constructor(make: () => Worker = makeWorker) {
    this.lanes = { run: new Lane(make), push: new Lane(make) };
  }

  submit(kind: JobKind, graph: string, arg: number | string): Job {
    const id = this.nextId++;
    const msg: ToMeasureWorker = kind === 'run' ? { type: 'run', id, graph, seconds: Number(arg) } : { type: 'push', id, graph, config: String(arg) };
    let pending!: Pending;
    const result = new Promise<string>((resolve, reject) => {
      pending = { msg, resolve, reject };
    });
    const lane = this.lanes[kind];
    lane.add(pending);
    return { result, cancel: () => lane.cancel(pending) };
  }

  dispose(): void {
    this.lanes.run.dispose();
    this.lanes.push.dispose();
  }
}
