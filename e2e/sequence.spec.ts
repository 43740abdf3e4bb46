/**
 * Controllers in sequence in the editor: stand-walk-jump lists its controllers, marks the
 * one the core runs (stand, then the walk once the stand has been balanced for 2 s, blending
 * in), and Reset starts the sequence over.
 */
import { expect, test } from '@playwright/test';
import { openEditor, openGraph, shot } from './editorHelpers';

test('the Controllers panel follows the running controller of stand-walk-jump', async ({ page }) => {
  test.setTimeout(180_000);
  await openEditor(page);
  await openGraph(page, 'stand-walk-jump');
  const list = page.getByRole('list', { name: 'Controllers in sequence' });
  await expect(list.getByRole('listitem')).toHaveCount(5);
  const current = list.locator('[aria-current="step"]');
  const running = () => current.getAttribute('data-controller');
  await expect.poll(running).toBe('stand');
  // the core switches to the walk at 2.03 s of sim time; SwiftShader may run it slower than real time
  await expect.poll(running, { timeout: 120_000 }).toBe('walk');
  const t = await page.evaluate(() => window.__mnet!.time());
  expect(t).toBeGreaterThan(2);
  await expect(page.getByRole('list', { name: 'Transitions' })).toContainText('walk → stop when walked, blend 2.5 s');
  await shot(page, 'editor-sequence');
  await page.getByRole('button', { name: 'Pause' }).click();
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect.poll(() => page.evaluate(() => window.__mnet!.time())).toBe(0);
  await expect.poll(running).toBe('stand');
});

test('Drive mode: Space held is the jump key of jump-on-key; the stand hands over to the jump and back', async ({ page }) => {
  test.setTimeout(180_000);
  await openEditor(page);
  await openGraph(page, 'jump-on-key');
  const drive = page.getByRole('toolbar', { name: '3D view' }).getByRole('button', { name: 'Drive' });
  await page.locator('body').press('g');
  await expect(drive).toHaveAttribute('aria-pressed', 'true');
  await expect(page.locator('.hud')).toContainText('Space jump');
  const current = page.getByRole('list', { name: 'Controllers in sequence' }).locator('[aria-current="step"]');
  const running = () => current.getAttribute('data-controller');
  // the stand is ready once balanced for 2 s of sim time
  await expect.poll(() => page.evaluate(() => window.__mnet!.time()), { timeout: 60_000 }).toBeGreaterThan(2.5);
  await expect.poll(running).toBe('stand');
  await page.keyboard.down('Space');
  const slider = page.getByRole('region', { name: 'Inputs' }).getByRole('slider', { name: 'jump' });
  await expect(slider).toHaveAttribute('aria-valuetext', /^1 /);
  await expect.poll(running, { timeout: 30_000 }).toBe('jump');
  await page.keyboard.up('Space');
  await expect(slider).toHaveAttribute('aria-valuetext', /^0 /);
  // Space was the drive's: the simulation kept playing
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
  await shot(page, 'editor-jump-on-key');
  // 3 s into the jump it stands again, upright
  await expect.poll(running, { timeout: 60_000 }).toBe('stand');
  expect(await page.evaluate(() => window.__mnet!.state().fell)).toBe(false);
});
