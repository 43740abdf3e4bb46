/**
 * The simulation view, end to end: real Chromium, the production build, the real wasm
 * core in the real worker. Nothing is mocked; waits poll the page instead of sleeping.
 */
import { expect, test } from '@playwright/test';
import { bodyPosition, imageStats, openApp, playFor, shownTime, simTime, watchErrors } from './helpers';

test('loads with no console errors and shows the controls', async ({ page }) => {
  const errors = watchErrors(page);
  await openApp(page);
  await expect(page.getByRole('button', { name: 'Play' })).toBeEnabled();
  await expect(page.getByRole('button', { name: 'Step' })).toBeEnabled();
  await expect(page.getByRole('button', { name: 'Reset' })).toBeEnabled();
  await expect(page.getByLabel('Speed')).toHaveValue(/\d/);
  expect(await shownTime(page)).toBe(0);
  await expect(page.getByRole('alert')).toHaveCount(0);
  // run a little so the worker and the renderer are exercised too
  await playFor(page, 0.5);
  await expect(page.getByRole('alert')).toHaveCount(0);
  expect(errors).toEqual([]);
});

test('the canvas shows the character, not a blank frame', async ({ page }) => {
  await openApp(page);
  const canvas = page.locator('canvas.viewport-canvas');
  await expect(canvas).toBeVisible();
  const box = await canvas.boundingBox();
  expect(box!.width).toBeGreaterThan(400);
  expect(box!.height).toBeGreaterThan(300);
  await expect
    .poll(async () => {
      const s = await imageStats(page, await canvas.screenshot());
      return s.std > 8 && s.colours > 50 && s.blue > 200 && s.orange > 200;
    })
    .toBe(true);
  const s = await imageStats(page, await canvas.screenshot());
  test.info().annotations.push({ type: 'canvas', description: JSON.stringify(s) });
});

test('sim time advances while playing and stops when paused', async ({ page }) => {
  await openApp(page);
  await page.getByRole('button', { name: 'Play' }).click();
  await expect.poll(() => shownTime(page)).toBeGreaterThan(0.3);
  await page.getByRole('button', { name: 'Pause' }).click();
  await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();
  const t1 = await simTime(page);
  await page.waitForTimeout(600);
  expect(await simTime(page)).toBe(t1);
  expect(await shownTime(page)).toBeCloseTo(t1, 1);
});

test('Space toggles play, Step advances one frame, Reset and Backspace return to 0', async ({ page }) => {
  await openApp(page);
  const hz = await page.evaluate(() => window.__mnet!.state().animHz);

  await page.getByRole('button', { name: 'Step' }).click();
  await expect.poll(() => simTime(page)).toBeCloseTo(1 / hz, 6);
  await page.getByRole('button', { name: 'Step' }).click();
  await expect.poll(() => simTime(page)).toBeCloseTo(2 / hz, 6);

  await page.keyboard.press('Space');
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
  await expect.poll(() => simTime(page)).toBeGreaterThan(0.3);
  await page.keyboard.press('Space');
  await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();

  await page.getByRole('button', { name: 'Reset' }).click();
  await expect.poll(() => shownTime(page)).toBe(0);
  expect(await simTime(page)).toBe(0);

  await playFor(page, 0.2);
  await page.keyboard.press('Backspace');
  await expect.poll(() => simTime(page)).toBe(0);
});

test('shortcuts do not fire while typing in an input', async ({ page }) => {
  await openApp(page);
  const force = page.getByLabel('Force (N)');
  await force.click();
  await force.press('Space');
  await force.press('Backspace');
  await force.press('ArrowRight');
  await page.waitForTimeout(300);
  await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();
  expect(await simTime(page)).toBe(0);
});

test('a slow speed runs slower than real time', async ({ page }) => {
  await openApp(page);
  await page.getByLabel('Speed').selectOption({ label: '1/4x' });
  await page.getByRole('button', { name: 'Play' }).click();
  const wall0 = Date.now();
  await expect.poll(() => simTime(page)).toBeGreaterThan(0.05);
  await page.waitForTimeout(1500);
  const t = await simTime(page);
  const wall = (Date.now() - wall0) / 1000;
  await page.getByRole('button', { name: 'Pause' }).click();
  // 1/4x of the elapsed wall time, with slack for the first frame; 1x would be ~4x more
  expect(t).toBeLessThan(wall * 0.25 + 0.1);
});

test('dragging a body with the mouse pushes the character', async ({ page }) => {
  await openApp(page);
  const body = 'torso';
  const start = await bodyPosition(page, body);
  const horizontal = (p: { x: number; z: number }) => Math.hypot(p.x - start.x, p.z - start.z);

  // Baseline: the same sim time without a drag.
  await playFor(page, 1.0);
  const still = horizontal(await bodyPosition(page, body));
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect.poll(() => simTime(page)).toBe(0);

  // The grab point: the torso's centre on screen.
  const at = await page.evaluate((b) => window.__mnet!.screenPosition(b), body);
  expect(at).not.toBeNull();
  await page.mouse.move(at!.x, at!.y);
  await expect(page.locator('.viewport')).toHaveAttribute('data-hover', body);
  await page.mouse.down();
  await page.mouse.move(at!.x + 220, at!.y, { steps: 8 });
  await expect(page.getByText(`Pushing ${body}`)).toBeVisible();
  await playFor(page, 1.0, { keys: true });
  await page.mouse.up();
  const pushed = horizontal(await bodyPosition(page, body));
  await expect(page.getByText(`Pushing ${body}`)).toHaveCount(0);

  test.info().annotations.push({ type: 'drag', description: `still ${still.toFixed(3)} m, pushed ${pushed.toFixed(3)} m` });
  expect(pushed).toBeGreaterThan(still + 0.05);
});

test('the push tool pushes the chosen body', async ({ page }) => {
  await openApp(page);
  const start = await bodyPosition(page, 'torso');
  await page.getByLabel('Body').selectOption('torso');
  await page.getByLabel('Direction').selectOption('backward');
  await page.getByLabel('Force (N)').fill('400');
  await page.getByLabel('Duration (s)').fill('0.25');
  await page.getByRole('button', { name: 'Push' }).click();
  await playFor(page, 0.6);
  const end = await bodyPosition(page, 'torso');
  // backward is -z (the character faces +z); standing still it barely moves
  expect(end.z - start.z).toBeLessThan(-0.05);
});

test('a graph the core rejects shows a clear message and the page stays up', async ({ page }) => {
  await openApp(page);
  await page.evaluate(() => window.__mnet!.client.loadGraph('{"format":"not-a-graph"}', 'broken'));
  const alert = page.getByRole('alert');
  await expect(alert).toBeVisible();
  await expect(alert).toContainText('The graph was rejected');
  await expect(alert.locator('.alert-message')).not.toBeEmpty();
  await expect(page.locator('canvas.viewport-canvas')).toBeVisible();
  // the character that was running is still there and can still be driven
  await page.getByRole('button', { name: 'Step' }).click();
  await expect.poll(() => simTime(page)).toBeGreaterThan(0);
});

test('a core that fails to load is reported in the page, which stays usable', async ({ page }) => {
  // a network failure for the wasm binary (the worker and the core themselves are real)
  await page.context().route(/\.wasm$/, (route) => route.abort('failed'));
  await page.goto('/');
  const alert = page.getByRole('alert');
  await expect(alert).toContainText('The simulation could not start');
  await expect(alert.locator('.alert-message')).toContainText(/wasm|core/i);
  await expect(page.getByRole('toolbar', { name: 'Simulation' })).toBeVisible();
  await expect(page.getByRole('button', { name: 'Play' })).toBeDisabled();
});
