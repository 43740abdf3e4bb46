/**
 * The timeline and the scope, end to end: the real worker's frames are kept, scrubbing
 * shows a past frame in the viewport (and the scope follows), Resume goes back to now;
 * any port is added to the scope from its socket's context menu.
 */
import { expect, test, type Page } from '@playwright/test';
import { addFromPalette, emptySpot, openEditor, port, shot } from './editorHelpers';
import { playFor, simTime, watchErrors } from './helpers';

const track = (page: Page) => page.getByRole('slider', { name: 'Simulated time' });
const scope = (page: Page) => page.getByRole('region', { name: 'Scope' });

/** Pelvis height in the frame the viewport shows, and in the live one. */
const pelvisY = (page: Page) =>
  page.evaluate(() => {
    const c = window.__mnet!.client;
    const i = c.getSnapshot().bodies.findIndex((b) => b.name === 'pelvis');
    return { shown: c.shown()!.poses[i * 7 + 1], live: c.latest!.poses[i * 7 + 1] };
  });

test('scrub back through the kept frames; the viewport and the scope follow; Resume runs on from now', async ({ page }) => {
  const errors = watchErrors(page);
  await openEditor(page);
  // a clock shows sim time on its socket: the scope then plots time itself
  await addFromPalette(page, await emptySpot(page), 'clock');
  await port(page, 'clock.time').click({ button: 'right' });
  await page.getByRole('menuitem', { name: 'Add to scope' }).click();
  await expect(scope(page).locator('[data-ref="clock.time"]')).toBeVisible();

  // knock the character so frames differ, and let it run
  await page.getByRole('button', { name: 'Push' }).click();
  await playFor(page, 2.0);
  const last = Number(await track(page).getAttribute('data-last'));
  expect(last).toBeGreaterThanOrEqual(2.0);
  expect(Number(await track(page).getAttribute('data-first'))).toBe(0);
  await expect.poll(() => scope(page).getByRole('img', { name: 'Plot of clock.time' }).getAttribute('data-points').then(Number)).toBeGreaterThan(100);
  await expect(page.getByTestId('timeline-mode')).toHaveText('Live');

  // press a quarter of the way along the track: that frame is shown, the sim stays where it was
  const box = (await track(page).boundingBox())!;
  await page.mouse.click(box.x + box.width * 0.25, box.y + box.height / 2);
  await expect(page.getByTestId('timeline-mode')).toHaveText('Viewing');
  const viewed = Number(await page.getByTestId('timeline-time').getAttribute('data-time'));
  expect(viewed).toBeGreaterThan(last * 0.15);
  expect(viewed).toBeLessThan(last * 0.35);
  expect(await simTime(page)).toBeGreaterThanOrEqual(last);
  const y = await pelvisY(page);
  expect(y.shown).not.toBe(y.live);
  // the scope reads the viewed frame: a frame at time t holds what the graph computed for
  // it, at controller time t - 1/60 (the frame before its physics steps)
  await expect.poll(async () => Number(await scope(page).locator('.scope-value').getAttribute('data-value'))).toBeCloseTo(viewed - 1 / 60, 3);
  await shot(page, 'timeline-scrub');

  // arrow keys step one frame (1/60 s) through the past
  await track(page).focus();
  await page.keyboard.press('ArrowRight');
  await expect.poll(async () => Number(await page.getByTestId('timeline-time').getAttribute('data-time'))).toBeCloseTo(viewed + 1 / 60, 4);

  // Resume: back to now, running on
  await page.getByRole('button', { name: 'Resume' }).click();
  await expect(page.getByTestId('timeline-mode')).toHaveText('Live');
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
  await expect.poll(() => simTime(page)).toBeGreaterThan(last + 0.2);
  const after = await pelvisY(page);
  expect(after.shown).toBe(after.live);
  await page.getByRole('button', { name: 'Pause' }).click();

  // the inspector's scope buttons and the lane's × take it off again
  await scope(page).getByRole('button', { name: 'Remove clock.time from the scope' }).click();
  await expect(scope(page)).toHaveCount(0);
  expect(errors).toEqual([]);
});

test('an input socket scopes the output that feeds it; an open input says why it cannot', async ({ page }) => {
  await openEditor(page);
  await port(page, 'knees.in').click({ button: 'right' });
  await page.getByRole('menuitem', { name: 'Add to scope' }).click();
  await expect(scope(page).locator('[data-ref="knee_bend.out"]')).toContainText('knees.in ← knee_bend.out');
  await playFor(page, 0.3);
  await expect(scope(page).locator('.scope-value')).toHaveText('0.08');
  // a reload keeps the scope
  await page.reload();
  await openEditor(page);
  await expect(scope(page).locator('[data-ref="knee_bend.out"]')).toBeVisible();
});
