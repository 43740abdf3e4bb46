/**
 * Worlds in the page, end to end (real Chromium, the production build, the real wasm core):
 * the world picker edits the document, the simulation restarts in the new world with the
 * character on its terrain, the viewport draws the terrain, undo goes back to the flat
 * ground, and a share link carries the world. MNET_EDITOR_SHOTS=<folder> keeps screenshots
 * of the stairs and the rubble.
 */
import { expect, test, type Page } from '@playwright/test';
import { openEditor, shot, syncState } from './editorHelpers';
import { bodyPosition, imageStats, openSharedLink, playFor, simTime, watchErrors } from './helpers';

const worldOf = (page: Page) =>
  page.evaluate(() => {
    const w = JSON.parse(window.__mnet!.state().world || '{}') as { name?: string; boxes?: unknown[] };
    return { name: w.name ?? '', boxes: w.boxes?.length ?? 0 };
  });

test('picking a world restarts the character on it and draws it; undo is the flat ground again', async ({ page }) => {
  const errors = watchErrors(page);
  await openEditor(page);
  const canvas = page.locator('canvas.viewport-canvas');
  const flatShot = await imageStats(page, await canvas.screenshot());
  expect(await worldOf(page)).toEqual({ name: 'flat', boxes: 0 });
  const flatPelvis = (await bodyPosition(page, 'pelvis')).y;
  await playFor(page, 0.5);

  await page.getByLabel('World').selectOption('stairs-down-10cm');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
  await expect.poll(() => worldOf(page)).toEqual({ name: 'stairs-down-10cm', boxes: 8 });
  // a new world starts at time 0, the character on the platform 0.8 m up
  await expect.poll(() => simTime(page)).toBe(0);
  expect((await bodyPosition(page, 'pelvis')).y).toBeCloseTo(flatPelvis + 0.8, 2);
  await playFor(page, 1);
  expect((await bodyPosition(page, 'pelvis')).y).toBeGreaterThan(flatPelvis + 0.6);
  // the steps are drawn: the frame differs from the flat ground's
  await expect.poll(async () => Math.abs((await imageStats(page, await canvas.screenshot())).mean - flatShot.mean)).toBeGreaterThan(1);
  await shot(page, 'world-stairs-down-10cm');

  await page.getByRole('button', { name: 'Undo' }).click();
  await expect.poll(() => worldOf(page)).toEqual({ name: 'flat', boxes: 0 });
  await expect(page.getByLabel('World')).toHaveValue('');
  expect((await bodyPosition(page, 'pelvis')).y).toBeCloseTo(flatPelvis, 2);
  expect(errors).toEqual([]);
});

test('a share link carries the world', async ({ page, browser }) => {
  await openEditor(page);
  await page.getByLabel('World').selectOption('rubble');
  await expect.poll(() => worldOf(page)).toEqual({ name: 'rubble', boxes: 74 });
  await shot(page, 'world-rubble');
  await page.getByRole('button', { name: 'Share' }).click();
  const url = await page.getByRole('textbox', { name: 'Share link' }).inputValue();
  const { context, page: other, errors } = await openSharedLink(browser, url);
  try {
    await expect.poll(() => worldOf(other)).toEqual({ name: 'rubble', boxes: 74 });
    await expect(other.getByLabel('World')).toHaveValue('rubble');
    expect(errors).toEqual([]);
  } finally {
    await context.close();
  }
});
