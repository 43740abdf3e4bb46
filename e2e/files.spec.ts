/**
 * Graph files, end to end: Save downloads the document, Open… and a file dropped on the
 * page open one (bad files say why and keep what was open; unknown node types open as
 * placeholders), and the example gallery starts an example fresh, running.
 */
import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { inspector, node, openEditor, shot, syncState } from './editorHelpers';
import { playFor, simTime } from './helpers';

const stand = readFileSync(new URL('../graphs/stand.json', import.meta.url), 'utf8');
const notice = (page: Page) => page.locator('.editor-notice');

function edited(mutate: (g: { name?: string; nodes: { id: string; type: string; params?: Record<string, unknown>; label?: string }[] }) => void): string {
  const g = JSON.parse(stand);
  mutate(g);
  return JSON.stringify(g);
}

async function openFile(page: Page, name: string, text: string): Promise<void> {
  await page.getByLabel('Graph file to open').setInputFiles({ name, mimeType: 'application/json', buffer: Buffer.from(text) });
}

test('Save downloads the graph; Open… opens a file and runs it fresh', async ({ page }) => {
  await openEditor(page);
  await node(page, 'knee_bend').click();
  await inspector(page).getByLabel('label').fill('Saved knees');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
  const [dl] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Save', exact: true }).click()]);
  expect(dl.suggestedFilename()).toBe('Stand.json');
  const saved = JSON.parse(readFileSync((await dl.path())!, 'utf8'));
  expect(saved.nodes.find((n: { id: string }) => n.id === 'knee_bend').label).toBe('Saved knees');

  await playFor(page, 1.0);
  const text = edited((g) => {
    g.name = 'Imported';
    g.nodes.find((n) => n.id === 'knee_bend')!.label = 'From a file';
  });
  await openFile(page, 'imported.json', text);
  await expect(node(page, 'knee_bend')).toContainText('From a file');
  await expect(notice(page)).toContainText('Opened imported.json.');
  // a fresh simulation of the file, running
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
  await expect.poll(() => page.evaluate(() => window.__mnet!.state().graphName)).toBe('imported');
  expect(await simTime(page)).toBeLessThan(1.0);
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
});

test('bad files say why and keep the open graph; an unknown node type opens as a placeholder', async ({ page }) => {
  await openEditor(page);
  await node(page, 'knee_bend').click();
  await inspector(page).getByLabel('label').fill('Mine');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');

  await openFile(page, 'notes.json', '{"shopping": ["milk"]');
  await expect(notice(page)).toHaveAttribute('data-notice', 'error');
  await expect(notice(page)).toContainText('Could not open notes.json: not valid JSON');
  await expect(node(page, 'knee_bend')).toContainText('Mine');

  await openFile(page, 'list.json', '[1, 2]');
  await expect(notice(page)).toContainText('not a graph file');
  await openFile(page, 'future.json', '{"format": "mnet-graph/7", "nodes": []}');
  await expect(notice(page)).toContainText('unsupported graph format "mnet-graph/7"; this build reads mnet-graph/0, mnet-graph/1, mnet-graph/2');
  await expect(node(page, 'knee_bend')).toContainText('Mine');

  await playFor(page, 0.3);
  const t = await simTime(page);
  const mystery = edited((g) => g.nodes.push({ id: 'mystery', type: 'flux_capacitor' }));
  await openFile(page, 'mystery.json', mystery);
  await expect(node(page, 'mystery')).toContainText('unknown type');
  await expect(node(page, 'knee_bend')).toBeVisible(); // the rest opened
  await expect(notice(page)).toContainText('node "mystery" (flux_capacitor) of a type this build does not know shows as a placeholder');
  await expect(syncState(page)).toHaveAttribute('data-sync', 'invalid');
  await shot(page, 'placeholder');
  // the simulation kept the previous graph and its clock
  expect(await simTime(page)).toBeGreaterThanOrEqual(t);
  await page.keyboard.press('Control+z');
});

test('a file over 16 MiB is refused from its size; a file within it is checked in a worker, off the page', async ({ page }) => {
  await openEditor(page);
  const workers: string[] = [];
  page.on('worker', (w) => workers.push(w.url()));
  // a valid graph padded past the core's 16 MiB graph file limit with a long description
  const big = edited((g) => Object.assign(g, { description: 'x'.repeat(17 << 20) }));
  await openFile(page, 'huge.json', big);
  await expect(notice(page)).toContainText('Could not open huge.json: it is 17.0 MiB, over the 16 MiB a graph file may have. Your graph is kept.');
  await expect(node(page, 'knee_bend')).toBeVisible();
  expect(workers.filter((u) => /shareCheck/.test(u))).toEqual([]); // refused before any reading
  await openFile(page, 'small.json', edited((g) => (g.nodes.find((n) => n.id === 'knee_bend')!.label = 'Checked')));
  await expect(node(page, 'knee_bend')).toContainText('Checked');
  expect(workers.filter((u) => /shareCheck/.test(u))).toHaveLength(1);
});

test('a graph file dropped onto the page opens', async ({ page }) => {
  await openEditor(page);
  const text = edited((g) => {
    g.nodes.find((n) => n.id === 'knee_bend')!.label = 'Dropped in';
  });
  const dt = await page.evaluateHandle((t) => {
    const d = new DataTransfer();
    d.items.add(new File([t], 'dropped.json', { type: 'application/json' }));
    return d;
  }, text);
  await page.dispatchEvent('.viewport-stage', 'dragenter', { dataTransfer: dt });
  await expect(page.getByText('Drop a graph file to open it')).toBeVisible();
  await page.dispatchEvent('.viewport-stage', 'drop', { dataTransfer: dt });
  await expect(node(page, 'knee_bend')).toContainText('Dropped in');
  await expect(page.getByText('Drop a graph file to open it')).toHaveCount(0);
  await expect(notice(page)).toContainText('Opened dropped.json.');
});

test('the example gallery opens an example fresh and runs it', async ({ page }) => {
  await openEditor(page);
  await node(page, 'knee_bend').click();
  await inspector(page).getByLabel('label').fill('Changed');
  await playFor(page, 1.0);
  await page.getByRole('button', { name: 'Examples' }).click();
  const gallery = page.getByRole('dialog', { name: 'Examples' });
  await expect(gallery).toContainText('Quiet standing and push recovery');
  await shot(page, 'gallery');
  await gallery.getByRole('button', { name: /^Stand stand\.json/ }).click();
  await expect(node(page, 'knee_bend')).toContainText('Knee bend (rad)');
  await expect(page.getByRole('button', { name: 'Pause' })).toBeVisible();
  expect(await simTime(page)).toBeLessThan(1.0);
  await expect.poll(() => simTime(page)).toBeGreaterThan(0.2);
  // undo brings back the edited graph
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect(node(page, 'knee_bend')).toContainText('Changed');
});
