#!/usr/bin/env node
// npm run build: the core to wasm, the runtime package (packages/runtime/dist), then a
// production build of the web app (vite build; its play page imports the package).
import path from 'node:path';
import { ROOT, fail, firstExisting, main, nodeBin, runOrFail, step } from './lib/util.mjs';
import { VITE_CONFIGS, buildWasm, ensureNpm, ensureRustTarget, ensureWasmBindgen } from './lib/steps.mjs';
import { buildRuntimePackage } from './lib/runtime-package.mjs';

await main(async () => {
  const force = process.argv.includes('--force');
  ensureNpm();
  ensureRustTarget();
  ensureWasmBindgen();
  buildWasm({ force });
  buildRuntimePackage({ force });

  step('Build the web app (vite build)');
  const config = firstExisting(VITE_CONFIGS);
  if (!config) fail(`no Vite config found (looked for ${VITE_CONFIGS.join(', ')}): the web app (web/) is not there yet?`);
  runOrFail('vite build', nodeBin('vite'), ['build', '--config', path.relative(ROOT, config)]);
  return 0;
});
