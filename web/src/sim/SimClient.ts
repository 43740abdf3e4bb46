/**
 * The UI side of the simulation: owns the worker, sends intents, keeps the latest frame.
 *
 * Its snapshot and its live values are zustand vanilla stores (React reads them with
 * `useStore`). Flow control: while playing,
 * one `tick` is in flight at a time, sent from requestAnimationFrame, so the worker posts
 * one frame per displayed frame and a slow worker cannot build up a queue.
 */
import { createStore } from 'zustand/vanilla';
import { RateMeter } from './pacing';
import { Watchdog, WATCHDOG_CHECK_MS } from './watchdog';
import { checkPoseBuffer, POSE_STRIDE, posesByName, type Pose } from './poses';
import { KeptFrames } from './kept';
import { markOnce, STARTUP_MARKS } from '../startup/marks';
import { clockValue, portValue, type TimelineFrame } from './timeline';
import type { ActiveController } from '../document/coreTypes';
import {
  errorMessage,
  type BodyInfo,
  type ErrorStage,
  type FrameMsg,
  type FromWorker,
  type InputInfo,
  type ToWorker,
  type Vec3,
} from './protocol';

export type SimStatus = 'loading' | 'ready' | 'error';

export interface SimError {
  id: number;
  stage: ErrorStage;
  message: string;
}

/** What the React UI renders; a new object whenever something visible changes. */
export interface SimSnapshot {
  status: SimStatus;
  playing: boolean;
  speed: number;
  time: number;
  animHz: number;
  bodies: BodyInfo[];
  /** Bumped when the body list changes (new graph), so the viewport rebuilds meshes. */
  bodiesVersion: number;
  /** The running world as the core reports it (`Sim.world_json()`: `mnet-world/1`), '' until known. */
  world: string;
  sensors: Record<string, unknown> | null;
  fell: boolean;
  /** The controller of a sequence running now (`Sim.active_controller_json()`), or null. */
  controller: ActiveController | null;
  /** Measured sim seconds per wall second while playing, null when unknown. */
  realtime: number | null;
  /** Frames were dropped lately and the sim runs clearly slower than asked: this machine
   *  cannot run the chosen speed. */
  lagging: boolean;
  errors: SimError[];
  graphName: string;
  /** Time of the kept frame being viewed (timeline scrubbing), or null: live. */
  scrub: number | null;
  /** Why the core in the worker refused to run the graph sent last (a graph `validate`
   *  accepts can still be refused, e.g. one whose pose at time 0 is not finite), or null
   *  once a graph loads. */
  refused: string | null;
  /** The running graph's inputs and their values (as the core last reported them). */
  inputs: InputInfo[];
}

/** A node output's live value: a number, a boolean or a vec3. */
export type OutputValue = number | boolean | [number, number, number];

export interface LatestFrame {
  seq: number;
  time: number;
  poses: Float32Array;
}

/** The worker's answer to `checkGraph`: the core's report (JSON), `restarted` when the
 *  worker was replaced before it answered (ask again), null when there is no worker. */
export type GraphCheck = { report: string } | { restarted: true } | null;

/** How long the worker may take to report that the core is loaded. */
const LOAD_TIMEOUT_MS = 20000;
/** The live values on the sockets follow the simulation at most this often (ms): they are
 *  for reading, and each update re-renders what shows them. */
const VALUES_EVERY_MS = 100;

export const newSimWorker = (): Worker => new Worker(new URL('./sim.worker.ts', import.meta.url), { type: 'module', name: 'sim' });

export class SimClient {
  private worker: Worker | null = null;
  /** What the UI renders (see SimSnapshot). */
  readonly state;
  private tickId = 0;
  private inFlight: number | null = null;
  private raf = 0;
  private errorId = 0;
  private loadTimer: ReturnType<typeof setTimeout> | null = null;
  private rate = new RateMeter(1);
  private sensorsText: string | null = null;
  private pendingGraphName: string | null = null;
  private lastDrop = -Infinity;
  /** Latest frame, read by the viewport every animation frame (not React state). */
  latest: LatestFrame | null = null;
  /** The frame whose values the editor's sockets show: the scrubbed one, else the latest
   *  at most every VALUES_EVERY_MS; a store of its own so only what shows them re-renders. */
  readonly values = createStore<TimelineFrame | null>()(() => null);
  private lastValues = -Infinity;
  /** The last 30 s of simulated frames (scrubbing, the scope, recordings). */
  private kept = new KeptFrames();
  readonly timeline = this.kept.timeline;
  /** Called with every simulated frame as it arrives (see KeptFrames.subscribe). */
  readonly subscribeFrames = this.kept.subscribe;
  private scrubSeq = 0;
  /** The character file of the running simulation (`Sim.character_json()`), for exports. */
  character = '';
  /** The last graph the worker accepted: what a restarted worker runs. */
  private goodGraph: string | null = null;
  /** Graphs sent and not yet answered, oldest first (the worker answers in order). */
  private sentGraphs: string[] = [];
  private checkId = 0;
  private checks = new Map<number, { swap: boolean; resolve: (r: GraphCheck) => void }>();
  private watchdog: Watchdog | null = null;
  private watchTimer: ReturnType<typeof setInterval> | null = null;
  /** Restarts so far (the alert counts them). */
  restarts = 0;
  private onStarted: () => void = () => {};
  /** Resolves once the first worker's script runs (or it failed to start): the page holds
   *  its heavy first render until then, since Chromium hands a new worker its script on the
   *  page's main thread, and a long task there would hold the worker (and the core's
   *  download and compile) back. */
  readonly started = new Promise<void>((resolve) => (this.onStarted = resolve));

  constructor(
    private graphJson: string | null,
    graphName: string,
    private makeWorker: () => Worker = newSimWorker,
  ) {
    this.state = createStore<SimSnapshot>()(() => ({
      status: 'loading',
      playing: false,
      speed: 1,
      time: 0,
      animHz: 60,
      bodies: [],
      bodiesVersion: 0,
      world: '',
      sensors: null,
      fell: false,
      controller: null,
      realtime: null,
      lagging: false,
      errors: [],
      graphName,
      scrub: null,
      refused: null,
      inputs: [],
    }));
  }

  // ---- store -------------------------------------------------------------------------
  subscribe = (fn: () => void): (() => void) => this.state.subscribe(() => fn());
  getSnapshot = (): SimSnapshot => this.state.getState();
  private get snap(): SimSnapshot {
    return this.state.getState();
  }
  private set(patch: Partial<SimSnapshot>): void {
    this.state.setState(patch);
  }

  // ---- lifecycle ---------------------------------------------------------------------
  start(): void {
    if (this.worker) return;
    if (this.graphJson === null) {
      this.addError('graph', `no graph to load: graphs/${this.snap.graphName}.json was not found in the build`);
      this.onStarted();
      return;
    }
    try {
      this.worker = this.makeWorker();
    } catch (err) {
      this.addError('load', `the simulation worker could not be started: ${errorMessage(err)}`);
      this.onStarted();
      return;
    }
    markOnce(STARTUP_MARKS.workerStart);
    const worker = this.worker;
    worker.onmessage = (e: MessageEvent<FromWorker>) => {
      if (this.worker === worker) this.onMessage(e.data);
    };
    worker.onerror = (e: ErrorEvent) => {
      e.preventDefault();
      this.onStarted();
      if (this.worker !== worker) return;
      const detail = e.message ? `: ${e.message}` : ' (the worker script or the wasm module did not load)';
      if (this.snap.status === 'ready') return this.restart(`the simulation worker failed${detail}`);
      this.addError('load', `the simulation worker failed${detail}`);
      this.stopLoop();
    };
    this.watchdog = new Watchdog(
      (id) => this.worker?.postMessage({ type: 'ping', id } satisfies ToWorker),
      (ms) => this.restart(`the simulation did not answer for ${(ms / 1000).toFixed(1)} s`),
    );
    this.watchTimer ??= setInterval(() => {
      if (this.snap.status === 'ready') this.watchdog?.check();
    }, WATCHDOG_CHECK_MS);
    this.worker.onmessageerror = () => this.addError('intent', 'a message from the simulation worker could not be read');
    this.loadTimer = setTimeout(() => {
      if (this.snap.status === 'loading') {
        this.addError('load', `the simulation core did not load within ${LOAD_TIMEOUT_MS / 1000} s`);
      }
    }, LOAD_TIMEOUT_MS);
    this.send({ type: 'init', graph: this.graphJson });
  }

  /**
   * Ends a hung or crashed worker and starts a new one with the last graph the core
   * accepted, from its initial pose, paused; says so in the alerts. The document is not
   * touched: the designer's graph stays as it is.
   */
  private restart(reason: string): void {
    this.stopLoop();
    if (this.loadTimer) clearTimeout(this.loadTimer);
    this.worker?.terminate();
    this.worker = null;
    this.watchdog = null;
    this.sentGraphs = [];
    this.pendingGraphName = null; // the name stays that of the graph it runs
    this.answerChecks({ restarted: true });
    this.restarts++;
    if (this.goodGraph !== null) this.graphJson = this.goodGraph;
    this.latest = null;
    this.set({ status: 'loading', playing: false, realtime: null, scrub: null });
    this.addError('crash', `${reason}. A new simulation was started with the last graph it accepted, from the initial pose (restart ${this.restarts}).`);
    this.start();
    if (this.snap.speed !== 1) this.send({ type: 'speed', speed: this.snap.speed });
  }

  /** Debug hook: ends the worker without telling anyone, as a crash would (the watchdog's test). */
  killWorkerForTest(): void {
    this.worker?.terminate();
  }

  private answerChecks(r: GraphCheck): void {
    const pending = [...this.checks.values()];
    this.checks.clear();
    pending.forEach((c) => c.resolve(r));
  }

  dispose(): void {
    this.answerChecks(null);
    this.stopLoop();
    if (this.watchTimer) clearInterval(this.watchTimer);
    this.watchTimer = null;
    if (this.loadTimer) clearTimeout(this.loadTimer);
    this.worker?.terminate();
    this.worker = null;
  }

  private send(msg: ToWorker): void {
    if (!this.worker) return;
    // the graphs the worker will answer with graph-loaded/ready or a refusal
    if (msg.type === 'init' || msg.type === 'load-graph' || msg.type === 'open-graph' || (msg.type === 'check' && msg.swap)) {
      this.sentGraphs.push(msg.graph);
    }
    this.worker.postMessage(msg);
    this.watchdog?.sent();
  }

  private addError(stage: ErrorStage, message: string): void {
    const errors = [...this.snap.errors.filter((e) => e.message !== message), { id: ++this.errorId, stage, message }];
    const status: SimStatus =
      stage === 'load' || (stage === 'graph' && this.snap.status !== 'ready' && this.restarts === 0) ? 'error' : this.snap.status;
    this.set({ errors: errors.slice(-5), status, ...(stage === 'step' ? { playing: false } : {}) });
  }

  dismissError(id: number): void {
    this.set({ errors: this.snap.errors.filter((e) => e.id !== id) });
  }

  private onMessage(msg: FromWorker): void {
    switch (msg.type) {
      case 'started':
        this.onStarted();
        return;
      case 'ready':
      case 'graph-loaded': {
        if (msg.type === 'ready') markOnce(STARTUP_MARKS.coreReady);
        if (this.loadTimer) clearTimeout(this.loadTimer);
        // a hot swap keeps the character: the meshes are rebuilt only if the bodies changed
        const same = msg.type === 'graph-loaded' && JSON.stringify(msg.bodies) === JSON.stringify(this.snap.bodies);
        if (!same) this.latest = null;
        this.kept.setLayout(msg.layout);
        this.character = msg.character ?? '';
        this.goodGraph = this.sentGraphs.shift() ?? this.goodGraph;
        this.set({
          status: 'ready',
          bodies: msg.bodies,
          bodiesVersion: this.snap.bodiesVersion + (same ? 0 : 1),
          world: msg.world ?? '',
          animHz: msg.animHz,
          graphName: this.pendingGraphName ?? this.snap.graphName,
          // a graph that loads replaces the errors of the graph it replaced
          errors: this.snap.errors.filter((e) => e.stage !== 'graph' && e.stage !== 'step'),
          refused: null,
        });
        return;
      }
      case 'frame':
        this.onFrame(msg);
        return;
      case 'pong':
        this.watchdog?.pong(msg.id);
        return;
      case 'inputs':
        this.set({ inputs: msg.inputs });
        return;
      case 'report': {
        const c = this.checks.get(msg.id);
        if (!c) return;
        this.checks.delete(msg.id);
        // a refused swap: its graph gets no graph-loaded
        if (c.swap && !reportAccepts(msg.report)) this.sentGraphs.shift();
        c.resolve({ report: msg.report });
        return;
      }
      case 'error':
        if (msg.fatal) return this.restart(`the simulation core crashed (${msg.message})`);
        if (msg.stage === 'graph' || (msg.stage === 'load' && this.snap.status === 'loading')) this.sentGraphs.shift();
        if (msg.stage === 'graph') this.set({ refused: msg.message });
        this.addError(msg.stage, msg.message);
        return;
    }
  }

  private onFrame(f: FrameMsg): void {
    if (f.reply !== null && f.reply === this.inFlight) this.inFlight = null;
    const b = f.frames;
    const n = b.times.length;
    try {
      if (!n) throw new Error('a frame message without frames');
      checkPoseBuffer(b.poses, n * this.snap.bodies.length);
    } catch (err) {
      this.addError('intent', errorMessage(err));
      return;
    }
    // the current frame is the batch's last: its poses are drawn, without a copy
    const stride = this.snap.bodies.length * POSE_STRIDE;
    this.latest = { seq: f.seq, time: f.time, poses: b.poses.subarray((n - 1) * stride) };
    this.onFrames(f);
    if (f.playing) this.rate.add(performance.now() / 1000, f.time);
    else this.rate.clear();
    const now = performance.now();
    if (f.dropped > 0) this.lastDrop = now;
    const rate = this.rate.rate;
    // dropped frames lately and clearly slower than asked (a drop now and then is noise)
    const lagging = f.playing && now - this.lastDrop < 1000 && rate !== null && rate < this.snap.speed * 0.9;
    const s = this.snap;
    const changed =
      f.time !== s.time ||
      f.playing !== s.playing ||
      f.fell !== s.fell ||
      f.controller?.name !== s.controller?.name ||
      f.controller?.weight !== s.controller?.weight ||
      f.sensors !== this.sensorsText ||
      lagging !== s.lagging;
    // e.g. a tick at 1/16x that stepped nothing: no new snapshot, no React render
    if (changed) {
      this.sensorsText = f.sensors;
      let sensors: Record<string, unknown> | null = s.sensors;
      if (f.sensors) {
        try {
          sensors = JSON.parse(f.sensors) as Record<string, unknown>;
        } catch {
          sensors = null;
        }
      }
      this.set({ time: f.time, playing: f.playing, sensors, fell: f.fell, controller: f.controller ?? null, realtime: rate, lagging });
    }
    // frames arrive in order, so the last one tells whether the worker is playing
    if (f.playing) this.startLoop();
    else this.stopLoop();
  }

  private onFrames(f: FrameMsg): void {
    this.kept.add(f.frames);
    // a reset (or a new graph) drops the kept frames: nothing left to scrub to
    if (this.snap.scrub !== null && this.timeline.last && this.snap.scrub > this.timeline.last.time) this.set({ scrub: null });
    // while playing at most ~10 Hz; a frame after an intent (step, reset, swap) always
    const now = performance.now();
    if (this.snap.scrub === null && (f.reply === null || now - this.lastValues >= VALUES_EVERY_MS)) {
      this.lastValues = now;
      this.values.setState(this.timeline.last, true);
    }
  }

  // ---- timeline -----------------------------------------------------------------------
  /** Shows the kept frame nearest to `time` (pausing the sim); the scope follows. */
  scrubTo(time: number): void {
    const f = this.timeline.at(time);
    if (!f) return;
    if (this.snap.playing) this.pause();
    this.scrubSeq++;
    this.set({ scrub: f.time });
    this.values.setState(f, true);
  }
  /** Back to the live simulation ("now"); `play`: and run on from there. */
  live(play = false): void {
    if (this.snap.scrub !== null) {
      this.set({ scrub: null });
      this.values.setState(this.timeline.last, true);
    }
    if (play) this.play();
  }
  /** The frame being viewed: the scrubbed one, else the latest. */
  shownFrame(): TimelineFrame | null {
    return this.kept.frameAt(this.snap.scrub);
  }
  /** What the viewport draws: the scrubbed frame, else the latest. */
  shown(): LatestFrame | null {
    const f = this.snap.scrub === null ? null : this.shownFrame();
    return f ? { seq: -this.scrubSeq, time: f.time, poses: f.poses } : this.latest;
  }
  /** The local time a trajectory node read its curve at in the frame being viewed. */
  clockOf(node: string): number | null {
    const f = this.shownFrame();
    return f ? clockValue(f, node) : null;
  }

  /** The value of an output ("node.port") the sockets show now (see `values`), or undefined. */
  valueOf(ref: string): OutputValue | undefined {
    const f = this.values.getState();
    return f ? portValue(f, ref) : undefined;
  }

  // ---- tick loop (while playing) ------------------------------------------------------
  private loop = (): void => {
    this.raf = requestAnimationFrame(this.loop);
    if (this.inFlight === null) {
      this.inFlight = ++this.tickId;
      this.send({ type: 'tick', id: this.inFlight });
    }
  };
  private startLoop(): void {
    if (!this.raf) this.raf = requestAnimationFrame(this.loop);
  }
  private stopLoop(): void {
    if (this.raf) cancelAnimationFrame(this.raf);
    this.raf = 0;
    this.inFlight = null;
  }

  // ---- intents -----------------------------------------------------------------------
  get canDrive(): boolean {
    return this.snap.status === 'ready';
  }
  play(): void {
    if (!this.canDrive) return;
    if (this.snap.scrub !== null) this.live();
    this.send({ type: 'play' });
    this.set({ playing: true });
    this.startLoop();
  }
  /** Pauses; `playing` turns false with the worker's paused frame, which follows the reply
   *  to any tick still in flight, so the time shown once paused is final. */
  pause(): void {
    if (!this.canDrive) return;
    this.send({ type: 'pause' });
    this.stopLoop();
    this.set({ realtime: null });
  }
  togglePlay(): void {
    if (this.snap.playing) this.pause();
    else this.play();
  }
  step(frames = 1): void {
    if (!this.canDrive) return;
    this.live();
    this.stopLoop();
    this.send({ type: 'step', frames });
    this.set({ playing: false, realtime: null });
  }
  reset(): void {
    if (!this.canDrive) return;
    this.live();
    this.rate.clear();
    this.send({ type: 'reset' });
    this.set({ errors: this.snap.errors.filter((e) => e.stage !== 'step') });
  }
  setSpeed(speed: number): void {
    this.send({ type: 'speed', speed });
    this.rate.clear();
    this.set({ speed, realtime: null });
  }
  /** A push from now, or from sim time `at` (a repeatable test after a reset). */
  push(body: string, force: Vec3, duration: number, at?: number): void {
    if (this.canDrive) this.send({ type: 'push', body, force, duration, ...(at === undefined ? {} : { at }) });
  }
  setDrag(body: string, force: Vec3): void {
    // a drag pushes the live character: show it, not a frame of the past
    if (this.snap.scrub !== null) this.live();
    if (this.canDrive) this.send({ type: 'drag', body, force });
  }
  clearDrag(): void {
    if (this.canDrive) this.send({ type: 'drag-clear' });
  }
  /** Sets a graph input from the next frame on; shown at once, and the core's answer (its
   *  value, or the old one with an alert when refused) follows. */
  setInput(name: string, value: number): void {
    if (!this.canDrive) return;
    this.set({ inputs: this.snap.inputs.map((i) => (i.name === name ? { ...i, value } : i)) });
    this.send({ type: 'set-input', name, value });
  }
  /** Hot-swaps the graph; the name shown changes only once the core accepts it. */
  loadGraph(json: string, name: string): void {
    this.graphJson = json;
    this.pendingGraphName = name;
    if (!this.worker) {
      this.set({ status: 'loading', errors: [], graphName: name });
      this.start();
    } else this.send({ type: 'load-graph', graph: json });
  }

  /** Starts a fresh simulation of another graph (the gallery, an imported file) from its
   *  initial pose, playing; the name shown changes once the core accepts it. */
  openGraph(json: string, name: string): void {
    this.graphJson = json;
    this.pendingGraphName = name;
    this.live();
    if (!this.worker) {
      this.set({ status: 'loading', errors: [], graphName: name });
      this.start();
    } else this.send({ type: 'open-graph', graph: json });
  }

  /**
   * The core in the worker checks an edited version of the open graph and, with `swap`,
   * hot-swaps it when it accepts it: one compile for the check and the swap. Resolves with
   * the core's report (see GraphCheck).
   */
  checkGraph(json: string, swap: boolean): Promise<GraphCheck> {
    if (!this.worker) return Promise.resolve(null);
    if (swap) this.graphJson = json;
    const id = ++this.checkId;
    return new Promise((resolve) => {
      this.checks.set(id, { swap, resolve });
      this.send({ type: 'check', id, graph: json, swap });
    });
  }

  /** Poses of the latest frame by body name (debug hook, readouts). */
  poses(): Record<string, Pose> | null {
    if (!this.latest) return null;
    return posesByName(this.snap.bodies, this.latest.poses);
  }
}

function reportAccepts(report: string): boolean {
  try {
    return (JSON.parse(report) as { ok?: unknown }).ok === true;
  } catch {
    return false;
  }
}
