/**
 * A pool of rollout Web Workers (one per core), each holding the same graph. `run` sends
 * one rollout to the next free worker; results come back as the core wrote them.
 */
import type { FromRolloutWorker, ToRolloutWorker } from './protocol';

/** What the sampler needs from whatever runs rollouts. */
export interface RolloutRunner {
  readonly size: number;
  /** The outcome JSON of one rollout of `params`. */
  run(params: number[]): Promise<string>;
  dispose(): void;
}

interface Job {
  id: number;
  params: number[];
  resolve: (json: string) => void;
  reject: (err: Error) => void;
}

export class WorkerPool implements RolloutRunner {
  private workers: Worker[] = [];
  private idle: Worker[] = [];
  private queue: Job[] = [];
  private running = new Map<Worker, Job>();
  private nextId = 1;
  private graphError: string | null = null;

  constructor(
    graph: string,
    readonly size: number = Math.max(1, navigator.hardwareConcurrency || 1),
    makeWorker: () => Worker = () => new Worker(new URL('./rollout.worker.ts', import.meta.url), { type: 'module', name: 'rollout' }),
  ) {
    for (let i = 0; i < size; i++) {
      const w = makeWorker();
      w.onmessage = (e: MessageEvent<FromRolloutWorker>) => this.received(w, e.data);
      w.onerror = (e) => this.failed(w, new Error(e.message || 'the rollout worker failed'));
      w.postMessage({ type: 'graph', graph } satisfies ToRolloutWorker);
      this.workers.push(w);
      this.idle.push(w);
    }
  }

  run(params: number[]): Promise<string> {
    if (this.graphError) return Promise.reject(new Error(this.graphError));
    return new Promise((resolve, reject) => {
      this.queue.push({ id: this.nextId++, params, resolve, reject });
      this.pump();
    });
  }

  private pump(): void {
    while (this.idle.length && this.queue.length) {
      const w = this.idle.pop()!;
      const job = this.queue.shift()!;
      this.running.set(w, job);
      w.postMessage({ type: 'run', id: job.id, params: job.params } satisfies ToRolloutWorker);
    }
  }

  private received(w: Worker, msg: FromRolloutWorker): void {
    if (msg.type === 'error' && msg.id === null) {
      this.graphError = msg.message;
      for (const j of this.queue.splice(0)) j.reject(new Error(msg.message));
      return;
    }
    const job = this.running.get(w);
    if (!job || job.id !== msg.id) return;
    this.running.delete(w);
    this.idle.push(w);
    if (msg.type === 'outcome') job.resolve(msg.json);
    else job.reject(new Error(msg.message));
    this.pump();
  }

  private failed(w: Worker, err: Error): void {
    const job = this.running.get(w);
    this.running.delete(w);
    job?.reject(err);
  }

  dispose(): void {
    for (const w of this.workers) w.terminate();
    for (const j of [...this.queue.splice(0), ...this.running.values()]) j.reject(new Error('the sampler was closed'));
    this.running.clear();
    this.workers = [];
    this.idle = [];
  }
}
