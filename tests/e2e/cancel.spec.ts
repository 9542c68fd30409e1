import { expect, test } from '@playwright/test';
import { appState, linkNamingFile, openApp, positions, slowWorkerProgress } from './support/page';

// Cancelling leaves no half state: what was shown stays, and the next action works.
test('Cancel stops a binding in flight; the shown scene stays and the next load works', async ({ page }) => {
  await openApp(page);
  const cage = await positions(page, 'cage');
  const mesh = await positions(page, 'mesh');
  await slowWorkerProgress(page);
  await expect(page.locator('#cancel')).toBeHidden();
  await page.locator('.lil-controller', { hasText: 'Sample' }).locator('select').selectOption({ label: 'Man (17,495 vertices)' });
  await expect(page.locator('#status')).toContainText('Binding 17,495 vertices');
  await page.locator('#cancel').click();
  await expect(page.locator('#status')).toContainText('cancelled');
  await expect(page.locator('#cancel')).toBeHidden();
  const state = await appState(page);
  expect(state.busy).toBe(false);
  expect(state.error).toBeNull();
  expect(state.mesh?.name).toBe('spot.obj');
  expect(await positions(page, 'cage')).toEqual(cage);
  expect(await positions(page, 'mesh')).toEqual(mesh);

  // The stopped workers were replaced by fresh ones: the same load now completes.
  await page.locator('.lil-controller', { hasText: 'Sample' }).locator('select').selectOption({ label: 'Man (17,495 vertices)' });
  await page.waitForFunction(() => window.cageApp.state().mesh?.name === 'man.obj');
  await page.evaluate(() => window.cageApp.ready());
  expect((await appState(page)).cage?.vertexCount).toBe(162);
});

test('Esc stops waiting for the file a link asks for', async ({ page }) => {
  await openApp(page);
  const link = (await page.evaluate(() => window.cageApp.shareLink())).split('#')[1];
  // A link naming a local file: the page asks for it and waits.
  const fileLink = await linkNamingFile('mine.obj', 'a'.repeat(64), new Float64Array(await positions(page, 'cage')));
  expect(link).not.toBe(fileLink);
  await page.evaluate((f) => (location.hash = f), fileLink);
  await expect(page.locator('#status')).toContainText('Waiting for mine.obj');
  await expect(page.locator('#cancel')).toBeVisible();
  await page.keyboard.press('Escape');
  await expect(page.locator('#status')).toContainText('cancelled');
  const state = await appState(page);
  expect(state.busy).toBe(false);
  expect(state.mesh?.name).toBe('spot.obj');
});
