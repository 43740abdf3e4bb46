import { expect, test, type Page } from '@playwright/test';
import { shot } from './editorHelpers';
import { openApp } from './helpers';
import { crouchTo } from './samplerHelpers';

/** Opens the crouch demo (a graph with a "sampling" section) from the gallery. */
async function openCrouch(page: Page): Promise<void> {
  await openApp(page);
  await page.getByLabel('Graph', { exact: true }).selectOption('crouch');
  await expect.poll(() => page.evaluate(() => window.__mnet!.state().graphName)).toBe('crouch');
}

const stats = (page: Page) => page.getByTestId('sampler-stats');
const tried = async (page: Page) => Number(await stats(page).getAttribute('data-tried'));

test('the sampler runs rollouts on a pool of workers, stops, resumes and charts what it found', async ({ page }) => {
  let rolloutWorkersStarted = 0;
  page.on('worker', (w) => {
    if (w.url().includes('rollout')) rolloutWorkersStarted++;
  });
  await openCrouch(page);
  const panel = page.getByRole('region', { name: 'Sampler' });
  await panel.getByRole('button', { name: 'Start', exact: true }).click();
  await expect(stats(page)).toHaveAttribute('data-status', 'running');
  await expect.poll(() => tried(page), { timeout: 60_000 }).toBeGreaterThanOrEqual(16);
  // the main thread stays responsive while the workers sample: the sim still steps
  await page.getByRole('button', { name: 'Step' }).click();
  await expect.poll(() => page.evaluate(() => window.__mnet!.time())).toBeGreaterThan(0);
  await panel.getByRole('button', { name: 'Stop' }).click();
  await expect(stats(page)).toHaveAttribute('data-status', 'stopped');
  const stopped = await tried(page);
  expect(stopped % 16).toBe(0); // whole batches only
  expect(Number(await stats(page).getAttribute('data-successes'))).toBeGreaterThan(0);
  await expect(page.getByTestId('best-curve')).toBeVisible();
  await expect(page.getByTestId('scatter')).toBeVisible();
  await panel.getByRole('button', { name: 'Resume' }).click();
  await expect.poll(() => tried(page), { timeout: 60_000 }).toBeGreaterThan(stopped);
  await panel.getByRole('button', { name: 'Stop' }).click();
  await expect(stats(page)).toHaveAttribute('data-status', 'stopped');
  await expect(panel).toContainText(/rollouts\/s on \d+ workers/);
  await shot(page, 'sampler-run');
  // a new run starts on the same warm workers: none is started for it
  const started = rolloutWorkersStarted;
  expect(started).toBeGreaterThan(0);
  const resumed = await tried(page); // at least two batches: a new run starts below it
  await panel.getByRole('button', { name: 'Start', exact: true }).click();
  await expect.poll(() => tried(page)).toBeLessThan(resumed);
  await expect.poll(() => tried(page), { timeout: 60_000 }).toBeGreaterThanOrEqual(16);
  await panel.getByRole('button', { name: 'Stop' }).click();
  expect(rolloutWorkersStarted).toBe(started);
});

test('the shipped archive drives the character to the height set on the slider', async ({ page }) => {
  await openCrouch(page);
  const panel = page.getByRole('region', { name: 'Sampler' });
  await panel.getByRole('button', { name: 'Shipped archive' }).click();
  // the gallery opens a graph playing; paused, a restart shows time 0 until Play
  await page.getByRole('button', { name: 'Pause' }).click();
  await expect(page.getByRole('button', { name: 'Play' })).toBeVisible();
  for (const want of [0.82, 0.88]) {
    const y = await crouchTo(page, panel, want);
    expect(Math.abs(y - want), `asked ${want} m, pelvis at ${y} m`).toBeLessThan(0.015);
  }
  await shot(page, 'sampler-archive');
});

test('CMA-ES runs on the same pool and fills the same archive', async ({ page }) => {
  await openCrouch(page);
  const panel = page.getByRole('region', { name: 'Sampler' });
  await panel.getByLabel('Search').selectOption('cmaes');
  await panel.getByLabel('Workers').fill('2');
  await panel.getByRole('button', { name: 'Start', exact: true }).click();
  await expect.poll(() => tried(page), { timeout: 60_000 }).toBeGreaterThanOrEqual(12);
  await panel.getByRole('button', { name: 'Stop' }).click();
  await expect(stats(page)).toHaveAttribute('data-status', /stopped|covered/);
  await expect(stats(page)).toHaveAttribute('data-workers', '2');
  expect(Number(await stats(page).getAttribute('data-successes'))).toBeGreaterThan(0);
  // its archive drives the sliders like a random run's
  await expect(panel.getByRole('slider', { name: 'Objective height' })).toBeVisible();
});
