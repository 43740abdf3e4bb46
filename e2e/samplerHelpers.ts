import type { Locator, Page } from '@playwright/test';
import { expect } from '@playwright/test';
import { bodyPosition, playFor } from './helpers';

/** Sets the crouch archive's height slider, restarts at time 0 (the sim must be paused)
 *  and plays 1.5 s; returns the pelvis height reached. */
export async function crouchTo(page: Page, panel: Locator, height: number): Promise<number> {
  await panel.getByRole('slider', { name: 'Objective height' }).fill(String(height));
  await panel.getByRole('button', { name: 'Restart at time 0' }).click();
  await expect.poll(() => page.evaluate(() => window.__mnet!.time())).toBe(0);
  await playFor(page, 1.5);
  return (await bodyPosition(page, 'pelvis')).y;
}
