/**
 * The sampler's sliders make an overlay on the document, and say so: the editor shows the
 * values that run, an ordinary edit keeps them, Commit makes them the graph's (one undo
 * step) and Drop goes back to the graph (real browser, real worker, real core).
 */
import { expect, test, type Locator, type Page } from '@playwright/test';
import { inspector, node, shot, syncState } from './editorHelpers';
import { bodyPosition, openApp, playFor } from './helpers';
import { crouchTo } from './samplerHelpers';

const banner = (page: Page) => page.getByRole('status', { name: 'Sampler overlay' });

/** Restarts at time 0 and plays 1.5 s; the pelvis height reached. */
async function heightAfterRestart(page: Page, panel: Locator): Promise<number> {
  await panel.getByRole('button', { name: 'Restart at time 0' }).click();
  await expect.poll(() => page.evaluate(() => window.__mnet!.time())).toBe(0);
  await playFor(page, 1.5);
  return (await bodyPosition(page, 'pelvis')).y;
}

/** The crouch node's vertical offset as the inspector shows it. */
const offsetField = (page: Page) => inspector(page).getByLabel('value y');
const offsetShown = (page: Page) => offsetField(page).inputValue();

test('the sliders make a visible overlay: shown in the inspector, kept by an edit, committed as one undo step or dropped', async ({ page }) => {
  await openApp(page);
  await page.getByLabel('Graph', { exact: true }).selectOption('crouch');
  await expect.poll(() => page.evaluate(() => window.__mnet!.state().graphName)).toBe('crouch');
  const panel = page.getByRole('region', { name: 'Sampler' });
  await panel.getByRole('button', { name: 'Shipped archive' }).click();
  await page.getByRole('button', { name: 'Pause' }).click();
  await expect(banner(page)).toHaveCount(0);
  await node(page, 'crouch').click();
  const base = await offsetShown(page);

  const low = await crouchTo(page, panel, 0.82);
  expect(Math.abs(low - 0.82)).toBeLessThan(0.015);
  await expect(banner(page)).toContainText(/Sampler overlay: [1-9]\d* values? on [1-9]\d* nodes?/);
  // the inspector shows the value that runs, marked, not the document's
  const row = inspector(page).locator('.param-row[data-overlaid]');
  await expect(row).toHaveCount(1);
  await expect(row).toContainText('sampler');
  await expect(offsetField(page)).not.toHaveValue(base);
  const running = await offsetShown(page);
  await shot(page, 'overlay-banner');

  // an ordinary edit elsewhere keeps the overlay on top
  await node(page, 'knee_bend').click();
  await inspector(page).getByLabel('label').fill('Knee bend, edited');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
  await expect(banner(page)).toBeVisible();
  expect(Math.abs((await heightAfterRestart(page, panel)) - low)).toBeLessThan(0.005);

  // commit: the document takes the values; one undo brings back the graph's own
  await banner(page).getByRole('button', { name: 'Commit into the graph' }).click();
  await expect(banner(page)).toHaveCount(0);
  await node(page, 'crouch').click();
  await expect(inspector(page).locator('.param-row[data-overlaid]')).toHaveCount(0);
  await expect(offsetField(page)).toHaveValue(running);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(offsetField(page)).toHaveValue(base);

  // drop: the graph runs as it is again
  const high = await crouchTo(page, panel, 0.88);
  await expect(banner(page)).toBeVisible();
  await banner(page).getByRole('button', { name: 'Drop' }).click();
  await expect(banner(page)).toHaveCount(0);
  await expect(offsetField(page)).toHaveValue(base);
  const dropped = await heightAfterRestart(page, panel);
  test.info().annotations.push({ type: 'pelvis', description: `overlay 0.82: ${low.toFixed(3)}, 0.88: ${high.toFixed(3)}, dropped: ${dropped.toFixed(3)}` });
  expect(Math.abs(dropped - high)).toBeGreaterThan(0.01);
});
