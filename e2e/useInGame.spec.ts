// The editor's "Use in your game" dialog: the install line, the snippet with the current
// document embedded (as the store serializes it), and both downloads.
import { expect, test } from '@playwright/test';
import { openApp, watchErrors } from './helpers';

test('Use in your game shows the install line and the document in the snippet, and downloads both', async ({ page }) => {
  const errors = watchErrors(page);
  await openApp(page);
  await page.getByRole('button', { name: 'Use in your game' }).click();
  const dialog = page.getByRole('dialog', { name: 'Use in your game' });
  await expect(dialog.getByRole('textbox', { name: 'Install command' })).toHaveValue('npm install @motion-networks/runtime three');
  const snippet = await dialog.getByRole('textbox', { name: 'Code snippet' }).inputValue();
  const start = snippet.indexOf('export const graph = ') + 'export const graph = '.length;
  const doc = JSON.parse(snippet.slice(start, snippet.indexOf(';\n\n/**', start)));
  expect(doc.format).toBe('mnet-graph/2');
  expect(doc.nodes.length).toBeGreaterThan(0);

  const [js] = await Promise.all([page.waitForEvent('download'), dialog.getByRole('button', { name: 'Download snippet' }).click()]);
  expect(js.suggestedFilename()).toMatch(/\.game\.js$/);
  const [json] = await Promise.all([page.waitForEvent('download'), dialog.getByRole('button', { name: 'Download document' }).click()]);
  expect(json.suggestedFilename()).toMatch(/\.json$/);
  await dialog.getByRole('button', { name: 'Close' }).click();
  await expect(dialog).toHaveCount(0);
  expect(errors).toEqual([]);
});
