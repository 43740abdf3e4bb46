/**
 * One rollout worker of the sampler's pool: a thin facade over RolloutHost (the wasm
 * `Rollouts`). It runs the rollouts it is sent and posts their outcomes; the search lives
 * elsewhere.
 */
import init from '../wasm/sim_core.js';
import { errorMessage } from '../sim/protocol';
import type { FromRolloutWorker, ToRolloutWorker } from './protocol';
import { RolloutHost } from './rolloutHost';

const host = new RolloutHost();
const ready = init({ module_or_path: new URL('../wasm/sim_core_bg.wasm', import.meta.url) });

function post(msg: FromRolloutWorker): void {
  self.postMessage(msg);
}

self.onmessage = async (e: MessageEvent<ToRolloutWorker>) => {
  const msg = e.data;
  try {
    await ready;
  } catch (err) {
    post({ type: 'error', id: msg.type === 'run' ? msg.id : null, generation: msg.type === 'graph' ? msg.generation : undefined, message: errorMessage(err) });
    return;
  }
  const reply = host.handle(msg);
  if (reply) post(reply);
};
