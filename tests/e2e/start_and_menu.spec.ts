// What the page says about what it opened: a damaged link's message stays, naming what was
// opened instead; the Sample menu names the open file. Real clicks and the real file picker.
import { expect, test, type Page } from '@playwright/test';
import { appState, linkNamingFile, openApp } from './support/page';
import { fixture } from './support/files';

const DAMAGED = 'v1.AAAAAAAAAAAAAAAAAAAAAAAA';

async function started(page: Page) {
  await page.waitForFunction(() => 'cageApp' in window);
  await page.evaluate(() => window.cageApp.ready());
  await expect.poll(async () => (await appState(page)).busy).toBe(false);
}

/** The text the Sample menu shows (the selected option). */
function sampleMenu(page: Page) {
  return page.locator('.lil-controller', { hasText: 'Sample' }).locator('select');
}

test('a damaged link over a saved session: the message stays and says the session was opened instead', async ({ page }) => {
  await openApp(page, '?sample=man');
  await page.evaluate(() => window.cageApp.saved()); // (else saved 400 ms after a change)
  await page.goto('about:blank');
  await page.goto('/#' + DAMAGED);
  await started(page);
  expect((await appState(page)).mesh?.name).toBe('man.obj');
  const banner = page.locator('#message');
  await expect(banner).toBeVisible();
  await expect(banner).toContainText('the link is damaged or was edited');
  await expect(banner).toContainText('Opened instead: your last session (man.obj).');
  await page.waitForTimeout(1500); // the old page hid it after about half a second
  await expect(banner).toBeVisible();
  await expect(banner).toContainText('Opened instead: your last session (man.obj).');
  await banner.getByRole('button', { name: 'Dismiss' }).click();
  await expect(banner).toBeHidden();
});

test('a damaged link without a saved session says the sample was opened instead', async ({ page }) => {
  await page.goto('/#' + DAMAGED);
  await started(page);
  const banner = page.locator('#message');
  await expect(banner).toContainText('the link is damaged or was edited');
  await expect(banner).toContainText('Opened instead: the sample Spot the cow');
  await page.waitForTimeout(1500);
  await expect(banner).toBeVisible();
});

test('the Sample menu shows the name of a file opened with the file picker, and samples again after', async ({ page }) => {
  await openApp(page);
  await expect(sampleMenu(page).locator('option:checked')).toHaveText(/Spot the cow/);
  const chooser = page.waitForEvent('filechooser');
  await page.locator('.lil-controller', { hasText: 'Open mesh…' }).locator('button').click();
  await (await chooser).setFiles(fixture('bunny-small.obj'));
  await page.waitForFunction(() => window.cageApp.state().mesh?.name === 'bunny-small.obj');
  await started(page);
  await expect(sampleMenu(page).locator('option:checked')).toHaveText('bunny-small.obj');
  await sampleMenu(page).selectOption({ label: 'Man (17,495 vertices)' });
  await page.waitForFunction(() => window.cageApp.state().mesh?.name === 'man.obj');
  await expect(sampleMenu(page).locator('option:checked')).toHaveText(/^Man/);
  await expect(sampleMenu(page).locator('option', { hasText: 'bunny-small.obj' })).toHaveCount(0);
});

test('a fresh page waiting for the file a link names: the Sample menu says no mesh is open; picking a sample stops the wait, opens it and nothing replaces it', async ({ page }) => {
  const link = await linkNamingFile('mine.obj', 'b'.repeat(64), new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]));
  await page.goto('/#' + link);
  await expect(page.locator('#status')).toContainText('Waiting for mine.obj');
  await expect(sampleMenu(page).locator('option:checked')).toHaveText('No mesh open yet');
  // Man, not the default sample: what startup would fall back to must not replace the user's pick.
  await sampleMenu(page).selectOption({ label: 'Man (17,495 vertices)' });
  await page.waitForFunction(() => window.cageApp.state().mesh?.name === 'man.obj');
  await started(page);
  await page.waitForTimeout(1000);
  expect((await appState(page)).mesh?.name).toBe('man.obj');
  await expect(sampleMenu(page).locator('option:checked')).toHaveText(/^Man/);
  await expect(sampleMenu(page).locator('option', { hasText: 'No mesh open yet' })).toHaveCount(0);
  expect((await appState(page)).error).toBeNull();
});
