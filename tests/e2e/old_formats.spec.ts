// Links and saved sessions written before cage settings became one type
// ({ kind: 'sparseness' | 'faces', value }) still open, with the cage they describe.
import { expect, test, type Page } from '@playwright/test';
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

/**
 * Replaces the page's database by the layout the app had before sessions per tab (database
 * version 1, one store 'session' holding 'current' and 'mesh-bytes'), holding `record`.
 */
async function writeVersion1Database(page: Page, record: unknown): Promise<void> {
  await page.evaluate(
    (record) =>
      new Promise<void>((resolve, reject) => {
        const removal = indexedDB.deleteDatabase('cagedeform');
        removal.onerror = () => reject(removal.error);
        removal.onsuccess = () => {
          const open = indexedDB.open('cagedeform', 1);
          open.onupgradeneeded = () => open.result.createObjectStore('session');
          open.onerror = () => reject(open.error);
          open.onsuccess = () => {
            const transaction = open.result.transaction('session', 'readwrite');
            transaction.objectStore('session').put(record, 'current');
            transaction.oncomplete = () => {
              open.result.close();
              resolve();
            };
          };
        };
      }),
    record,
  );
}

/** The record this page saved last (the store of sessions per tab). */
async function latestRecord(page: Page): Promise<{ cage: { settings: { kind: string; value: number } } } & Record<string, unknown>> {
  return page.evaluate(
    () =>
      new Promise((resolve, reject) => {
        const open = indexedDB.open('cagedeform');
        open.onerror = () => reject(open.error);
        open.onsuccess = () => {
          const transaction = open.result.transaction(['sessions', 'summaries'], 'readonly');
          const summaries = transaction.objectStore('summaries').getAll();
          summaries.onsuccess = () => {
            const latest = summaries.result.sort((a, b) => b.savedAt - a.savedAt)[0];
            const get = transaction.objectStore('sessions').get(latest.id);
            get.onsuccess = () => resolve(get.result);
          };
        };
      }),
  );
}

test('a version 1 saved session (cage params) in the database of before sessions per tab reopens as it was saved', async ({ page, context }) => {
  await openApp(page, '#' + OLD_LINK);
  const cage = await positions(page, 'cage');
  await page.waitForTimeout(1000); // saved 400 ms after the last change
  // The record in the old shape, as the app before cage settings stored it, in the old database.
  const record = await latestRecord(page);
  const { settings, ...rest } = record.cage;
  if (settings.kind !== 'faces') throw new Error('expected the link to give target faces');
  const old = { ...record, version: 1, cage: { ...rest, params: { sparseness: 0.5, targetFaces: settings.value } } };
  await page.goto('/samples/LICENSES.md'); // the site's origin, without the app holding the database open
  await writeVersion1Database(page, old);
  // A new tab (no session of its own): the migrated session is the most recent one, and opens.
  const tab = await context.newPage();
  await tab.goto('/');
  await tab.waitForFunction(() => 'cageApp' in window);
  await tab.evaluate(() => window.cageApp.ready());
  const state = await appState(tab);
  expect(state.error).toBeNull();
  expect(state.cage).toEqual({ name: 'generated cage', vertexCount: 152, triangleCount: 300, source: 'generated' });
  expect(await positions(tab, 'cage')).toEqual(cage);
  await expect(tab.locator('.cage-report')).toContainText('300 target faces');
  // The old store is gone; the session is listed in File → Recent sessions.
  expect(await tab.evaluate(async () => (await indexedDB.databases()).find((d) => d.name === 'cagedeform')?.version)).toBe(2);
  await tab.locator('.lil-controller', { hasText: 'Recent sessions' }).locator('button').click();
  await expect(tab.locator('dialog.recent-sessions li')).toHaveCount(1);
  await expect(tab.locator('dialog.recent-sessions li')).toContainText('spot.obj');
});
