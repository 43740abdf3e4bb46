/**
 * The sampler in the page, for `npm run bench` (scripts/lib/bench-page-sampler.mjs): the
 * editor's own pool of Web Workers (web/src/sampler/pool.ts) sampling the jump from the
 * Sampler panel with 1 and with 2 workers, seed 1 (the CLI's candidates). Numbers only, no
 * thresholds; opt-in with MNET_PERF=1. In the page, each batch's end is when the panel
 * shows its rollouts (a MutationObserver on data-tried); the first batch runs from the Start
 * click (the pool starting, the wasm compiling), the warm ones from the first batch's end.
 * Writes test-results/sampler-bench.json.
 *   MNET_PERF=1 npx playwright test -c playwright.config.ts sampler-bench
 *   MNET_BENCH_WORKERS=1,2 MNET_BENCH_BATCHES=2 MNET_BENCH_GRAPH=jump
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import { expect, test } from '@playwright/test';
import { openApp } from './helpers';

const workerCounts = (process.env.MNET_BENCH_WORKERS ?? '1,2').split(',').map(Number);
const batches = Number(process.env.MNET_BENCH_BATCHES ?? 2);
const graph = process.env.MNET_BENCH_GRAPH ?? 'jump';

interface Mark {
  tried: number;
  t: number;
}

test('sampler rollouts per second in the page', async ({ page }) => {
  test.setTimeout(900_000);
  await openApp(page);
  await page.getByLabel('Graph', { exact: true }).selectOption(graph);
  await expect.poll(() => page.evaluate(() => window.__mnet!.state().graphName)).toBe(graph);
  // the sampler alone: the character's own simulation paused
  const pause = page.getByRole('button', { name: 'Pause' });
  if (await pause.isVisible()) await pause.click();
  const panel = page.getByRole('region', { name: 'Sampler' });
  const stats = page.getByTestId('sampler-stats');
  const tried = async () => Number(await stats.getAttribute('data-tried'));
  const runs = [];
  for (const workers of workerCounts) {
    await panel.getByLabel('Workers').fill(String(workers));
    await page.evaluate(() => {
      const w = window as unknown as { __marks: { tried: number; t: number }[]; __t0: number; __observer?: MutationObserver };
      w.__observer?.disconnect();
      w.__marks = [];
      const el = document.querySelector('[data-testid="sampler-stats"]')!;
      const start = [...document.querySelectorAll('button')].find((b) => b.textContent?.trim() === 'Start')!;
      start.addEventListener('click', () => (w.__t0 = performance.now()), { capture: true, once: true });
      let last = Number(el.getAttribute('data-tried'));
      w.__observer = new MutationObserver(() => {
        const n = Number(el.getAttribute('data-tried'));
        if (n !== last && n > 0) w.__marks.push({ tried: n, t: performance.now() });
        last = n;
      });
      w.__observer.observe(el, { attributes: true, attributeFilter: ['data-tried'] });
    });
    await panel.getByRole('button', { name: 'Start', exact: true }).click();
    await expect(stats).toHaveAttribute('data-workers', String(workers));
    // the last batch is in flight once batches - 1 have landed: Stop lets it finish
    const marked = () => page.evaluate(() => (window as unknown as { __marks: Mark[] }).__marks.length);
    await expect.poll(marked, { timeout: 600_000, intervals: [100] }).toBeGreaterThanOrEqual(batches - 1);
    await panel.getByRole('button', { name: 'Stop' }).click();
    await expect(stats).toHaveAttribute('data-status', 'stopped', { timeout: 600_000 });
    const { marks, t0 } = await page.evaluate(() => {
      const w = window as unknown as { __marks: Mark[]; __t0: number };
      return { marks: w.__marks, t0: w.__t0 };
    });
    expect(marks.length).toBeGreaterThanOrEqual(batches);
    const [first, last] = [marks[0], marks[marks.length - 1]];
    const s = (ms: number) => +(ms / 1000).toFixed(3);
    runs.push({
      workers,
      batch: first.tried,
      first_batch: { rollouts: first.tried, seconds: s(first.t - t0), rollouts_per_second: +(first.tried / ((first.t - t0) / 1000)).toFixed(2) },
      warm: { rollouts: last.tried - first.tried, seconds: s(last.t - first.t), rollouts_per_second: +((last.tried - first.tried) / ((last.t - first.t) / 1000)).toFixed(2) },
    });
    expect(await tried()).toBe(last.tried);
  }
  const report = {
    graph,
    batches,
    runs,
    cores: await page.evaluate(() => navigator.hardwareConcurrency),
    load_average_1m: +os.loadavg()[0].toFixed(2),
    browser: 'headless Chromium (the production build, vite preview)',
  };
  mkdirSync('test-results', { recursive: true });
  writeFileSync('test-results/sampler-bench.json', JSON.stringify(report, null, 2));
  console.log(JSON.stringify(report, null, 2));
});
