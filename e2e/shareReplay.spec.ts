/**
 * A controller built from an empty graph by the UI, reset and played, gives exactly the
 * motion its share link gives in a fresh browser: the document, the link and the core
 * agree (real browser, real worker, real wasm).
 */
import { expect, test, type Page } from '@playwright/test';
import { addFromPalette, canvas, centre, drag, edge, inspector, node, shot, syncState } from './editorHelpers';
import { openApp, openSharedLink, playFor, watchErrors } from './helpers';

const EMPTY = JSON.stringify({ format: 'mnet-graph/1', name: 'empty', nodes: [], edges: [] });

/** Plays from time 0 until past 2 s and returns the pelvis pose of the kept frame at 2 s. */
async function pelvisAt2s(page: Page): Promise<number[]> {
  await expect.poll(() => page.evaluate(() => window.__mnet!.time())).toBe(0);
  await playFor(page, 2.05);
  return page.evaluate(() => {
    const m = window.__mnet!;
    const f = m.client.timeline.at(2)!;
    const i = m.state().bodies.findIndex((b) => b.name === 'pelvis');
    return [f.time, ...Array.from(f.poses.subarray(7 * i, 7 * i + 7))];
  });
}

test('built by the UI from an empty graph: after Reset it moves exactly as its share link does in a fresh browser', async ({ page, browser }) => {
  const errors = watchErrors(page);
  await openApp(page);
  await page.getByLabel('Graph file to open').setInputFiles({ name: 'empty.json', mimeType: 'application/json', buffer: Buffer.from(EMPTY) });
  await expect(page.locator('.react-flow__node')).toHaveCount(0);
  const box = (await canvas(page).boundingBox())!;

  await addFromPalette(page, { x: box.x + box.width * 0.25, y: box.y + box.height * 0.4 }, 'constant');
  await expect(node(page, 'constant')).toBeVisible();
  await inspector(page).getByLabel('value').fill('1.0');
  await addFromPalette(page, { x: box.x + box.width * 0.6, y: box.y + box.height * 0.4 }, 'output');
  await expect(node(page, 'output')).toBeVisible();
  await inspector(page).getByLabel('Add channel').selectOption('joint/left_knee/angle/x');
  await inspector(page).getByLabel('Add channel').selectOption('joint/right_knee/angle/x');
  // two nodes fill the fitted view: zoom out and move the output clear of the constant
  for (let i = 0; i < 3; i++) await page.getByRole('button', { name: 'Zoom Out' }).click();
  const out = (await node(page, 'output').boundingBox())!;
  await drag(page, { x: out.x + 30, y: out.y + 8 }, { x: out.x + 230, y: out.y + 8 });
  await drag(page, await centre(page, 'constant.out'), await centre(page, 'output.in'));
  await expect(edge(page, 'constant.out', 'output.in')).toHaveCount(1);
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
  await expect(node(page, 'output')).toContainText('left_knee');
  await shot(page, 'replay-built');

  // played (an opened file runs at once), then reset: from here on it must be a fresh start
  await page.getByRole('button', { name: 'Pause' }).click();
  await playFor(page, 0.5);
  await page.getByRole('button', { name: 'Reset' }).click();
  const here = await pelvisAt2s(page);

  await page.getByRole('button', { name: 'Share' }).click();
  const url = await page.getByRole('textbox', { name: 'Share link' }).inputValue();
  expect(url).toMatch(/#g=/);

  const { context: ctx, page: other, errors: otherErrors } = await openSharedLink(browser, url);
  await expect(node(other, 'output')).toBeVisible();
  const there = await pelvisAt2s(other);
  await shot(other, 'replay-shared');
  test.info().annotations.push({ type: 'pelvis at 2 s', description: `after Reset ${here.join(', ')}; shared ${there.join(', ')}` });
  // the shared page runs the same controller: the constant drives the knees
  expect(await other.evaluate(() => window.__mnet!.client.valueOf('constant.out'))).toBe(1);
  expect(here[0]).toBeCloseTo(2, 9);
  // exactly the same numbers (the core is deterministic; Reset is a fresh start)
  expect(there).toEqual(here);
  await ctx.close();
  expect(errors).toEqual([]);
  expect(otherErrors).toEqual([]);
});
