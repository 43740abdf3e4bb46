/**
 * Record and export, end to end: a take of simulated motion downloaded as BVH and as a
 * glTF animation; both read back (the core's BVH parser and forward kinematics, in this
 * Node process, and a .glb reader) give the poses the simulation had in those frames.
 */
import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { BVH_UNITS_PER_METRE } from '../web/src/export/bvh';
import { bodyPoses, parseBvh } from '../web/src/export/bvhRead';
import { parseCharacter } from '../web/src/export/clip';
import * as wasm from '../web/src/wasm/sim_core.js';
import { accessorFloats, readGlb, track } from './glb';
import { openApp, simTime } from './helpers';

wasm.initSync({ module: readFileSync('web/src/wasm/sim_core_bg.wasm') }); // for parseBvh

/** The simulation's kept frames from `t0` on: times and pose buffers. */
const kept = (page: Page, t0: number) =>
  page.evaluate((t) => [...window.__mnet!.client.timeline.range(t - 1e-6, Infinity)].map((f) => ({ time: f.time, poses: Array.from(f.poses) })), t0);

async function takeDownload(page: Page, name: string): Promise<{ file: string; data: Buffer }> {
  const [dl] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name, exact: true }).click()]);
  return { file: dl.suggestedFilename(), data: readFileSync((await dl.path())!) };
}

test('record a take and export it as BVH and glTF; both read back with the simulated poses', async ({ page }) => {
  await openApp(page);
  await page.getByLabel('Force (N)').fill('90');
  await page.getByRole('button', { name: 'Push' }).click();
  const rec = page.getByRole('button', { name: 'Record' });
  await rec.click();
  await expect(rec).toHaveAttribute('aria-pressed', 'true');
  const t0 = await simTime(page);
  await page.getByRole('button', { name: 'Play' }).click();
  await expect.poll(() => simTime(page), { timeout: 60_000 }).toBeGreaterThan(t0 + 1.5);
  await page.getByRole('button', { name: 'Pause' }).click();
  await rec.click(); // stop
  await expect(rec).toHaveAttribute('aria-pressed', 'false');
  const frames = await kept(page, t0);
  const character = parseCharacter(await page.evaluate(() => window.__mnet!.client.character));

  const bvh = await takeDownload(page, 'BVH');
  expect(bvh.file).toBe('stand-motion.bvh');
  const parsed = parseBvh(bvh.data.toString('utf8'));
  expect(parsed.frames).toBe(frames.length);
  const back = bodyPoses(parsed, character, BVH_UNITS_PER_METRE);
  let worst = 0;
  back.forEach((p, k) => p.forEach((x, i) => i % 7 < 3 && (worst = Math.max(worst, Math.abs(x - frames[k].poses[i])))));
  test.info().annotations.push({ type: 'bvh', description: `${frames.length} frames, worst body position error ${(worst * 1000).toFixed(2)} mm` });
  expect(worst).toBeLessThan(0.002);

  const glb = await takeDownload(page, 'glTF');
  expect(glb.file).toBe('stand-motion.glb');
  const g = readGlb(glb.data);
  const bodies = character.bodies.map((b) => b.name);
  expect(g.json.nodes.map((n) => n.name)).toEqual(expect.arrayContaining(bodies));
  // the keys are the simulated poses, as f32 (one expect at the end: Playwright's are slow)
  let off = 0;
  for (const [i, name] of bodies.entries()) {
    const tr = track(g, name, 'translation');
    const rot = track(g, name, 'rotation');
    expect(tr.times.length).toBe(frames.length);
    expect(tr.times[1] - tr.times[0]).toBeCloseTo(1 / 60, 5);
    frames.forEach((f, k) => {
      for (let c = 0; c < 3; c++) off = Math.max(off, Math.abs(tr.values[k * 3 + c] - f.poses[i * 7 + c]));
      for (let c = 0; c < 4; c++) off = Math.max(off, Math.abs(rot.values[k * 4 + c] - f.poses[i * 7 + 3 + c]));
    });
  }
  expect(off).toBe(0);
  expect(accessorFloats(g, 0).length).toBeGreaterThan(0);
});
