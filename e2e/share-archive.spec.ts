import { expect, test, type Page } from '@playwright/test';
import { shot } from './editorHelpers';
import { openApp } from './helpers';
import { crouchTo } from './samplerHelpers';

/** Opens gallery graph `name` and loads its shipped archive in the sampler. */
async function withShippedArchive(page: Page, name: string) {
  await openApp(page);
  await page.getByLabel('Graph', { exact: true }).selectOption(name);
  await expect.poll(() => page.evaluate(() => window.__mnet!.state().graphName)).toBe(name);
  const panel = page.getByRole('region', { name: 'Sampler' });
  await panel.getByRole('button', { name: 'Shipped archive' }).click();
  await expect(panel.getByRole('button', { name: 'Restart at time 0' })).toBeVisible();
}

async function shareUrl(page: Page): Promise<string> {
  await page.getByRole('button', { name: 'Share' }).click();
  return page.getByRole('textbox', { name: 'Share link' }).inputValue();
}

test('a share link carries the crouch archive: the sliders drive the character in a new browser context', async ({ page, browser }) => {
  await withShippedArchive(page, 'crouch');
  const url = await shareUrl(page);
  expect(url).toMatch(/#g=[A-Za-z0-9_-]+\.[0-9a-z]+&a=[A-Za-z0-9_-]+\.[0-9a-z]+$/);
  await expect(page.getByRole('status', { name: 'Archive in the link' })).toHaveText('The sampler archive is in the link.');

  const ctx = await browser.newContext();
  const other = await ctx.newPage();
  await other.goto(url);
  await expect.poll(() => other.evaluate(() => window.__mnet?.state().status)).toBe('ready');
  await expect.poll(() => other.evaluate(() => window.__mnet!.state().graphName)).toBe('shared');
  await expect(other.getByRole('status').filter({ hasText: 'The sampler has the archive from the link' })).toBeVisible();
  const panel = other.getByRole('region', { name: 'Sampler' });
  const slider = panel.getByRole('slider', { name: 'Objective height' });
  await expect(slider).toBeVisible();
  if (process.env.MNET_EDITOR_SHOTS) await panel.screenshot({ path: `${process.env.MNET_EDITOR_SHOTS}/shared-archive-sampler.png` });
  await shot(other, 'shared-archive-page');
  const pause = other.getByRole('button', { name: 'Pause' });
  if (await pause.isVisible()) await pause.click();
  await expect(other.getByRole('button', { name: 'Play' })).toBeVisible();
  const heights: number[] = [];
  for (const want of [0.82, 0.88]) {
    const y = await crouchTo(other, panel, want);
    expect(Math.abs(y - want), `asked ${want} m, pelvis at ${y} m`).toBeLessThan(0.015);
    heights.push(y);
  }
  expect(heights[1] - heights[0]).toBeGreaterThan(0.03);
  await ctx.close();

  // the same link cut short: the graph opens, the archive does not, and the page says why
  const cutCtx = await browser.newContext();
  const cut = await cutCtx.newPage();
  await cut.goto(url.slice(0, -100));
  await expect.poll(() => cut.evaluate(() => window.__mnet?.state().status)).toBe('ready');
  await expect.poll(() => cut.evaluate(() => window.__mnet!.state().graphName)).toBe('shared');
  await expect(cut.getByRole('alert')).toContainText(
    /^Opened the shared graph\. The sampler archive in the link was not loaded: it is (damaged|incomplete) .*cut off/,
  );
  await expect(cut.getByRole('region', { name: 'Sampler' }).getByRole('slider')).toHaveCount(0);
  await shot(cut, 'shared-archive-cut');
  await cutCtx.close();
});

test('an archive too big for a link is left out, and the share box says so', async ({ page }) => {
  await withShippedArchive(page, 'jump');
  const url = await shareUrl(page);
  expect(url).not.toContain('&a=');
  await expect(page.getByRole('status', { name: 'Archive in the link' })).toHaveText(
    /^The link holds the graph only: archive not in the link \(\d+ KB compressed, limit 32 KB for the whole link\): use Save archive/,
  );
  await shot(page, 'share-archive-too-big');
});
