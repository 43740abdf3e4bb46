// Crowd throughput: many walkers in one rapier world, natively (`mnet crowd --json`) and in
// wasm in Node (the `Crowd` binding of web/src/wasm). Reports characters x real time
// (characters * sim seconds / wall seconds) at a few crowd sizes and the largest crowd that
// still runs in real time at the graph's physics rate (1200 Hz for graphs/walk.json).
// Every measurement is a fresh crowd timed from time 0 for BENCH_CROWD_SECONDS sim seconds
// (default 3); the wasm is warmed up first. Beside wall-clock time, each run reports the
// stepping thread's time on a CPU (Linux's /proc/thread-self/schedstat), which leaves out
// the waits for a core on a machine busy with other work: the "_on_cpu" figures estimate
// an idle core.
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
    characters_x_real_time_on_cpu: out.characters_x_real_time_on_cpu ?? null,
    real_time_factor_on_cpu: out.cpu_seconds ? out.sim_seconds / out.cpu_seconds : null,
    steps_per_second: out.steps_per_second,
    wall_seconds: out.wall_seconds,
    cpu_seconds: out.cpu_seconds ?? null,
    fell: out.fell,
  };
}

/** This thread's time on a CPU (s), where Linux tells it; else null. */
function threadCpuSeconds() {
  try {
    return Number(fs.readFileSync('/proc/thread-self/schedstat', 'utf8').split(' ')[0]) * 1e-9;
  } catch {
    return null;
  }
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
  const cpu0 = threadCpuSeconds();
  const t0 = performance.now();
  try {
    crowd.step_frames(frames);
  } catch (e) {
    fail(`crowd.step_frames(${frames}) with ${n} characters threw: ${e?.message ?? e}`);
  }
  const wall = (performance.now() - t0) / 1000;
  const cpu = cpu0 === null ? null : threadCpuSeconds() - cpu0;
  const sim = crowd.time();
  const fell = crowd.fallen();
  crowd.free?.();
  info(`wasm crowd of ${n}: ${((n * sim) / wall).toFixed(2)} characters x real time`);
  return {
    characters: n,
    characters_x_real_time: (n * sim) / wall,
    real_time_factor: sim / wall,
    characters_x_real_time_on_cpu: cpu ? (n * sim) / cpu : null,
    real_time_factor_on_cpu: cpu ? sim / cpu : null,
    steps_per_second: steps / wall,
    wall_seconds: wall,
    cpu_seconds: cpu,
    fell,
  };
}

/**
 * The largest crowd whose `key` (a real-time factor) is at least 1, from the runs so far:
 * between the largest size that was real time and the smallest larger one that was not
 * (doubling up to the first that is not), by bisection. Each probe is a fresh run, added to
 * `runs`.
 */
function largestRealTime(measure, runs, key) {
  const realTime = (r) => r[key] >= 1;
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

/** Sizes, then the searches (wall clock, then on-CPU time), on one backend. */
function sweep(measure) {
  const runs = SIZES.map((n) => measure(n));
  const at = Object.fromEntries(runs.map((r) => [r.characters, r]));
  const figures = (key) => Object.fromEntries(SIZES.map((n) => [n, at[n][key] === null ? null : +at[n][key].toFixed(3)]));
  const largest = largestRealTime(measure, runs, 'real_time_factor');
  const onCpu = runs[0].real_time_factor_on_cpu === null ? null : largestRealTime(measure, runs, 'real_time_factor_on_cpu');
  return {
    largest_real_time_characters: largest,
    largest_real_time_characters_on_cpu: onCpu,
    characters_x_real_time: figures('characters_x_real_time'),
    characters_x_real_time_on_cpu: figures('characters_x_real_time_on_cpu'),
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
  // Warm-up, not timed: the engine compiles the wasm in tiers, so the first second of the
  // first crowd would run several times slower than every later one.
  const probe = new Crowd(graphJson, 2);
  const physicsHz = probe.physics_hz();
  probe.step_frames(Math.round(2 * probe.anim_hz()));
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
