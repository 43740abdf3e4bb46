// Sampler throughput: rollouts per second with 1 and 2 workers, natively (`mnet sample
// --workers`, rayon), in wasm on Node worker threads (the browser's rollout code, pooled
// like web/src/sampler/pool.ts) and in the page (the editor's own pool of Web Workers in
// headless Chromium: e2e/sampler-bench.spec.ts). Everywhere the same search (seed 1) draws
// the same candidates batch by batch; the first batch and the later ones (workers warm:
// started, wasm compiled and tiered up) are timed apart. Scaling: the warm rate on 2
// workers / (2 x the warm rate on 1); 1.0 is perfect.
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { performance } from 'node:perf_hooks';
import { ROOT, StepError, fail, info } from './util.mjs';
import { MNET } from './steps.mjs';
import { loadWasm } from './bench-wasm.mjs';
import { benchPageSampler } from './bench-page-sampler.mjs';

/** Worker counts measured (the scaling compares the two). */
export const WORKER_COUNTS = [1, 2];

/** The graph the sampler benchmark runs: the jump once it exists, else the crouch demo. */
export function samplerGraph() {
  for (const g of ['graphs/jump.json', 'graphs/crouch.json']) {
    const p = path.join(ROOT, g);
    if (fs.existsSync(p) && JSON.parse(fs.readFileSync(p, 'utf8')).sampling) return g;
  }
  fail('no graph with a "sampling" section (graphs/jump.json or graphs/crouch.json)');
}

const round = (x, d = 2) => +x.toFixed(d);

/** First batch and warm batches from the times (s, since the start) each batch ended. */
export function batchRates(workers, ends, batch, startupSeconds = null) {
  if (ends.length < 2) fail(`only ${ends.length} batch(es) finished: the warm rate needs 2`);
  const first = ends[0].t - (startupSeconds ?? 0);
  const warm = ends[ends.length - 1].t - ends[0].t;
  const warmRollouts = ends[ends.length - 1].tried - ends[0].tried;
  return {
    workers,
    batch,
    ...(startupSeconds === null ? {} : { startup_seconds: round(startupSeconds, 3) }),
    first_batch: { rollouts: ends[0].tried, seconds: round(first, 3), rollouts_per_second: round(ends[0].tried / first) },
    warm: { rollouts: warmRollouts, seconds: round(warm, 3), rollouts_per_second: round(warmRollouts / warm) },
  };
}

/** `mnet sample`'s rollouts per second over a whole run (of the `mnet` at `bin`, by default
 *  the glibc build; bench-static.mjs compares the static one with it). */
export function nativeRate(graph, workers, budget, bin = MNET) {
  const out = path.join(os.tmpdir(), `mnet-bench-archive-${process.pid}.json`);
  const args = ['sample', graph, '--seed', '1', '--workers', String(workers), '--budget', String(budget), '--out', out, '--quiet', '--json'];
  info(`$ ${path.relative(ROOT, bin)} ${args.join(' ')}`);
  const r = spawnSync(bin, args, { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] });
  fs.rmSync(out, { force: true });
  if (r.status !== 0) fail(`mnet sample exited with ${r.status}: ${r.stdout.slice(0, 300)}`);
  const s = JSON.parse(r.stdout);
  return { workers, tried: s.tried, seconds: s.seconds, rollouts_per_second: s.rollouts_per_second };
}

/** `mnet sample` on `workers` threads for `batches` batches; a batch ends at its progress line. */
function nativeBatchRates(graph, workers, batch, batches) {
  const out = path.join(os.tmpdir(), `mnet-bench-archive-${process.pid}.json`);
  const args = ['sample', graph, '--seed', '1', '--workers', String(workers), '--budget', String(batch * batches), '--out', out, '--json'];
  info(`$ ${path.relative(ROOT, MNET)} ${args.join(' ')}`);
  return new Promise((resolve, reject) => {
    const t0 = performance.now();
    const child = spawn(MNET, args, { cwd: ROOT, stdio: ['ignore', 'pipe', 'pipe'] });
    const ends = [];
    let stdout = '';
    let rest = '';
    child.stdout.on('data', (d) => (stdout += d));
    child.stderr.on('data', (d) => {
      const t = (performance.now() - t0) / 1000;
      const lines = (rest + d).split('\n');
      rest = lines.pop();
      for (const l of lines) {
        const m = /^sample \(.*\): tried (\d+)/.exec(l);
        if (m) ends.push({ tried: Number(m[1]), t });
        else if (l.trim()) process.stderr.write(`${l}\n`);
      }
    });
    child.on('error', reject);
    child.on('close', (code) => {
      fs.rmSync(out, { force: true });
      try {
        if (code !== 0) fail(`mnet sample exited with ${code}: ${stdout.slice(0, 300)}`);
        const s = JSON.parse(stdout);
        // the process's start (reading the graph, the thread pool) counts in the first batch
        resolve({ ...batchRates(workers, ends, batch), mnet_seconds: round(s.seconds, 3), tried: s.tried });
      } catch (e) {
        reject(e);
      }
    });
  });
}

/** The Node pool (bench-sampler-wasm.mjs) in a process of its own: V8 shares compiled wasm
 *  code within a process, so only a fresh one starts its workers cold, as a page does. */
function wasmRate(graph, workers, batches) {
  const args = [path.join(ROOT, 'scripts', 'lib', 'bench-sampler-wasm.mjs'), graph, String(workers), String(batches)];
  const r = spawnSync(process.execPath, args, { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'inherit'] });
  if (r.status !== 0) fail(`the wasm sampler on ${workers} worker thread(s) failed (exit ${r.status})`);
  return JSON.parse(r.stdout);
}

const scaling = (rows) => {
  const [one, two] = [1, 2].map((n) => rows?.find?.((r) => r.workers === n));
  if (!one || !two) return null;
  const s = (k) => round(two[k].rollouts_per_second / (2 * one[k].rollouts_per_second));
  return { warm: s('warm'), first_batch: s('first_batch') };
};

/** Rollouts per second on 1 and 2 workers, native, wasm (Node) and in the page. */
export async function benchSampler({ batches = 2, page = true } = {}) {
  if (!(batches >= 2)) fail('BENCH_BATCHES must be at least 2 (the first batch, then warm ones)');
  const graph = samplerGraph();
  const graphJson = fs.readFileSync(path.join(ROOT, graph), 'utf8');
  const { SamplerSearch } = await loadWasm();
  const probe = new SamplerSearch(graphJson, 1);
  const batch = probe.batch_size();
  probe.free();

  const native = [];
  for (const n of WORKER_COUNTS) native.push(await nativeBatchRates(graph, n, batch, batches));
  const wasm = [];
  for (const n of WORKER_COUNTS) wasm.push(wasmRate(graph, n, batches));
  let pageResult = { skipped: 'BENCH_PAGE=0' };
  if (page) {
    try {
      pageResult = await benchPageSampler({ graph, workerCounts: WORKER_COUNTS, batches });
    } catch (e) {
      if (!(e instanceof StepError)) throw e;
      pageResult = { error: e.message };
      process.stderr.write(`error: ${e.message}\n`);
    }
  }

  const report = { graph, batch, batches, rollouts_per_run: batch * batches, native, wasm, page: pageResult };
  for (const k of ['native', 'wasm', 'page']) {
    const rows = Array.isArray(report[k]) ? report[k] : report[k]?.runs;
    if (!Array.isArray(rows)) continue;
    info(`${k}: ${rows.map((x) => `${x.warm.rollouts_per_second}/s warm (first batch ${x.first_batch.rollouts_per_second}/s) on ${x.workers}`).join(', ')}`);
  }
  report.scaling = {
    native: scaling(native),
    wasm: scaling(wasm),
    page: scaling(pageResult?.runs),
    goal: 0.9,
    note: 'rate on 2 workers / (2 x rate on 1); warm: batches 2 and later, the workers already up',
  };
  report.load_average_1m = round(os.loadavg()[0]);
  return report;
}
