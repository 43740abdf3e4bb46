// The runtime package (packages/runtime): its size as npm gives it (the tarball of
// `npm pack`, unpacked, the wasm inside gzipped) and the walk's physics steps per second
// through its public API in a fresh Node process (scripts/lib/bench-runtime-steps.mjs) and,
// unless BENCH_PAGE=0, in headless Chromium (e2e/runtime-bench.spec.ts: play.html?bench=1).
import { execFileSync, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { ROOT, fail, info } from './util.mjs';
import { RUNTIME_DIR, RUNTIME_DIST } from './runtime-package.mjs';
import { freePort } from './bench-page-sampler.mjs';
import { ensureChromium } from './steps.mjs';

/** The page's figure (the app's production build served by vite preview, as the e2e tests). */
async function chromiumWalk() {
  ensureChromium();
  const out = path.join(ROOT, 'test-results', 'runtime-bench.json');
  fs.rmSync(out, { force: true });
  const r = spawnSync('npx', ['playwright', 'test', '-c', 'playwright.config.ts', 'e2e/runtime-bench.spec.ts'], {
    cwd: ROOT,
    stdio: ['ignore', 2, 2], // stdout carries only the bench's JSON
    env: { ...process.env, MNET_PERF: '1', MNET_E2E_PORT: process.env.MNET_E2E_PORT ?? String(await freePort()) },
  });
  if (r.status !== 0 || !fs.existsSync(out)) fail(`e2e/runtime-bench.spec.ts failed (exit ${r.status})`);
  return { benchmark: 'walk', runs: 3, sim_seconds_per_run: 10, stepping: 'step(1 / anim_hz) a frame, on the page thread', ...JSON.parse(fs.readFileSync(out, 'utf8')) };
}

export async function benchRuntime({ simSeconds = 10, runs = 5 } = {}) {
  const entry = path.join(RUNTIME_DIST, 'index.js');
  if (!fs.existsSync(entry)) fail('packages/runtime/dist is missing: the runtime package build did not run?');
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'mnet-runtime-bench-'));
  try {
    const [packed] = JSON.parse(execFileSync('npm', ['pack', '--json', '--pack-destination', dir], { cwd: RUNTIME_DIR, encoding: 'utf8' }));
    const tarball = fs.statSync(path.join(dir, packed.filename)).size;
    const inline = fs.readFileSync(path.join(RUNTIME_DIST, 'core', 'wasm-inline.js'), 'utf8');
    const b64 = inline.match(/'([A-Za-z0-9+/=]+)'/)?.[1];
    if (!b64) fail('packages/runtime/dist/core/wasm-inline.js holds no base64 wasm');
    const size = {
      tarball_bytes: tarball,
      unpacked_bytes: packed.unpackedSize,
      files: packed.entryCount,
      wasm_gzip_bytes: Buffer.from(b64, 'base64').length,
    };
    info(`tarball ${(tarball / 1024).toFixed(0)} KiB, the wasm inside ${(size.wasm_gzip_bytes / 1024).toFixed(0)} KiB gzipped`);
    const out = execFileSync(process.execPath, [path.join(ROOT, 'scripts', 'lib', 'bench-runtime-steps.mjs'), entry, path.join(ROOT, 'graphs', 'walk.json'), String(simSeconds), String(runs)], {
      encoding: 'utf8',
      stdio: ['ignore', 'pipe', 'inherit'],
    });
    const walk = { benchmark: 'walk', runs, sim_seconds_per_run: simSeconds, stepping: 'step(1 / anim_hz) a frame', ...JSON.parse(out) };
    info(`walk through the package in Node: ${Math.round(walk.steps_per_second)} steps/s (first simulation ready in ${walk.first_simulation_ms} ms)`);
    const chromium = process.env.BENCH_PAGE === '0' ? { skipped: 'BENCH_PAGE=0' } : { walk: await chromiumWalk() };
    if (chromium.walk) info(`walk through the package in Chromium: ${Math.round(chromium.walk.steps_per_second)} steps/s`);
    return { size, node: { walk }, chromium };
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
}
