/**
 * The history's measuring worker: a thin facade over the wasm core's `run_summary_json` and
 * `push_test_json`. One job at a time; a stale job is stopped by ending the worker.
 */
import init, { push_test_json, run_summary_json } from '../wasm/sim_core.js';
import { errorMessage } from '../sim/protocol';
import type { FromMeasureWorker, ToMeasureWorker } from './protocol';

const ready = init({ module_or_path: new URL('../wasm/sim_core_bg.wasm', import.meta.url) });

const post = (msg: FromMeasureWorker) => self.postMessage(msg);

self.onmessage = async (e: MessageEvent<ToMeasureWorker>) => {
  const msg = e.data;
  try {
    await ready;
    const json = msg.type === 'run' ? run_summary_json(msg.graph, msg.seconds) : push_test_json(msg.graph, msg.config);
    post({ type: 'done', id: msg.id, json });
  } catch (err) {
    post({ type: 'error', id: msg.id, message: errorMessage(err) });
  }
};
