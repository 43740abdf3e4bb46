// The sampler in the page: e2e/sampler-bench.spec.ts in headless Chromium (the editor's
// pool of Web Workers, the production build served by vite preview as for the e2e tests).
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import path from 'node:path';
import { ROOT, StepError, fail, info } from './util.mjs';
import { CHROMIUM, ensureChromium } from './steps.mjs';

const OUT = path.join(ROOT, 'test-results', 'sampler-bench.json');

/** A port nothing listens on now: Playwright's web server reuses a running one, which on
 *  a shared machine may be someone else's build. */
export function freePort() {
  return new Promise((resolve, reject) => {
    const srv = net.createServer();
    srv.once('error', reject);
    srv.listen(0, '127.0.0.1', () => {
      const { port } = srv.address();
      srv.close(() => resolve(port));
    });
  });
}

/** Rollouts per second in the page per worker count, or { skipped } without Chromium. */
export async function benchPageSampler({ graph, workerCounts, batches }) {
  try {
    ensureChromium();
  } catch (e) {
    if (e instanceof StepError) return { skipped: `no Chromium at ${CHROMIUM}: ${e.message.split('\n')[0]}` };
    throw e;
  }
  fs.rmSync(OUT, { force: true });
  info('$ npx playwright test -c playwright.config.ts sampler-bench   (MNET_PERF=1)');
  const r = spawnSync('npx', ['playwright', 'test', '-c', 'playwright.config.ts', 'sampler-bench'], {
    cwd: ROOT,
    // its report goes to stderr: stdout carries only the bench's one JSON object
    stdio: ['ignore', 2, 2],
    env: {
      ...process.env,
      MNET_PERF: '1',
      MNET_E2E_PORT: process.env.MNET_E2E_PORT ?? String(await freePort()),
      MNET_BENCH_GRAPH: path.basename(graph, '.json'),
      MNET_BENCH_WORKERS: workerCounts.join(','),
      MNET_BENCH_BATCHES: String(batches),
    },
  });
  if (r.status !== 0 || !fs.existsSync(OUT)) fail(`the page sampler benchmark failed (exit ${r.status})`);
  return JSON.parse(fs.readFileSync(OUT, 'utf8'));
}
