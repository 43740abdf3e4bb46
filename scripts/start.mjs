#!/usr/bin/env node
// npm start: install what is missing, build the core to wasm, serve the app with Vite.
//   PORT=8080 npm start      serve on another port (default 5173)
import { spawn } from 'node:child_process';
import path from 'node:path';
import { ROOT, bold, fail, firstExisting, green, info, main, nodeBin, step } from './lib/util.mjs';
import { VITE_CONFIGS, buildWasm, ensureNpm, ensureRustTarget, ensureWasmBindgen } from './lib/steps.mjs';

await main(async () => {
  const port = Number(process.env.PORT || 5173);
  if (!Number.isInteger(port) || port <= 0 || port > 65535) fail(`PORT must be a port number, got "${process.env.PORT}"`);

  ensureNpm();
  ensureRustTarget();
  ensureWasmBindgen();
  buildWasm();

  step('Serve the web app (Vite dev server)');
  const config = firstExisting(VITE_CONFIGS);
  if (!config) fail(`no Vite config found (looked for ${VITE_CONFIGS.join(', ')}): the web app (web/) is not there yet?`);
  const vite = nodeBin('vite');
  const url = `http://localhost:${port}/`;
  // --strictPort: fail instead of silently moving to another port, so the URL printed is true.
  const args = ['--config', path.relative(ROOT, config), '--port', String(port), '--strictPort'];
  info(`$ vite ${args.join(' ')}`);

  const child = spawn(vite, args, { cwd: ROOT, stdio: ['inherit', 'pipe', 'inherit'] });
  let announced = false;
  child.stdout.on('data', (chunk) => {
    process.stdout.write(chunk);
    if (!announced && /ready in|Local:/.test(chunk.toString())) {
      announced = true;
      process.stdout.write(`\n  ${bold(green(`Motion Networks is running at ${url}`))}\n  (Ctrl+C to stop)\n\n`);
    }
  });
  for (const sig of ['SIGINT', 'SIGTERM', 'SIGHUP']) process.on(sig, () => child.kill(sig));
  const res = await new Promise((resolve) => {
    child.on('error', (err) => resolve({ err }));
    child.on('exit', (code, signal) => resolve({ code, signal }));
  });
  if (res.err) fail(`could not start vite: ${res.err.message}`);
  if (res.signal) return 0; // stopped with Ctrl+C / kill
  if (res.code !== 0) fail(`the Vite dev server exited with code ${res.code} (is port ${port} already in use? set PORT=...)`);
  return 0;
});
