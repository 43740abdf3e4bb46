/**
 * Graphs a designer can read: every shipped graph opens from the gallery with no two node
 * boxes overlapping (counted from the boxes the browser drew, live values showing), every
 * wire running left to right and some of its boxes in the first view; Arrange is one undo
 * step; a file without positions opens arranged; New keeps the open graph one Undo away;
 * Find jumps to a node.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { canvas, layoutProblems, node, openEditor, shot } from './editorHelpers';

const shipped = readdirSync('graphs')
  .filter((f) => f.endsWith('.json') && !f.endsWith('.archive.json'))
  .map((f) => f.replace(/\.json$/, ''))
  .sort();

async function openExample(page: Page, name: string) {
  await page.getByRole('button', { name: 'Examples' }).click();
  const gallery = page.getByRole('dialog', { name: 'Examples' });
  await gallery.locator('.gallery-item').filter({ has: page.getByText(`${name}.json`, { exact: true }) }).click();
}

async function nodesDrawn(page: Page, count: number) {
  await expect.poll(() => page.locator('.react-flow__node-mnet').count()).toBe(count);
  await expect.poll(() => page.evaluate(() => [...document.querySelectorAll('.react-flow__node')].every((n) => (n as HTMLElement).offsetWidth > 0))).toBe(true);
}

/** Node and note boxes the canvas shows, wholly or in part. */
async function boxesInView(page: Page): Promise<number> {
  return page.evaluate(() => {
    const pane = document.querySelector('[aria-label="Graph editor canvas"]')!.getBoundingClientRect();
    return [...document.querySelectorAll('.react-flow__node-mnet, .react-flow__node-note')].filter((n) => {
      const b = n.getBoundingClientRect();
      return b.width > 0 && b.right > pane.left && b.left < pane.right && b.bottom > pane.top && b.top < pane.bottom;
    }).length;
  });
}

test('every shipped graph opens from the gallery with no overlapping boxes, wires left to right, boxes in its first view', async ({ page }) => {
  test.setTimeout(240_000);
  await openEditor(page);
  const counts: Record<string, number> = {};
  for (const name of shipped) {
    await openExample(page, name);
    await expect.poll(() => page.evaluate(() => window.__mnet!.state().graphName)).toBe(name);
    const n = (JSON.parse(readFileSync(`graphs/${name}.json`, 'utf8')) as { nodes: unknown[] }).nodes.length;
    await nodesDrawn(page, n);
    // running: the output sockets show live values (the widest a box gets)
    await expect(page.locator('.gnode .live').first()).toBeVisible();
    const r = await layoutProblems(page);
    counts[name] = r.overlaps.length;
    expect(r.nodes, name).toBe(n);
    expect(r.overlaps, `${name}: overlapping boxes`).toEqual([]);
    expect(r.backwards, `${name}: wires not left to right`).toEqual([]);
    // the first view shows some of the graph, not an empty stretch between frames
    await expect.poll(() => boxesInView(page), `${name}: node boxes in the first view`).toBeGreaterThan(0);
    if (name === 'walk' && process.env.MNET_EDITOR_SHOTS) {
      // the whole arranged walk, for a person to look at: a tall window, the canvas fitted
      await page.setViewportSize({ width: 2200, height: 2000 });
      await canvas(page).focus();
      await canvas(page).press('f');
      await page.waitForTimeout(800);
      await canvas(page).screenshot({ path: `${process.env.MNET_EDITOR_SHOTS}/layout-walk.png` });
      await page.setViewportSize({ width: 1280, height: 800 });
    }
  }
  console.log('overlapping node boxes per shipped graph (DOM):', JSON.stringify(counts));
});

/** A graph whose boxes pile up: every node at the same spot. */
function piled(name: string, at: [number, number] | null) {
  const g = JSON.parse(readFileSync(`graphs/${name}.json`, 'utf8')) as { name: string; nodes: { position?: [number, number] }[] };
  for (const n of g.nodes) {
    if (at) n.position = at;
    else delete n.position;
  }
  g.name = `${g.name} (piled)`;
  return JSON.stringify(g);
}

async function openFile(page: Page, name: string, text: string) {
  await page.getByLabel('Graph file to open').setInputFiles({ name, mimeType: 'application/json', buffer: Buffer.from(text) });
}

test('Arrange untangles a piled graph in one undo step', async ({ page }) => {
  await openEditor(page);
  await openFile(page, 'piled.json', piled('balance-reach', [100, 100]));
  await expect(page.locator('.editor-name')).toHaveText(/\(piled\)$/);
  await nodesDrawn(page, 60);
  expect((await layoutProblems(page)).overlaps.length).toBeGreaterThan(1000);
  await page.getByRole('button', { name: 'Arrange' }).click();
  await expect.poll(async () => (await layoutProblems(page)).overlaps.length).toBe(0);
  expect((await layoutProblems(page)).backwards).toEqual([]);
  // one undo step: the pile is back, and a second undo the stand that was open
  await canvas(page).press('Control+z');
  await expect.poll(async () => (await layoutProblems(page)).overlaps.length).toBeGreaterThan(1000);
  await canvas(page).press('Shift+L');
  await expect.poll(async () => (await layoutProblems(page)).overlaps.length).toBe(0);
  await canvas(page).press('Control+z');
  await canvas(page).press('Control+z');
  await expect(node(page, 'knee_bend')).toBeVisible();
  await expect(page.locator('.editor-name')).toHaveText('Stand');
});

test('a file without positions opens arranged, and Undo goes back to the graph that was open', async ({ page }) => {
  await openEditor(page);
  await openFile(page, 'bare.json', piled('walk', null));
  await expect(page.locator('.editor-name')).toHaveText('Walk (piled)');
  await nodesDrawn(page, 98);
  await expect.poll(async () => (await layoutProblems(page)).overlaps.length).toBe(0);
  expect((await layoutProblems(page)).backwards).toEqual([]);
  await canvas(page).press('Control+z');
  await expect(page.locator('.editor-name')).toHaveText('Stand');
});

test('New opens a template and keeps the open graph one Undo away', async ({ page }) => {
  await openEditor(page);
  await page.getByRole('button', { name: 'New' }).click();
  const menu = page.getByRole('menu', { name: 'New graph' });
  await expect(menu.getByRole('menuitem')).toHaveCount(3);
  await menu.getByRole('menuitem', { name: /Gait skeleton/ }).click();
  await expect(page.locator('.editor-name')).toHaveText('Gait skeleton');
  await expect(node(page, 'stance_state')).toBeVisible();
  await expect(page.getByRole('status', { name: 'Graph status' })).toHaveAttribute('data-sync', 'synced');
  await nodesDrawn(page, 27);
  expect((await layoutProblems(page)).overlaps).toEqual([]);
  await shot(page, 'layout-new-gait');
  await page.getByRole('button', { name: 'New' }).click();
  await page.getByRole('menuitem', { name: /Untitled/ }).click();
  await expect(page.locator('.react-flow__node')).toHaveCount(0);
  await canvas(page).press('Control+z');
  await expect(node(page, 'stance_state')).toBeVisible();
  await canvas(page).press('Control+z');
  await expect(node(page, 'knee_bend')).toBeVisible();
});

test('Find (Ctrl+F) jumps to a node by channel and selects it; Escape closes', async ({ page }) => {
  await openEditor(page);
  await openExample(page, 'walk');
  await nodesDrawn(page, 98);
  await canvas(page).click({ position: { x: 5, y: 5 } });
  await canvas(page).press('Control+f');
  const field = page.getByRole('combobox', { name: 'Find node by id, label, type or channel' });
  await expect(field).toBeFocused();
  await field.fill('right_foot/rotation');
  await expect(page.getByRole('listbox', { name: 'Matching nodes' }).getByRole('option').first()).toHaveAttribute('data-find-hit', 'right_foot_rot_out');
  await field.press('Enter');
  await expect(field).toHaveCount(0);
  await expect(node(page, 'right_foot_rot_out')).toHaveClass(/selected/);
  await expect(node(page, 'right_foot_rot_out')).toBeInViewport();
  // centred in the canvas
  const c = (await canvas(page).boundingBox())!;
  const b = (await node(page, 'right_foot_rot_out').boundingBox())!;
  expect(Math.abs(b.x + b.width / 2 - (c.x + c.width / 2))).toBeLessThan(60);
  await canvas(page).press('Control+f');
  await page.getByRole('combobox', { name: /Find node/ }).press('Escape');
  await expect(page.getByRole('combobox', { name: /Find node/ })).toHaveCount(0);
  await expect(canvas(page)).toBeFocused();
});
