import { expect, test } from '@playwright/test';
import { appState, openApp, positions } from './support/page';

// A worker that dies in the middle of binding must not cost the user anything: the page says
// what failed, keeps the mesh, cage and pose that were shown, and works again afterwards.
test('a worker dying mid-binding leaves the shown mesh, cage and pose intact', async ({ page }) => {
  await openApp(page);
  const rest = await positions(page, 'cage');
  const stretch = page.locator('.lil-controller', { hasText: 'Stretch x' }).locator('input');
  await stretch.fill('1.5');
  await stretch.press('Enter');
  await expect.poll(async () => (await positions(page, 'cage'))[0]).not.toBe(rest[0]);
  const cageBefore = await positions(page, 'cage');
  const meshBefore = await positions(page, 'mesh');

  // Make every core worker throw an uncaught error on its first binding progress message.
  expect(page.workers().length).toBeGreaterThan(0);
  for (const worker of page.workers()) {
    await worker.evaluate(() => {
      const post = self.postMessage.bind(self);
      (self as unknown as { postMessage: unknown }).postMessage = (message: { type: string }, transfer?: Transferable[]) => {
        if (message.type === 'progress') setTimeout(() => { throw new Error('injected failure'); });
        post(message, transfer ?? []);
      };
    });
  }
  await page.locator('.lil-controller', { hasText: 'Sample' }).locator('select').selectOption({ label: 'Man (17,495 vertices)' });

  await expect(page.locator('#message')).toContainText(/worker failed.*injected failure/);
  await page.evaluate(() => window.cageApp.ready());
  const state = await appState(page);
  expect(state.mesh?.name).toBe('spot.obj');
  expect(state.cage?.name).toBe('spot_cage200.obj');
  expect(state.error).toMatch(/worker/);
  expect(await positions(page, 'cage')).toEqual(cageBefore);
  expect(await positions(page, 'mesh')).toEqual(meshBefore);

  // Fresh workers replace the dead ones: the same request now succeeds.
  await page.locator('.lil-controller', { hasText: 'Sample' }).locator('select').selectOption({ label: 'Camel (9,770 vertices)' });
  await page.waitForFunction(() => window.cageApp.state().mesh?.name === 'camel.obj');
  await page.evaluate(() => window.cageApp.ready());
  expect((await appState(page)).error).toBeNull();
});
