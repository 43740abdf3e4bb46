#!/usr/bin/env node
// npm run bench: prints ONE JSON object on stdout (everything else goes to stderr) and
// appends its headline figures to bench/history.jsonl (node scripts/bench-history.mjs
// prints that as a table).
//   native   `mnet bench <graph> --json` on graphs/stand.json and graphs/walk.json
//   wasm     the same graphs in web/src/wasm (what the worker runs), in Node, Sim.step_frames
//   mujoco   the anchor: MuJoCo's humanoid with PD servos at the same 1200 Hz, a Python loop
//            over mj_step on one thread (venv in .cache/mujoco-venv; { skipped } without
//            Python or pip); `ratios` divides ours by it, and wasm by native, per graph
//   sampler  jump rollouts/s on 1 and 2 workers: native (mnet sample), wasm (Node worker
//            threads), the page (the editor's Web Worker pool in headless Chromium); the first
//            batch and the warm ones apart, and the scaling 2 / (2 x 1)
//   size     the worker's wasm and the production build's scripts: raw, gzip 9, brotli 11
//   runtime  the runtime package (packages/runtime): npm pack's tarball, unpacked, the wasm
//            inside gzipped; the walk's steps/s through its API in Node (step(1/60) a frame)
//   crowd    walkers in one world: characters x real time at 1, 5, 10, 20 and the largest
//            real-time crowd, native (mnet crowd) and wasm (the Crowd binding in Node)
//   static   BENCH_STATIC=1: the static musl mnet (the container image's) against the glibc
//            one: steps/s and sampler rollouts/s (builds it: minutes; BENCH_ROLLOUTS=32)
//   editor   BENCH_EDITOR=1: the editor in headless Chromium (e2e/perf.spec.ts)
// Every steps/s figure: BENCH_RUNS runs (median), each a fresh sim warmed up 1 s of sim
// time, then BENCH_SECONDS of sim time timed.
//   BENCH_SECONDS=10 BENCH_RUNS=5   sim seconds per timed run, runs
//   BENCH_BATCHES=2                 sampler batches per measurement (the first, then warm)
//   BENCH_PAGE=0                    no page sampler (it builds the app and starts Chromium)
//   BENCH_HISTORY=0                 do not append to bench/history.jsonl
// Add a benchmark by appending to BENCHMARKS: { name, needs, run(ctx) -> object }.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { spawnSync } from 'node:child_process';
import { ROOT, StepError, fail, info, logToStderr, main, step } from './lib/util.mjs';
import { MUSL_TARGET, buildNative, buildStatic, buildWasm, ensureChromium, ensureRustTarget, ensureWasmBindgen } from './lib/steps.mjs';
import { benchNativeSteps } from './lib/bench-native.mjs';
import { benchWasmSteps } from './lib/bench-wasm.mjs';
import { benchMujoco } from './lib/bench-mujoco.mjs';
import { benchSampler } from './lib/bench-sampler.mjs';
import { freePort } from './lib/bench-page-sampler.mjs';
import { benchStatic } from './lib/bench-static.mjs';
import { benchSize } from './lib/bench-size.mjs';
import { benchCrowd } from './lib/bench-crowd.mjs';
import { benchRuntime } from './lib/bench-runtime.mjs';
import { buildRuntimePackage } from './lib/runtime-package.mjs';
import { HISTORY, appendHistory, gitState, historyRecord } from './lib/bench-history.mjs';

logToStderr();

/** The graphs timed natively and in wasm, by name. */
const GRAPHS = { stand: 'graphs/stand.json', walk: 'graphs/walk.json' };
const PHYSICS_HZ = 1200;

const PREP = {
  native: buildNative,
  wasm: () => {
    ensureRustTarget();
    ensureWasmBindgen();
    buildWasm();
    buildRuntimePackage();
  },
};

/** Run `fn` per graph; a graph that fails gets { error } and the others still run. */
async function perGraph(ctx, fn) {
  const out = {};
  for (const [name, file] of Object.entries(GRAPHS)) {
    try {
      out[name] = await fn(name, file);
    } catch (e) {
      if (!(e instanceof StepError)) throw e;
      ctx.failures++;
      out[name] = { error: e.message };
      process.stderr.write(`error: ${e.message}\n`);
    }
  }
  return out;
}

const BENCHMARKS = [
  {
    name: 'native',
    needs: ['native'],
    run: (ctx) => {
      step('Benchmark: native steps per second (mnet bench <graph> --json)');
      return perGraph(ctx, (_, file) => benchNativeSteps({ graph: file, simSeconds: ctx.simSeconds, runs: ctx.runs }));
    },
  },
  {
    name: 'wasm',
    needs: ['wasm'],
    run: (ctx) => {
      step(`Benchmark: wasm steps per second in Node ${process.version} (Sim.step_frames)`);
      return perGraph(ctx, (name, file) =>
        benchWasmSteps({ name, graphJson: fs.readFileSync(path.join(ROOT, file), 'utf8'), physicsHz: PHYSICS_HZ, animHz: 60, simSeconds: ctx.simSeconds, runs: ctx.runs }),
      );
    },
  },
  {
    name: 'mujoco',
    needs: [],
    run: (ctx) => {
      step(`Benchmark: MuJoCo's humanoid with PD servos at ${PHYSICS_HZ} Hz (the anchor)`);
      return benchMujoco({ physicsHz: PHYSICS_HZ, simSeconds: ctx.simSeconds, runs: ctx.runs });
    },
  },
  {
    name: 'sampler',
    needs: ['native', 'wasm'],
    run: () => {
      step('Benchmark: sampler rollouts per second on 1 and 2 workers (native, wasm in Node, the page)');
      return benchSampler({ batches: Math.round(Number(process.env.BENCH_BATCHES || 2)), page: process.env.BENCH_PAGE !== '0' });
    },
  },
  {
    name: 'size',
    needs: ['wasm'],
    run: () => {
      step('Benchmark: sizes of the wasm and the production scripts');
      return benchSize();
    },
  },
  {
    name: 'runtime',
    needs: ['wasm'],
    run: (ctx) => {
      step('Benchmark: the runtime package (tarball size; the walk through its API in Node)');
      return benchRuntime({ simSeconds: ctx.simSeconds, runs: ctx.runs });
    },
  },
  {
    name: 'crowd',
    needs: ['native', 'wasm'],
    run: () => {
      step('Benchmark: crowds of walkers in one world, native and wasm (characters x real time)');
      return benchCrowd();
    },
  },
  {
    name: 'static',
    needs: ['native'],
    run: (ctx) => {
      if (!process.env.BENCH_STATIC) return { skipped: "set BENCH_STATIC=1 to compare the static musl mnet (the container image's) with the glibc one" };
      ensureRustTarget(MUSL_TARGET);
      buildStatic();
      step('Benchmark: the static mnet against the glibc one (steps/s, sampler rollouts/s)');
      return benchStatic({ simSeconds: ctx.simSeconds, runs: ctx.runs, budget: Math.round(Number(process.env.BENCH_ROLLOUTS || 32)) });
    },
  },
  {
    name: 'editor',
    needs: ['wasm'],
    run: async () => {
      if (!process.env.BENCH_EDITOR) return { skipped: 'set BENCH_EDITOR=1 to measure the editor in headless Chromium' };
      step('Benchmark: editor in headless Chromium (e2e/perf.spec.ts)');
      ensureChromium();
      const out = path.join(ROOT, 'test-results', 'perf.json');
      fs.rmSync(out, { force: true });
      const r = spawnSync('npx', ['playwright', 'test', '-c', 'playwright.config.ts', 'perf'], {
        cwd: ROOT,
        // its report goes to stderr: stdout carries only the one JSON object
        stdio: ['ignore', 2, 2],
        env: { ...process.env, MNET_PERF: '1', MNET_E2E_PORT: process.env.MNET_E2E_PORT ?? String(await freePort()) },
      });
      if (r.status !== 0 || !fs.existsSync(out)) fail(`the editor performance script failed (exit ${r.status})`);
      return JSON.parse(fs.readFileSync(out, 'utf8'));
    },
  },
];

/** a / b to 3 places, or null when either is missing. */
const ratio = (a, b) => (typeof a === 'number' && typeof b === 'number' && b > 0 ? +(a / b).toFixed(3) : null);

function ratios(report) {
  const mj = report.mujoco?.steps_per_second;
  const out = {};
  for (const g of Object.keys(GRAPHS)) {
    const n = report.native?.[g]?.steps_per_second;
    const w = report.wasm?.[g]?.steps_per_second;
    out[g] = { native_over_mujoco: ratio(n, mj), wasm_over_mujoco: ratio(w, mj), wasm_over_native: ratio(w, n) };
  }
  return out;
}

await main(async () => {
  for (const file of Object.values(GRAPHS)) if (!fs.existsSync(path.join(ROOT, file))) fail(`${file} is missing: the benchmark graph is not there yet?`);
  const simSeconds = Number(process.env.BENCH_SECONDS || 10);
  const runs = Math.round(Number(process.env.BENCH_RUNS || 5));
  if (!(simSeconds > 0) || !(runs >= 1)) fail('BENCH_SECONDS and BENCH_RUNS must be positive numbers');
  const ctx = { simSeconds, runs, failures: 0 };
  // before anything is built or written: the tree as committed or not
  const git = gitState();

  const prepFailed = {};
  for (const [name, fn] of Object.entries(PREP)) {
    try {
      fn();
    } catch (e) {
      if (!(e instanceof StepError)) throw e;
      prepFailed[name] = e.message;
      process.stderr.write(`error: ${e.message}\n`);
    }
  }

  const report = {
    date: new Date().toISOString(),
    commit: git.commit,
    dirty: git.dirty,
    machine: {
      cpu: os.cpus()[0]?.model ?? 'unknown',
      cores: os.cpus().length,
      platform: `${process.platform}-${process.arch}`,
      node: process.version,
      load_average_1m: +os.loadavg()[0].toFixed(2),
    },
    settings: { sim_seconds_per_run: simSeconds, runs, warmup_seconds: 1, physics_hz: PHYSICS_HZ, graphs: GRAPHS },
  };
  for (const b of BENCHMARKS) {
    const missing = b.needs.filter((n) => prepFailed[n]);
    try {
      if (missing.length) fail(`not run: ${missing.map((n) => `${n} build failed`).join(', ')}`);
      report[b.name] = await b.run(ctx);
    } catch (e) {
      if (!(e instanceof StepError)) throw e;
      ctx.failures++;
      report[b.name] = { error: e.message };
      process.stderr.write(`error: ${e.message}\n`);
    }
  }
  report.ratios = ratios(report);
  // the load after the runs too: a busy machine makes every figure here slower
  report.machine.load_average_1m_end = +os.loadavg()[0].toFixed(2);

  if (process.env.BENCH_HISTORY !== '0') {
    appendHistory(historyRecord(report));
    info(`appended a line to ${path.relative(ROOT, HISTORY)} (node scripts/bench-history.mjs prints them)`);
  }
  process.stdout.write(JSON.stringify(report, null, 2) + '\n');
  return ctx.failures ? 1 : 0;
});
