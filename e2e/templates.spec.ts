/**
 * Templates, end to end: Ctrl+G groups the selection into a template instance (the core
 * expands it back, the graph keeps running the same), and the palette instantiates it.
 */
import { expect, test } from '@playwright/test';
import { addFromPalette, edge, emptySpot, node, openEditor, shot, syncState } from './editorHelpers';
import { playFor, simTime } from './helpers';

test('Ctrl+G groups nodes into a template instance; the palette adds another instance', async ({ page }) => {
  await openEditor(page);
  await node(page, 'knee_bend').click();
  await node(page, 'hip_bend').click({ modifiers: ['Control'] });
  await expect(page.locator('.react-flow__node.selected')).toHaveCount(2);
  await page.keyboard.press('Control+g');
  await expect(node(page, 'knee_bend')).toHaveCount(0);
  const group = node(page, 'group');
  await expect(group).toBeVisible();
  await expect(group.locator('.gnode-title')).toHaveText('group');
  await expect(group.locator('.gnode-type')).toHaveText('template');
  await expect(edge(page, 'group.knee_bend_out', 'knees.in')).toHaveCount(1);
  await expect(edge(page, 'group.hip_bend_out', 'hips.in')).toHaveCount(1);
  await expect(syncState(page)).toHaveAttribute('data-sync', 'synced');
  // the instance's outputs carry the inner nodes' live values
  await playFor(page, 0.3);
  await expect(group.locator('.live').first()).toHaveText('0.08');
  await shot(page, 'template');

  // the palette offers the file's template; a second instance is another group node
  await addFromPalette(page, await emptySpot(page), 'group');
  await expect(node(page, 'group_2')).toBeVisible();
  await expect(node(page, 'group_2')).toContainText('knee_bend_out');
  // one undo step each way
  const t = await simTime(page);
  await page.keyboard.press('Control+z');
  await expect(node(page, 'group_2')).toHaveCount(0);
  await page.keyboard.press('Control+z');
  await expect(node(page, 'knee_bend')).toBeVisible();
  await expect(node(page, 'group')).toHaveCount(0);
  expect(await simTime(page)).toBeGreaterThanOrEqual(t);
});
