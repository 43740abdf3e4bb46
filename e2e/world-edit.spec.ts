/**
 * Editing the world in the page, end to end (real Chromium, the production build, the real
 * wasm core): the world panel adds a box in front of the character, its fields make it a
 * 20 cm step, the core runs that world (its world JSON has the box; a step moved under the
 * character starts the character 20 cm up), Ctrl+Z takes the edits back one by one to the
 * flat ground, a negative size shows the core's error naming the place while the edit is
 * kept, and a share link carries the edited world. MNET_EDITOR_SHOTS=docs writes
 * docs/editor-world-edit.png.
 */
import { expect, test, type Page } from '@playwright/test';
import { openEditor, openWalkPaused, shot, syncState } from './editorHelpers';
import { bodyPosition, openSharedLink, watchErrors } from './helpers';

/** The world the core runs (`Sim.world_json()`), not the document's. */
const coreWorld = (page: Page) =>
  page.evaluate(() => {
    const w = JSON.parse(window.__mnet!.state().world || '{}') as { name?: string; boxes?: { size: number[]; position: number[] }[] };
    return { name: w.name ?? '', boxes: (w.boxes ?? []).map((b) => ({ size: b.size, position: b.position })) };
  });
const pelvisY = async (page: Page) => (await bodyPosition(page, 'pelvis')).y;
const panel = (page: Page) => page.getByRole('complementary', { name: 'World editor' });
const field = (page: Page, label: string) => panel(page).getByLabel(label, { exact: true });
const picker = (page: Page) => page.getByRole('combobox', { name: 'World', exact: true });

/** Dollies the camera back (the wheel over the 3D view) so the ground ahead is in view. */
async function zoomOut(page: Page): Promise<void> {
  const b = (await page.locator('canvas.viewport-canvas').boundingBox())!;
  await page.mouse.move(b.x + b.width * 0.8, b.y + b.height * 0.3);
  for (let i = 0; i < 3; i++) await page.mouse.wheel(0, 300);
}

async function set(page: Page, label: string, value: string): Promise<void> {
  await field(page, label).fill(value);
  await expect(syncState(page)).not.toHaveAttribute('data-sync', 'pending');
}

test('a box added in the world panel is a 20 cm step the core runs; Ctrl+Z takes it away again', async ({ page }) => {
  const errors = watchErrors(page);
  await openWalkPaused(page);
  const flat = await pelvisY(page);
  const ahead = (await bodyPosition(page, 'pelvis')).z + 1.5;

  await page.getByRole('button', { name: 'Edit', exact: true }).click();
  await expect(panel(page)).toBeVisible();
  await panel(page).getByRole('button', { name: 'Add box' }).click();
  // the flat ground became an embedded world with one box, 1.5 m in front, selected
  await expect.poll(() => coreWorld(page)).toMatchObject({ name: 'flat ground (edited)', boxes: [{ size: [1, 0.1, 0.5] }] });
  expect((await coreWorld(page)).boxes[0].position[2]).toBeCloseTo(ahead, 2);
  await expect(picker(page)).toHaveValue('embedded');
  await expect(panel(page).getByRole('button', { name: /^box 1/, pressed: true })).toBeVisible();

  // a 20 cm step: 20 cm high, standing on the ground
  await set(page, 'size y', '0.2');
  await set(page, 'position y', '0.1');
  await set(page, 'rotation y', '5');
  await expect.poll(async () => (await coreWorld(page)).boxes[0]).toEqual({ size: [1, 0.2, 0.5], position: [expect.any(Number), 0.1, expect.any(Number)] });
  // degrees in the panel, radians in the file
  const rotation = await page.evaluate(() => (JSON.parse(window.__mnet!.state().world) as { boxes: { rotation: number[] }[] }).boxes[0].rotation[1]);
  expect(rotation).toBeCloseTo((5 * Math.PI) / 180, 6); // the core keeps f32
  expect(await pelvisY(page)).toBeCloseTo(flat, 2);
  await zoomOut(page);
  await shot(page, 'editor-world-edit');

  // moved under the character, the step lifts its start by its height: the core has it
  await set(page, 'position z', '0');
  await expect.poll(() => pelvisY(page)).toBeCloseTo(flat + 0.2, 2);

  // each edit was one undo step: back to the step ahead, then to the flat ground
  await field(page, 'position z').press('Control+z');
  await expect.poll(() => pelvisY(page)).toBeCloseTo(flat, 2);
  await expect.poll(async () => (await coreWorld(page)).boxes[0]?.position[2]).toBeCloseTo(ahead, 2);
  for (let i = 0; i < 4; i++) await panel(page).press('Control+z');
  await expect.poll(() => coreWorld(page)).toEqual({ name: 'flat', boxes: [] });
  await expect(picker(page)).toHaveValue('');
  await expect(panel(page).getByText('No boxes: the flat ground.')).toBeVisible();
  expect(errors).toEqual([]);
});

test('a negative size shows the core\'s error naming the place, and the edit is kept', async ({ page }) => {
  await openEditor(page);
  await picker(page).selectOption('stairs-up-10cm');
  await expect.poll(() => coreWorld(page).then((w) => w.boxes.length)).toBe(8);
  await page.getByRole('button', { name: 'Edit', exact: true }).click();
  await panel(page).getByRole('button', { name: /^box 3/ }).click();
  await field(page, 'size y').fill('-0.1');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'invalid');
  const alert = panel(page).getByRole('alert');
  await expect(alert).toHaveText(/^world\.boxes\[2\]\.size\[1\]\s*must be a size in metres from 0\.001 to 1000, found -0\.1$/);
  // kept: the field, the box list (an embedded copy of the stairs), the document
  await expect(field(page, 'size y')).toHaveValue('-0.1');
  await expect(panel(page).getByRole('list', { name: 'Boxes' }).getByRole('listitem')).toHaveCount(8);
  await expect(panel(page).getByRole('button', { name: /^box 3/ })).toHaveClass(/bad/);
  await expect(picker(page)).toHaveValue('embedded');
  // the simulation keeps the last good world: the shipped stairs, unchanged
  expect((await coreWorld(page)).name).toBe('stairs-up-10cm');
  await field(page, 'size y').fill('0.15');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
  await expect.poll(async () => (await coreWorld(page)).name).toBe('stairs-up-10cm (edited)');
  expect((await coreWorld(page)).boxes[2].size[1]).toBe(0.15);
  await expect(alert).toHaveCount(0);
});

test('a share link carries the edited world', async ({ page, browser }) => {
  await openEditor(page);
  await page.getByRole('button', { name: 'Edit', exact: true }).click();
  await panel(page).getByRole('button', { name: 'Add box' }).click();
  await panel(page).getByRole('button', { name: 'Duplicate' }).click();
  await set(page, 'friction', '0.2');
  await expect.poll(() => coreWorld(page).then((w) => w.boxes.length)).toBe(2);
  // a click on the first box in the 3D view selects it in the panel
  await zoomOut(page);
  await expect(panel(page).getByRole('button', { name: /^box 2/, pressed: true })).toBeVisible();
  await expect.poll(() => page.evaluate(() => window.__mnet!.screenPosition('world-box:0'))).not.toBeNull();
  const at = (await page.evaluate(() => window.__mnet!.screenPosition('world-box:0')))!;
  await page.mouse.click(at.x, at.y);
  await expect(panel(page).getByRole('button', { name: /^box 1/, pressed: true })).toBeVisible();
  await expect(field(page, 'friction')).toHaveValue('0.9');
  await page.getByRole('button', { name: 'Share' }).click();
  const url = await page.getByRole('textbox', { name: 'Share link' }).inputValue();
  const { context, page: other, errors } = await openSharedLink(browser, url);
  try {
    await expect.poll(() => coreWorld(other)).toEqual(await coreWorld(page));
    const friction = await other.evaluate(() => (JSON.parse(window.__mnet!.state().world) as { boxes: { friction: number }[] }).boxes.map((b) => b.friction));
    expect(friction).toEqual([0.9, 0.2]);
    await expect(picker(other)).toHaveValue('embedded');
    expect(errors).toEqual([]);
  } finally {
    await context.close();
  }
});

test('dragging the selected box by its handle in the 3D view moves it, one undo step', async ({ page }) => {
  const errors = watchErrors(page);
  await openEditor(page);
  await page.getByRole('button', { name: 'Edit', exact: true }).click();
  await panel(page).getByRole('button', { name: 'Add box' }).click();
  await expect.poll(() => coreWorld(page).then((w) => w.boxes.length)).toBe(1);
  const before = (await coreWorld(page)).boxes[0];
  await expect(panel(page).getByRole('button', { name: 'Move', pressed: true })).toBeVisible();
  await zoomOut(page);
  await expect.poll(() => page.evaluate(() => window.__mnet!.screenPosition('world-box:0'))).not.toBeNull();
  const at = (await page.evaluate(() => window.__mnet!.screenPosition('world-box:0')))!;
  // onto the handle at the box's centre (hovering picks it), then drag it to the right
  await page.mouse.move(at.x + 2, at.y);
  await page.mouse.move(at.x, at.y);
  await page.mouse.down();
  for (let i = 1; i <= 8; i++) await page.mouse.move(at.x + i * 10, at.y);
  await page.mouse.up();
  await expect.poll(async () => Math.abs((await coreWorld(page)).boxes[0].position[0] - before.position[0])).toBeGreaterThan(0.1);
  expect((await coreWorld(page)).boxes[0].size).toEqual(before.size);
  await expect(field(page, 'position x')).not.toHaveValue(String(before.position[0]));
  await panel(page).press('Control+z');
  await expect.poll(async () => (await coreWorld(page)).boxes[0]?.position).toEqual(before.position);
  expect(errors).toEqual([]);
});

test('the ground friction field makes the ground ice: the core runs it and the feet feel it', async ({ page }) => {
  const errors = watchErrors(page);
  await openWalkPaused(page);
  await page.getByRole('button', { name: 'Edit', exact: true }).click();
  await expect(field(page, 'ground friction')).toHaveValue('0.9');
  await set(page, 'ground friction', '0.2');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
  await expect
    .poll(() => page.evaluate(() => (JSON.parse(window.__mnet!.state().world || '{}') as { ground_friction?: number }).ground_friction))
    .toBe(0.2);
  // the sensors report the friction under each foot
  await page.getByRole('button', { name: 'Step' }).first().click();
  await expect
    .poll(() => page.evaluate(() => (window.__mnet!.state().sensors as { feet?: { friction: number }[] } | null)?.feet?.map((f) => f.friction)))
    .toEqual([0.2, 0.2]);
  await canvasUndo(page);
  await expect.poll(() => page.evaluate(() => (JSON.parse(window.__mnet!.state().world || '{}') as { ground_friction?: number }).ground_friction)).toBe(0.9);
  expect(errors).toEqual([]);
});

/** Ctrl+Z with the world panel focused: the document's undo. */
async function canvasUndo(page: Page): Promise<void> {
  await panel(page).focus();
  await page.keyboard.press('Control+z');
}
