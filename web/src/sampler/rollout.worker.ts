/**
 * One rollout worker of the sampler's pool: a thin facade over the wasm `Rollouts`. It
 * runs the rollouts it is sent and posts their outcomes; the search lives elsewhere.
 */
import init, { Rollouts } from '../wasm/sim_core.js';
import { errorMessage } from '../sim/protocol';
import type { FromRolloutWorker, ToRolloutWorker } from './protocol';

let rollouts: Rollouts | null = null;
const ready = init({ module_or_path: new URL('../wasm/sim_core_bg.wasm', import.meta.url) });

function post(msg: FromRolloutWorker): void {
  self.postMessage(msg);
}

self.onmessage = async (e: MessageEvent<ToRolloutWorker>) => {
  const msg = e.data;
  try {
    await ready;
    if (msg.type === 'graph') {
      rollouts?.free();
      rollouts = new Rollouts(msg.graph);
    } else if (msg.type === 'run') {
      if (!rollouts) throw new Error('no graph loaded in the rollout worker');
      post({ type: 'outcome', id: msg.id, json: rollouts.run_json(JSON.stringify(msg.params)) });
    }
  } catch (err) {
    post({ type: 'error', id: msg.type === 'run' ? msg.id : null, message: errorMessage(err) });
  }
};
