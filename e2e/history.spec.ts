/**
 * The history panel in the real browser: every autosave point a version with its
 * background run (the real core in a worker), a named version's push test, the mark where
 * the graph started to fall, restore (undoable, itself a version), versions kept across a
 * reload (IndexedDB), and the diff of two versions on the canvas and in words.
 */
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { expect, test, type Page } from '@playwright/test';
import * as wasm from '../web/src/wasm/sim_core.js';
import { findNode, inspector, node, shot, syncState } from './editorHelpers';

/** A small push test so that it ends within the test: 2 directions, 1 phase, 100 N steps. */
const PUSH = { directions: 2, phases: 1, step: 100, max_force: 500, settle: 2, warmup: 1 };

const history = (page: Page) => page.getByRole('region', { name: 'History' });
const versions = (page: Page) => history(page).locator('li.version');
const newest = (page: Page) => versions(page).first();

async function open(page: Page): Promise<void> {
  await page.goto(`/?push-test=${encodeURIComponent(JSON.stringify(PUSH))}`);
  await expect.poll(() => page.evaluate(() => window.__mnet?.state().status ?? 'no-hook'), { timeout: 30_000 }).toBe('ready');
  await expect(node(page, 'knee_bend')).toBeVisible();
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
}

async function setKnee(page: Page, value: string): Promise<void> {
  await node(page, 'knee_bend').click();
  await inspector(page).getByLabel('value').fill(value);
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
}

/** The core in Node, for what the browser's worker should have found. */
function nodeCore(): typeof wasm {
  wasm.initSync({ module: readFileSync(fileURLToPath(new URL('../web/src/wasm/sim_core_bg.wasm', import.meta.url))) });
  return wasm;
}

test('every autosave is a version with its run; naming one runs its push test; a fall is marked; restore is a new version and undoable; reload keeps them', async ({ page }) => {
  test.setTimeout(300_000);
  await open(page);
  await expect(versions(page)).toHaveCount(1);
  const first = newest(page).locator('.version-measure');
  await expect(first).toHaveAttribute('data-run', 'upright', { timeout: 90_000 });
  await expect(first).toContainText(/stood 10 s/);

  // an edit that makes it fall at once: a new version, measured, marked
  await setKnee(page, '1.2');
  await expect(versions(page)).toHaveCount(2);
  await expect(newest(page).locator('.version-measure')).toHaveAttribute('data-run', 'fell', { timeout: 90_000 });
  await expect(newest(page)).toContainText(/fell at 0\.\d s/);
  await expect(newest(page)).toContainText('started to fall here');

  // naming the first version runs its push test in the worker: the core's answer in Node
  const baseline = versions(page).nth(1);
  await baseline.getByRole('button', { name: /^Name the version/ }).click();
  await history(page).getByRole('textbox', { name: /Name of the version/ }).fill('baseline');
  await page.keyboard.press('Enter');
  await expect(baseline).toHaveAttribute('data-label', 'baseline');
  await expect(baseline.locator('.version-measure')).toHaveAttribute('data-weakest', /\d+/, { timeout: 120_000 });
  const storedJson = await page.evaluate(() => new Promise<string>((resolve, reject) => {
    const r = indexedDB.open('mnet-history');
    r.onsuccess = () => {
      const all = r.result.transaction('versions').objectStore('versions').getAll();
      all.onsuccess = () => resolve((all.result as { json: string; label?: string }[]).find((v) => v.label === 'baseline')!.json);
      all.onerror = () => reject(all.error);
    };
  }));
  const expected = JSON.parse(nodeCore().push_test_json(storedJson, JSON.stringify(PUSH))) as { weakest_n: number };
  await expect(baseline.locator('.version-measure')).toHaveAttribute('data-weakest', String(expected.weakest_n));
  await expect(baseline).toContainText(`weakest push ${expected.weakest_n} N`);
  await shot(page, 'history-panel');

  // restore: the knee is back, the restore is a version of its own (its run is the baseline's)
  await baseline.getByRole('button', { name: /^Restore the version/ }).click();
  await expect(versions(page)).toHaveCount(3);
  await expect(newest(page)).toContainText('(restored)');
  await expect(newest(page).locator('.version-measure')).toHaveAttribute('data-run', 'upright');
  await node(page, 'knee_bend').click();
  await expect(inspector(page).getByLabel('value')).toHaveValue('0.08');
  // ... and undoable: the fallen graph comes back (as one more version)
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(inspector(page).getByLabel('value')).toHaveValue('1.2');
  await expect(versions(page)).toHaveCount(4);

  await page.reload();
  await expect.poll(() => page.evaluate(() => window.__mnet?.state().status ?? 'no-hook'), { timeout: 30_000 }).toBe('ready');
  await expect(versions(page)).toHaveCount(4);
  await expect(history(page).locator('li.version[data-label="baseline"]')).toContainText(`weakest push ${expected.weakest_n} N`);
});

test('the diff of two versions: listed with old and new values, coloured on the canvas, and Exit gives the editor back', async ({ page }) => {
  test.setTimeout(180_000);
  await open(page);
  await expect(versions(page)).toHaveCount(1);
  await setKnee(page, '0.3');
  // a removed node and its wire
  await node(page, 'elbow_bend').click();
  await page.keyboard.press('Delete');
  await expect(node(page, 'elbow_bend')).toHaveCount(0);
  // elbows.in is left unwired: invalid, and kept as a version all the same
  await expect(syncState(page)).toHaveAttribute('data-sync', 'invalid');
  await expect.poll(() => versions(page).count()).toBeGreaterThanOrEqual(2);

  const oldest = versions(page).last();
  await oldest.getByRole('checkbox', { name: /^Compare/ }).check();
  await newest(page).getByRole('checkbox', { name: /^Compare/ }).check();
  await history(page).getByRole('button', { name: /^Show diff/ }).click();

  const view = page.getByRole('region', { name: 'Diff view' });
  await expect(view).toBeVisible();
  const list = view.getByRole('region', { name: 'Changes' });
  await expect(list.locator('li[data-node="knee_bend"] li[data-path="params.value"]')).toHaveText('params.value 0.08 → 0.3');
  await expect(list).toContainText('Nodes removed (1)');
  await expect(list).toContainText('elbow_bend');
  await expect(list).toContainText('elbow_bend.out → elbows.in');
  await expect(list).toContainText('Nodes added (0)');
  // on the canvas: amber for the change, red for the removal, their outlines drawn
  const changed = view.locator('.react-flow__node.diff-changed[data-id="knee_bend"] .diff-node');
  const removed = view.locator('.react-flow__node.diff-removed[data-id="elbow_bend"] .diff-node');
  await expect(changed).toBeVisible();
  await expect(removed).toBeVisible();
  expect(await changed.evaluate((e) => getComputedStyle(e).outlineColor)).toBe('rgb(210, 153, 34)');
  expect(await removed.evaluate((e) => getComputedStyle(e).outlineColor)).toBe('rgb(248, 81, 73)');
  await expect(view.locator('.react-flow__edge.diff-edge-removed')).toHaveCount(1);
  await shot(page, 'history-diff');

  await view.getByRole('button', { name: 'Exit diff' }).click();
  await expect(view).toHaveCount(0);
  await expect(page.getByLabel('Graph editor canvas')).toBeVisible();
  await expect(node(page, 'knee_bend')).toBeVisible();
  // Escape leaves it too
  await history(page).getByRole('button', { name: /^Show diff/ }).click();
  await expect(view).toBeVisible();
  await page.keyboard.press('Escape');
  await expect(view).toHaveCount(0);
});

test('the diff of the walk draws its frames behind the nodes, the changed node inside its own', async ({ page }) => {
  test.setTimeout(120_000);
  await open(page);
  await page.getByLabel('Graph', { exact: true }).selectOption('walk');
  await expect.poll(() => page.evaluate(() => window.__mnet!.state().graphName)).toBe('walk');
  await expect(node(page, 'forward_velocity')).toBeVisible();
  const before = await versions(page).count();
  await findNode(page, 'forward_velocity');
  await inspector(page).getByLabel('value').fill('1.2');
  await expect.poll(() => versions(page).count()).toBeGreaterThan(before);
  await versions(page).nth(0).getByRole('checkbox', { name: /^Compare/ }).check();
  await versions(page).nth(1).getByRole('checkbox', { name: /^Compare/ }).check();
  await history(page).getByRole('button', { name: /^Show diff/ }).click();
  const canvas = page.getByLabel('Diff canvas');
  const frames = JSON.parse(readFileSync('graphs/walk.json', 'utf8')).editor.frames as { label: string; nodes: string[] }[];
  await expect(canvas.locator('.diff-frame')).toHaveCount(frames.length);
  const own = frames.find((f) => f.nodes.includes('forward_velocity'))!;
  const frameBox = await canvas.locator('.diff-frame', { hasText: own.label }).boundingBox();
  const nodeBox = await canvas.locator('.diff-node.changed').boundingBox();
  expect(frameBox && nodeBox).toBeTruthy();
  expect(nodeBox!.x).toBeGreaterThan(frameBox!.x);
  expect(nodeBox!.y).toBeGreaterThan(frameBox!.y);
  expect(nodeBox!.x + nodeBox!.width).toBeLessThan(frameBox!.x + frameBox!.width);
});
