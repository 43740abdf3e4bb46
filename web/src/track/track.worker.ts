/** One tracking worker: a thin facade over TrackHost (one replica of the core's search). */
import init from '../wasm/sim_core.js';
import { errorMessage } from '../sim/protocol';
import type { FromTrackWorker, ToTrackWorker } from './protocol';
import { TrackHost } from './trackHost';

const host = new TrackHost();
const ready = init({ module_or_path: new URL('../wasm/sim_core_bg.wasm', import.meta.url) });

self.onmessage = async (e: MessageEvent<ToTrackWorker>) => {
  const msg = e.data;
  let reply: FromTrackWorker;
  try {
    await ready;
    reply = host.handle(msg);
  } catch (err) {
    reply = { type: 'error', id: msg.id, message: errorMessage(err) };
  }
  self.postMessage(reply);
};
