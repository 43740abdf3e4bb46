/**
 * The push tool's repeatable test, end to end: Repeat the test pushes at a set sim time, and
 * doing it twice gives the same motion frame for frame (the core is deterministic).
 */
import { expect, test, type Page } from '@playwright/test';
import { shot } from './editorHelpers';
import { openApp, simTime } from './helpers';

/** The kept frame's pose buffer at sim time `t` (the timeline keeps every frame). */
const poseAt = (page: Page, t: number) => page.evaluate((time) => Array.from(window.__mnet!.client.timeline.at(time)!.poses), t);

async function runTest(page: Page): Promise<number[]> {
  // start from a paused time 0, so the time read below is this run's and not the last one's
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect.poll(() => simTime(page)).toBe(0);
  await page.getByRole('button', { name: 'Repeat the test at the set time' }).click();
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
  await expect.poll(() => simTime(page), { timeout: 60_000 }).toBeGreaterThan(1.6);
  await page.getByRole('button', { name: 'Pause' }).click();
  return poseAt(page, 1.5);
}

test('a push at a set angle and time after a reset repeats exactly', async ({ page }) => {
  await openApp(page);
  await page.getByLabel('Body').selectOption('torso');
  await page.getByLabel('Direction').selectOption('angle');
  await page.getByLabel('Heading (°)').fill('45');
  await page.getByLabel('Force (N)').fill('120');
  await page.getByLabel('Duration (s)').fill('0.2');
  await page.getByLabel('At time (s)').fill('0.5');
  const before = await poseAt(page, 0);
  const a = await runTest(page);
  await expect(page.getByRole('status', { name: 'Last push' })).toHaveText('Test from reset: 120 N at 45° (0° up) on torso for 0.2 s at 0.5 s');
  await shot(page, 'push-test');
  const b = await runTest(page);
  expect(b).toEqual(a);
  // and the push did something: forward-left (+x, +z) of where a quiet stand is
  const torso = 2 * 7;
  expect(a[torso] - before[torso]).toBeGreaterThan(0.005);
  expect(a[torso + 2] - before[torso + 2]).toBeGreaterThan(0.005);
});
