/**
 * Hostile input and a failing worker end in a clear message, and the designer's graph
 * survives a reload (real browser, real worker, real wasm; nothing mocked).
 */
import { expect, test, type Page } from '@playwright/test';
import { encodeShare } from '../web/src/document/share';
import { findNode, inspector, node, openEditor, shot, syncState } from './editorHelpers';
import { openApp, simTime } from './helpers';

/** Makes the designer's own graph: the stand graph with one value changed (autosaved). */
async function makeLocalWork(page: Page): Promise<void> {
  await openEditor(page);
  await node(page, 'knee_bend').click();
  await inspector(page).getByLabel('value').fill('0.123');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
}

async function expectLocalWork(page: Page): Promise<void> {
  await node(page, 'knee_bend').click();
  await expect(inspector(page).getByLabel('value')).toHaveValue('0.123');
}

async function heapMB(page: Page): Promise<number> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Performance.enable');
  const { metrics } = await cdp.send('Performance.getMetrics');
  await cdp.detach();
  return (metrics.find((m) => m.name === 'JSHeapUsedSize')?.value ?? 0) / 1024 / 1024;
}

test('a deflate bomb link is refused with a clear message; the page stays light and the graph is kept', async ({ page }) => {
  await makeLocalWork(page);
  // 200 MB of graph text in a link of some hundred KB
  const bomb = encodeShare(JSON.stringify({ format: 'mnet-graph/1', nodes: [{ id: 'a', type: 'constant', label: 'x'.repeat(200 * 1024 * 1024) }], edges: [] }));
  const refused = () =>
    expect(page.getByRole('alert').filter({ hasText: 'This share link could not be opened' })).toContainText(
      'the graph in it is too large (it unpacks to more than 4 MB, the limit for a link). Your current graph is kept.',
    );
  // pasted into the open tab (a hash change), then opened in a fresh page (the boot path)
  await page.goto(`/${bomb}`);
  await refused();
  await expectLocalWork(page);
  await page.goto('about:blank');
  const t0 = Date.now();
  await page.goto(`/${bomb}`);
  await refused();
  const ms = Date.now() - t0;
  const heap = await heapMB(page);
  test.info().annotations.push({ type: 'bomb link', description: `${Math.round(bomb.length / 1024)} KB link refused ${ms} ms after the page began to load; page JS heap ${heap.toFixed(1)} MB` });
  expect(heap).toBeGreaterThan(1); // a real reading
  expect(heap).toBeLessThan(150); // the 200 MB were never unpacked in the page
  await expectLocalWork(page);
  await shot(page, 'hostile-bomb');
  await page.reload();
  await expect.poll(() => page.evaluate(() => window.__mnet?.state().status)).toBe('ready');
  await expectLocalWork(page);
});

/** A valid graph whose values overflow to infinity once it runs: a ramp from 0 (finite at
 *  time 0, so the core accepts it) times 1e6, seven times. */
function overflowGraph(): string {
  const ramp = { duration: 1, mode: 'hold', points: [{ t: 0, v: 0 }, { t: 1, v: 1 }] };
  const nodes: unknown[] = [{ id: 'big', type: 'spline', params: ramp, position: [0, 0] }];
  const edges: { from: string; to: string }[] = [];
  let prev = 'big';
  for (let i = 1; i <= 7; i++) {
    nodes.push({ id: `g${i}`, type: 'gain', params: { gain: 1e6, offset: 0 }, position: [160 * i, 0] });
    edges.push({ from: `${prev}.out`, to: `g${i}.in` });
    prev = `g${i}`;
  }
  nodes.push({ id: 'knees', type: 'output', params: { channels: ['joint/left_knee/angle/x', 'joint/right_knee/angle/x'] }, position: [1300, 0] });
  edges.push({ from: `${prev}.out`, to: 'knees.in' });
  return JSON.stringify({ format: 'mnet-graph/1', name: 'overflow', nodes, edges });
}

/** A valid graph that is infinite from the start: a constant 1 times 1e6, seven times. */
function infiniteAtZero(): string {
  const g = JSON.parse(overflowGraph());
  g.name = 'infinite';
  g.nodes[0] = { id: 'big', type: 'constant', params: { value: 1 }, position: [0, 0] };
  return JSON.stringify(g);
}

test('a graph that is not finite at time 0 is refused by the core\'s check, naming the channel, not shown as Live', async ({ page }) => {
  await openApp(page);
  await page.getByLabel('Graph file to open').setInputFiles({ name: 'infinite.json', mimeType: 'application/json', buffer: Buffer.from(infiniteAtZero()) });
  await expect(node(page, 'g7')).toBeVisible();
  await expect(syncState(page)).toHaveAttribute('data-sync', 'invalid');
  await expect(syncState(page)).toContainText('1 error — sim keeps the last good graph');
  await expect(syncState(page)).toHaveAttribute('title', /channel "joint\/left_knee\/angle\/x" to a non-finite value.*at time 0/);
  await shot(page, 'hostile-infinite-at-zero');
  // the designer fixes it: the last gain small again, and it runs
  await node(page, 'g7').click();
  await inspector(page).getByLabel('gain').fill('0.000001');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
  await expect(syncState(page)).toContainText('Live');
});

test('a graph that drives a joint to infinity while it runs: the core says where, the graph is kept, Reset works', async ({ page }) => {
  await openApp(page);
  await page.getByLabel('Graph file to open').setInputFiles({ name: 'overflow.json', mimeType: 'application/json', buffer: Buffer.from(overflowGraph()) });
  await expect(node(page, 'g7')).toBeVisible();
  const blewUp = page.getByRole('alert').filter({ hasText: 'The simulation blew up' });
  await expect(blewUp).toContainText(/joint\/left_knee\/angle\/x.*non-finite value|non-finite value.*joint\/left_knee\/angle\/x/, { timeout: 30_000 });
  await expect(blewUp).toContainText('Your graph is kept');
  await shot(page, 'hostile-overflow');
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect.poll(() => simTime(page)).toBe(0);
  await expect(blewUp).toHaveCount(0);
  // the designer fixes it: one gain of 1e-6 instead, and it runs. The chain of gains is
  // wider than the canvas at a readable zoom, so g7 is found by name (Ctrl+F), as a
  // designer would, not clicked where it may lie outside the canvas.
  await findNode(page, 'g7');
  await inspector(page).getByLabel('gain').fill('0.000001');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
  await page.reload();
  await expect.poll(() => page.evaluate(() => window.__mnet?.state().status)).toBe('ready');
  await findNode(page, 'g7');
  await expect(inspector(page).getByLabel('gain')).toHaveValue('0.000001');
});

test('a worker that dies is noticed by the watchdog and restarted with the graph; the page says so', async ({ page }) => {
  await makeLocalWork(page);
  await page.evaluate(() => window.__mnet!.killWorker());
  await page.getByRole('button', { name: 'Play' }).click();
  const alert = page.getByRole('alert').filter({ hasText: 'The simulation stopped and was restarted' });
  await expect(alert).toContainText(/did not answer for [5-9]\.\d s\. A new simulation was started with the last graph it accepted/, { timeout: 15_000 });
  await expect(alert).toContainText('Your graph is kept as it is');
  await expect.poll(() => page.evaluate(() => window.__mnet!.state().status)).toBe('ready');
  await shot(page, 'hostile-restarted');
  // it runs again, and runs the designer's graph
  await page.getByRole('button', { name: 'Play' }).click();
  await expect.poll(() => simTime(page), { timeout: 20_000 }).toBeGreaterThan(0.3);
  expect(await page.evaluate(() => window.__mnet!.client.valueOf('knee_bend.out'))).toBeCloseTo(0.123, 5);
  await expectLocalWork(page);
  await page.reload();
  await expect.poll(() => page.evaluate(() => window.__mnet?.state().status)).toBe('ready');
  await expectLocalWork(page);
});
