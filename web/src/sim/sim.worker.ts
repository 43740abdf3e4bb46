/**
 * The simulation worker: a thin facade over the wasm `Sim`.
 *
 * It forwards intents (play, pause, step, reset, speed, push, drag, graph swaps) to the
 * core and posts frames (one transferred binary batch per post: poses, watched values and
 * clocks of every frame stepped; see FrameBatch). It knows nothing about
 * physics or graph semantics; the only logic here is real-time pacing (see pacing.ts).
 */
import init, { Sim, validate_json } from '../wasm/sim_core.js';
import { Pacer, stepWithinBudget } from './pacing';
import { parseBodies } from './poses';
import { HistoryRecorder } from './history';
import { errorMessage, type ErrorStage, type FrameLayout, type FromWorker, type ToWorker } from './protocol';
import type { ActiveController } from '../document/coreTypes';

/** Most work one tick may do before the rest of the backlog is dropped (ms). */
const TICK_BUDGET_MS = 30;

let sim: Sim | null = null;
let pacer = new Pacer({ frameDt: 1 / 60 });
let playing = false;
let speed = 1;
let lastTick: number | null = null;
let seq = 0;
let dragBody: string | null = null;
/** The core trapped (panicked): nothing more is asked of it; the page starts a new worker. */
let broken = false;
const history = new HistoryRecorder();

function post(msg: FromWorker, transfer: Transferable[] = []): void {
  self.postMessage(msg, { transfer });
}

function fail(stage: ErrorStage, err: unknown): void {
  if (err instanceof WebAssembly.RuntimeError) throw err; // a trap, not a refusal: see answerFailure
  post({ type: 'error', stage, message: errorMessage(err) });
}

function describe(s: Sim): {
  bodies: ReturnType<typeof parseBodies>;
  animHz: number;
  layout: FrameLayout;
  character: string;
  world: string;
} {
  const animHz = s.anim_hz();
  pacer = new Pacer({ frameDt: 1 / animHz, maxFramesPerTick: Math.max(8, Math.ceil(animHz / 4)) });
  const layout: FrameLayout = { watch: JSON.parse(s.watch_json()), clocks: JSON.parse(s.clock_nodes_json()) };
  return { bodies: parseBodies(s.bodies_json()), animHz, layout, character: s.character_json(), world: s.world_json() };
}

/** The current frame, for the timeline. */
function capture(s: Sim): void {
  history.add(s.time(), s.poses(), s.watch_values(), s.clock_values());
}

/** The graph's inputs and their current values. */
function postInputs(s: Sim): void {
  post({ type: 'inputs', inputs: JSON.parse(s.inputs_json()) });
}

function postFrame(reply: number | null, dropped = 0): void {
  if (!sim) return;
  // the frames stepped since the last post, or the current one (after a reset, a swap)
  if (history.empty) capture(sim);
  const frames = history.take();
  let sensors: string | null = null;
  let fell = false;
  let controller: ActiveController | null = null;
  try {
    sensors = sim.sensors_json();
    fell = sim.fell();
    controller = JSON.parse(sim.active_controller_json()) as ActiveController | null;
  } catch {
    /* sensors are informational; a failure here must not stop frames */
  }
  post(
    { type: 'frame', seq: ++seq, reply, time: sim.time(), sensors, fell, controller, playing, dropped, frames },
    [frames.times.buffer, frames.poses.buffer, frames.values.buffer, frames.clocks.buffer] as ArrayBuffer[],
  );
}

/** Runs up to `frames` frames within the tick budget; on a blow-up pauses and reports it.
 *  Returns how many frames were stepped. */
function advance(frames: number, budgetMs = TICK_BUDGET_MS): number {
  if (!sim || frames <= 0) return 0;
  const s = sim;
  let done = 0;
  try {
    // count in the callback so the frames before a blow-up are counted too
    stepWithinBudget(
      frames,
      () => {
        s.step_frames(1);
        done++;
        capture(s);
      },
      () => performance.now(),
      budgetMs,
    );
  } catch (err) {
    playing = false;
    pacer.reset();
    fail('step', err);
  }
  return done;
}

const ACCEPTED = JSON.stringify({ ok: true, errors: [], warnings: [] });
const refusedWith = (message: string) => JSON.stringify({ ok: false, errors: [{ message }], warnings: [] });

/** The core's report on `graph`; with `swap`, a graph that compiles replaces the running
 *  one in the same step (compiled once). A refused swap is explained by the full report. */
function checkGraph(graph: string, swap: boolean): string {
  try {
    if (swap && sim) {
      try {
        sim.load_graph(graph);
      } catch (err) {
        if (err instanceof WebAssembly.RuntimeError) throw err;
        const report = validate_json(graph);
        return (JSON.parse(report) as { ok?: boolean }).ok === true ? refusedWith(errorMessage(err)) : report;
      }
      post({ type: 'graph-loaded', ...describe(sim) });
      postInputs(sim);
      postFrame(null);
      return ACCEPTED;
    }
    return validate_json(graph);
  } catch (err) {
    if (err instanceof WebAssembly.RuntimeError) throw err;
    return refusedWith(`the core could not check the graph: ${errorMessage(err)}`);
  }
}

const ready: Promise<void> = init({ module_or_path: new URL('../wasm/sim_core_bg.wasm', import.meta.url) }).then(
  () => undefined,
);
ready.catch(() => {}); // reported when the first graph arrives, not as an unhandled rejection
post({ type: 'started' });

async function handle(msg: ToWorker): Promise<void> {
  if (msg.type === 'init') {
    try {
      await ready;
    } catch (err) {
      fail('load', `the simulation core (wasm) failed to load: ${errorMessage(err)}`);
      return;
    }
    try {
      sim?.free();
      sim = null;
      sim = new Sim(msg.graph);
      history.clear();
      post({ type: 'ready', ...describe(sim) });
      postInputs(sim);
      postFrame(null);
    } catch (err) {
      fail('graph', err);
    }
    return;
  }
  if (msg.type === 'open-graph') {
    // the old simulation stays until the new graph is known to compile
    let next: Sim;
    try {
      next = new Sim(msg.graph);
    } catch (err) {
      fail('graph', err);
      return;
    }
    sim?.free();
    sim = next;
    history.clear();
    dragBody = null;
    post({ type: 'graph-loaded', ...describe(sim) });
    postInputs(sim);
    playing = true;
    lastTick = performance.now();
    postFrame(null);
    return;
  }
  if (msg.type === 'check') {
    post({ type: 'report', id: msg.id, report: checkGraph(msg.graph, msg.swap) });
    return;
  }
  if (!sim) return; // nothing to drive yet; the init error has been reported
  switch (msg.type) {
    case 'load-graph':
      try {
        sim.load_graph(msg.graph);
        post({ type: 'graph-loaded', ...describe(sim) });
        postInputs(sim);
        postFrame(null);
      } catch (err) {
        fail('graph', err);
      }
      return;
    case 'tick': {
      const now = performance.now();
      let dropped = 0;
      if (playing && lastTick !== null) {
        const r = pacer.tick((now - lastTick) / 1000, speed);
        // frames owed beyond the cap or the budget are dropped: the sim runs slower than asked
        dropped = r.dropped + (r.frames - advance(r.frames));
      }
      lastTick = playing ? now : null;
      postFrame(msg.id, dropped);
      return;
    }
    case 'play':
      playing = true;
      lastTick = performance.now();
      postFrame(null);
      return;
    case 'pause':
      playing = false;
      lastTick = null;
      pacer.reset();
      postFrame(null);
      return;
    case 'step':
      playing = false;
      lastTick = null;
      pacer.reset();
      advance(msg.frames, Infinity);
      postFrame(null);
      return;
    case 'reset':
      sim.reset();
      history.clear();
      pacer.reset();
      if (dragBody) sim.clear_drag();
      dragBody = null;
      lastTick = playing ? performance.now() : null;
      postInputs(sim);
      postFrame(null);
      return;
    case 'speed':
      speed = msg.speed;
      return;
    case 'push':
      if (msg.at === undefined) sim.push(msg.body, msg.force[0], msg.force[1], msg.force[2], msg.duration);
      else sim.push_at(msg.body, msg.force[0], msg.force[1], msg.force[2], msg.at, msg.duration);
      return;
    case 'drag':
      if (dragBody && dragBody !== msg.body) sim.clear_drag();
      dragBody = msg.body;
      sim.set_drag(msg.body, msg.force[0], msg.force[1], msg.force[2]);
      return;
    case 'drag-clear':
      dragBody = null;
      sim.clear_drag();
      return;
    case 'set-input':
      try {
        sim.set_input(msg.name, msg.value);
      } finally {
        postInputs(sim); // a refused value: the page's slider goes back to the core's
      }
      return;
  }
}

/** Answers an intent that failed; whatever fails while answering is reported, never thrown
 *  (a throw here would leave the queue rejected and the worker deaf for good). */
function answerFailure(msg: ToWorker, err: unknown): void {
  const fatal = err instanceof WebAssembly.RuntimeError;
  if (fatal) {
    // a trap (a panic in the core): the wasm instance may be inconsistent from here on
    playing = false;
    broken = true;
  }
  try {
    post({ type: 'error', stage: msg.type === 'init' ? 'load' : fatal ? 'crash' : 'intent', message: errorMessage(err), fatal });
    // a failed intent still answers a tick so the UI's tick token is released
    if (msg.type === 'tick' && !broken) postFrame(msg.id);
  } catch (again) {
    try {
      post({ type: 'error', stage: 'crash', message: `${errorMessage(err)}; then, answering it: ${errorMessage(again)}`, fatal: true });
    } catch {
      /* nothing more can be said from here; the page's watchdog notices the silence */
    }
  }
}

// Handle messages strictly in order, even across the async init; the chain never rejects.
let queue: Promise<void> = Promise.resolve();
self.onmessage = (e: MessageEvent<ToWorker>) => {
  const msg = e.data;
  queue = queue.then(async () => {
    try {
      if (msg.type === 'ping') post({ type: 'pong', id: msg.id });
      else if (!broken) await handle(msg);
    } catch (err) {
      answerFailure(msg, err);
    }
  });
};
