/**
 * Graph inputs in the side panel: a graph with an `input` node shows a slider for it (its
 * name, range and default), and moving the slider changes what the character does in the
 * real wasm core: the stand whose elbow bend is an input, run twice for the same time.
 */
import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { encodeShare } from '../web/src/document/share';
import { playFor, watchErrors } from './helpers';

const ELBOW = readFileSync('sim-core/tests/fixtures/stand-elbow-input.json', 'utf8');

async function lowerArmY(page: Page): Promise<number> {
  return page.evaluate(() => window.__mnet!.poses()!.left_lower_arm.position[1]);
}

test('the Inputs section: a slider per graph input, and moving it bends the arms', async ({ page }) => {
  test.setTimeout(180_000);
  const errors = watchErrors(page);
  await page.goto(`/${encodeShare(ELBOW)}`);
  await expect.poll(() => page.evaluate(() => window.__mnet?.state().status ?? 'no-hook'), { timeout: 30_000 }).toBe('ready');

  const panel = page.getByRole('region', { name: 'Inputs' });
  const slider = panel.getByRole('slider', { name: 'elbow' });
  await expect(slider).toHaveAttribute('min', '-2.5');
  await expect(slider).toHaveAttribute('max', '0');
  await expect(slider).toHaveAttribute('aria-valuetext', /-0\.2.*from -2\.5 to 0, default -0\.2/);

  // At the default, 1 s of standing.
  await playFor(page, 1);
  const atDefault = await lowerArmY(page);

  // Bend the elbows hard, reset, and stand the same 1 s: the reset keeps the graph but
  // restores the input's default, so set it again after the reset.
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect.poll(() => page.evaluate(() => window.__mnet!.time())).toBe(0);
  await expect(slider).toHaveAttribute('aria-valuetext', /^-0\.2/);
  await slider.fill('-2');
  await expect(panel.getByTestId('input-value-elbow')).toHaveText('-2');
  await expect.poll(() => page.evaluate(() => window.__mnet!.state().inputs[0]?.value)).toBe(-2);
  await playFor(page, 1);
  const bent = await lowerArmY(page);
  // A forearm bent up by 2 rad rises by centimetres; at the default it hangs.
  expect(bent - atDefault).toBeGreaterThan(0.05);

  // A value the core refuses never reaches it: the slider cannot go past its range.
  await slider.fill('5');
  await expect.poll(() => page.evaluate(() => window.__mnet!.state().inputs[0]?.value)).toBe(0);
  expect(errors).toEqual([]);
});
