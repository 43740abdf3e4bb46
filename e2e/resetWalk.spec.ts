/**
 * The walk, edited live, then Reset: 10 s of it are exactly what its share link gives in a
 * fresh browser and what `mnet run` of the same document gives natively (the browser's wasm
 * core and the CLI compute the same bits; Reset is opening the current document afresh).
 */
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import { decodeShare } from '../web/src/document/share';
import { canvas, inspector, openEditor } from './editorHelpers';
import { openSharedLink, playFor, watchErrors } from './helpers';

const MNET = path.join('sim-core', 'target', 'release', 'mnet');
const SECONDS = 10;

/** Plays from time 0 past `SECONDS` and returns the pelvis pose of the kept frame then. */
async function pelvisAt(page: Page): Promise<number[]> {
  await expect.poll(() => page.evaluate(() => window.__mnet!.time())).toBe(0);
  await playFor(page, SECONDS + 0.05);
  return page.evaluate((t) => {
    const m = window.__mnet!;
    const f = m.client.timeline.at(t)!;
    const i = m.state().bodies.findIndex((b) => b.name === 'pelvis');
    return [f.time, ...Array.from(f.poses.subarray(7 * i, 7 * i + 7))];
  }, SECONDS);
}

/** The same pose from the native CLI's recording of `json`. */
function nativePelvisAt(json: string): number[] {
  const dir = mkdtempSync(path.join(tmpdir(), 'mnet-reset-'));
  try {
    writeFileSync(path.join(dir, 'walk.json'), json);
    const rec = path.join(dir, 'rec.json');
    execFileSync(MNET, ['run', path.join(dir, 'walk.json'), '--seconds', String(SECONDS), '--record', rec, '--json']);
    const r = JSON.parse(readFileSync(rec, 'utf8')) as { anim_hz: number; bodies: string[]; frames: { time: number; poses: number[] }[] };
    const f = r.frames[Math.round(SECONDS * r.anim_hz)];
    const i = r.bodies.indexOf('pelvis');
    return [f.time, ...f.poses.slice(7 * i, 7 * i + 7).map(Math.fround)];
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

test('the walk edited live, then Reset: 10 s equal its share link in a fresh browser and mnet run, bit for bit', async ({ page, browser }) => {
  test.setTimeout(240_000);
  const errors = watchErrors(page);
  await openEditor(page);
  await page.getByRole('button', { name: 'Examples' }).click();
  await page.getByRole('dialog', { name: 'Examples' }).locator('.gallery-item').filter({ has: page.getByText('walk.json', { exact: true }) }).click();
  await expect.poll(() => page.evaluate(() => window.__mnet!.state().graphName)).toBe('walk');
  await page.getByRole('button', { name: 'Pause' }).click();
  await playFor(page, 1);

  // a live edit (hot swap while it walks): a slower desired speed
  await canvas(page).click({ position: { x: 5, y: 5 } });
  await canvas(page).press('Control+f');
  const find = page.getByRole('combobox', { name: /Find node/ });
  await find.fill('forward_velocity');
  await find.press('Enter');
  await inspector(page).getByLabel('value').fill('0.9');
  await expect(page.getByRole('status', { name: 'Graph status' })).toHaveAttribute('data-sync', 'synced');
  await playFor(page, 1);

  await page.getByRole('button', { name: 'Reset' }).click();
  const here = await pelvisAt(page);
  expect(here[0]).toBeCloseTo(SECONDS, 9);

  await page.getByRole('button', { name: 'Share' }).click();
  const url = await page.getByRole('textbox', { name: 'Share link' }).inputValue();
  const json = decodeShare(new URL(url).hash);
  expect(json).toContain('0.9');

  const { context: ctx, page: other, errors: otherErrors } = await openSharedLink(browser, url);
  const there = await pelvisAt(other);
  await ctx.close();

  expect(existsSync(MNET), `${MNET} is built by the rust suite before e2e`).toBe(true);
  const native = nativePelvisAt(json);
  test.info().annotations.push({ type: `pelvis at ${SECONDS} s`, description: `after Reset ${here}; shared ${there}; native ${native}` });
  expect(there).toEqual(here);
  expect(native.slice(1)).toEqual(here.slice(1));
  expect(errors).toEqual([]);
  expect(otherErrors).toEqual([]);
});
