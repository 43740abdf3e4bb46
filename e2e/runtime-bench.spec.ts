// The walk's speed through the runtime package in headless Chromium (play.html?bench=1,
// the page's thread): a number for `npm run bench`, not a check. MNET_PERF=1 only.
import { expect, test } from '@playwright/test';
import fs from 'node:fs';

test('the walk through the runtime package in Chromium (steps/s)', async ({ page }) => {
  test.setTimeout(180_000);
  await page.goto('/play.html?bench=1');
  await expect.poll(() => page.evaluate(() => (window as unknown as { __play: { bench?: unknown } }).__play.bench ?? null), { timeout: 170_000 }).not.toBeNull();
  const bench = await page.evaluate(() => (window as unknown as { __play: { bench: unknown } }).__play.bench);
  const version = page.context().browser()?.version();
  fs.mkdirSync('test-results', { recursive: true });
  fs.writeFileSync('test-results/runtime-bench.json', JSON.stringify({ browser: `chromium ${version}`, ...(bench as object) }, null, 2));
});
