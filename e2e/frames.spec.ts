/**
 * Frames, notes, collapse and reroutes in the real editor (production build, real core in
 * the real worker): made with the mouse and keys, undone, kept by the autosave and by a
 * share link opened in a fresh browser; and the shipped walk organised in frames, laid out
 * so that frames overlap neither each other nor a node outside them (screenshots in
 * test-results/ for a person to look at).
 */
import { readFileSync } from 'node:fs';
import { expect, test, type Locator, type Page } from '@playwright/test';
import { canvas, drag, edge, inspector, node, openEditor, syncState } from './editorHelpers';
import { watchErrors } from './helpers';

const frame = (page: Page, id: string) => page.locator(`.react-flow__node[data-id="frame:${id}"]`);
const note = (page: Page, id: string) => page.locator(`.react-flow__node[data-id="note:${id}"]`);
const reroutes = (page: Page) => page.locator('button.reroute');
const box = async (sel: Locator) => (await sel.boundingBox())!;
const inside = (outer: { x: number; y: number; width: number; height: number }, inner: { x: number; y: number; width: number; height: number }) =>
  inner.x >= outer.x && inner.y >= outer.y && inner.x + inner.width <= outer.x + outer.width && inner.y + inner.height <= outer.y + outer.height;

/** The middle of a wire's drawn path, in page pixels. */
async function wireMiddle(page: Page, from: string, to: string) {
  return edge(page, from, to)
    .locator('path.react-flow__edge-path')
    .evaluate((p: SVGPathElement) => {
      const m = p.getPointAtLength(p.getTotalLength() / 2);
      const pt = p.ownerSVGElement!.createSVGPoint();
      pt.x = m.x;
      pt.y = m.y;
      const s = pt.matrixTransform(p.getScreenCTM()!);
      return { x: s.x, y: s.y };
    });
}

/** What a page shows of the frame, note and reroute made in the first test. */
async function expectKept(page: Page) {
  await expect(frame(page, 'frame')).toContainText('Knees and hips');
  await expect(frame(page, 'frame').locator('.gframe')).toHaveAttribute('data-collapsed', 'true');
  await expect(node(page, 'knee_bend')).toHaveCount(0); // hidden in the collapsed frame
  await expect(note(page, 'note').getByRole('textbox')).toHaveValue('Bend the knees a little');
  await expect(reroutes(page)).toHaveCount(1);
  await expect(node(page, 'ankles').locator('.gnode')).toHaveAttribute('data-collapsed', 'true');
  const f = await box(frame(page, 'frame'));
  expect(f.height).toBeLessThan(40); // the title row alone
}

test('frame a selection, move it, collapse it; a note and a reroute; undo; autosave and share link keep them', async ({ page, browser }) => {
  const errors = watchErrors(page);
  // a tall editor, so the whole stand graph fits at a zoom its buttons can be clicked at
  await page.setViewportSize({ width: 1280, height: 1300 });
  await page.addInitScript(() => localStorage.setItem('mnet.editor.height', '860'));
  await openEditor(page);
  // select two nodes and frame them (Ctrl+J)
  await node(page, 'knee_bend').click();
  await node(page, 'knees').click({ modifiers: ['Control'] });
  await canvas(page).press('Control+j');
  await expect(frame(page, 'frame')).toBeVisible();
  await canvas(page).press('f');
  await expect(frame(page, 'frame').locator('.frame-head')).toBeInViewport({ ratio: 1 });
  await page.waitForTimeout(400); // the fit's animation
  let f = await box(frame(page, 'frame'));
  expect(inside(f, await box(node(page, 'knee_bend')))).toBe(true);
  expect(inside(f, await box(node(page, 'knees')))).toBe(true);
  expect(inside(f, await box(node(page, 'hips')))).toBe(false);

  // rename and recolour in the inspector
  await inspector(page).getByLabel('frame title').fill('Knees and hips');
  await inspector(page).getByRole('radio', { name: 'colour #8a4a4a' }).click();
  await expect(frame(page, 'frame')).toContainText('Knees and hips');

  // drag the frame by its title: its nodes move with it, the others stay
  const k0 = await box(node(page, 'knee_bend'));
  const h0 = await box(node(page, 'hips'));
  const head = await box(frame(page, 'frame').locator('.frame-head'));
  await drag(page, { x: head.x + 60, y: head.y + head.height / 2 }, { x: head.x + 60 + 150, y: head.y + head.height / 2 - 20 });
  const k1 = await box(node(page, 'knee_bend'));
  const kn1 = await box(node(page, 'knees'));
  expect(k1.x - k0.x).toBeGreaterThan(100);
  expect(await box(node(page, 'hips'))).toEqual(h0);
  f = await box(frame(page, 'frame'));
  expect(inside(f, k1) && inside(f, kn1)).toBe(true);
  // one undo step puts the frame and its nodes back
  await canvas(page).press('Control+z');
  await expect.poll(async () => (await box(node(page, 'knee_bend'))).x).toBeCloseTo(k0.x, 0);
  await canvas(page).press('Control+Shift+z');
  await expect.poll(async () => (await box(node(page, 'knee_bend'))).x).toBeCloseTo(k1.x, 0);

  // drag a node into the frame: it joins, and the frame grows to hold it
  const hips = await box(node(page, 'hips').locator('.gnode-head'));
  const inFrame = await box(frame(page, 'frame'));
  await drag(page, { x: hips.x + 40, y: hips.y + hips.height / 2 }, { x: inFrame.x + inFrame.width - 60, y: inFrame.y + inFrame.height - 10 });
  await expect(frame(page, 'frame').locator('.gframe')).toHaveAttribute('data-members', 'knee_bend knees hips');
  expect(inside(await box(frame(page, 'frame')), await box(node(page, 'hips')))).toBe(true);
  // ... and out again: it leaves
  const hips2 = await box(node(page, 'hips').locator('.gnode-head'));
  await drag(page, { x: hips2.x + 40, y: hips2.y + hips2.height / 2 }, { x: h0.x + 40, y: h0.y + 10 });
  await expect(frame(page, 'frame').locator('.gframe')).toHaveAttribute('data-members', 'knee_bend knees');

  // a selection box inside the frame takes the nodes, not the frame
  const kb = await box(node(page, 'knee_bend'));
  await drag(page, { x: kb.x - 6, y: kb.y - 6 }, { x: kb.x + kb.width + 6, y: kb.y + kb.height + 6 });
  await expect(node(page, 'knee_bend')).toHaveClass(/selected/);
  await expect(frame(page, 'frame')).not.toHaveClass(/selected/);

  // collapse a node with its header button: its wire still ends at it
  await node(page, 'ankles').getByRole('button', { name: 'Collapse node' }).click();
  await expect(node(page, 'ankles').locator('.gnode')).toHaveAttribute('data-collapsed', 'true');
  await expect(edge(page, 'ankle_bend.out', 'ankles.in')).toBeVisible();
  expect((await box(node(page, 'ankles'))).height).toBeLessThan(35);

  // a note, typed into
  await page.getByRole('button', { name: 'Add note' }).click();
  await expect(note(page, 'note')).toBeVisible();
  await note(page, 'note').getByRole('textbox').fill('Bend the knees a little');

  // a reroute point: double-click a wire, then drag the dot; Delete removes it, undo brings it back
  const mid = await wireMiddle(page, 'torso_kd.out', 'torso_kd_out.in');
  await page.mouse.dblclick(mid.x, mid.y);
  await expect(reroutes(page)).toHaveCount(1);
  const dot = await box(reroutes(page).first());
  await drag(page, { x: dot.x + dot.width / 2, y: dot.y + dot.height / 2 }, { x: dot.x + dot.width / 2, y: dot.y + 80 });
  await expect.poll(async () => (await box(reroutes(page).first())).y).toBeGreaterThan(dot.y + 60);
  await reroutes(page).first().focus();
  await page.keyboard.press('Delete');
  await expect(reroutes(page)).toHaveCount(0);
  await canvas(page).press('Control+z');
  await expect(reroutes(page)).toHaveCount(1);
  // Alt+click adds one too (undone again)
  await page.keyboard.down('Alt');
  const mid2 = await wireMiddle(page, 'com_kd.out', 'com_kd_out.in');
  await page.mouse.click(mid2.x, mid2.y);
  await page.keyboard.up('Alt');
  await expect(reroutes(page)).toHaveCount(2);
  await canvas(page).press('Control+z');
  await expect(reroutes(page)).toHaveCount(1);

  // collapse the frame (H with it selected): its nodes hide, the wire out of it ends at its header
  await frame(page, 'frame').locator('.frame-title').click();
  await canvas(page).press('h');
  await expect(node(page, 'knee_bend')).toHaveCount(0);
  await expect(frame(page, 'frame').locator('.gframe')).toHaveAttribute('data-collapsed', 'true');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
  await page.screenshot({ path: 'test-results/frames-stand.png' });

  // the autosave keeps all of it
  await page.reload();
  await expect.poll(() => page.evaluate(() => window.__mnet?.state().status)).toBe('ready');
  await expectKept(page);

  // so does a share link, opened in a fresh browser
  await page.getByRole('button', { name: 'Share' }).click();
  const url = await page.getByRole('textbox', { name: 'Share link' }).inputValue();
  const ctx = await browser.newContext();
  const other = await ctx.newPage();
  await other.goto(url);
  await expect.poll(() => other.evaluate(() => window.__mnet?.state().status)).toBe('ready');
  await expectKept(other);
  // expanding it there shows the nodes in it again
  await frame(other, 'frame').getByRole('button', { name: 'Expand frame' }).click();
  await expect(node(other, 'knee_bend')).toBeVisible();
  await ctx.close();

  // deleting the frame keeps its nodes
  await frame(page, 'frame').locator('.frame-title').click();
  await canvas(page).press('h');
  await expect(node(page, 'knee_bend')).toBeVisible();
  await canvas(page).press('Delete');
  await expect(frame(page, 'frame')).toHaveCount(0);
  await expect(node(page, 'knee_bend')).toBeVisible();
  await expect(node(page, 'knees')).toBeVisible();
  expect(errors).toEqual([]);
});

const walk = JSON.parse(readFileSync('graphs/walk.json', 'utf8')) as { nodes: { id: string }[]; editor: { frames: { id: string; label: string; nodes: string[] }[] } };

/** Frames overlapping each other or a node not theirs, and members outside their frame (page pixels). */
function frameProblems(page: Page) {
  return page.evaluate(() => {
    const hit = (p: DOMRect, q: DOMRect) => p.left < q.right && q.left < p.right && p.top < q.bottom && q.top < p.bottom;
    const within = (o: DOMRect, i: DOMRect) => i.left >= o.left && i.top >= o.top && i.right <= o.right && i.bottom <= o.bottom;
    const nodes = new Map([...document.querySelectorAll<HTMLElement>('.react-flow__node-mnet')].map((el) => [el.dataset.id!, el.getBoundingClientRect()]));
    const frames = [...document.querySelectorAll<HTMLElement>('.react-flow__node-frame')].map((el) => ({
      id: el.dataset.id!,
      box: el.getBoundingClientRect(),
      members: (el.querySelector<HTMLElement>('[data-members]')?.dataset.members ?? '').split(' '),
    }));
    const problems: string[] = [];
    for (const [i, f] of frames.entries()) {
      for (const g of frames.slice(i + 1)) if (hit(f.box, g.box)) problems.push(`${f.id} overlaps ${g.id}`);
      for (const [id, b] of nodes) {
        if (f.members.includes(id)) {
          if (!within(f.box, b)) problems.push(`${id} sticks out of ${f.id}`);
        } else if (hit(f.box, b)) problems.push(`${f.id} covers ${id}`);
      }
    }
    return { frames: frames.length, problems };
  });
}

test('the walk in frames by job: no frame overlaps another or a node not its own, also after Arrange and collapsed', async ({ page }) => {
  test.setTimeout(180_000);
  const errors = watchErrors(page);
  // a big window and editor: the whole walk on one screenshot
  await page.setViewportSize({ width: 2400, height: 1900 });
  await page.addInitScript(() => localStorage.setItem('mnet.editor.height', '1450'));
  await openEditor(page);
  await page.getByRole('button', { name: 'Examples' }).click();
  await page.getByRole('dialog', { name: 'Examples' }).locator('.gallery-item').filter({ has: page.getByText('walk.json', { exact: true }) }).click();
  await expect.poll(() => page.evaluate(() => window.__mnet!.state().graphName)).toBe('walk');
  await expect.poll(() => page.locator('.react-flow__node-mnet').count()).toBe(walk.nodes.length);
  for (const f of walk.editor.frames) await expect(frame(page, f.id)).toContainText(f.label);
  await canvas(page).focus();
  await canvas(page).press('f');
  await page.waitForTimeout(800);
  expect(await frameProblems(page)).toEqual({ frames: walk.editor.frames.length, problems: [] });
  await canvas(page).screenshot({ path: 'test-results/frames-walk.png' });

  // Arrange in the editor keeps the frames apart too
  await canvas(page).press('Shift+L');
  await page.waitForTimeout(1500);
  await expect.poll(async () => (await frameProblems(page)).problems).toEqual([]);

  // every frame collapsed: the wires between frames end at their title rows
  await canvas(page).press('Control+a');
  await canvas(page).press('h');
  await expect(node(page, 'stance_state')).toHaveCount(0);
  await expect(page.locator('.gframe[data-collapsed="true"]')).toHaveCount(walk.editor.frames.length);
  await expect(edge(page, 'stance_state.out', 'left_foot_y.step')).toBeVisible();
  await canvas(page).press('f');
  await page.waitForTimeout(800);
  await canvas(page).screenshot({ path: 'test-results/frames-walk-collapsed.png' });
  await canvas(page).press('Control+z');
  await expect(node(page, 'stance_state')).toBeVisible();
  expect(errors).toEqual([]);
});
