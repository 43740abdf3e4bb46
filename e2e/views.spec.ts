/**
 * The shipped demos in the app: each opens from the gallery, runs in the real worker and
 * stays in view (the camera follows the pelvis). With MNET_EDITOR_SHOTS=<folder> each view
 * is also saved as a PNG for a person to look at.
 */
import { expect, test } from '@playwright/test';
import { shot } from './editorHelpers';
import { bodyPosition, openApp, playFor } from './helpers';

// up: the lowest pelvis height that is not a fall for that demo (the mocap clip squats)
for (const { graph, seconds, moved, up } of [
  { graph: 'walk', seconds: 4, moved: 2, up: 0.8 },
  { graph: 'walk-mocap-swing', seconds: 4, moved: 2, up: 0.8 },
  { graph: 'jump', seconds: 2.5, moved: 0.4, up: 0.7 },
  { graph: 'balance-reach', seconds: 5, moved: 0, up: 0.8 },
  { graph: 'step-height', seconds: 3, moved: 0.5, up: 0.5 },
]) {
  test(`the ${graph} demo runs from the gallery and stays in view`, async ({ page }) => {
    await openApp(page);
    await page.getByLabel('Graph', { exact: true }).selectOption(graph);
    await expect.poll(() => page.evaluate(() => window.__mnet!.state().graphName)).toBe(graph);
    // the gallery opens it playing: stop, restart, then play a set stretch of sim time
    await page.getByRole('button', { name: 'Pause' }).click();
    await page.getByRole('button', { name: 'Reset' }).click();
    await expect.poll(() => page.evaluate(() => window.__mnet!.time())).toBe(0);
    const start = await bodyPosition(page, 'pelvis');
    await playFor(page, seconds);
    const pelvis = await bodyPosition(page, 'pelvis');
    expect(await page.evaluate(() => window.__mnet!.state().fell), 'fell').toBe(false);
    expect(pelvis.y, 'the pelvis is up').toBeGreaterThan(up);
    expect(Math.hypot(pelvis.x - start.x, pelvis.z - start.z), 'how far the pelvis moved').toBeGreaterThanOrEqual(moved);
    // in the canvas, not walked off the screen
    const at = await page.evaluate(() => window.__mnet!.screenPosition('pelvis'));
    const box = (await page.locator('.viewport canvas').boundingBox())!;
    expect(at).not.toBeNull();
    expect(at!.x).toBeGreaterThan(box.x);
    expect(at!.x).toBeLessThan(box.x + box.width);
    expect(at!.y).toBeGreaterThan(box.y);
    expect(at!.y).toBeLessThan(box.y + box.height);
    await shot(page, `view-${graph}`);
  });
}
