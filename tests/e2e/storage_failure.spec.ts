// When the browser refuses to store the work (quota, private mode), the page says so in a banner
// that stays, Export and Copy link still keep the work, and saving resumes by itself once storage
// works again: a reload then restores the last pose. Storage is made to fail the way a full
// quota does: IDBObjectStore.put throws QuotaExceededError while the test says so.
import { readFileSync } from 'node:fs';
import { expect, test, type Page } from '@playwright/test';
import { appState, openApp, positions, stretchInput, stretchX } from './support/page';
import { dropAs, fixture } from './support/files';

/** Puts into the named object stores (all when empty) throw QuotaExceededError while localStorage 'test-refuse' lists them. */
async function refusableStorage(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const put = IDBObjectStore.prototype.put;
    IDBObjectStore.prototype.put = function (this: IDBObjectStore, value: unknown, key?: IDBValidKey) {
      const refused = localStorage.getItem('test-refuse');
      if (refused !== null && (refused === '' || refused.split(',').includes(this.name))) {
        throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
      }
      return put.call(this, value, key);
    };
  });
}

const refuse = (page: Page, stores: string) => page.evaluate((s) => localStorage.setItem('test-refuse', s), stores);
const accept = (page: Page) => page.evaluate(() => localStorage.removeItem('test-refuse'));

test('storage refused: the banner says the work is not saved and Export works; once storage returns, saving resumes and a reload restores the last pose', async ({ page }) => {
  await refusableStorage(page);
  await openApp(page);
  await page.evaluate(() => window.cageApp.saved());
  await refuse(page, '');
  await stretchX(page, '2');
  const banner = page.locator('#storage-message');
  await expect(banner).toBeVisible();
  await expect(banner).toContainText('Your work is not being saved in this browser');
  await expect(banner).toContainText('The quota has been exceeded.');
  expect((await page.evaluate(() => window.cageApp.saved())).failing).toBe(true);
  // Another message does not replace it (it has its own element); it stays through later edits.
  await stretchX(page, '2.5');
  const posed = await positions(page, 'mesh');
  await page.waitForTimeout(2500); // a retry ran (every 2 s) and failed again
  await expect(banner).toBeVisible();

  // Export: the deformed mesh as OBJ, with the posed positions.
  const download = page.waitForEvent('download');
  await banner.getByRole('button', { name: 'Export' }).click();
  const file = await (await download).path();
  const vertices = readFileSync(file, 'utf8').split('\n').filter((line) => line.startsWith('v '));
  expect(vertices.length).toBe(posed.length / 3);
  const [x, y, z] = vertices[0].split(/\s+/).slice(1).map(Number);
  expect(Math.hypot(x - posed[0], y - posed[1], z - posed[2])).toBeLessThan(1e-4);
  // Copy link: the address then holds a link to the pose.
  await banner.getByRole('button', { name: 'Copy link' }).click();
  await expect(page.locator('#status')).toContainText(/Link copied|the link is in the address bar/);

  // Storage returns: the next retry saves, the banner goes, without any further edit.
  await accept(page);
  await expect(banner).toBeHidden({ timeout: 10_000 });
  await expect(page.locator('#status')).toContainText('being saved in this browser again');
  await page.reload();
  await page.waitForFunction(() => 'cageApp' in window);
  await page.evaluate(() => window.cageApp.ready());
  await expect(stretchInput(page)).toHaveValue('2.5');
  expect(await positions(page, 'mesh')).toEqual(posed);
});

test('a mesh file too large for the storage is said once, by name; the pose is saved again when storage allows', async ({ page }) => {
  await refusableStorage(page);
  await openApp(page);
  await refuse(page, 'mesh-bytes');
  await dropAs(page, 'bunny-small.obj', readFileSync(fixture('bunny-small.obj')), 'mesh');
  await page.waitForFunction(() => window.cageApp.state().mesh?.name === 'bunny-small.obj');
  await page.evaluate(() => window.cageApp.ready());
  const banner = page.locator('#storage-message');
  await expect(banner).toContainText(/bunny-small\.obj \(\d+\.\d MiB\) is too large for this browser's storage/);
  await banner.getByRole('button', { name: 'Dismiss' }).click();
  await expect(banner).toBeHidden();
  // Retries and later edits fail too, but it is not said again.
  await stretchX(page, '1.5');
  await page.waitForTimeout(4500); // two retries
  expect((await page.evaluate(() => window.cageApp.saved())).failing).toBe(true);
  await expect(banner).toBeHidden();
  await accept(page);
  expect((await page.evaluate(() => window.cageApp.saved())).failing).toBe(false);
  await page.reload();
  await page.waitForFunction(() => 'cageApp' in window);
  await page.evaluate(() => window.cageApp.ready());
  expect((await appState(page)).mesh?.name).toBe('bunny-small.obj');
  await expect(stretchInput(page)).toHaveValue('1.5');
});
