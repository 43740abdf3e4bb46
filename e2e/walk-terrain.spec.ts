/**
 * The terrain-reading walk in the page (real Chromium, the production build, the real wasm
 * core): walk-terrain.json climbs the 10 cm stairs, walks down the 15 cm ones and crosses the
 * rubble with the same graph, as the native core does (docs/world-format.md).
 * MNET_EDITOR_SHOTS=<folder> keeps screenshots of each (docs/world-stairs.png,
 * docs/world-stairs-down.png, docs/world-rubble.png).
 */
import { expect, test, type Page } from '@playwright/test';
import { openEditor, openGraph, shot, syncState } from './editorHelpers';
import { bodyPosition, playFor, simTime, watchErrors } from './helpers';

async function walkTerrainIn(page: Page, world: string): Promise<void> {
  await openGraph(page, 'walk-terrain');
  const pause = page.getByRole('button', { name: 'Pause' });
  if (await pause.isVisible()) await pause.click();
  await page.getByLabel('World').selectOption(world);
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
  await expect.poll(() => page.evaluate(() => JSON.parse(window.__mnet!.state().world || '{}').name)).toBe(world);
  await expect.poll(() => simTime(page)).toBe(0);
}

test('walk-terrain climbs the 10 cm stairs, walks down the 15 cm ones and crosses the rubble in the browser', async ({ page }) => {
  test.setTimeout(300_000);
  const errors = watchErrors(page);
  await openEditor(page);

  await walkTerrainIn(page, 'stairs-up-10cm');
  const start = await bodyPosition(page, 'pelvis');
  // the first riser is at z = 1.5 m: at the first steps 2.5 s in, on the stairs at 5 s
  await playFor(page, 2.5);
  await shot(page, 'world-stairs');
  await playFor(page, 2.5);
  const climbing = await bodyPosition(page, 'pelvis');
  expect(climbing.y - start.y).toBeGreaterThan(0.2);
  await expect(page.getByLabel('Simulation status')).not.toHaveClass(/fell/);
  await playFor(page, 3);
  const up = await bodyPosition(page, 'pelvis');
  // eight risers of 10 cm: at the top by 8 s (the native run is 0.72 m up at 7 s)
  expect(up.y - start.y).toBeGreaterThan(0.7);
  expect(up.z).toBeGreaterThan(4);

  await walkTerrainIn(page, 'stairs-down-15cm');
  const top = await bodyPosition(page, 'pelvis');
  // the first step down is at z = 1.5 m: on the stairs at 3 s, on the ground below by 4 s
  await playFor(page, 3);
  await shot(page, 'world-stairs-down');
  await playFor(page, 2);
  const down = await bodyPosition(page, 'pelvis');
  // eight steps of 15 cm: 1.2 m down, and across (a metre past the last step, z = 4.6 m)
  expect(top.y - down.y).toBeGreaterThan(1.1);
  expect(down.z).toBeGreaterThan(4.6);
  await expect(page.getByLabel('Simulation status')).not.toHaveClass(/fell/);

  await walkTerrainIn(page, 'rubble');
  await playFor(page, 5);
  const over = await bodyPosition(page, 'pelvis');
  expect(over.z).toBeGreaterThan(3);
  expect(over.y).toBeGreaterThan(0.8);
  await expect(page.getByLabel('Simulation status')).not.toHaveClass(/fell/);
  await shot(page, 'world-rubble');
  expect(errors).toEqual([]);
});
