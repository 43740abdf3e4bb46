/**
 * A sampling run in the browser, framework-free: the core's search (`SamplerSearch`)
 * draws a batch of candidates, the pool's workers run them, and their outcomes go back to
 * the search in the order they were drawn (so the pool's size and finishing order do not
 * change the archive; the candidates are the CLI's for the same seed).
 * React components read its state (a zustand vanilla store) and send intents (start, stop, resume).
 */
import { createStore } from 'zustand/vanilla';
import type { RolloutRunner } from './pool';
import type { ArchiveView, Candidate, Progress } from './protocol';

/** The core's search as the wasm exports it. */
export interface SearchCore {
  batch_size(): number;
  next_batch_json(n: number): string;
  report_json(candidates: string, outcomes: string): void;
  progress_json(): string;
  archive_json(): string;
  covered(): boolean;
  free(): void;
}

export type RunStatus = 'idle' | 'running' | 'stopping' | 'stopped' | 'covered' | 'error';

export interface RunState {
  status: RunStatus;
  progress: Progress | null;
  archive: ArchiveView | null;
  /** Rollouts per second over the last batch (wall clock). */
  rate: number | null;
  workers: number;
  error: string | null;
}

const IDLE: RunState = { status: 'idle', progress: null, archive: null, rate: null, workers: 0, error: null };

export class SamplerRun {
  readonly state = createStore<RunState>()(() => IDLE);
  private search: SearchCore | null = null;
  private pool: RolloutRunner | null = null;
  private archiveText: string | null = null;

  constructor(private now: () => number = () => performance.now()) {}

  subscribe = (fn: () => void): (() => void) => this.state.subscribe(() => fn());
  getState = (): RunState => this.state.getState();

  private set(patch: Partial<RunState>): void {
    this.state.setState(patch);
  }

  /** The archive so far as the core wrote it (`mnet-archive/1`), or null before a run. */
  archiveJson(): string | null {
    return this.archiveText;
  }

  /** Starts a new run with `search` and `pool` (they are owned by the run from now on). */
  start(search: SearchCore, pool: RolloutRunner): Promise<void> {
    this.close();
    this.search = search;
    this.pool = pool;
    this.refresh();
    this.set({ status: 'running', error: null, rate: null, workers: pool.size });
    return this.loop();
  }

  /** Finishes the batch in flight, then stops (resume continues the same search). */
  stop(): void {
    if (this.getState().status === 'running') this.set({ status: 'stopping' });
  }

  resume(): Promise<void> {
    if (!this.search || !this.pool || (this.getState().status !== 'stopped' && this.getState().status !== 'stopping')) return Promise.resolve();
    const wasStopping = this.getState().status === 'stopping';
    this.set({ status: 'running' });
    // a stop that had not landed yet: the running loop simply goes on
    return wasStopping ? Promise.resolve() : this.loop();
  }

  /** Ends the run and frees the workers and the search. */
  close(): void {
    this.pool?.dispose();
    this.search?.free();
    this.pool = null;
    this.search = null;
    if (this.getState().status === 'running' || this.getState().status === 'stopping') this.set({ status: 'stopped' });
  }

  /** Closes the run and forgets what it found (another graph was opened). */
  reset(): void {
    this.close();
    this.archiveText = null;
    this.set(IDLE);
  }

  private refresh(): void {
    if (!this.search) return;
    this.archiveText = this.search.archive_json();
    this.set({
      progress: JSON.parse(this.search.progress_json()) as Progress,
      archive: JSON.parse(this.archiveText) as ArchiveView,
    });
  }

  private async loop(): Promise<void> {
    const search = this.search;
    const pool = this.pool;
    if (!search || !pool) return;
    try {
      while (this.getState().status === 'running' && !search.covered()) {
        const t0 = this.now();
        const batchJson = search.next_batch_json(search.batch_size());
        const batch = JSON.parse(batchJson) as Candidate[];
        const outcomes = await Promise.all(batch.map((c) => pool.run(c.params)));
        if (this.search !== search) return; // closed meanwhile
        search.report_json(batchJson, `[${outcomes.join(',')}]`);
        const dt = (this.now() - t0) / 1000;
        this.set({ rate: dt > 0 ? batch.length / dt : null });
        this.refresh();
      }
      if (this.search !== search) return;
      this.set({ status: search.covered() ? 'covered' : 'stopped' });
    } catch (err) {
      if (this.search === search) this.set({ status: 'error', error: err instanceof Error ? err.message : String(err) });
    }
  }
}
