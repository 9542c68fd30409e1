// Links and saved sessions written before cage settings became one type
// ({ kind: 'sparseness' | 'faces', value }) still open, with the cage they describe.
import { expect, test } from '@playwright/test';
import { appState, openApp, positions } from './support/page';

// Made by the app at commit f09d58e: sample spot, cage generated with { sparseness: 0.5,
// targetFaces: 300 } (target faces won: 152 vertices, 300 faces), cage vertex 0 moved to
// (0.61896, 0.54969, ...). It names generator version 1 (link format 1), which rebuilds that
// cage exactly (tests/unit/cage_settings.test.ts compares it with the f09d58e build's).
const OLD_LINK = 'v1.goQ4z2NgKS7IL2FkZgCDB_ZrmEBMBwaGBnsGBgcHBgwAEgcBBacZjLahyXvta47ZMTC-6eX8eoyFYTojAA';

test('a link made before cage settings opens with the cage it named and its pose', async ({ page }) => {
  await openApp(page, '#' + OLD_LINK);
  const state = await appState(page);
  expect(state.error).toBeNull();
  expect(state.cage).toEqual({ name: 'generated cage', vertexCount: 152, triangleCount: 300, source: 'generated' });
  const cage = await positions(page, 'cage');
  expect(cage[0]).toBeCloseTo(0.61896, 4);
  expect(cage[1]).toBeCloseTo(0.54969, 4);
  await expect(page.locator('.cage-report')).toContainText('generated cage (generated, 300 target faces, generator 1)');
});

test('a version 1 saved session (cage params) reopens as it was saved', async ({ page }) => {
  await openApp(page, '#' + OLD_LINK);
  const cage = await positions(page, 'cage');
  // Rewrite the saved record in the old shape, as the app before this change stored it.
  await page.waitForTimeout(1000); // saved 400 ms after the last change
  await page.evaluate(
    () =>
      new Promise<void>((resolve, reject) => {
        const open = indexedDB.open('cagedeform', 1);
        open.onerror = () => reject(open.error);
        open.onsuccess = () => {
          const store = open.result.transaction('session', 'readwrite').objectStore('session');
          const get = store.get('current');
          get.onsuccess = () => {
            const record = get.result;
            const { settings, ...rest } = record.cage;
            if (settings.kind !== 'faces') throw new Error('expected the link to give target faces');
            record.version = 1;
            record.cage = { ...rest, params: { sparseness: 0.5, targetFaces: settings.value } };
            store.put(record, 'current').onsuccess = () => resolve();
          };
        };
      }),
  );
  await page.goto('/');
  await page.waitForFunction(() => 'cageApp' in window);
  await page.evaluate(() => window.cageApp.ready());
  const state = await appState(page);
  expect(state.error).toBeNull();
  expect(state.cage).toEqual({ name: 'generated cage', vertexCount: 152, triangleCount: 300, source: 'generated' });
  expect(await positions(page, 'cage')).toEqual(cage);
  await expect(page.locator('.cage-report')).toContainText('300 target faces');
});
