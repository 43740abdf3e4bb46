/**
 * The history of the document: every autosave point a version (versions.ts says how they
 * merge and which are dropped), kept in IndexedDB, named by the designer, restorable, each
 * with its measured behaviour. Framework-free (a zustand vanilla store for the views).
 *
 * Measuring: the newest version's behaviour is run in the background (RUN_SECONDS of sim
 * time, the real core in a worker); when a newer version arrives, the run of an older one
 * is cancelled. A push test runs when asked for and for a named version; those are not
 * cancelled by newer versions, only when their version is dropped. Versions whose
 * behaviour key is the same (they differ only in positions or labels) share measurements.
 */
import { createStore } from 'zustand/vanilla';
import { Cancelled, type Job, type Measurer } from './jobs';
import { PUSH_CONFIG, RUN_SECONDS } from './protocol';
import type { VersionStorage } from './storage';
import { append, behaviourKey, LIMITS, overLimit, pushSummary, runSummary, type Limits, type Measured, type Version } from './versions';

export interface HistoryState {
  versions: Version[];
  loaded: boolean;
  /** Behaviour keys being measured now or queued. */
  running: string[];
  pushing: string[];
  /** Up to two versions picked for the diff. */
  picked: number[];
  /** The diff shown on the canvas, older -> newer. */
  diff: { from: number; to: number } | null;
  /** Why the versions are not being kept (storage failed), or null. */
  problem: string | null;
}

export interface HistoryOptions {
  now?: () => number;
  limits?: Limits;
  /** Sim seconds of each background run (RUN_SECONDS). */
  runSeconds?: number;
  /** The push test's `PushTestConfig` as JSON (PUSH_CONFIG); the core checks it. */
  pushConfig?: string;
  /** How long a version must stay the newest before its run starts (RUN_DELAY_MS). */
  runDelayMs?: number;
}

/** A burst of edits (typing, dragging) is not measured version by version. */
export const RUN_DELAY_MS = 1500;

export class HistoryStore {
  readonly state = createStore<HistoryState>()(() => ({ versions: [], loaded: false, running: [], pushing: [], picked: [], diff: null, problem: null }));
  readonly ready: Promise<void>;
  private nextId = 1;
  /** The version this page opened with (or the graph opened since): never merged into. */
  private opened: number | undefined;
  private run: { key: string; job: Job } | null = null;
  private pushes = new Map<string, Job>();
  private restoring: { json: string; from: number } | null = null;
  private chain: Promise<void> = Promise.resolve();
  private keys = new Map<number, string>();

  private now: () => number;
  private limits: Limits;
  private runSeconds: number;
  private pushConfig: string;
  private runDelayMs: number;
  private runTimer: ReturnType<typeof setTimeout> | null = null;

  constructor(
    private storage: VersionStorage,
    private measurer: Measurer,
    options: HistoryOptions = {},
  ) {
    this.now = options.now ?? (() => Date.now());
    this.limits = options.limits ?? LIMITS;
    this.runSeconds = options.runSeconds ?? RUN_SECONDS;
    this.pushConfig = options.pushConfig ?? JSON.stringify(PUSH_CONFIG);
    this.runDelayMs = options.runDelayMs ?? RUN_DELAY_MS;
    this.ready = storage.load().then(
      (versions) => {
        this.nextId = versions.reduce((m, v) => Math.max(m, v.id), 0) + 1;
        this.set({ versions, loaded: true });
      },
      (err) => this.set({ loaded: true, problem: `the history could not be read (${String(err)}); versions are kept only until the page closes` }),
    );
  }

  getState = (): HistoryState => this.state.getState();
  private set(patch: Partial<HistoryState>): void {
    this.state.setState(patch);
  }
  get versions(): Version[] {
    return this.getState().versions;
  }
  /** A version's behaviour key, computed once. */
  keyOf(v: Version): string {
    let k = this.keys.get(v.id);
    if (k === undefined) {
      k = behaviourKey(v.json);
      this.keys.set(v.id, k);
    }
    return k;
  }
  find(id: number): Version | undefined {
    return this.versions.find((v) => v.id === id);
  }

  /** An autosave point: the document's text and the graph's name. Saves are taken in order. */
  record(json: string, graph: string): Promise<void> {
    this.chain = this.chain.then(() => this.ready).then(() => this.take(json, graph));
    return this.chain;
  }

  private async take(json: string, graph: string): Promise<void> {
    const from = this.restoring?.json === json ? this.restoring.from : undefined;
    this.restoring = null;
    const last = this.versions[this.versions.length - 1];
    const r = append(this.versions, { json, graph, at: this.now(), ...(from !== undefined ? { restoredFrom: from } : {}) }, this.nextId, this.opened);
    // the first save of this page, or of a graph opened since, is what was opened: kept apart
    if (!r.added) {
      this.opened ??= last?.id;
      return;
    }
    if (this.opened === undefined || last?.graph !== graph) this.opened = r.added.id;
    this.nextId++;
    const known = this.measured(this.keyOf(r.added));
    const added: Version = { ...r.added, ...known };
    let list = r.list.map((v) => (v.id === added.id ? added : v));
    const dropped = overLimit(list, this.limits);
    list = list.filter((v) => !dropped.includes(v.id));
    this.set({ versions: list, picked: this.getState().picked.filter((id) => !dropped.includes(id)) });
    await this.persist([added], [...dropped, ...(r.replaced ? [r.replaced.id] : [])]);
    this.forgetJobs();
    if (this.runTimer) clearTimeout(this.runTimer);
    this.runTimer = null;
    if (added.run) return;
    // an older version's run is stale now; the newest is run once it has stayed the newest
    if (this.run && this.run.key !== this.keyOf(added)) {
      this.run.job.cancel();
      this.run = null;
    }
    this.set({ running: [this.keyOf(added)] });
    this.runTimer = setTimeout(() => {
      this.runTimer = null;
      const newest = this.versions[this.versions.length - 1];
      if (newest && !newest.run) this.startRun(newest);
    }, this.runDelayMs);
  }

  /** Measurements already made for a behaviour key. */
  private measured(key: string): Pick<Version, 'run' | 'push'> {
    const out: Pick<Version, 'run' | 'push'> = {};
    for (const v of this.versions) {
      if (this.keyOf(v) !== key) continue;
      if (v.run && !out.run) out.run = v.run;
      if (v.push && !out.push) out.push = v.push;
    }
    return out;
  }

  private startRun(v: Version): void {
    const key = this.keyOf(v);
    if (this.run?.key === key) return;
    this.run?.job.cancel();
    const job = this.measurer.submit('run', v.json, this.runSeconds);
    this.run = { key, job };
    this.set({ running: [key] });
    void this.settle(job, key, 'run', (json) => runSummary(JSON.parse(json)));
  }

  /** Asks for a push test of version `id` (also done when a version is named). */
  requestPush(id: number): void {
    const v = this.find(id);
    if (!v || v.push?.ok) return;
    const key = this.keyOf(v);
    if (this.pushes.has(key)) return;
    const job = this.measurer.submit('push', v.json, this.pushConfig);
    this.pushes.set(key, job);
    this.set({ pushing: [...this.pushes.keys()] });
    void this.settle(job, key, 'push', (json) => pushSummary(JSON.parse(json)));
  }

  private async settle<T>(job: Job, key: string, what: 'run' | 'push', read: (json: string) => T): Promise<void> {
    let m: Measured<T>;
    try {
      m = { ok: true, value: read(await job.result) };
    } catch (err) {
      if (err instanceof Cancelled) return;
      m = { ok: false, error: err instanceof Error ? err.message : String(err) };
    }
    if (what === 'run') {
      if (this.run?.job === job) this.run = null;
      this.set({ running: this.run ? [this.run.key] : [] });
    } else {
      this.pushes.delete(key);
      this.set({ pushing: [...this.pushes.keys()] });
    }
    const changed: Version[] = [];
    const versions = this.versions.map((v) => {
      if (this.keyOf(v) !== key) return v;
      const next = { ...v, [what]: m };
      changed.push(next);
      return next;
    });
    this.set({ versions });
    await this.persist(changed, []);
  }

  /** Jobs whose versions are all gone are cancelled. */
  private forgetJobs(): void {
    const keys = new Set(this.versions.map((v) => this.keyOf(v)));
    for (const [key, job] of this.pushes) {
      if (keys.has(key)) continue;
      job.cancel();
      this.pushes.delete(key);
    }
    if (this.run && !keys.has(this.run.key)) {
      this.run.job.cancel();
      this.run = null;
    }
    this.set({ running: this.run ? [this.run.key] : [], pushing: [...this.pushes.keys()] });
  }

  /** Names a version (an empty name unnames it); a named version gets its push test. */
  rename(id: number, label: string): Promise<void> {
    const name = label.trim().slice(0, 80);
    let changed: Version | null = null;
    const versions = this.versions.map((v) => {
      if (v.id !== id) return v;
      const { label: _old, ...rest } = v;
      changed = name ? { ...rest, label: name } : rest;
      return changed;
    });
    if (!changed) return Promise.resolve();
    this.set({ versions });
    if (name) this.requestPush(id);
    return this.persist([changed], []);
  }

  /** The version to restore; the save that follows is recorded as its restore. */
  beginRestore(id: number): Version | null {
    const v = this.find(id);
    if (v) this.restoring = { json: v.json, from: id };
    return v ?? null;
  }

  /** Picks a version for the diff (two at most: a third replaces the older pick). */
  togglePick(id: number): void {
    const picked = this.getState().picked;
    this.set({ picked: picked.includes(id) ? picked.filter((x) => x !== id) : [...picked, id].slice(-2) });
  }

  /** Shows the diff of the two picked versions (one picked: it against the newest). */
  showDiff(): void {
    const picked = this.getState().picked;
    const newest = this.versions[this.versions.length - 1];
    const ids = picked.length === 1 && newest ? [picked[0], newest.id] : picked;
    if (ids.length !== 2 || ids[0] === ids[1]) return;
    const [from, to] = [...ids].sort((a, b) => a - b);
    this.set({ diff: { from, to } });
  }

  exitDiff(): void {
    this.set({ diff: null });
  }

  private async persist(put: Version[], remove: number[]): Promise<void> {
    try {
      if (remove.length) await this.storage.remove(remove);
      if (put.length) await this.storage.put(put);
    } catch (err) {
      this.set({ problem: `the history could not be saved (${String(err)}); versions are kept only until the page closes` });
    }
  }

  dispose(): void {
    if (this.runTimer) clearTimeout(this.runTimer);
    this.measurer.dispose();
  }
}
