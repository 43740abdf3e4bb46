// Crowd throughput: many walkers in one rapier world, natively (`mnet crowd --json`) and in
// wasm in Node (the `Crowd` binding of web/src/wasm). Reports characters x real time
// (characters * sim seconds / wall seconds) at a few crowd sizes and the largest crowd that
// still runs in real time at the graph's physics rate (1200 Hz for graphs/walk.json).
// Every measurement is a fresh crowd timed from time 0 for BENCH_CROWD_SECONDS sim seconds.
//
// Needs the native build (sim-core/target/release/mnet) and the wasm build (web/src/wasm).
// Run alone: node scripts/lib/bench-crowd.mjs (builds both first, prints one JSON object).
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { performance } from 'node:perf_hooks';
import { pathToFileURL } from 'node:url';
import { ROOT, fail, info } from './util.mjs';
import { MNET } from './steps.mjs';
import { loadWasm } from './bench-wasm.mjs';

const GRAPH = 'graphs/walk.json';
const SIZES = [1, 5, 10, 20];
/** The core's limit on characters (sim::crowd::MAX_CHARACTERS). */
const MAX_CHARACTERS = 1000;

/** `mnet crowd` for `n` characters: its report. */
function nativeRun(graph, n, seconds) {
  const args = ['crowd', graph, '--characters', String(n), '--seconds', String(seconds), '--json'];
  info(`$ ${path.relative(ROOT, MNET)} ${args.join(' ')}`);
  const r = spawnSync(MNET, args, { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] });
  if (r.error) fail(`could not run mnet: ${r.error.message}`);
  let out = null;
  try {
    out = JSON.parse(r.stdout);
  } catch {
    /* reported below */
  }
  if (r.status !== 0 || typeof out?.characters_x_real_time !== 'number') {
    fail(`mnet ${args.join(' ')} exited with ${r.status}: ${r.stdout.slice(0, 300)}`);
  }
  return {
    characters: n,
    characters_x_real_time: out.characters_x_real_time,
    real_time_factor: out.real_time_factor,
    steps_per_second: out.steps_per_second,
    wall_seconds: out.wall_seconds,
    fell: out.fell,
  };
}

/** The wasm `Crowd` for `n` characters, timed like `mnet crowd`. */
function wasmRun(Crowd, graphJson, n, seconds) {
  let crowd;
  try {
    crowd = new Crowd(graphJson, n);
  } catch (e) {
    fail(`new Crowd(graph, ${n}) threw: ${e?.message ?? e}`);
  }
  const frames = Math.round(seconds * crowd.anim_hz());
  const steps = frames * Math.max(1, Math.round(crowd.physics_hz() / crowd.anim_hz()));
  const t0 = performance.now();
  try {
    crowd.step_frames(frames);
  } catch (e) {
    fail(`crowd.step_frames(${frames}) with ${n} characters threw: ${e?.message ?? e}`);
  }
  const wall = (performance.now() - t0) / 1000;
  const sim = crowd.time();
  const fell = crowd.fallen();
  crowd.free?.();
  info(`wasm crowd of ${n}: ${((n * sim) / wall).toFixed(2)} characters x real time`);
  return {
    characters: n,
    characters_x_real_time: (n * sim) / wall,
    real_time_factor: sim / wall,
    steps_per_second: steps / wall,
    wall_seconds: wall,
    fell,
  };
}

/**
 * The largest crowd with a real-time factor of at least 1, from the runs so far: between
 * the largest size that was real time and the smallest larger one that was not (doubling
 * up to the first that is not), by bisection. Each probe is a fresh run, added to `runs`.
 */
function largestRealTime(measure, runs) {
  const realTime = (r) => r.real_time_factor >= 1;
  let lo = Math.max(0, ...runs.filter(realTime).map((r) => r.characters));
  const slower = runs.filter((r) => !realTime(r) && r.characters > lo).map((r) => r.characters);
  let hi = slower.length ? Math.min(...slower) : null;
  const probe = (n) => {
    const r = measure(n);
    runs.push(r);
    return realTime(r);
  };
  while (hi === null) {
    const n = Math.min(MAX_CHARACTERS, Math.max(1, lo * 2));
    if (probe(n)) lo = n;
    else hi = n;
    if (lo === MAX_CHARACTERS) return lo;
  }
  while (hi - lo > 1) {
    const mid = Math.floor((lo + hi) / 2);
    if (probe(mid)) lo = mid;
    else hi = mid;
  }
  return lo;
}

/** Sizes, then the search, on one backend; runs sorted by size. */
function sweep(measure) {
  const runs = SIZES.map((n) => measure(n));
  const at = Object.fromEntries(runs.map((r) => [r.characters, r]));
  const largest = largestRealTime(measure, runs);
  return {
    largest_real_time_characters: largest,
    characters_x_real_time: Object.fromEntries(SIZES.map((n) => [n, +at[n].characters_x_real_time.toFixed(3)])),
    runs: runs.sort((a, b) => a.characters - b.characters),
  };
}

/** The crowd benchmark: native and wasm, on graphs/walk.json. */
export async function benchCrowd({ graph = GRAPH, simSeconds = Number(process.env.BENCH_CROWD_SECONDS || 3) } = {}) {
  if (!(simSeconds > 0)) fail('BENCH_CROWD_SECONDS must be a positive number');
  const graphPath = path.join(ROOT, graph);
  if (!fs.existsSync(graphPath)) fail(`${graph} is missing`);
  if (!fs.existsSync(MNET)) fail(`${path.relative(ROOT, MNET)} is missing: the native build did not run?`);
  const graphJson = fs.readFileSync(graphPath, 'utf8');
  const { Crowd } = await loadWasm();
  if (typeof Crowd !== 'function') fail('web/src/wasm/sim_core.js does not export a Crowd class (an old wasm build?)');
  const probe = new Crowd(graphJson, 1);
  const physicsHz = probe.physics_hz();
  probe.free?.();
  return {
    graph,
    physics_hz: physicsHz,
    sim_seconds_per_run: simSeconds,
    native: sweep((n) => nativeRun(graph, n, simSeconds)),
    wasm: sweep((n) => wasmRun(Crowd, graphJson, n, simSeconds)),
  };
}

if (process.argv[1] && import.meta.url === pathToFileURL(path.resolve(process.argv[1])).href) {
  const { buildNative, buildWasm, ensureRustTarget, ensureWasmBindgen } = await import('./steps.mjs');
  const { logToStderr, main } = await import('./util.mjs');
  logToStderr();
  await main(async () => {
    buildNative();
    ensureRustTarget();
    ensureWasmBindgen();
    buildWasm();
    process.stdout.write(JSON.stringify(await benchCrowd(), null, 2) + '\n');
    return 0;
  });
}
