/**
 * The phone layout (390 x 844, touch): a share link opens in the viewer layout, the 3D
 * view full width with play / reset / push as touch buttons, the graph and the panels one
 * tap away. Screenshots of each tab go to test-results/phone/ to be looked at.
 */
import { expect, test, type Page } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { encodeShare } from '../web/src/document/share';
import { bodyPosition, simTime } from './helpers';

test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });

const SHOTS = 'test-results/phone';
const stand = readFileSync(new URL('../graphs/stand.json', import.meta.url), 'utf8');

/** Nothing of `sel` is outside the window's width (cut off). */
async function overflowing(page: Page, sel: string): Promise<string[]> {
  return page.evaluate((s) => {
    const out: string[] = [];
    for (const el of document.querySelectorAll<HTMLElement>(s)) {
      const r = el.getBoundingClientRect();
      if (r.width > 0 && (r.right > window.innerWidth + 1 || r.left < -1)) out.push(`${el.tagName.toLowerCase()}.${el.className} ${Math.round(r.left)}..${Math.round(r.right)}`);
    }
    return out;
  }, sel);
}

test('a share link on a phone: the view, play and a push by tap, then the graph tab shows its nodes', async ({ page }) => {
  test.setTimeout(180_000);
  await page.goto(`/${encodeShare(stand)}`);
  await expect.poll(() => page.evaluate(() => window.__mnet?.state().status ?? 'no-hook'), { timeout: 30_000 }).toBe('ready');
  await expect.poll(() => page.evaluate(() => window.__mnet!.state().graphName)).toBe('shared');

  const tabs = page.getByRole('tablist', { name: 'Views' });
  await expect(tabs.getByRole('tab', { name: 'View' })).toHaveAttribute('aria-selected', 'true');
  // the 3D view is the whole width, the graph editor and the side panel are not shown
  const view = page.locator('.viewport canvas');
  await expect(view).toBeVisible();
  const box = (await view.boundingBox())!;
  expect(box.width).toBeGreaterThanOrEqual(388);
  expect(box.height).toBeGreaterThan(400);
  await expect(page.getByRole('region', { name: 'Graph editor' })).toBeHidden();
  await expect(page.getByRole('complementary', { name: 'Character' })).toBeHidden();
  expect(await overflowing(page, '.toolbar *, .touch-bar *, .phone-tabs *')).toEqual([]);

  // play by tap
  await page.getByRole('button', { name: 'Play' }).tap();
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
  await expect.poll(() => simTime(page), { timeout: 30_000 }).toBeGreaterThan(1);
  await page.screenshot({ path: `${SHOTS}/view.png` });

  // push by tap: the torso is pushed backward (it stood still before)
  const before = await bodyPosition(page, 'torso');
  await page.getByRole('button', { name: 'Push', exact: true }).tap();
  await expect(page.getByRole('status').filter({ hasText: 'Pushed 150 N backward on torso' })).toHaveCount(1);
  let moved = 0;
  await expect.poll(async () => {
    moved = Math.min(moved, (await bodyPosition(page, 'torso')).z - before.z);
    return moved;
  }, { timeout: 30_000, intervals: [50] }).toBeLessThan(-0.05);
  await page.getByRole('button', { name: 'Pause' }).tap();

  // the graph, one tap away: its nodes are there and on screen
  await tabs.getByRole('tab', { name: 'Graph' }).tap();
  await expect(tabs.getByRole('tab', { name: 'Graph' })).toHaveAttribute('aria-selected', 'true');
  const knee = page.locator('.react-flow__node[data-id="knee_bend"]');
  await expect(knee).toBeVisible();
  await expect.poll(() => page.locator('.react-flow__node').count()).toBe(22);
  const canvas = (await page.getByLabel('Graph editor canvas').boundingBox())!;
  expect(canvas.width).toBeGreaterThanOrEqual(388);
  expect(canvas.height).toBeGreaterThan(200);
  const inView = await page.evaluate(() => {
    const c = document.querySelector('.graph-canvas')!.getBoundingClientRect();
    return [...document.querySelectorAll('.react-flow__node')].filter((n) => {
      const r = n.getBoundingClientRect();
      return r.right > c.left && r.left < c.right && r.bottom > c.top && r.top < c.bottom;
    }).length;
  });
  expect(inView).toBeGreaterThan(3);
  expect(await overflowing(page, '.editor-head > *')).toEqual([]);
  await page.screenshot({ path: `${SHOTS}/graph.png` });

  // the panels: the readouts fit the width
  await tabs.getByRole('tab', { name: 'Panels' }).tap();
  await expect(page.getByRole('complementary', { name: 'Character' })).toBeVisible();
  expect(await overflowing(page, '.side-panel dd, .side-panel dt, .side-panel button, .side-panel input, .side-panel select')).toEqual([]);
  await page.screenshot({ path: `${SHOTS}/panels.png` });
  await page.getByRole('region', { name: 'History' }).scrollIntoViewIfNeeded();
  await page.screenshot({ path: `${SHOTS}/panels-history.png` });

  // back to the view: it is drawn again at full size
  await tabs.getByRole('tab', { name: 'View' }).tap();
  await expect(view).toBeVisible();
  expect((await view.boundingBox())!.width).toBeGreaterThanOrEqual(388);
});
