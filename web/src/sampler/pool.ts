/**
 * The sampler's rollout Web Workers. They are started once, when the sampler panel opens,
 * and kept warm between runs: a worker's first rollout pays for compiling the wasm and
 * building the world (seconds on a slow machine), so a Start that made new workers each
 * time began with that wait. A run takes a lease on the pool (`lease`); closing the run
 * cancels the lease's rollouts but keeps the workers for the next one.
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

/** The most rollout workers a pool starts, whatever the page asks for. */
export const MAX_WORKERS = 64;

const makeRolloutWorker = () => new Worker(new URL('./rollout.worker.ts', import.meta.url), { type: 'module', name: 'rollout' });

export class WorkerPool {
  private workers: Worker[] = [];
  private idle: Worker[] = [];
  private queue: Job[] = [];
  /** What each busy worker runs; null: a cancelled job whose answer is still to come. */
  private running = new Map<Worker, Job | null>();
  private nextId = 1;
  private graph: string | null = null;
  private generation = 0;
  private graphError: string | null = null;

  constructor(
    size: number = defaultSize(),
    private makeWorker: () => Worker = makeRolloutWorker,
  ) {
    this.resize(size);
  }

  get size(): number {
    return this.workers.length;
  }

  /** Starts or ends workers so that `n` (1..MAX_WORKERS) run; idle ones end first. */
  resize(n: number): void {
    const want = Math.min(MAX_WORKERS, Math.max(1, Math.floor(n) || 1));
    while (this.workers.length < want) this.add();
    while (this.workers.length > want) {
      const w = this.idle.pop() ?? this.workers[this.workers.length - 1];
      this.remove(w);
    }
  }

  /** The graph later rollouts run (every worker builds it once, in its own time). */
  load(graph: string): void {
    if (graph === this.graph && !this.graphError) return;
    this.graph = graph;
    this.graphError = null;
    this.generation++;
    for (const w of this.workers) this.sendGraph(w);
  }

  /** A runner for one sampler run: its `dispose` cancels its rollouts, not the workers. */
  lease(): RolloutRunner {
    this.cancel();
    return { size: this.size, run: (params) => this.run(params), dispose: () => this.cancel() };
  }

  run(params: number[]): Promise<string> {
    if (this.graph === null) return Promise.reject(new Error('the rollout pool has no graph'));
    if (this.graphError) return Promise.reject(new Error(this.graphError));
    return new Promise((resolve, reject) => {
      this.queue.push({ id: this.nextId++, params, resolve, reject });
      this.pump();
    });
  }

  /** Rejects every queued and running rollout; busy workers rejoin when they answer. */
  cancel(): void {
    const err = new Error('the sampler run was closed');
    for (const j of this.queue.splice(0)) j.reject(err);
    for (const [w, j] of this.running) {
      j?.reject(err);
      this.running.set(w, null);
    }
  }

  /** Ends every worker (the panel closed). */
  dispose(): void {
    this.cancel();
    for (const w of this.workers) w.terminate();
    this.workers = [];
    this.idle = [];
    this.running.clear();
  }

  private add(): void {
    const w = this.makeWorker();
    w.onmessage = (e: MessageEvent<FromRolloutWorker>) => this.received(w, e.data);
    w.onerror = (e) => this.failed(w, new Error(e.message || 'the rollout worker failed'));
    this.workers.push(w);
    this.idle.push(w);
    if (this.graph !== null) this.sendGraph(w);
  }

  private remove(w: Worker): void {
    const job = this.running.get(w);
    job?.reject(new Error('the rollout worker was ended'));
    this.running.delete(w);
    this.idle = this.idle.filter((x) => x !== w);
    this.workers = this.workers.filter((x) => x !== w);
    w.terminate();
  }

  private sendGraph(w: Worker): void {
    w.postMessage({ type: 'graph', graph: this.graph!, generation: this.generation } satisfies ToRolloutWorker);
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
      // a refusal of an older graph than the one loaded now says nothing about it
      if (msg.generation !== this.generation) return;
      this.graphError = msg.message;
      for (const j of this.queue.splice(0)) j.reject(new Error(msg.message));
      return;
    }
    if (!this.running.has(w)) return;
    const job = this.running.get(w);
    this.running.delete(w);
    this.idle.push(w);
    if (job && job.id === msg.id) {
      if (msg.type === 'outcome') job.resolve(msg.json);
      else job.reject(new Error(msg.message));
    }
    this.pump();
  }

  private failed(w: Worker, err: Error): void {
    // a worker that failed outside a rollout is replaced, so the pool keeps its size
    const job = this.running.get(w);
    job?.reject(err);
    this.remove(w);
    this.add();
    this.pump();
  }
}

function defaultSize(): number {
  return Math.max(1, (typeof navigator !== 'undefined' && navigator.hardwareConcurrency) || 1);
}
