/** Reads a share link off the UI thread (see readShare.ts): one request, one reply. */
import init, * as wasm from '../wasm/sim_core.js';
import { coreFrom } from './core';
import { readShare, type ShareRead } from './readShare';

self.onmessage = async (e: MessageEvent<{ hash: string }>) => {
  let reply: ShareRead;
  try {
    await init({ module_or_path: new URL('../wasm/sim_core_bg.wasm', import.meta.url) });
    reply = readShare(coreFrom(wasm), e.data.hash);
  } catch (err) {
    reply = { error: `This share link could not be checked: ${err instanceof Error ? err.message : String(err)}. Your current graph is kept.` };
  }
  self.postMessage(reply);
};
