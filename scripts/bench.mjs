#!/usr/bin/env node
// npm run bench: prints ONE JSON object on stdout (everything else goes to stderr).
//   native  sim-core/target/release/mnet bench --json
//   wasm    web/src/wasm (what the worker runs) timed in Node with Sim.step_frames
//   sampler rollouts/s with 1 worker and all cores, native (mnet sample) and wasm (worker threads)
// Add a benchmark by appending to BENCHMARKS: { name, needs, run(ctx) -> object }.
//   BENCH_SECONDS=10 BENCH_RUNS=5   sim seconds per timed run, number of runs (median reported);
//                                   both benchmarks use the same (fresh sim per run, 1 s warm-up)
//   BENCH_ROLLOUTS=32               rollouts per sampler measurement (the same candidates each time)
//   BENCH_EDITOR=1                  also the editor in headless Chromium (e2e/perf.spec.ts: fps
//                                   while simulating, a 200-node graph panned and zoomed)
//   BENCH_STATIC=1                  also the static musl mnet (the container image's) against the
//                                   glibc one: steps/s and sampler rollouts/s (builds it: minutes)
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { ROOT, StepError, fail, info, logToStderr, main, step } from './lib/util.mjs';
import { MNET, MUSL_TARGET, buildNative, buildStatic, buildWasm, ensureChromium, ensureRustTarget, ensureWasmBindgen } from './lib/steps.mjs';
import { benchWasmSteps } from './lib/bench-wasm.mjs';
import { benchSampler } from './lib/bench-sampler.mjs';
import { benchStatic } from './lib/bench-static.mjs';

logToStderr();

const GRAPH = 'graphs/stand.json';
const DEFAULT_PHYSICS_HZ = 1200;
const DEFAULT_ANIM_HZ = 60;

/** physics_hz / anim_hz from the graph file (top level or one object down), else the defaults. */
function graphRates(graph) {
  const find = (key) => {
    if (typeof graph?.[key] === 'number') return graph[key];
    for (const v of Object.values(graph ?? {})) if (v && typeof v === 'object' && typeof v[key] === 'number') return v[key];
    return undefined;
  };
  return { physicsHz: find('physics_hz') ?? DEFAULT_PHYSICS_HZ, animHz: find('anim_hz') ?? DEFAULT_ANIM_HZ };
}

/** Last JSON object printed on stdout (the CLI may log lines before it). */
function parseJsonOutput(text) {
  try {
    return JSON.parse(text);
  } catch {
    const lines = text.trim().split('\n').reverse();
    for (const l of lines) {
      if (!l.trim().startsWith('{')) continue;
      try {
        return JSON.parse(l);
      } catch {
        /* keep looking */
      }
    }
  }
  return null;
}

const PREP = {
  native: buildNative,
  wasm: () => {
    ensureRustTarget();
    ensureWasmBindgen();
    buildWasm();
  },
};

const BENCHMARKS = [
  {
    name: 'native',
    needs: ['native'],
    run: (ctx) => {
      step('Benchmark: native (mnet bench --json)');
      const args = ['bench', '--json', '--seconds', String(ctx.simSeconds), '--runs', String(ctx.runs)];
      info(`$ ${path.relative(ROOT, MNET)} ${args.join(' ')}`);
      const r = spawnSync(MNET, args, { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] });
      if (r.error) fail(`could not run mnet: ${r.error.message}`);
      if (r.status !== 0) fail(`mnet bench --json exited with ${r.status}`);
      const out = parseJsonOutput(r.stdout);
      if (!out || typeof out.steps_per_second !== 'number') fail(`mnet bench --json printed no JSON with steps_per_second:\n${r.stdout.slice(0, 500)}`);
      return { ...out, real_time_factor: out.real_time_factor ?? out.steps_per_second / (out.physics_hz ?? ctx.physicsHz) };
    },
  },
  {
    name: 'wasm',
    needs: ['wasm'],
    run: async (ctx) => {
      step(`Benchmark: wasm in Node ${process.version} (Sim.step_frames on ${GRAPH})`);
      return benchWasmSteps({
        graphJson: ctx.graphJson,
        physicsHz: ctx.physicsHz,
        animHz: ctx.animHz,
        simSeconds: ctx.simSeconds,
        runs: ctx.runs,
      });
    },
  },
  {
    name: 'sampler',
    needs: ['native', 'wasm'],
    run: async () => {
      step('Benchmark: sampler rollouts per second, 1 worker and all cores (native and wasm)');
      return benchSampler({ budget: Math.round(Number(process.env.BENCH_ROLLOUTS || 32)) });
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
    run: () => {
      if (!process.env.BENCH_EDITOR) return { skipped: 'set BENCH_EDITOR=1 to measure the editor in headless Chromium' };
      step('Benchmark: editor in headless Chromium (e2e/perf.spec.ts)');
      ensureChromium();
      const out = path.join(ROOT, 'test-results', 'perf.json');
      fs.rmSync(out, { force: true });
      const r = spawnSync('npx', ['playwright', 'test', '-c', 'playwright.config.ts', 'perf'], {
        cwd: ROOT,
        // its report goes to stderr: stdout carries only the one JSON object
        stdio: ['ignore', 2, 2],
        env: { ...process.env, MNET_PERF: '1', MNET_E2E_PORT: process.env.MNET_E2E_PORT ?? '4199' },
      });
      if (r.status !== 0 || !fs.existsSync(out)) fail(`the editor performance script failed (exit ${r.status})`);
      return JSON.parse(fs.readFileSync(out, 'utf8'));
    },
  },
];

await main(async () => {
  const graphPath = path.join(ROOT, GRAPH);
  if (!fs.existsSync(graphPath)) fail(`${GRAPH} is missing: the benchmark graph is not there yet?`);
  const graphJson = fs.readFileSync(graphPath, 'utf8');
  const { physicsHz, animHz } = graphRates(JSON.parse(graphJson));
  const simSeconds = Number(process.env.BENCH_SECONDS || 10);
  const runs = Math.round(Number(process.env.BENCH_RUNS || 5));
  if (!(simSeconds > 0) || !(runs >= 1)) fail('BENCH_SECONDS and BENCH_RUNS must be positive numbers');
  const ctx = { graphJson, physicsHz, animHz, simSeconds, runs };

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
    graph: GRAPH,
    physics_hz: physicsHz,
    anim_hz: animHz,
    machine: { cpu: os.cpus()[0]?.model ?? 'unknown', cores: os.cpus().length, platform: `${process.platform}-${process.arch}`, node: process.version },
    date: new Date().toISOString(),
  };
  let failures = 0;
  for (const b of BENCHMARKS) {
    const missing = b.needs.filter((n) => prepFailed[n]);
    try {
      if (missing.length) fail(`not run: ${missing.map((n) => `${n} build failed`).join(', ')}`);
      report[b.name] = await b.run(ctx);
    } catch (e) {
      if (!(e instanceof StepError)) throw e;
      failures++;
      report[b.name] = { error: e.message };
      process.stderr.write(`error: ${e.message}\n`);
    }
  }
  const n = report.native?.steps_per_second;
  const w = report.wasm?.steps_per_second;
  if (typeof n === 'number' && typeof w === 'number') report.wasm_over_native = +(w / n).toFixed(3);
  process.stdout.write(JSON.stringify(report, null, 2) + '\n');
  return failures ? 1 : 0;
});
