/**
 * Controllers in sequence in the editor: stand-walk-jump lists its controllers, marks the
 * one the core runs (stand, then the walk once the stand has been balanced for 2 s, blending
 * in), and Reset starts the sequence over.
 */
import { expect, test } from '@playwright/test';
import { openEditor, shot, syncState } from './editorHelpers';

test('the Controllers panel follows the running controller of stand-walk-jump', async ({ page }) => {
  test.setTimeout(180_000);
  await openEditor(page);
  await page.getByLabel('Graph', { exact: true }).selectOption('stand-walk-jump');
  await expect.poll(() => page.evaluate(() => window.__mnet!.state().graphName)).toBe('stand-walk-jump');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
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
