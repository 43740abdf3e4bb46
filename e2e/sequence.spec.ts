/**
 * Controllers in sequence in the editor: stand-walk-jump lists its controllers, marks the
 * one the core runs (stand, then the walk once the stand has been balanced for 2 s, blending
 * in), and Reset starts the sequence over.
 */
import { expect, test } from '@playwright/test';
import { openEditor, openGraph, shot, syncState } from './editorHelpers';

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
  const transitions = page.getByRole('list', { name: 'Transitions' });
  await expect(transitions.getByLabel('transition 2 when')).toHaveValue('walked');
  await expect(transitions.getByLabel('transition 2 blend')).toHaveValue('2.5');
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

test("a transition's blend and condition are edited in the panel; the core's error names the place, the edit is kept, Undo takes it back", async ({ page }) => {
  await openEditor(page);
  await openGraph(page, 'stand-walk-jump');
  const panel = page.getByRole('region', { name: 'Controllers' });
  const blend = panel.getByLabel('transition 1 blend', { exact: true });
  await expect(blend).toHaveValue('0.3');
  await blend.fill('-1');
  await expect(panel.getByRole('list', { name: 'Sequence errors' })).toContainText('sequence.transitions[0].blend');
  await expect(panel.getByRole('list', { name: 'Sequence errors' })).toContainText('must be from 0 to 60 s');
  await expect(blend).toHaveValue('-1');
  const when = panel.getByLabel('transition 1 when', { exact: true });
  await when.fill('ready_clock.time');
  await expect(panel.getByRole('list', { name: 'Sequence errors' })).toContainText('is a scalar output');
  await when.fill('ready');
  await blend.fill('0.8');
  await expect(panel.getByRole('list', { name: 'Sequence errors' })).toHaveCount(0);
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
  // one undo step per field typed in: the blend goes back to -1 and its error with it
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(blend).toHaveValue('-1');
  await expect(panel.getByRole('list', { name: 'Sequence errors' })).toContainText('sequence.transitions[0].blend');
  await expect(when).toHaveValue('ready');
});
