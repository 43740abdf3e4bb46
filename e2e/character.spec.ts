/**
 * Picking and editing the character in the page, end to end (real Chromium, the production
 * build, the real wasm core): the Character picker's "child" restarts the walk with the
 * child's bodies (the pelvis starts lower), Ctrl+Z brings back the humanoid, and the
 * character panel's head mass of -1 shows the core's error naming the body while the edit
 * is kept; 8 kg runs, as the embedded "humanoid (edited)". MNET_EDITOR_SHOTS=docs writes
 * docs/editor-character.png.
 */
import { expect, test, type Page } from '@playwright/test';
import { canvas, openWalkPaused, shot, syncState } from './editorHelpers';
import { bodyPosition, watchErrors } from './helpers';

/** The character the core runs (`Sim.character_json()`), not the document's. */
const coreCharacter = (page: Page) =>
  page.evaluate(() => {
    const c = JSON.parse(window.__mnet!.client.character || '{}') as { name?: string; bodies?: { name: string; mass: number }[] };
    return { name: c.name ?? '', head: c.bodies?.find((b) => b.name === 'head')?.mass ?? null };
  });
const pelvisY = async (page: Page) => (await bodyPosition(page, 'pelvis')).y;
const panel = (page: Page) => page.getByRole('complementary', { name: 'Character editor' });
const picker = (page: Page) => page.getByRole('combobox', { name: 'Character', exact: true });

test('picking "child" restarts the walk with the child\'s bodies; Ctrl+Z brings back the humanoid', async ({ page }) => {
  const errors = watchErrors(page);
  await openWalkPaused(page);
  await expect(picker(page)).toHaveValue('humanoid');
  await expect(picker(page).locator('option', { hasText: 'child (31 kg, 1.35 m)' })).toHaveCount(1);
  const adult = await pelvisY(page);
  expect((await coreCharacter(page)).name).toBe('humanoid');

  await picker(page).selectOption('child');
  await expect.poll(async () => (await coreCharacter(page)).name).toBe('child');
  // the child stands at three quarters of the humanoid's height
  await expect.poll(() => pelvisY(page)).toBeLessThan(adult - 0.1);
  expect(await page.evaluate(() => window.__mnet!.time())).toBeLessThan(0.1);

  // the graph canvas's Ctrl+Z: the picker was one undo step of the document
  await canvas(page).focus();
  await page.keyboard.press('Control+z');
  await expect.poll(async () => (await coreCharacter(page)).name).toBe('humanoid');
  await expect(picker(page)).toHaveValue('humanoid');
  await expect.poll(() => pelvisY(page)).toBeCloseTo(adult, 2);
  expect(errors).toEqual([]);
});

test('a head of -1 kg shows the core\'s error naming the body, the edit kept; 8 kg runs as an embedded copy', async ({ page }) => {
  await openWalkPaused(page);
  await page.getByRole('button', { name: 'Edit character' }).click();
  await expect(panel(page)).toBeVisible();
  await expect(panel(page).locator('.inspector-id')).toHaveText('humanoid (shipped)');
  // the humanoid's file gives its gains: none derived
  await expect(panel(page).getByRole('table', { name: 'Joints' })).toContainText('file');

  const head = panel(page).getByLabel('mass of head', { exact: true });
  await head.fill('-1');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'invalid');
  const alert = panel(page).getByRole('alert');
  await expect(alert).toHaveText(/^character: body "head"\s*mass must be a positive number of kg up to 10000, found -1$/);
  // kept: the field, the document (an embedded copy), while the core runs the last good one
  await expect(head).toHaveValue('-1');
  await expect(picker(page)).toHaveValue('embedded');
  expect((await coreCharacter(page)).name).toBe('humanoid');

  await head.fill('8');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
  await expect.poll(() => coreCharacter(page)).toEqual({ name: 'humanoid (edited)', head: 8 });
  await expect(alert).toHaveCount(0);
  await expect(panel(page).locator('.inspector-id')).toHaveText('humanoid (edited)');
  await shot(page, 'editor-character');
});

test('a shipped character\'s derived gains show as the core runs them, marked derived', async ({ page }) => {
  await openWalkPaused(page);
  await picker(page).selectOption('child');
  await expect.poll(async () => (await coreCharacter(page)).name).toBe('child');
  await page.getByRole('button', { name: 'Edit character' }).click();
  const kp = panel(page).getByLabel('kp of left_knee', { exact: true });
  const running = await page.evaluate(() => (JSON.parse(window.__mnet!.client.character) as { joints: { name: string; kp: number }[] }).joints.find((j) => j.name === 'left_knee')!.kp);
  await expect(kp).toHaveValue(String(running));
  await expect(panel(page).getByRole('table', { name: 'Joints' })).toContainText('derived');
  // a limit typed in degrees reaches the core in radians
  await panel(page).getByLabel('limit x max of left_knee', { exact: true }).fill('10');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
  await expect
    .poll(() => page.evaluate(() => (JSON.parse(window.__mnet!.client.character) as { joints: { name: string; limits: { x: number[] } }[] }).joints.find((j) => j.name === 'left_knee')!.limits.x[1]))
    .toBeCloseTo((10 * Math.PI) / 180, 5);
  // one undo step takes the edit (and the embedded copy) back
  await panel(page).press('Control+z');
  await expect(picker(page)).toHaveValue('child');
});
