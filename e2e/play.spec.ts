// The game demo (play.html): the runtime package in the browser, its simulation in a Web
// Worker; the walker walks, a thrown ball pushes it, R resets, a share link picks the
// controller. Real wasm, real worker, real WebGL (SwiftShader here).
import { expect, test, type Page } from '@playwright/test';
import { encodeShare } from '../web/src/document/share';
import type { PlayState } from '../web/src/play/playState';
import { watchErrors } from './helpers';
import fs from 'node:fs';

type Play = Omit<PlayState, 'screenOf' | 'bench'>;

const play = (page: Page) => page.evaluate(() => {
  const { screenOf: _, ...rest } = (window as unknown as { __play: Play & { screenOf: unknown } }).__play;
  return rest as Play;
});

async function simTime(page: Page, atLeast: number) {
  await expect.poll(async () => (await play(page)).time, { timeout: 60_000 }).toBeGreaterThanOrEqual(atLeast);
}

test('the walker walks, a thrown ball pushes it, R resets', async ({ page }) => {
  const errors = watchErrors(page);
  await page.goto('/play.html');
  await expect.poll(async () => (await play(page)).ready).toBe(true);
  const start = await play(page);
  expect(start.worker).toBe(true);
  expect(start.from).toBe('default');
  expect(start.name).toBe('Walk');

  // It walks (0.98 m/s in the results table): after 4 s of simulated time, over 2 m along +z.
  await simTime(page, 4);
  const walked = await play(page);
  expect(walked.fell).toBe(false);
  expect(walked.pelvis[2] - start.pelvis[2]).toBeGreaterThan(2);
  expect(walked.pelvis[1]).toBeGreaterThan(0.8);

  // Click on the torso: a ball flies from the camera, reaches a body, pushes it once.
  const at = await page.evaluate(() => (window as unknown as { __play: { screenOf(b: string): [number, number] | null } }).__play.screenOf('torso'));
  expect(at).not.toBeNull();
  await page.mouse.click(at![0], at![1]);
  await expect.poll(async () => (await play(page)).hits.length, { timeout: 15_000 }).toBe(1);
  const hit = (await play(page)).hits[0];
  const f = hit.force;
  const newtons = Math.hypot(f[0], f[1], f[2]);
  expect(newtons).toBeGreaterThan(100);
  // The camera stands at +x of the walker, so the ball pushes towards -x: 1 s later the
  // pelvis has moved that way by more than the walk's own sway (a few cm), or it fell.
  await simTime(page, hit.time + 1);
  const after = await play(page);
  const side = (after.pelvis[0] - hit.pelvis[0]) * Math.sign(f[0]);
  expect(after.fell || side > 0.08, `pelvis moved ${side.toFixed(3)} m along the ball's push`).toBe(true);

  fs.mkdirSync('test-results', { recursive: true });
  await page.screenshot({ path: 'test-results/play.png' });

  // R resets to the document's start.
  await page.keyboard.press('r');
  await expect.poll(async () => (await play(page)).time, { timeout: 10_000 }).toBeLessThan(hit.time);
  expect(errors).toEqual([]);
});

test('a share link picks the controller (on the page thread: ?worker=0); a broken one says why', async ({ page }) => {
  const errors = watchErrors(page);
  const stand = fs.readFileSync('graphs/stand.json', 'utf8');
  await page.goto(`/play.html?worker=0${encodeShare(stand)}`);
  await expect.poll(async () => (await play(page)).ready).toBe(true);
  const s = await play(page);
  expect(s.from).toBe('link');
  expect(s.worker).toBe(false);
  expect(s.name).toBe('Stand');
  await simTime(page, 2);
  const stood = await play(page);
  expect(stood.fell).toBe(false);
  expect(Math.abs(stood.pelvis[2] - s.pelvis[2])).toBeLessThan(0.2);
  expect(errors).toEqual([]);

  await page.goto('/play.html#g=AAAA.zzz');
  await page.reload();
  await expect(page.locator('#play-hud')).toContainText("The link's controller cannot be read: it is damaged");
});
