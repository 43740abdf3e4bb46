#!/usr/bin/env node
// npm run build: the core to wasm, then a production build of the web app (vite build).
import path from 'node:path';
import { ROOT, fail, firstExisting, main, nodeBin, runOrFail, step } from './lib/util.mjs';
import { VITE_CONFIGS, buildWasm, ensureNpm, ensureRustTarget, ensureWasmBindgen } from './lib/steps.mjs';

await main(async () => {
  const force = process.argv.includes('--force');
  ensureNpm();
  ensureRustTarget();
  ensureWasmBindgen();
  buildWasm({ force });

  step('Build the web app (vite build)');
  const config = firstExisting(VITE_CONFIGS);
  if (!config) fail(`no Vite config found (looked for ${VITE_CONFIGS.join(', ')}): the web app (web/) is not there yet?`);
  runOrFail('vite build', nodeBin('vite'), ['build', '--config', path.relative(ROOT, config)]);
  return 0;
});
