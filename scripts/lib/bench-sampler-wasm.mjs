// The sampler in wasm on Node worker threads: the browser's loop (web/src/sampler/run.ts)
// over a pool like web/src/sampler/pool.ts, each thread with its own wasm instance and
// `Rollouts` (as rollout.worker.ts), made once and kept for every batch. bench-sampler.mjs
// runs it in a fresh process per measurement (cold workers, like a page's):
//   node scripts/lib/bench-sampler-wasm.mjs graphs/jump.json <workers> <batches>   -> JSON
import fs from 'node:fs';
import path from 'node:path';
import { performance } from 'node:perf_hooks';
import { pathToFileURL } from 'node:url';
import { Worker } from 'node:worker_threads';
import { ROOT, StepError, logToStderr, main } from './util.mjs';
import { WASM_BG, WASM_JS } from './steps.mjs';
import { loadWasm } from './bench-wasm.mjs';
import { batchRates } from './bench-sampler.mjs';

// A rollout worker thread, as web/src/sampler/rollout.worker.ts: the wasm `Rollouts` of the
// graph, made once; then one rollout per message.
const WORKER = `
import { parentPort, workerData } from 'node:worker_threads';
import fs from 'node:fs';
const mod = await import(workerData.js);
mod.initSync({ module: fs.readFileSync(workerData.bg) });
const r = new mod.Rollouts(workerData.graph);
parentPort.postMessage({ ready: true });
parentPort.on('message', ({ id, params }) => parentPort.postMessage({ id, json: r.run_json(JSON.stringify(params)) }));
`;

/** A pool of rollout worker threads that stays up between batches: the next free one takes
 *  the next rollout (as the page's WorkerPool). */
class NodePool {
  static async create(graphJson, size) {
    const pool = new NodePool();
    pool.workers = Array.from(
      { length: size },
      () => new Worker(new URL(`data:text/javascript,${encodeURIComponent(WORKER)}`), { workerData: { js: pathToFileURL(WASM_JS).href, bg: WASM_BG, graph: graphJson } }),
    );
    await Promise.all(pool.workers.map((w) => new Promise((resolve, reject) => (w.once('message', resolve), w.once('error', reject)))));
    pool.idle = [...pool.workers];
    pool.queue = [];
    pool.jobs = new Map();
    for (const w of pool.workers) {
      w.on('message', ({ id, json }) => {
        pool.jobs.get(id).resolve(json);
        pool.jobs.delete(id);
        pool.idle.push(w);
        pool.pump();
      });
      w.on('error', (e) => {
        for (const j of [...pool.jobs.values(), ...pool.queue.splice(0)]) j.reject(new StepError(`a rollout worker thread failed: ${e.message}`));
        pool.jobs.clear();
      });
    }
    pool.nextId = 1;
    return pool;
  }

  run(params) {
    return new Promise((resolve, reject) => {
      this.queue.push({ id: this.nextId++, params, resolve, reject });
      this.pump();
    });
  }

  pump() {
    while (this.idle.length && this.queue.length) {
      const job = this.queue.shift();
      this.jobs.set(job.id, job);
      this.idle.pop().postMessage({ id: job.id, params: job.params });
    }
  }

  close() {
    return Promise.all(this.workers.map((w) => w.terminate()));
  }
}

/** The browser's loop (web/src/sampler/run.ts) on a Node pool: draw a batch, run it, report. */
export async function wasmRate(graphJson, workers, batches) {
  const { SamplerSearch } = await loadWasm();
  const search = new SamplerSearch(graphJson, 1);
  const batch = search.batch_size();
  const t0 = performance.now();
  const pool = await NodePool.create(graphJson, workers);
  const startup = (performance.now() - t0) / 1000;
  const ends = [];
  let tried = 0;
  try {
    for (let b = 0; b < batches; b++) {
      const batchJson = search.next_batch_json(batch);
      const outcomes = await Promise.all(JSON.parse(batchJson).map((c) => pool.run(c.params)));
      search.report_json(batchJson, `[${outcomes.join(',')}]`);
      tried += outcomes.length;
      ends.push({ tried, t: (performance.now() - t0) / 1000 });
    }
  } finally {
    await pool.close();
    search.free();
  }
  return batchRates(workers, ends, batch, startup);
}

if (process.argv[1] && path.resolve(process.argv[1]) === path.resolve(new URL(import.meta.url).pathname)) {
  logToStderr();
  await main(async () => {
    const [graph, workers, batches] = process.argv.slice(2);
    const graphJson = fs.readFileSync(path.resolve(ROOT, graph), 'utf8');
    process.stdout.write(JSON.stringify(await wasmRate(graphJson, Number(workers), Number(batches))) + '\n');
  });
}
