/**
 * The graph editor, end to end: real Chromium, the production build, the real wasm core
 * in the real worker and on the page. Nothing is mocked; waits poll the page.
 */
import { readFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';
import { addFromPalette, canvas, centre, drag, edge, emptySpot, inspector, node, openEditor, port, shot, syncState } from './editorHelpers';
import { bodyPosition, playFor, simTime, watchErrors } from './helpers';

const standFile = JSON.parse(readFileSync(new URL('../graphs/stand.json', import.meta.url), 'utf8')) as {
  nodes: unknown[];
  edges: unknown[];
};

test('opens the loaded graph with its nodes at their stored positions, typed sockets and live values', async ({ page }) => {
  const errors = watchErrors(page);
  await openEditor(page);
  await expect(page.locator('.react-flow__nodes .react-flow__node')).toHaveCount(standFile.nodes.length);
  await expect(page.locator('.react-flow__edges .react-flow__edge')).toHaveCount(standFile.edges.length);
  await expect(node(page, 'knee_bend')).toContainText('Knee bend (rad)');
  await expect(node(page, 'knees')).toContainText('joint/left_knee/angle/x');
  // stored positions: knee_bend (40, 40) is left of knees (360, 40) at the same height
  const a = (await node(page, 'knee_bend').boundingBox())!;
  const b = (await node(page, 'knees').boundingBox())!;
  expect(b.x).toBeGreaterThan(a.x + 100);
  expect(Math.abs(b.y - a.y)).toBeLessThan(2);
  // typed sockets: scalar and bool outputs have different colours
  const colour = (ref: string) => port(page, ref).evaluate((e) => getComputedStyle(e).backgroundColor);
  expect(await colour('knee_bend.out')).not.toBe(await colour('both_feet.out'));
  await expect(port(page, 'both_feet.out')).toHaveAttribute('data-port-type', 'bool');
  await expect(page.locator('.react-flow__minimap')).toBeVisible();
  // live values from the running core
  await playFor(page, 0.3);
  await expect(node(page, 'knee_bend').locator('.live')).toHaveText('0.08');
  await expect(node(page, 'both_feet').locator('.live')).toHaveText('on');
  await shot(page, 'open');
  expect(errors).toEqual([]);
});

test('add a node with the keyboard, wire it with the mouse, edit it: the character responds', async ({ page }) => {
  const errors = watchErrors(page);
  await openEditor(page);
  await playFor(page, 0.5);
  const y0 = (await bodyPosition(page, 'pelvis')).y;

  await addFromPalette(page, await emptySpot(page), 'constant');
  await expect(node(page, 'constant')).toBeVisible();
  await expect(inspector(page)).toContainText('constant');

  await drag(page, await centre(page, 'constant.out'), await centre(page, 'knees.in'));
  await expect(edge(page, 'constant.out', 'knees.in')).toHaveCount(1);
  // the input takes one wire: the old one was replaced
  await expect(edge(page, 'knee_bend.out', 'knees.in')).toHaveCount(0);

  await node(page, 'constant').click();
  await inspector(page).getByLabel('value').fill('0.4');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
  // the hot swap kept the character and the clock
  expect(await simTime(page)).toBeGreaterThan(0.4);
  await shot(page, 'wired');
  await playFor(page, 1.0);
  await expect(node(page, 'constant').locator('.live')).toHaveText('0.4');
  const y1 = (await bodyPosition(page, 'pelvis')).y;
  test.info().annotations.push({ type: 'pelvis', description: `before ${y0.toFixed(3)} m, knees at 0.4 rad ${y1.toFixed(3)} m` });
  expect(y1).toBeLessThan(y0 - 0.03);
  expect(errors).toEqual([]);
});

test('a wire the core would refuse is refused while dragging, with the reason', async ({ page }) => {
  await openEditor(page);
  await addFromPalette(page, await emptySpot(page), 'invert');
  await expect(node(page, 'invert')).toBeVisible();
  // a required input left open: the core's error shows as a badge on the node
  await expect(node(page, 'invert').getByRole('status')).toHaveText('1');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'invalid');

  const edgesBefore = await page.locator('.react-flow__edges .react-flow__edge').count();
  await drag(page, await centre(page, 'knee_bend.out'), await centre(page, 'invert.in'), async () => {
    // the core's own reason, with its hint
    await expect(page.getByRole('tooltip')).toContainText('type mismatch: scalar "knee_bend.out" cannot feed bool input "in"');
    await shot(page, 'refused');
  });
  await expect(page.getByRole('tooltip')).toHaveCount(0);
  await expect(page.locator('.react-flow__edges .react-flow__edge')).toHaveCount(edgesBefore);
  // the sim kept the last good graph and still runs
  await playFor(page, 0.2);
});

test('delete, undo and redo through the history; Backspace in the canvas does not reset the sim', async ({ page }) => {
  await openEditor(page);
  await playFor(page, 0.3);
  const t = await simTime(page);
  await node(page, 'knee_bend').click();
  await page.keyboard.press('Backspace');
  await expect(node(page, 'knee_bend')).toHaveCount(0);
  await expect(edge(page, 'knee_bend.out', 'knees.in')).toHaveCount(0);
  expect(await simTime(page)).toBeGreaterThanOrEqual(t); // not reset to 0
  await expect(node(page, 'knees').getByRole('status')).toBeVisible(); // its input is now open
  await shot(page, 'badge');

  await page.keyboard.press('Control+z');
  await expect(node(page, 'knee_bend')).toHaveCount(1);
  await expect(edge(page, 'knee_bend.out', 'knees.in')).toHaveCount(1);
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');

  await page.keyboard.press('Control+Shift+z');
  await expect(node(page, 'knee_bend')).toHaveCount(0);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(node(page, 'knee_bend')).toHaveCount(1);

  // copy / paste and duplicate make fresh ids
  await node(page, 'hip_bend').click();
  await page.keyboard.press('Control+c');
  await page.keyboard.press('Control+v');
  await expect(node(page, 'hip_bend_2')).toHaveCount(1);
  await page.keyboard.press('Control+d');
  await expect(node(page, 'hip_bend_3')).toHaveCount(1);
  expect(await simTime(page)).toBeGreaterThanOrEqual(t);
});

test('autosave: a reload keeps the edits', async ({ page }) => {
  await openEditor(page);
  await node(page, 'knee_bend').click();
  await inspector(page).getByLabel('label').fill('Knees <b>bent</b>');
  await expect(node(page, 'knee_bend')).toContainText('Knees <b>bent</b>'); // text, never HTML
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
  await page.reload();
  await openEditor(page);
  await expect(node(page, 'knee_bend')).toContainText('Knees <b>bent</b>');
  await expect(node(page, 'knee_bend').locator('b')).toHaveCount(0);
});

test('share link: round trip in a new browser context; local work is never replaced unasked', async ({ page, browser }) => {
  await openEditor(page);
  await node(page, 'knee_bend').click();
  await inspector(page).getByLabel('value').fill('0.2');
  await inspector(page).getByLabel('label').fill('Shared knees');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
  await page.getByRole('button', { name: 'Share' }).click();
  const url = await page.getByRole('textbox', { name: 'Share link' }).inputValue();
  expect(url).toMatch(/#g=[A-Za-z0-9_-]+\.[0-9a-z]+$/);

  const ctx = await browser.newContext();
  const other = await ctx.newPage();
  await other.goto(url);
  await expect.poll(() => other.evaluate(() => window.__mnet?.state().status)).toBe('ready');
  await expect(node(other, 'knee_bend')).toContainText('Shared knees');
  await expect.poll(() => other.evaluate(() => window.__mnet!.state().graphName)).toBe('shared');
  await node(other, 'knee_bend').click();
  await expect(inspector(other).getByLabel('value')).toHaveValue('0.2');

  // the other designer edits, then opens the first link again: asked, and may keep theirs
  await inspector(other).getByLabel('label').fill('Mine');
  await expect(syncState(other)).toHaveAttribute('data-sync', 'synced');
  const u = new URL(url);
  await other.goto(`${u.origin}/`);
  await other.goto(url);
  const ask = other.getByRole('alertdialog', { name: 'Open shared graph' });
  await expect(ask).toBeVisible();
  await expect(node(other, 'knee_bend')).toContainText('Mine');
  await ask.getByRole('button', { name: 'Keep mine' }).click();
  await expect(node(other, 'knee_bend')).toContainText('Mine');
  await ctx.close();
});

test('a damaged share link says so and keeps the current graph', async ({ page }) => {
  await openEditor(page);
  await node(page, 'knee_bend').click();
  await inspector(page).getByLabel('label').fill('Keep me');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
  await page.getByRole('button', { name: 'Share' }).click();
  const url = await page.getByRole('textbox', { name: 'Share link' }).inputValue();
  const cut = url.slice(0, url.indexOf('#g=') + 40) + url.slice(url.lastIndexOf('.'));
  const damaged = page.getByRole('alert').filter({ hasText: 'This share link could not be opened' });
  // pasted into the open tab (a hash change) ...
  await page.goto(cut);
  await expect(damaged).toBeVisible();
  await expect(node(page, 'knee_bend')).toContainText('Keep me');
  await shot(page, 'damaged-link');
  // ... and opened fresh
  await page.goto('about:blank');
  await page.goto(cut);
  await expect(damaged).toBeVisible();
  await expect(damaged).toContainText(/damaged|cut off/);
  await expect(node(page, 'knee_bend')).toContainText('Keep me');
  await page.goto(url.slice(0, url.indexOf('#')) + '#g=not*base64.x');
  await expect(damaged).toContainText('characters a share link never has');
});

test('a wire dropped on empty canvas opens the palette filtered to compatible nodes and connects the pick', async ({ page }) => {
  await openEditor(page);
  const spot = await emptySpot(page);
  await drag(page, await centre(page, 'knee_bend.out'), spot);
  const palette = page.getByRole('dialog', { name: 'Add node' });
  await expect(palette).toBeVisible();
  await expect(page.getByRole('textbox', { name: 'Search nodes' })).toHaveAttribute('placeholder', /scalar/);
  // a scalar output: nodes with a scalar input are offered; sources (no inputs), bool-only
  // and vec3-only inputs are not
  const options = palette.getByRole('option');
  await expect(options.filter({ hasText: 'gain' })).toHaveCount(1);
  await expect(options.filter({ hasText: 'compose' })).toHaveCount(1);
  await expect(options.filter({ hasText: /^constant/ })).toHaveCount(0);
  await expect(options.filter({ hasText: 'invert' })).toHaveCount(0);
  await expect(options.filter({ hasText: 'split' })).toHaveCount(0);
  await shot(page, 'palette-filtered');
  await page.keyboard.type('gain');
  await page.keyboard.press('Enter');
  await expect(node(page, 'gain')).toBeVisible();
  await expect(edge(page, 'knee_bend.out', 'gain.in')).toHaveCount(1);
  // the output keeps its own wire (an output feeds any number of inputs)
  await expect(edge(page, 'knee_bend.out', 'knees.in')).toHaveCount(1);

  // double-click on the canvas opens the same palette, unfiltered; Escape closes it
  const c = (await canvas(page).boundingBox())!;
  await page.mouse.dblclick(spot.x, c.y + c.height - 30);
  await expect(palette).toBeVisible();
  await expect(palette.getByRole('option').filter({ hasText: /^constant/ }).first()).toBeVisible();
  await page.keyboard.press('Escape');
  await expect(palette).toHaveCount(0);
});

test('box select and delete; F fits the whole graph', async ({ page }) => {
  await openEditor(page);
  const a = (await node(page, 'knee_bend').boundingBox())!;
  const b = (await node(page, 'hip_bend').boundingBox())!;
  // drag a box on empty canvas around the first two constants
  await drag(page, { x: a.x - 12, y: a.y - 12 }, { x: b.x + b.width / 2, y: b.y + b.height / 2 });
  await expect(page.locator('.react-flow__node.selected')).toHaveCount(2);
  await page.keyboard.press('Delete');
  await expect(node(page, 'knee_bend')).toHaveCount(0);
  await expect(node(page, 'hip_bend')).toHaveCount(0);
  await expect(node(page, 'knees').getByRole('status')).toBeVisible();
  await expect(syncState(page)).toHaveAttribute('data-sync', 'invalid');

  const transform = () => page.locator('.react-flow__viewport').evaluate((e) => getComputedStyle(e).transform);
  const before = await transform();
  await page.keyboard.press('f');
  await expect.poll(transform).not.toBe(before);
  // everything fits: the last node is inside the canvas
  const c = (await canvas(page).boundingBox())!;
  const bottom = async () => {
    const last = (await node(page, 'torso_kd_out').boundingBox())!;
    return last.y + last.height;
  };
  await expect.poll(bottom).toBeLessThanOrEqual(c.y + c.height + 1); // after the short animation
});

test('the inspector edits trajectory points, choices and channels from the catalog', async ({ page }) => {
  await openEditor(page);
  await addFromPalette(page, await emptySpot(page), 'step');
  await expect(node(page, 'step')).toBeVisible();
  const insp = inspector(page);
  await expect(insp.getByRole('table', { name: 'points' })).toBeVisible();
  await expect(insp.getByLabel('mode')).toHaveValue('loop');
  await insp.getByLabel('mode').selectOption('hold');
  await insp.getByRole('button', { name: '+ point' }).click();
  await expect(insp.getByRole('table', { name: 'points' }).locator('tbody tr')).toHaveCount(3);
  await shot(page, 'inspector-step');

  await node(page, 'support').click();
  await expect(insp.getByLabel('Channel 1', { exact: true })).toHaveValue('double_support');
  await insp.getByLabel('Add channel').selectOption('stance');
  await expect(node(page, 'support')).toContainText('stance');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
  await insp.getByLabel('Negate channel 2').click();
  await expect(node(page, 'support')).toContainText('-stance');
  await shot(page, 'inspector-channels');
});
