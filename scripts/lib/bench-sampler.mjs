// Sampler throughput: rollouts per second with 1 worker and with all cores, natively
// (`mnet sample`, rayon) and in wasm (the browser's rollout code, on Node worker threads
// standing in for the page's Web Workers). Both run the same candidates: the first
// `budget` the core's search draws from seed 1.
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { performance } from 'node:perf_hooks';
import { pathToFileURL } from 'node:url';
import { Worker } from 'node:worker_threads';
import { ROOT, fail, info } from './util.mjs';
import { MNET, WASM_BG, WASM_JS } from './steps.mjs';
import { loadWasm } from './bench-wasm.mjs';

/** The graph the sampler benchmark runs: the jump once it exists, else the crouch demo. */
export function samplerGraph() {
  for (const g of ['graphs/jump.json', 'graphs/crouch.json']) {
    const p = path.join(ROOT, g);
    if (fs.existsSync(p) && JSON.parse(fs.readFileSync(p, 'utf8')).sampling) return g;
  }
  fail('no graph with a "sampling" section (graphs/jump.json or graphs/crouch.json)');
}

/** `mnet sample`'s rollouts per second (of the `mnet` at `bin`, by default the glibc build). */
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

// A worker thread: runs its share of rollouts with the wasm `Rollouts`, posts the time taken.
const WORKER = `
import { parentPort, workerData } from 'node:worker_threads';
import fs from 'node:fs';
const mod = await import(workerData.js);
mod.initSync({ module: fs.readFileSync(workerData.bg) });
const r = new mod.Rollouts(workerData.graph);
parentPort.postMessage('ready');
parentPort.once('message', () => {
  const t0 = performance.now();
  for (const p of workerData.params) r.run_json(JSON.stringify(p));
  parentPort.postMessage(performance.now() - t0);
});
`;

async function wasmRate(graphJson, params, workers) {
  const shares = Array.from({ length: workers }, (_, k) => params.filter((_, i) => i % workers === k));
  const threads = shares.map(
    (share) =>
      new Worker(new URL(`data:text/javascript,${encodeURIComponent(WORKER)}`), {
        workerData: { js: pathToFileURL(WASM_JS).href, bg: WASM_BG, graph: graphJson, params: share },
      }),
  );
  const once = (w) => new Promise((resolve, reject) => (w.once('message', resolve), w.once('error', reject)));
  await Promise.all(threads.map(once));
  const t0 = performance.now();
  const done = threads.map(once);
  threads.forEach((w) => w.postMessage('go'));
  await Promise.all(done);
  const seconds = (performance.now() - t0) / 1000;
  await Promise.all(threads.map((w) => w.terminate()));
  return { workers, tried: params.length, seconds, rollouts_per_second: params.length / seconds };
}

/** Rollouts per second with 1 worker and with every core, native and wasm. */
export async function benchSampler({ budget = 32 } = {}) {
  const graph = samplerGraph();
  const graphJson = fs.readFileSync(path.join(ROOT, graph), 'utf8');
  const cores = os.availableParallelism?.() ?? os.cpus().length;
  const { SamplerSearch } = await loadWasm();
  const search = new SamplerSearch(graphJson, 1);
  const params = JSON.parse(search.next_batch_json(budget)).map((c) => c.params);
  search.free();
  const native = [nativeRate(graph, 1, budget), nativeRate(graph, cores, budget)];
  const wasm = [await wasmRate(graphJson, params, 1), await wasmRate(graphJson, params, cores)];
  for (const [k, v] of Object.entries({ native, wasm })) {
    info(`${k}: ${v.map((x) => `${x.rollouts_per_second.toFixed(2)} rollouts/s on ${x.workers}`).join(', ')}`);
  }
  const scaling = (v) => +(v[1].rollouts_per_second / v[0].rollouts_per_second).toFixed(2);
  return {
    graph,
    rollouts: budget,
    cores,
    native,
    wasm,
    native_scaling: scaling(native),
    wasm_scaling: scaling(wasm),
    note: 'wasm: the browser rollout code on Node worker threads (one per core), not a page',
  };
}
