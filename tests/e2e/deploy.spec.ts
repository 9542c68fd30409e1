// The built folder served as a static host serves it: under a subpath, with no
// cross-origin-isolation headers. The page loads every asset, the workers and the wasm, opens
// the default sample and deforms it; what needs isolation says so (the JS heap figure).
import { expect, test } from '@playwright/test';
import { serveDist, type StaticServer } from './support/static_server';

let server: StaticServer;
test.beforeAll(async () => {
  server = await serveDist('/cagedeform/');
});
test.afterAll(async () => {
  await server.close();
});

test('dist/ under /cagedeform/ on a plain static server: loads, deforms, and says what isolation would add', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  const failed: string[] = [];
  page.on('response', (response) => {
    if (response.status() >= 400) failed.push(response.status() + ' ' + response.url());
  });
  await page.goto(server.url);
  await page.waitForFunction(() => 'cageApp' in window, null, { timeout: 30_000 });
  await page.evaluate(() => window.cageApp.ready());
  expect(failed).toEqual([]);
  expect(server.missing).toEqual([]);
  expect(errors).toEqual([]);
  expect(await page.evaluate(() => crossOriginIsolated)).toBe(false);
  const state = await page.evaluate(() => window.cageApp.state());
  expect(state.mesh?.name).toBe('spot.obj');
  expect(state.error).toBeNull();
  // A real edit: the Stretch x field, typed into. The mesh moves.
  const rest = await page.evaluate(() => Array.from(window.cageApp.meshPositions()));
  const input = page.locator('.lil-controller', { hasText: 'Stretch x' }).locator('input');
  await input.fill('1.5');
  await input.press('Enter');
  await expect.poll(async () => {
    const now = await page.evaluate(() => Array.from(window.cageApp.meshPositions()));
    return now.some((x, i) => Math.abs(x - rest[i]) > 1e-3);
  }).toBe(true);
  // The memory figure says that the JS heap is coarse without isolation.
  await expect(page.locator('#status')).toContainText('not cross-origin isolated');
});
