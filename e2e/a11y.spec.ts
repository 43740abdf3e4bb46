/**
 * axe-core (the real engine, in the real page) on the main views: the editor with the walk
 * open, the sampler panel with an archive, the history panel. No serious or critical
 * violation is allowed; every violation found is printed with its impact and attached to
 * the report, so the moderate ones are seen too.
 */
import AxeBuilder from '@axe-core/playwright';
import { expect, test, type Page, type TestInfo } from '@playwright/test';
import { inspector, node } from './editorHelpers';
import { openApp } from './helpers';

async function audit(page: Page, info: TestInfo, view: string) {
  const result = await new AxeBuilder({ page })
    // WebGL pixels are not text; the rule cannot read them either way
    .exclude('.viewport canvas')
    .analyze();
  const found = result.violations.map((v) => ({ id: v.id, impact: v.impact, nodes: v.nodes.length, targets: v.nodes.slice(0, 5).map((n) => n.target.join(' ')) }));
  console.log(`axe ${view}: ${found.length} violation(s)${found.map((f) => `\n  ${f.impact} ${f.id} x${f.nodes}: ${f.targets.join(' | ')}`).join('')}`);
  await info.attach(`axe-${view}.json`, { body: JSON.stringify(found, null, 2), contentType: 'application/json' });
  return found;
}

const severe = (found: { impact?: string | null }[]) => found.filter((f) => f.impact === 'serious' || f.impact === 'critical');

test.setTimeout(180_000);

test('the editor with the walk open has no serious or critical axe violation', async ({ page }, info) => {
  await openApp(page);
  await page.getByLabel('Graph', { exact: true }).selectOption('walk');
  await expect.poll(() => page.evaluate(() => window.__mnet!.state().graphName)).toBe('walk');
  await expect(page.locator('.react-flow__node').first()).toBeVisible();
  await expect(page.getByRole('status', { name: 'Graph status' })).toHaveAttribute('data-sync', 'synced');
  const found = await audit(page, info, 'editor-walk');
  expect(severe(found)).toEqual([]);
});

test('the "New character from" dialog with its mapping has no serious or critical axe violation', async ({ page }, info) => {
  await openApp(page);
  await expect(page.locator('.react-flow__node').first()).toBeVisible();
  await page.getByLabel('Graph file to open').setInputFiles('public/mocap/cmu-131_01-start-walk-stop.bvh');
  const dialog = page.getByRole('dialog', { name: 'New character from cmu-131_01-start-walk-stop.bvh' });
  await expect(dialog.getByRole('combobox', { name: 'left foot joint' })).toHaveValue('LeftAnkle');
  const found = await audit(page, info, 'character-from');
  expect(severe(found)).toEqual([]);
});

test('the world editor with a box selected and a core error has no serious or critical axe violation', async ({ page }, info) => {
  await openApp(page);
  await expect(page.getByRole('status', { name: 'Graph status' })).toHaveAttribute('data-sync', 'synced');
  await page.getByRole('button', { name: 'Edit', exact: true }).click();
  const panel = page.getByRole('complementary', { name: 'World editor' });
  await panel.getByRole('button', { name: 'Add box' }).click();
  await panel.getByLabel('size x', { exact: true }).fill('-1');
  await expect(panel.getByRole('alert')).toContainText('world.boxes[0].size[0]');
  const found = await audit(page, info, 'world-editor');
  expect(severe(found)).toEqual([]);
});

test('the character editor with a core error has no serious or critical axe violation', async ({ page }, info) => {
  await openApp(page);
  await expect(page.getByRole('status', { name: 'Graph status' })).toHaveAttribute('data-sync', 'synced');
  await page.getByRole('combobox', { name: 'Character', exact: true }).selectOption('child');
  await page.getByRole('button', { name: 'Edit character' }).click();
  const panel = page.getByRole('complementary', { name: 'Character editor' });
  await panel.getByLabel('mass of head', { exact: true }).fill('-1');
  await expect(panel.getByRole('alert')).toContainText('character: body "head"');
  const found = await audit(page, info, 'character-editor');
  expect(severe(found)).toEqual([]);
});

test('the sampler panel with an archive has no serious or critical axe violation', async ({ page }, info) => {
  await openApp(page);
  await page.getByLabel('Graph', { exact: true }).selectOption('crouch');
  await expect.poll(() => page.evaluate(() => window.__mnet!.state().graphName)).toBe('crouch');
  const panel = page.getByRole('region', { name: 'Sampler' });
  await panel.getByRole('button', { name: 'Shipped archive' }).click();
  await expect(panel.getByRole('slider', { name: 'Objective height' })).toBeVisible();
  await panel.scrollIntoViewIfNeeded();
  const found = await audit(page, info, 'sampler');
  expect(severe(found)).toEqual([]);
});

test('the history panel and the diff view have no serious or critical axe violation', async ({ page }, info) => {
  await openApp(page);
  const history = page.getByRole('region', { name: 'History' });
  await expect(history.locator('li.version')).toHaveCount(1);
  await node(page, 'knee_bend').click();
  await inspector(page).getByLabel('value').fill('0.3');
  await expect(history.locator('li.version')).toHaveCount(2);
  await history.locator('li.version').first().getByRole('button', { name: /^Name the version/ }).click();
  await history.getByRole('textbox', { name: /Name of the version/ }).fill('bent knees');
  await page.keyboard.press('Enter');
  await expect(history.locator('li.version[data-label="bent knees"]')).toHaveCount(1);
  await history.scrollIntoViewIfNeeded();
  const panel = await audit(page, info, 'history');
  for (const box of await history.getByRole('checkbox', { name: /^Compare/ }).all()) await box.check();
  await history.getByRole('button', { name: /^Show diff/ }).click();
  await expect(page.getByRole('region', { name: 'Diff view' })).toBeVisible();
  const diff = await audit(page, info, 'diff');
  expect(severe([...panel, ...diff])).toEqual([]);
});

test.describe('on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });
  test('the viewer layout and its tabs have no serious or critical axe violation', async ({ page }, info) => {
    await openApp(page);
    const view = await audit(page, info, 'phone-view');
    await page.getByRole('tab', { name: 'Graph' }).tap();
    await expect(page.locator('.react-flow__node').first()).toBeVisible();
    const graph = await audit(page, info, 'phone-graph');
    expect(severe([...view, ...graph])).toEqual([]);
  });
});
