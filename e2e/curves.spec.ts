/**
 * The curve editor, end to end: keys, tangents, step edges and dense offsets edited with
 * the mouse and keyboard in real Chromium; the plot is the core's samples; edits are
 * undoable and reach the running simulation.
 */
import { expect, test, type Page } from '@playwright/test';
import { addFromPalette, centre, drag, edge, emptySpot, inspector, openEditor, shot, syncState } from './editorHelpers';
import { bodyPosition, playFor, watchErrors } from './helpers';

const panel = (page: Page) => page.getByRole('region', { name: 'Curve editor' });
const key = (page: Page, i: number) => panel(page).locator(`circle.key[data-key="${i}"]`);
const num = async (page: Page, sel: string, attr: string) => Number(await panel(page).locator(sel).getAttribute(attr));

async function keyAt(page: Page, i: number): Promise<{ x: number; y: number }> {
  const b = (await key(page, i).boundingBox())!;
  return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
}

test('spline keys: drag, Ctrl+click adds, tangent modes, numeric entry, Delete, undo; the curve drives the sim', async ({ page }) => {
  const errors = watchErrors(page);
  await openEditor(page);
  await addFromPalette(page, await emptySpot(page), 'spline');
  await expect(panel(page)).toBeVisible();
  await expect(panel(page)).toHaveAttribute('data-kind', 'spline');
  await expect(key(page, 1)).toBeVisible();
  const path0 = await panel(page).getByTestId('curve-path').getAttribute('d');

  // drag the second key (t = 1, v = 0) up: its value rises, snapped to the grid
  const k1 = await keyAt(page, 1);
  await drag(page, k1, { x: k1.x, y: k1.y - 60 });
  const v1 = await num(page, 'circle.key[data-key="1"]', 'data-v');
  expect(v1).toBeGreaterThan(0.05);
  expect(Math.abs(v1 * 100 - Math.round(v1 * 100))).toBeLessThan(1e-4); // on the grid (f32 from the core)
  await expect.poll(() => panel(page).getByTestId('curve-path').getAttribute('d')).not.toBe(path0);
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');

  // Ctrl+click between the keys adds one there
  const a = await keyAt(page, 0);
  const b = await keyAt(page, 1);
  await page.keyboard.down('Control');
  await page.mouse.click((a.x + b.x) / 2, a.y - 30);
  await page.keyboard.up('Control');
  await expect(panel(page).locator('circle.key')).toHaveCount(3);
  await expect(key(page, 1)).toHaveClass(/selected/);
  const tNew = await num(page, 'circle.key[data-key="1"]', 'data-t');
  expect(tNew).toBeGreaterThan(0.3);
  expect(tNew).toBeLessThan(0.7);

  // tangent modes on the selected key: handles show for auto; linear straightens; step holds
  await expect(panel(page).locator('circle.handle')).toHaveCount(2);
  await panel(page).getByRole('button', { name: 'Linear' }).click();
  await expect(panel(page).getByRole('button', { name: 'Linear' })).toHaveAttribute('aria-pressed', 'true');
  await panel(page).getByRole('button', { name: 'Step' }).click();
  await expect(key(page, 1)).toHaveClass(/step/);
  await shot(page, 'curve-spline');

  // a tangent handle sets the slope by hand: the key becomes "free"
  await panel(page).getByRole('button', { name: 'Auto' }).click();
  const h = (await panel(page).locator('circle.handle[data-handle="out"]').boundingBox())!;
  await drag(page, { x: h.x + h.width / 2, y: h.y + h.height / 2 }, { x: h.x + h.width / 2, y: h.y - 25 });
  await expect(panel(page).getByText('free', { exact: true })).toBeVisible();
  const slope = await num(page, 'circle.handle[data-handle="out"]', 'data-slope');
  expect(Number.isFinite(slope)).toBe(true);

  // numeric entry of the selected key
  await panel(page).getByLabel('Key value').fill('0.25');
  await expect(key(page, 1)).toHaveAttribute('data-v', '0.25');

  // Delete removes the key, Ctrl+Z brings it back (the panel keeps the keyboard)
  await key(page, 1).click();
  await page.keyboard.press('Delete');
  await expect(panel(page).locator('circle.key')).toHaveCount(2);
  await page.keyboard.press('Control+z');
  await expect(panel(page).locator('circle.key')).toHaveCount(3);
  await expect(key(page, 1)).toHaveAttribute('data-v', '0.25');

  // loop mode and duration
  await panel(page).getByLabel('Loop mode').selectOption('hold');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');

  // wire it into the knees and run: the playhead follows the controller, the knees bend
  await drag(page, await centre(page, 'spline.out'), await centre(page, 'knees.in'));
  await expect(edge(page, 'spline.out', 'knees.in')).toHaveCount(1);
  await key(page, 1).click();
  await panel(page).getByLabel('Key value').fill('0.8');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
  const y0 = (await bodyPosition(page, 'pelvis')).y;
  await playFor(page, 1.2);
  // (a vertical line has no width: Playwright calls it hidden, so read what it shows)
  const ph = panel(page).getByTestId('playhead');
  await expect(ph).not.toHaveCSS('display', 'none');
  expect(Number(await ph.getAttribute('data-time'))).toBeGreaterThan(0.9); // hold: at the end
  expect((await bodyPosition(page, 'pelvis')).y).not.toBeCloseTo(y0, 2);
  expect(errors).toEqual([]);
});

test('step functions: 0/1 holds from the core, draggable edges, Ctrl+click adds an edge, double-click flips a hold', async ({ page }) => {
  await openEditor(page);
  await addFromPalette(page, await emptySpot(page), 'step');
  await expect(panel(page)).toHaveAttribute('data-kind', 'step');
  const edges = panel(page).locator('g.edge');
  await expect(edges).toHaveCount(2); // the catalog default: high at 0, low at 0.5
  const grip = async (i: number) => {
    const b = (await edges.nth(i).locator('rect.edge-grip').boundingBox())!;
    return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
  };
  const path0 = await panel(page).getByTestId('curve-path').getAttribute('d');
  const g1 = await grip(1);
  await drag(page, g1, { x: g1.x + 40, y: g1.y });
  const t1 = Number(await edges.nth(1).getAttribute('data-t'));
  expect(t1).toBeGreaterThan(0.55);
  await expect.poll(() => panel(page).getByTestId('curve-path').getAttribute('d')).not.toBe(path0);
  await shot(page, 'curve-step');

  // Ctrl+click in the low hold after the second edge: a new edge going high
  const plot = (await panel(page).locator('svg.curve-svg').boundingBox())!;
  const end = (await panel(page).locator('line.end-line').boundingBox())!;
  await page.keyboard.down('Control');
  await page.mouse.click((g1.x + 40 + end.x) / 2, plot.y + plot.height / 2);
  await page.keyboard.up('Control');
  await expect(edges).toHaveCount(3);
  await expect(panel(page).getByLabel('Key value')).toHaveValue('1');
  // double-click on that hold flips it back to low; Delete removes its edge
  await page.mouse.dblclick((g1.x + 40 + end.x) / 2 + 8, plot.y + plot.height / 2);
  await expect(panel(page).getByLabel('Key value')).toHaveValue('0');
  await page.keyboard.press('Delete');
  await expect(edges).toHaveCount(2);
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
});

test('dense samples: the curve is dragged up by an offset; the offset buttons move every sample', async ({ page }) => {
  await openEditor(page);
  await addFromPalette(page, await emptySpot(page), 'samples');
  await expect(panel(page)).toHaveAttribute('data-kind', 'dense');
  const values = () => inspector(page).getByLabel('values').inputValue();
  await expect.poll(values).toBe('0, 0');
  await panel(page).getByRole('button', { name: '+ up' }).click();
  await expect.poll(values).toBe('0.1, 0.1');
  await expect(panel(page).locator('circle.sample')).toHaveCount(2);
  const plot = (await panel(page).locator('svg.curve-svg').boundingBox())!;
  await drag(page, { x: plot.x + plot.width * 0.3, y: plot.y + plot.height * 0.5 }, { x: plot.x + plot.width * 0.3, y: plot.y + plot.height * 0.2 });
  const [a, b] = (await values()).split(', ').map(Number);
  expect(a).toBeGreaterThan(0.2);
  expect(b).toBe(a);
  await shot(page, 'curve-dense');
  await page.keyboard.press('Control+z');
  await expect.poll(values).toBe('0.1, 0.1');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
});
