#!/usr/bin/env node
// npm start: install what is missing, build the core to wasm, serve the app with Vite.
//   PORT=8080 npm start      serve on another port (default 5173)
//   MNET_NO_WATCH=1          don't rebuild the wasm when sim-core changes
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { ROOT, SIM_CORE, bold, fail, firstExisting, green, info, log, main, nodeBin, step, warn } from './lib/util.mjs';
import { VITE_CONFIGS, buildWasm, ensureNpm, ensureRustTarget, ensureWasmBindgen } from './lib/steps.mjs';
import { buildRuntimePackage } from './lib/runtime-package.mjs';

await main(async () => {
  const port = Number(process.env.PORT || 5173);
  if (!Number.isInteger(port) || port <= 0 || port > 65535) fail(`PORT must be a port number, got "${process.env.PORT}"`);

  ensureNpm();
  ensureRustTarget();
  ensureWasmBindgen();
  buildWasm();
  buildRuntimePackage();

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
  const announce = () => {
    if (announced) return;
    announced = true;
    process.stdout.write(`\n  ${bold(green(`Motion Networks is running at ${url}`))}\n  (Ctrl+C to stop)\n\n`);
  };
  child.stdout.on('data', (chunk) => {
    process.stdout.write(chunk);
    // After Vite's own "Local: / Network:" lines.
    if (/Local:/.test(chunk.toString())) setTimeout(announce, 150);
    else if (/ready in/.test(chunk.toString())) setTimeout(announce, 1500);
  });
  const watchers = process.env.MNET_NO_WATCH ? [] : watchSimCore();
  for (const sig of ['SIGINT', 'SIGTERM', 'SIGHUP']) process.on(sig, () => child.kill(sig));
  const res = await new Promise((resolve) => {
    child.on('error', (err) => resolve({ err }));
    child.on('exit', (code, signal) => resolve({ code, signal }));
  });
  for (const w of watchers) w.close();
  if (res.err) fail(`could not start vite: ${res.err.message}`);
  if (res.signal) return 0; // stopped with Ctrl+C / kill
  if (res.code !== 0) fail(`the Vite dev server exited with code ${res.code} (is port ${port} already in use? set PORT=...)`);
  return 0;
});

/** Rebuild the wasm and the runtime package (node scripts/build-runtime.mjs, in the
 *  background) when sim-core changes; Vite then reloads the page with the new core. */
function watchSimCore() {
  const watchers = [];
  let timer = null;
  let building = false;
  let again = false;
  const rebuild = () => {
    if (building) {
      again = true;
      return;
    }
    building = true;
    log(bold('\n==> sim-core changed: rebuilding the wasm'));
    const b = spawn(process.execPath, [path.join(ROOT, 'scripts', 'build-runtime.mjs')], { cwd: ROOT, stdio: 'inherit' });
    b.on('exit', (code) => {
      building = false;
      if (code === 0) log(green('    wasm rebuilt: Vite reloads the page'));
      else warn('the wasm rebuild failed (see above); still serving the previous build');
      if (again) {
        again = false;
        rebuild();
      }
    });
  };
  // the shipped worlds (worlds/) are compiled into the core too
  for (const dir of ['src', 'characters', '../worlds']) {
    const full = path.join(SIM_CORE, dir);
    if (!fs.existsSync(full)) continue;
    try {
      watchers.push(
        fs.watch(full, { recursive: true }, () => {
          clearTimeout(timer);
          timer = setTimeout(rebuild, 400);
        }),
      );
    } catch (e) {
      warn(`cannot watch sim-core/${dir} (${e.message}); restart npm start after changing the core`);
    }
  }
  if (watchers.length) info('watching sim-core/src, sim-core/characters and worlds: the wasm is rebuilt when they change');
  return watchers;
}
