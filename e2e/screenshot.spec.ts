/**
 * Writes docs/screenshot.png for the README (opt-in: playwright.config.ts only runs it with
 * MNET_SCREENSHOT=1, since it overwrites the file):
 *   MNET_SCREENSHOT=1 npx playwright test -c playwright.config.ts screenshot
 * The character has stood for a moment, the knees' angle is plotted in the scope, and a
 * drag on its left hand shows the force arrow.
 */
import { expect, test } from '@playwright/test';
import { openApp, playFor } from './helpers';

test('docs screenshot', async ({ page }) => {
  await page.setViewportSize({ width: 1440, height: 860 });
  await openApp(page);
  // a scope lane: the knees' input, read from the constant that feeds it
  await page.locator('[data-port="knees.in"]').click({ button: 'right' });
  await page.getByRole('menuitem', { name: 'Add to scope' }).click();
  await playFor(page, 1.5);
  const at = await page.evaluate(() => window.__mnet!.screenPosition('left_lower_arm'));
  expect(at).not.toBeNull();
  await page.mouse.move(at!.x, at!.y);
  await page.mouse.down();
  await page.mouse.move(at!.x + 90, at!.y - 50, { steps: 6 });
  await expect(page.getByText('Pushing left_lower_arm')).toBeVisible();
  await page.waitForTimeout(300);
  await page.screenshot({ path: 'docs/screenshot.png' });
  await page.mouse.up();
});
