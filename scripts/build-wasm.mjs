#!/usr/bin/env node
// Only the wasm: `node scripts/build-wasm.mjs [--force]` (what the other scripts run first).
import { main } from './lib/util.mjs';
import { buildWasm, ensureRustTarget, ensureWasmBindgen } from './lib/steps.mjs';

await main(async () => {
  ensureRustTarget();
  ensureWasmBindgen();
  buildWasm({ force: process.argv.includes('--force') });
  return 0;
});
