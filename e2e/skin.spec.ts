/**
 * A character from a dropped skeleton, end to end (real Chromium, the production build,
 * the real wasm core): the "New character from" dialog shows the core's mapping, a changed
 * role runs the core again, "Use this character" embeds it and the walk runs on it; the CMU
 * BVH makes a boxes character; the mannequin glb walks as a skinned mesh; a glb without a
 * skin shows the core's error and leaves the document as it was.
 * MNET_EDITOR_SHOTS=docs writes docs/editor-character-from.png and docs/editor-skinned-walk.png.
 */
import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { openWalkPaused, shot } from './editorHelpers';
import { bodyPosition, openSharedLink, playFor, watchErrors } from './helpers';
import { readGlb } from './glb';

const CMU = 'public/mocap/cmu-131_01-start-walk-stop.bvh';
const MANNEQUIN = 'public/characters/skins/mannequin.glb';

const dialog = (page: Page, file: string) => page.getByRole('dialog', { name: `New character from ${file}` });
const mapping = (page: Page) => page.getByRole('table', { name: 'Mapping' });
const coreCharacter = (page: Page) => page.evaluate(() => (JSON.parse(window.__mnet!.client.character || '{}') as { name?: string }).name ?? '');
const picker = (page: Page) => page.getByRole('combobox', { name: 'Character', exact: true });
const undo = (page: Page) => page.getByRole('button', { name: 'Undo', exact: true });

async function openFile(page: Page, name: string, buffer: Buffer): Promise<void> {
  await page.getByLabel('Graph file to open').setInputFiles({ name, mimeType: 'application/octet-stream', buffer });
}

/** A drop onto the page, as a file manager makes it (a DataTransfer with the file). */
async function dropFile(page: Page, name: string, buffer: Buffer): Promise<void> {
  const transfer = await page.evaluateHandle(
    ({ name, bytes }) => {
      const dt = new DataTransfer();
      dt.items.add(new File([new Uint8Array(bytes)], name));
      return dt;
    },
    { name, bytes: [...buffer] },
  );
  await page.dispatchEvent('body', 'dragenter', { dataTransfer: transfer });
  await page.dispatchEvent('body', 'drop', { dataTransfer: transfer });
}

async function takeDownload(page: Page, name: string): Promise<Buffer> {
  const [dl] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name, exact: true }).click()]);
  return readFileSync((await dl.path())!);
}

/** A glb with one node and no mesh, no skin. */
function glbWithoutSkin(): Buffer {
  let json = JSON.stringify({ asset: { version: '2.0' }, scenes: [{ nodes: [0] }], scene: 0, nodes: [{ name: 'Empty' }] });
  json += ' '.repeat((4 - (json.length % 4)) % 4);
  const head = Buffer.alloc(20);
  head.writeUInt32LE(0x46546c67, 0);
  head.writeUInt32LE(2, 4);
  head.writeUInt32LE(20 + json.length, 8);
  head.writeUInt32LE(json.length, 12);
  head.writeUInt32LE(0x4e4f534a, 16);
  return Buffer.concat([head, Buffer.from(json)]);
}

test('the CMU BVH makes a boxes character: the mapping, a changed height runs the core again, Use embeds it', async ({ page }) => {
  const errors = watchErrors(page);
  await openWalkPaused(page);
  await dropFile(page, 'cmu-131_01-start-walk-stop.bvh', readFileSync(CMU));
  const d = dialog(page, 'cmu-131_01-start-walk-stop.bvh');
  await expect(d).toBeVisible();
  await expect(d.getByLabel('Made character')).toContainText('1.47 m');
  await expect(d.getByRole('combobox', { name: 'left foot joint' })).toHaveValue('LeftAnkle');
  await expect(d.getByRole('combobox', { name: 'head joint' })).toHaveValue('Head');
  await expect(mapping(page)).toContainText('LeftHip');
  await d.getByLabel('Height (m)').fill('1.8');
  await expect(d.getByLabel('Made character')).toContainText('1.80 m');
  await shot(page, 'editor-character-from'); // the mannequin's dialog below writes it again, when it runs
  await d.getByRole('button', { name: 'Use this character' }).click();
  await expect(d).toBeHidden();
  await expect.poll(() => coreCharacter(page)).toBe('cmu-131_01-start-walk-stop');
  await expect(picker(page)).toHaveValue('embedded');
  // boxes: no skin, no Mesh / Boxes / Both toggle
  expect(await page.evaluate(() => window.__mnet!.skin())).toBeNull();
  await expect(page.getByRole('group', { name: 'Draw the character as' })).toHaveCount(0);
  const z0 = (await bodyPosition(page, 'pelvis')).z;
  await playFor(page, 3);
  expect((await bodyPosition(page, 'pelvis')).z).toBeGreaterThan(z0 + 1);
  expect(errors).toEqual([]);
});

test("a glb without a skin shows the core's error; nothing is loaded", async ({ page }) => {
  await openWalkPaused(page);
  await expect(picker(page)).toHaveValue('humanoid');
  const couldUndo = await undo(page).isEnabled();
  await openFile(page, 'empty.glb', glbWithoutSkin());
  const d = dialog(page, 'empty.glb');
  await expect(d.getByRole('alert')).toBeVisible();
  await expect(d.getByRole('alert')).not.toHaveText('');
  await expect(d.getByRole('button', { name: 'Use this character' })).toBeDisabled();
  await d.getByRole('button', { name: 'Cancel' }).click();
  await expect(d).toBeHidden();
  expect(await coreCharacter(page)).toBe('humanoid');
  // the document is as it was: the same character, no new undo step
  await expect(picker(page)).toHaveValue('humanoid');
  expect(await undo(page).isEnabled()).toBe(couldUndo);
});

test('the mannequin glb: the mapping, a changed role runs the core again, Use walks it as a skinned mesh', async ({ page, browser }) => {
  const errors = watchErrors(page);
  await openWalkPaused(page);
  await dropFile(page, 'mannequin.glb', readFileSync(MANNEQUIN));
  const d = dialog(page, 'mannequin.glb');
  await expect(d.getByLabel('Made character')).toBeVisible();
  const foot = d.getByRole('combobox', { name: 'left foot joint' });
  await expect(foot).toHaveValue(/LeftFoot/);
  const made = await d.getByLabel('Made character').textContent();
  await shot(page, 'editor-character-from');
  // the toe as the left foot: the core runs again and answers another character (or says why not)
  const toe = (await foot.locator('option').allTextContents()).find((o) => /LeftToeBase/.test(o))!;
  await foot.selectOption(toe);
  await expect(async () => {
    const now = (await d.getByLabel('Made character').count()) ? await d.getByLabel('Made character').textContent() : await d.getByRole('alert').textContent();
    expect(now).not.toBe(made);
  }).toPass();
  await foot.selectOption((await foot.locator('option').allTextContents()).find((o) => /LeftFoot$/.test(o))!);
  await expect(d.getByLabel('Made character')).toHaveText(made!);
  await d.getByRole('button', { name: 'Use this character' }).click();
  await expect(d).toBeHidden();
  await expect.poll(() => coreCharacter(page)).toBe('mannequin');
  await expect.poll(() => page.evaluate(() => window.__mnet!.skin()?.file ?? null)).toBe('mannequin.glb');
  await expect(page.getByRole('button', { name: 'Mesh', pressed: true })).toBeVisible();
  const hips0 = Object.values((await page.evaluate(() => window.__mnet!.skin()))!.bones)[0];
  const z0 = (await bodyPosition(page, 'pelvis')).z;
  await playFor(page, 4);
  const z1 = (await bodyPosition(page, 'pelvis')).z;
  expect(z1).toBeGreaterThan(z0 + 1);
  // the mesh went along: its first bone moved forward with the pelvis
  const hips1 = Object.values((await page.evaluate(() => window.__mnet!.skin()))!.bones)[0];
  expect(hips1[2] - hips0[2]).toBeGreaterThan(0.8 * (z1 - z0));
  // closer, to see the mesh (OrbitControls zoom under the wheel)
  const view = (await page.locator('.viewport').boundingBox())!;
  await page.mouse.move(view.x + view.width / 2, view.y + view.height / 2);
  for (let k = 0; k < 2; k++) await page.mouse.wheel(0, -150);
  await page.waitForTimeout(500);
  await shot(page, 'editor-skinned-walk');

  // exports on the user's skeleton: the BVH names the skin's joints, the glb is the skinned file animated
  const bones = Object.keys((await page.evaluate(() => window.__mnet!.skin()))!.bones);
  const bvh = (await takeDownload(page, 'BVH')).toString();
  for (const b of bones) expect(bvh).toMatch(new RegExp(`(ROOT|JOINT) ${b.replace(/\s+/g, '_').replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}\n`));
  const glb = readGlb(await takeDownload(page, 'glTF'));
  expect((glb.json as unknown as { skins?: unknown[] }).skins?.length).toBeGreaterThan(0);
  expect(glb.json.animations[0].channels.length).toBe(2 * bones.length);

  // Boxes: the mesh is hidden and exports are the boxes' again
  await page.getByRole('button', { name: 'Boxes' }).click();
  await expect(page.getByRole('button', { name: 'Boxes', pressed: true })).toBeVisible();
  expect(await takeDownload(page, 'BVH').then((b) => b.toString())).toMatch(/ROOT Hips\n[^]*JOINT Chest\n/); // the boxes' skeleton (Mixamo has no Chest)

  // a reload shows the mesh again (kept in IndexedDB for this embedded character)
  await page.reload();
  await expect.poll(() => page.evaluate(() => window.__mnet?.skin()?.file ?? null), { timeout: 30_000 }).toBe('mannequin.glb');

  // a share link carries the character, not the mesh: another browser shows its boxes
  await page.getByRole('button', { name: 'Share' }).click();
  const url = await page.getByRole('textbox', { name: 'Share link' }).inputValue();
  const other = await openSharedLink(browser, url);
  await expect.poll(() => coreCharacter(other.page)).toBe('mannequin');
  expect(await other.page.evaluate(() => window.__mnet!.skin())).toBeNull();
  await expect(other.page.getByRole('group', { name: 'Draw the character as' })).toHaveCount(0);
  await other.context.close();
  expect([...errors, ...other.errors]).toEqual([]);
});
