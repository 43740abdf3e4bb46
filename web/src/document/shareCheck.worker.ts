/** Reads a share link or a graph file off the UI thread (see checkShare.ts): one request,
 *  one reply. */
import init, * as wasm from '../wasm/sim_core.js';
import { readGraphFile } from '../files/readGraph';
import type { CheckRequest, FileRead } from './checkShare';
import { coreFrom } from './core';
import { readShare, type ShareRead } from './readShare';

self.onmessage = async (e: MessageEvent<CheckRequest>) => {
  const req = e.data;
  let reply: ShareRead | FileRead;
  try {
    await init({ module_or_path: new URL('../wasm/sim_core_bg.wasm', import.meta.url) });
    const core = coreFrom(wasm);
    reply = 'hash' in req ? readShare(core, req.hash) : readGraphFile(core, await req.file.text(), req.file.name);
  } catch (err) {
    const why = err instanceof Error ? err.message : String(err);
    reply = { error: 'hash' in req ? `This share link could not be checked: ${why}. Your current graph is kept.` : `Could not open ${req.file.name}: ${why}. Your graph is kept.` };
  }
  self.postMessage(reply);
};
