import { expect, type Browser, type BrowserContext, type Page } from '@playwright/test';

export interface Vec {
  x: number;
  y: number;
  z: number;
}

/** Opens the app and waits until the real wasm core reports the character.
 *  MNET_PAGE_QUERY (e.g. `render=full`) is added to the URL, for comparing runs. */
export async function openApp(page: Page): Promise<void> {
  await page.goto(process.env.MNET_PAGE_QUERY ? `/?${process.env.MNET_PAGE_QUERY}` : '/');
  await expect
    .poll(() => page.evaluate(() => window.__mnet?.state().status ?? 'no-hook'), { timeout: 30_000 })
    .toBe('ready');
  await expect.poll(() => page.evaluate(() => window.__mnet!.poses() !== null)).toBe(true);
}

/** Exact sim time from the debug hook (the readout shows it rounded). */
export function simTime(page: Page): Promise<number> {
  return page.evaluate(() => window.__mnet!.time());
}

/** The time shown in the toolbar readout, in seconds. */
export async function shownTime(page: Page): Promise<number> {
  const text = (await page.getByRole('timer', { name: 'Sim time' }).textContent()) ?? '';
  const m = /(-?\d+\.\d{2})\s*s/.exec(text);
  if (!m) throw new Error(`sim time readout "${text}" is not "<seconds with 2 decimals> s"`);
  return Number(m[1]);
}

export async function bodyPosition(page: Page, body: string): Promise<Vec> {
  const p = await page.evaluate((b) => window.__mnet!.poses()?.[b]?.position ?? null, body);
  if (!p) throw new Error(`no pose for ${body}`);
  return { x: p[0], y: p[1], z: p[2] };
}

/**
 * Plays until the sim clock has advanced by `seconds` (sim time, not wall time), then
 * pauses. With `keys`, uses Space instead of the buttons, so a held mouse button (a drag)
 * is not released by a click elsewhere.
 */
export async function playFor(page: Page, seconds: number, opts: { keys?: boolean } = {}): Promise<void> {
  const t0 = await simTime(page);
  if (opts.keys) await page.keyboard.press('Space');
  else await page.getByRole('button', { name: 'Play' }).click();
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
  await expect.poll(() => simTime(page), { timeout: 60_000, intervals: [50] }).toBeGreaterThanOrEqual(t0 + seconds);
  if (opts.keys) await page.keyboard.press('Space');
  else await page.getByRole('button', { name: 'Pause' }).click();
  await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();
}

/**
 * Decodes a PNG in the page and returns simple statistics, so a test can tell a rendered
 * scene from a blank canvas without any image library in Node.
 */
export async function imageStats(page: Page, png: Buffer) {
  return page.evaluate(async (b64) => {
    const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
    const bmp = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
    const c = new OffscreenCanvas(bmp.width, bmp.height);
    const g = c.getContext('2d')!;
    g.drawImage(bmp, 0, 0);
    const d = g.getImageData(0, 0, bmp.width, bmp.height).data;
    const n = d.length / 4;
    let sum = 0;
    let sum2 = 0;
    let blue = 0;
    let orange = 0;
    const colours = new Set<number>();
    for (let i = 0; i < d.length; i += 4) {
      const r = d[i];
      const gg = d[i + 1];
      const b = d[i + 2];
      const l = 0.2126 * r + 0.7152 * gg + 0.0722 * b;
      sum += l;
      sum2 += l * l;
      if (colours.size < 5000) colours.add((r >> 3) | ((gg >> 3) << 5) | ((b >> 3) << 10));
      if (b > 120 && b > r + 50) blue++; // left side bodies
      if (r > 140 && r > b + 70 && gg < r) orange++; // right side bodies
    }
    const mean = sum / n;
    return { width: bmp.width, height: bmp.height, mean, std: Math.sqrt(sum2 / n - mean * mean), colours: colours.size, blue, orange };
  }, png.toString('base64'));
}

/** Collects console errors and uncaught page errors for the whole test. */
export function watchErrors(page: Page): string[] {
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(`console.error: ${m.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`pageerror: ${e.message}`));
  page.on('requestfailed', (r) => errors.push(`request failed: ${r.url()} ${r.failure()?.errorText ?? ''}`));
  return errors;
}

/** Opens a share link in a fresh browser context (no autosave, no history) and waits until
 *  the shared graph is ready. Close `context` when done. */
export async function openSharedLink(browser: Browser, url: string): Promise<{ context: BrowserContext; page: Page; errors: string[] }> {
  const context = await browser.newContext();
  const page = await context.newPage();
  const errors = watchErrors(page);
  await page.goto(url);
  await expect.poll(() => page.evaluate(() => window.__mnet?.state().status)).toBe('ready');
  await expect.poll(() => page.evaluate(() => window.__mnet!.state().graphName)).toBe('shared');
  return { context, page, errors };
}
