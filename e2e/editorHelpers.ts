/** Shared steps of the editor's end-to-end tests (real Chromium, real core, nothing mocked). */
import { expect, type Page } from '@playwright/test';
import { openApp } from './helpers';

export const canvas = (page: Page) => page.getByLabel('Graph editor canvas');
export const node = (page: Page, id: string) => page.locator(`.react-flow__node[data-id="${id}"]`);
export const port = (page: Page, ref: string) => page.locator(`[data-port="${ref}"]`);
export const edge = (page: Page, from: string, to: string) => page.locator(`.react-flow__edge[data-id="${from}->${to}"]`);
export const inspector = (page: Page) => page.getByRole('complementary', { name: 'Inspector' });
export const syncState = (page: Page) => page.getByRole('status', { name: 'Graph status' });

export async function openEditor(page: Page): Promise<void> {
  await openApp(page);
  await expect(node(page, 'knee_bend')).toBeVisible();
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
}

/** A shipped graph picked in the toolbar's Graph picker, loaded and in sync. */
export async function openGraph(page: Page, name: string): Promise<void> {
  await page.getByLabel('Graph', { exact: true }).selectOption(name);
  await expect.poll(() => page.evaluate(() => window.__mnet!.state().graphName)).toBe(name);
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
}

/** A node selected and brought to the middle of the canvas with Find (Ctrl+F), as a person
 *  reaches a node of a big graph that the first view does not show. */
export async function findNode(page: Page, id: string): Promise<void> {
  await canvas(page).click({ position: { x: 5, y: 5 } });
  await canvas(page).press('Control+f');
  const field = page.getByRole('combobox', { name: 'Find node by id, label, type or channel' });
  await field.fill(id);
  await expect(page.getByRole('listbox', { name: 'Matching nodes' }).getByRole('option').first()).toHaveAttribute('data-find-hit', id);
  await field.press('Enter');
  await expect(node(page, id)).toHaveClass(/selected/);
  await expect(node(page, id)).toBeInViewport();
}

/** The walk, paused and reset to time 0 (the gallery opens it playing). */
export async function openWalkPaused(page: Page): Promise<void> {
  await openEditor(page);
  await page.getByLabel('Graph', { exact: true }).selectOption('walk');
  await expect.poll(() => page.evaluate(() => window.__mnet!.state().graphName)).toBe('walk');
  await page.getByRole('button', { name: 'Pause' }).click();
  await page.getByRole('button', { name: 'Reset' }).click();
  await expect.poll(() => page.evaluate(() => window.__mnet!.time())).toBe(0);
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
}

/** A screenshot for a person to look at, when MNET_EDITOR_SHOTS names a folder. */
export async function shot(page: Page, name: string): Promise<void> {
  if (process.env.MNET_EDITOR_SHOTS) await page.screenshot({ path: `${process.env.MNET_EDITOR_SHOTS}/${name}.png` });
}

export async function centre(page: Page, ref: string): Promise<{ x: number; y: number }> {
  const b = (await port(page, ref).boundingBox())!;
  return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
}

/** A point on empty canvas right of the output column, at the height of the first row. */
export async function emptySpot(page: Page): Promise<{ x: number; y: number }> {
  const c = (await canvas(page).boundingBox())!;
  const knees = (await node(page, 'knees').boundingBox())!;
  return { x: knees.x + knees.width + 14, y: Math.max(c.y + 30, knees.y) };
}

/** Shift+A at a point, type, Enter. */
export async function addFromPalette(page: Page, at: { x: number; y: number }, query: string): Promise<void> {
  await page.mouse.move(at.x, at.y);
  await page.mouse.click(at.x, at.y);
  await page.keyboard.press('Shift+A');
  const search = page.getByRole('textbox', { name: 'Search nodes' });
  await expect(search).toBeFocused();
  await page.keyboard.type(query);
  await page.keyboard.press('Enter');
  await expect(page.getByRole('dialog', { name: 'Add node' })).toHaveCount(0);
}

export async function drag(page: Page, from: { x: number; y: number }, to: { x: number; y: number }, hold?: () => Promise<void>) {
  await page.mouse.move(from.x, from.y);
  await page.mouse.down();
  await page.mouse.move(to.x, to.y, { steps: 12 });
  if (hold) await hold();
  await page.mouse.up();
}

/** Centre of an element's box. */
export async function middle(page: Page, selector: string): Promise<{ x: number; y: number }> {
  const b = (await page.locator(selector).boundingBox())!;
  return { x: b.x + b.width / 2, y: b.y + b.height / 2 };
}

/** The pairs of drawn node boxes that overlap (frames too: with each other and with a node
 *  or note not theirs), and the wires whose source box is not left of their target box
 *  (screen pixels: the view's zoom scales both the same). */
export function layoutProblems(page: Page) {
  return page.evaluate(() => {
    const hit = (p: DOMRect, q: DOMRect) => p.left < q.right && q.left < p.right && p.top < q.bottom && q.top < p.bottom;
    const boxes = new Map<string, DOMRect>();
    for (const el of document.querySelectorAll<HTMLElement>('.react-flow__node-mnet')) boxes.set(el.dataset.id!, el.getBoundingClientRect());
    const b = [...boxes.entries()];
    const overlaps: string[] = [];
    for (let i = 0; i < b.length; i++)
      for (let j = i + 1; j < b.length; j++) if (hit(b[i][1], b[j][1])) overlaps.push(`${b[i][0]} / ${b[j][0]}`);
    const frames = [...document.querySelectorAll<HTMLElement>('.react-flow__node-frame')].map((el) => ({
      id: el.dataset.id!,
      box: el.getBoundingClientRect(),
      members: new Set((el.querySelector<HTMLElement>('[data-members]')?.dataset.members ?? '').split(' ')),
    }));
    for (let i = 0; i < frames.length; i++) {
      for (let j = i + 1; j < frames.length; j++) if (hit(frames[i].box, frames[j].box)) overlaps.push(`${frames[i].id} / ${frames[j].id}`);
      for (const el of document.querySelectorAll<HTMLElement>('.react-flow__node-mnet, .react-flow__node-note')) {
        if (!frames[i].members.has(el.dataset.id!) && hit(frames[i].box, el.getBoundingClientRect())) overlaps.push(`${frames[i].id} / ${el.dataset.id}`);
      }
    }
    const backwards: string[] = [];
    for (const el of document.querySelectorAll<SVGElement>('.react-flow__edge')) {
      const [from, to] = (el.dataset.id ?? '').split('->').map((r) => r.slice(0, r.indexOf('.')));
      const f = boxes.get(from);
      const t = boxes.get(to);
      if (f && t && f.right >= t.left) backwards.push(el.dataset.id!);
    }
    return { nodes: b.length, overlaps, backwards };
  });
}
