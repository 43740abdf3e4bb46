/**
 * "Simulate this clip", end to end (real Chromium, the production build, the real wasm
 * core in the tracking workers): an opened .bvh offers it beside "New character from"; the
 * Tracking panel runs the core's search window by window, its Cancel ends the run and
 * leaves the document as it was, a clip the core refuses shows its message; a short clip
 * runs to its end, its result opens as the document, playing, with the clip's ghost drawn
 * beside it until another graph is opened.
 * MNET_EDITOR_SHOTS=docs writes docs/track-panel.png and docs/track-ghost.png.
 */
import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { layoutProblems, openGraph, openWalkPaused, shot } from './editorHelpers';
import { watchErrors } from './helpers';

const CMU = readFileSync('public/mocap/cmu-131_01-start-walk-stop.bvh', 'utf8');
const ONE_LEG = readFileSync('sim-core/tests/hostile/bvh/character-one-leg.bvh');

/** The shipped clip's first `frames` frames, its hierarchy as it is. */
function shortClip(frames: number): Buffer {
  const lines = CMU.split(/\r?\n/);
  const at = lines.findIndex((l) => /^\s*Frames:/.test(l));
  return Buffer.from([...lines.slice(0, at), `Frames: ${frames}`, lines[at + 1], ...lines.slice(at + 2, at + 2 + frames)].join('\n') + '\n');
}

async function openFile(page: Page, name: string, buffer: Buffer): Promise<void> {
  await page.getByLabel('Graph file to open').setInputFiles({ name, mimeType: 'application/octet-stream', buffer });
}

/** Opens `name` and chooses "Simulate this clip" in the dialog it opens. */
async function simulate(page: Page, name: string, buffer: Buffer) {
  await openFile(page, name, buffer);
  const from = page.getByRole('dialog', { name: `New character from ${name}` });
  await from.getByRole('button', { name: 'Simulate this clip' }).click();
  await expect(from).toBeHidden();
  const panel = page.getByRole('dialog', { name: `Simulate ${name}` });
  await expect(panel).toBeVisible();
  await panel.getByLabel('Samples per window').fill('8');
  await panel.getByLabel('Keep').fill('2');
  return panel;
}

const windowDone = (page: Page) => page.getByTestId('track-window').getAttribute('data-window').then(Number);
/** The page's tracking Web Workers still alive. */
const trackWorkers = (page: Page) => page.workers().filter((w) => /track\.worker/.test(w.url())).length;
const undo = (page: Page) => page.getByRole('button', { name: 'Undo', exact: true });

test('the Tracking panel: progress moves, Cancel ends it with the document untouched; a refused clip names the problem', async ({ page }) => {
  const errors = watchErrors(page);
  await openWalkPaused(page);
  const couldUndo = await undo(page).isEnabled();
  const panel = await simulate(page, 'walk-2s.bvh', shortClip(240));
  await expect(panel.getByLabel('Samples per window')).toHaveValue('8');
  await panel.getByRole('button', { name: 'Start' }).click();
  await expect(panel.getByTestId('track-window')).toHaveText(/^window \d+ of \d+$/);
  await expect.poll(() => windowDone(page), { timeout: 60_000 }).toBeGreaterThanOrEqual(2);
  const windows = Number(await page.getByTestId('track-window').getAttribute('data-windows'));
  expect(windows).toBeGreaterThan(10);
  expect(Number(await panel.getByTestId('track-rollouts').textContent())).toBeGreaterThan(16);
  expect(await panel.getByTestId('track-seconds').textContent()).toMatch(/^0\.[1-9]\d s$|^[1-9]\.\d\d s$/);
  await shot(page, 'track-panel');
  expect(trackWorkers(page)).toBeGreaterThanOrEqual(1);
  await panel.getByRole('button', { name: 'Cancel' }).click();
  await expect(panel.getByRole('status')).toContainText('Cancelled');
  await expect.poll(() => trackWorkers(page)).toBe(0); // the workers are ended, not left running
  const at = await windowDone(page);
  await page.waitForTimeout(1000);
  expect(await windowDone(page)).toBe(at);
  await expect(panel.getByRole('button', { name: 'Open the simulated result' })).toHaveCount(0);
  expect(await page.evaluate(() => window.__mnet!.state().graphName)).toBe('walk');
  expect(await undo(page).isEnabled()).toBe(couldUndo);
  await panel.getByRole('button', { name: 'Close' }).click();
  await expect(panel).toBeHidden();

  // a one-legged skeleton: the core's reason, in the panel
  const refused = await simulate(page, 'one-leg.bvh', ONE_LEG);
  await refused.getByRole('button', { name: 'Start' }).click();
  await expect(refused.getByRole('alert')).toBeVisible();
  await expect(refused.getByRole('alert')).toContainText(/leg|foot|biped|hip/i);
  expect(await page.evaluate(() => window.__mnet!.state().graphName)).toBe('walk');
  expect(errors).toEqual([]);
});

test('a short clip tracked to its end opens as the document, playing, with its ghost', async ({ page }) => {
  const errors = watchErrors(page);
  await openWalkPaused(page);
  const panel = await simulate(page, 'walk-start.bvh', shortClip(36));
  await panel.getByRole('button', { name: 'Start' }).click();
  const open = panel.getByRole('button', { name: 'Open the simulated result' });
  await expect(open).toBeVisible({ timeout: 80_000 });
  await expect(panel.getByRole('status')).toContainText(/Tracked/);
  await open.click();
  await expect(panel).toBeHidden();
  await expect.poll(() => page.evaluate(() => window.__mnet!.state().graphName)).toBe('walk-start-tracked');
  await expect(undo(page)).toBeEnabled();
  // the tracked graph is readable: no node box on another, every wire left to right
  await expect.poll(() => page.locator('.react-flow__node-mnet').count()).toBeGreaterThan(100);
  const layout = await layoutProblems(page);
  expect(layout.overlaps).toEqual([]);
  expect(layout.backwards).toEqual([]);
  // the ghost: one box per simulated body, the clip's frames, following the sim's time
  await expect.poll(() => page.evaluate(() => window.__mnet!.ghost()?.bodies ?? 0)).toBe(await page.evaluate(() => window.__mnet!.state().bodies.length));
  const ghost = (await page.evaluate(() => window.__mnet!.ghost()))!;
  expect(ghost.visible).toBe(true);
  expect(ghost.frames).toBeGreaterThan(1);
  await expect.poll(() => page.evaluate(() => window.__mnet!.time()), { timeout: 20_000 }).toBeGreaterThan(0.5);
  // past the clip's end the ghost stays on its last frame
  expect((await page.evaluate(() => window.__mnet!.ghost()))!.frame).toBe(ghost.frames - 1);
  await page.getByRole('button', { name: 'Pause' }).click();
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect.poll(() => page.evaluate(() => window.__mnet!.ghost()?.frame)).toBe(0);
  // the picture: a frame inside the clip, the simulation beside its ghost
  for (let k = 0; k < 15; k++) await page.getByRole('button', { name: 'Step' }).click();
  await expect.poll(() => page.evaluate(() => window.__mnet!.ghost()?.frame)).toBeGreaterThan(5);
  await shot(page, 'track-ghost');
  const toggle = page.getByRole('checkbox', { name: 'Ghost of the clip' });
  await toggle.uncheck();
  await expect.poll(() => page.evaluate(() => window.__mnet!.ghost())).toBeNull();
  await toggle.check();
  await expect.poll(() => page.evaluate(() => window.__mnet!.ghost()?.visible)).toBe(true);
  // another document: the ghost goes
  await openGraph(page, 'walk');
  await expect.poll(() => page.evaluate(() => window.__mnet!.ghost())).toBeNull();
  await expect(toggle).toHaveCount(0);
  expect(errors).toEqual([]);
});
