#!/usr/bin/env node
// Rebuild only the runtime package's dist/ (after the wasm): node scripts/build-runtime.mjs [--force]
import { main } from './lib/util.mjs';
import { buildWasm } from './lib/steps.mjs';
import { buildRuntimePackage } from './lib/runtime-package.mjs';

await main(async () => {
  buildWasm();
  buildRuntimePackage({ force: process.argv.includes('--force') });
  return 0;
});
