/**
 * Editor performance, measured in real Chromium (opt-in: MNET_PERF=1; `npm run bench` runs
 * it with BENCH_EDITOR=1). Numbers only, no pass/fail thresholds: the display frame rate
 * while the walk graph simulates, frame times while a 200-node graph is panned and zoomed,
 * how long an edit takes to reach the running simulation, and the browser sampler's jump
 * rollouts per second with 1 and all cores' workers, and the start-up: from the navigation
 * to the first pose of the core drawn in the viewport, over fresh (cold-cache) page loads.
 * Writes test-results/perf.json.
 *   MNET_PERF=1 npx playwright test -c playwright.config.ts perf
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import { expect, test, type Browser, type Page } from '@playwright/test';
import { inspector, node, openEditor, syncState } from './editorHelpers';

/** Counts display frames (requestAnimationFrame) in the page for `ms` while `during` runs. */
async function frames(page: Page, ms: number, during: () => Promise<void> = async () => {}) {
  await page.evaluate(() => {
    const w = window as unknown as { __perf: number[]; __perfOn: boolean };
    w.__perf = [];
    w.__perfOn = true;
    const loop = (t: number) => {
      if (!w.__perfOn) return;
      w.__perf.push(t);
      requestAnimationFrame(loop);
    };
    requestAnimationFrame(loop);
  });
  const t0 = Date.now();
  await during();
  const left = ms - (Date.now() - t0);
  if (left > 0) await page.waitForTimeout(left);
  const ts = await page.evaluate(() => {
    const w = window as unknown as { __perf: number[]; __perfOn: boolean };
    w.__perfOn = false;
    return w.__perf;
  });
  const dt = ts.slice(1).map((t, i) => t - ts[i]).sort((a, b) => a - b);
  const span = (ts[ts.length - 1] - ts[0]) / 1000;
  const pick = (q: number) => +(dt[Math.min(dt.length - 1, Math.floor(q * dt.length))] ?? NaN).toFixed(1);
  return {
    fps: +((ts.length - 1) / span).toFixed(1),
    frames: ts.length,
    median_ms: pick(0.5),
    p95_ms: pick(0.95),
    worst_ms: +(dt[dt.length - 1] ?? NaN).toFixed(1),
    // frames that took longer than 1.5 display frames at 60 Hz
    long_frames: dt.filter((d) => d > 25).length,
  };
}

/** Share of the page's main thread spent running code (not idle) over `ms`, from a CPU
 *  profile: tells the editor's own work apart from rendering and a loaded machine. */
async function mainThreadBusy(page: Page, run: () => Promise<unknown>): Promise<number> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Profiler.enable');
  await cdp.send('Profiler.setSamplingInterval', { interval: 1000 });
  await cdp.send('Profiler.start');
  await run();
  const { profile } = await cdp.send('Profiler.stop');
  await cdp.detach();
  const idle = new Set(profile.nodes.filter((n) => n.callFrame.functionName === '(idle)').map((n) => n.id));
  const samples = profile.samples ?? [];
  return +((1 - samples.filter((x) => idle.has(x)).length / Math.max(1, samples.length)) * 100).toFixed(1);
}

const STARTUP_LOADS = 5;

/**
 * Start-up over `STARTUP_LOADS` page loads, each in a fresh browser context (an empty HTTP
 * cache, so the wasm is fetched and compiled each time): ms from the navigation start to
 * the app's marks (web/src/startup/marks.ts) and the wasm's download, median over the loads.
 */
async function startup(browser: Browser, baseURL: string, viewport: { width: number; height: number } | null) {
  const loads: Record<string, number>[] = [];
  for (let i = 0; i < STARTUP_LOADS; i++) {
    const context = await browser.newContext({ baseURL, viewport });
    const page = await context.newPage();
    await page.goto('/');
    await page.waitForFunction(() => performance.getEntriesByName('mnet:first-frame').length > 0, null, { timeout: 60_000 });
    loads.push(
      await page.evaluate(() => {
        const at = (name: string) => +(performance.getEntriesByName(name)[0]?.startTime ?? NaN).toFixed(1);
        const nav = performance.getEntriesByType('navigation')[0] as PerformanceNavigationTiming | undefined;
        const wasm = performance.getEntriesByType('resource').find((e) => e.name.endsWith('.wasm')) as PerformanceResourceTiming | undefined;
        return {
          dom_content_loaded_ms: +(nav?.domContentLoadedEventEnd ?? NaN).toFixed(1),
          app_start_ms: at('mnet:app-start'),
          worker_start_ms: at('mnet:worker-start'),
          core_ready_ms: at('mnet:core-ready'),
          first_frame_ms: at('mnet:first-frame'),
          // the page's own fetch of the wasm (the editor's validation core); the worker's is in the worker
          page_wasm_fetched_ms: +(wasm?.responseEnd ?? NaN).toFixed(1),
        };
      }),
    );
    await context.close();
  }
  const median = (k: string) => {
    const xs = loads.map((l) => l[k]).sort((a, b) => a - b);
    return xs[xs.length >> 1];
  };
  const keys = Object.keys(loads[0]);
  return {
    loads: STARTUP_LOADS,
    median: Object.fromEntries(keys.map((k) => [k, median(k)])),
    first_frame_ms_each: loads.map((l) => l.first_frame_ms),
  };
}

/** A valid 200-node graph: a constant, 198 gains in a chain laid out in a grid, one output. */
function bigGraph(): string {
  const nodes: unknown[] = [{ id: 'src', type: 'constant', params: { value: 0.1 }, position: [0, 0] }];
  const edges: { from: string; to: string }[] = [];
  let prev = 'src';
  for (let i = 0; i < 198; i++) {
    const id = `g${i}`;
    nodes.push({ id, type: 'gain', params: { gain: 1 }, position: [((i + 1) % 14) * 220, Math.floor((i + 1) / 14) * 110] });
    edges.push({ from: `${prev}.out`, to: `${id}.in` });
    prev = id;
  }
  nodes.push({ id: 'knees', type: 'output', params: { channels: ['joint/left_knee/angle/x', 'joint/right_knee/angle/x'] }, position: [0, 1700] });
  edges.push({ from: `${prev}.out`, to: 'knees.in' });
  return JSON.stringify({ format: 'mnet-graph/1', name: 'Perf 200', nodes, edges });
}

test('editor performance', async ({ page, browser, baseURL }) => {
  test.setTimeout(300_000);
  const start = await startup(browser, baseURL!, page.viewportSize());
  await openEditor(page);
  const idle = await frames(page, 3000);

  // an edit reaching the running simulation (the stand graph, playing): from the typed
  // value to the first simulated frame whose graph evaluation used it (read from the
  // frames the worker sends), in ms and in displayed frames
  await page.getByRole('button', { name: 'Play' }).click();
  await page.waitForTimeout(1000);
  await node(page, 'knee_bend').click();
  const edit = await page.evaluate(async () => {
    const c = window.__mnet!.client;
    const input = document.querySelector<HTMLInputElement>('[aria-label="Inspector"] input[aria-label="value"]')!;
    const knee = () => {
      const f = c.timeline.last;
      const p = f?.layout.ports.get('knee_bend.out');
      return f && p ? f.values[p.offset] : NaN;
    };
    const t = performance.now();
    let displayed = 0;
    const set = Object.getOwnPropertyDescriptor(HTMLInputElement.prototype, 'value')!.set!;
    set.call(input, '0.11');
    input.dispatchEvent(new Event('input', { bubbles: true }));
    while (Math.abs(knee() - 0.11) > 1e-6 && performance.now() - t < 5000) {
      await new Promise((r) => requestAnimationFrame(r));
      displayed++;
    }
    return { ms: +(performance.now() - t).toFixed(1), displayed_frames: displayed };
  });
  await expect(inspector(page).getByLabel('value')).toHaveValue('0.11');
  await page.getByRole('button', { name: 'Pause' }).click();

  // the walk graph simulating (the gallery opens it playing; the editor, the viewport and
  // live values on screen)
  await page.getByLabel('Graph', { exact: true }).selectOption('walk');
  await expect.poll(() => page.evaluate(() => window.__mnet!.state().graphName)).toBe('walk');
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
  await page.waitForTimeout(1000);
  const t0 = await page.evaluate(() => window.__mnet!.time());
  let simulating!: Awaited<ReturnType<typeof frames>>;
  const simBusy = await mainThreadBusy(page, async () => (simulating = await frames(page, 5000)));
  const t1 = await page.evaluate(() => window.__mnet!.time());
  const realtime = +((t1 - t0) / 5).toFixed(2);
  await page.getByRole('button', { name: 'Pause' }).click();

  // a 200-node graph: pan (right-button drag) and zoom (wheel)
  await page.getByLabel('Graph file to open').setInputFiles({ name: 'perf.json', mimeType: 'application/json', buffer: Buffer.from(bigGraph()) });
  await expect(page.locator('.react-flow__node')).toHaveCount(200);
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
  await page.getByRole('button', { name: 'Pause' }).click();
  const box = (await page.getByLabel('Graph editor canvas').boundingBox())!;
  const cx = box.x + box.width / 2;
  const cy = box.y + box.height / 2;
  await page.keyboard.press('f');
  let pan!: Awaited<ReturnType<typeof frames>>;
  const panBusy = await mainThreadBusy(page, async () => (pan = await frames(page, 3000, async () => {
    await page.mouse.move(cx, cy);
    await page.mouse.down({ button: 'right' });
    for (let i = 0; i < 60; i++) await page.mouse.move(cx + Math.sin(i / 6) * 200, cy + Math.cos(i / 6) * 80);
    await page.mouse.up({ button: 'right' });
  })));
  let zoom!: Awaited<ReturnType<typeof frames>>;
  const zoomBusy = await mainThreadBusy(page, async () => (zoom = await frames(page, 3000, async () => {
    await page.mouse.move(cx, cy);
    for (let i = 0; i < 40; i++) await page.mouse.wheel(0, i < 20 ? -60 : 60);
  })));

  // the sampler in the browser: jump rollouts per second on a pool of 1 and of all cores'
  // Web Workers (from the 16th to the 48th rollout: the pool is up and the wasm compiled)
  await page.getByLabel('Graph', { exact: true }).selectOption('jump');
  await expect.poll(() => page.evaluate(() => window.__mnet!.state().graphName)).toBe('jump');
  await page.getByRole('button', { name: 'Pause' }).click();
  const sampler = page.getByRole('region', { name: 'Sampler' });
  const stats = page.getByTestId('sampler-stats');
  const tried = async () => Number(await stats.getAttribute('data-tried'));
  const cores = await page.evaluate(() => navigator.hardwareConcurrency || 1);
  const browserSampler: { workers: number; rollouts_per_second: number }[] = [];
  for (const workers of [...new Set([1, cores])]) {
    await sampler.getByLabel('Workers').fill(String(workers));
    await sampler.getByRole('button', { name: 'Start', exact: true }).click();
    await expect.poll(tried, { timeout: 120_000, intervals: [50] }).toBeGreaterThanOrEqual(16);
    const [n0, t0] = [await tried(), Date.now()];
    await expect.poll(tried, { timeout: 240_000, intervals: [50] }).toBeGreaterThanOrEqual(48);
    const [n1, t1] = [await tried(), Date.now()];
    browserSampler.push({ workers, rollouts_per_second: +((n1 - n0) / ((t1 - t0) / 1000)).toFixed(2) });
    await sampler.getByRole('button', { name: 'Stop' }).click();
    await expect(stats).toHaveAttribute('data-status', 'stopped');
  }

  const report = {
    date: new Date().toISOString(),
    machine: { cpu: os.cpus()[0]?.model ?? 'unknown', cores: os.cpus().length, load_average_1m: +os.loadavg()[0].toFixed(2) },
    renderer: 'headless Chromium, SwiftShader (software WebGL)',
    viewport: page.viewportSize(),
    startup: start,
    idle,
    walk_simulating: { ...simulating, sim_realtime_factor: realtime, main_thread_busy_pct: simBusy },
    edit_to_simulation: edit,
    graph_200_nodes: { pan: { ...pan, main_thread_busy_pct: panBusy }, zoom: { ...zoom, main_thread_busy_pct: zoomBusy } },
    browser_sampler_jump: browserSampler,
  };
  mkdirSync('test-results', { recursive: true });
  writeFileSync('test-results/perf.json', JSON.stringify(report, null, 2));
  console.log(JSON.stringify(report, null, 2));
  test.info().annotations.push({ type: 'perf', description: JSON.stringify(report) });
});
