// Work is never lost across tabs and reloads: each tab keeps its own session (two pages of one
// browser context are two tabs), an opened sample address or link gives way to the tab's edits
// on reload, a new tab reopens the most recent session and says when another tab has it open,
// and File → Recent sessions lists, opens and deletes them. Real clicks, menus and typing.
import { expect, test, type Page } from '@playwright/test';
import { appStarted, appState, openApp, positions, stretchInput, stretchX } from './support/page';

async function pickSample(page: Page, label: string, file: string): Promise<void> {
  await page.locator('.lil-controller', { hasText: 'Sample' }).locator('select').selectOption({ label });
  await page.waitForFunction((name) => window.cageApp.state().mesh?.name === name, file);
  await appStarted(page);
}

/** Writes the tab's session now (instead of waiting out the 400 ms debounce). */
async function saved(page: Page): Promise<void> {
  const result = await page.evaluate(() => window.cageApp.saved());
  expect(result.failing).toBe(false);
}

async function reload(page: Page): Promise<void> {
  await page.reload();
  await appStarted(page);
}

const MAN = 'Man (17,495 vertices)';
const CAMEL = 'Camel (9,770 vertices)';

test('two tabs keep their own work: reloading tab A shows its posed man, not the camel tab B posed after', async ({ context }) => {
  const a = await context.newPage();
  await openApp(a);
  await pickSample(a, MAN, 'man.obj');
  await stretchX(a, '2');
  const man = await positions(a, 'cage');
  await saved(a);

  // Tab B reopens the most recent session, A's man, which A has open: it says so.
  const b = await context.newPage();
  await b.goto('/');
  await appStarted(b);
  expect((await appState(b)).mesh?.name).toBe('man.obj');
  await expect(b.locator('#message')).toContainText('is also open in another tab');
  await pickSample(b, CAMEL, 'camel.obj');
  await stretchX(b, '1.5');
  const camel = await positions(b, 'cage');
  await saved(b);

  await reload(a);
  expect((await appState(a)).mesh?.name).toBe('man.obj');
  expect(await positions(a, 'cage')).toEqual(man);
  await expect(stretchInput(a)).toHaveValue('2');

  await reload(b);
  expect((await appState(b)).mesh?.name).toBe('camel.obj');
  expect(await positions(b, 'cage')).toEqual(camel);
  await expect(stretchInput(b)).toHaveValue('1.5');
});

test('a ?sample= address opens the sample once: after edits, a reload restores them', async ({ page }) => {
  await openApp(page, '?sample=man');
  expect((await appState(page)).mesh?.name).toBe('man.obj');
  const rest = await positions(page, 'cage');
  await stretchX(page, '2');
  const posed = await positions(page, 'cage');
  expect(posed).not.toEqual(rest);
  await saved(page);
  await reload(page);
  expect((await appState(page)).mesh?.name).toBe('man.obj');
  expect(await positions(page, 'cage')).toEqual(posed);
  await expect(stretchInput(page)).toHaveValue('2');
  expect(new URL(page.url()).search).toBe('');
});

test('the posing tools\' settings set in the panel come back after a reload', async ({ page }) => {
  await openApp(page, '?sample=man');
  const mirror = page.getByLabel('Mirror', { exact: true });
  await mirror.selectOption({ label: 'X' });
  await page.getByLabel('Falloff', { exact: true }).selectOption({ label: 'Linear' });
  const radius = page.getByLabel('Soft radius (0 off)', { exact: true });
  await radius.fill('0.3');
  await radius.press('Enter');
  const set = await page.evaluate(() => window.cageApp.poseTools());
  expect(set).toMatchObject({ mirror: 'x', falloff: 'linear', softRadius: 0.3 });
  await saved(page);
  await reload(page);
  expect(await page.evaluate(() => window.cageApp.poseTools())).toEqual(set);
  await expect(radius).toHaveValue('0.3');
  await expect(mirror.locator('option:checked')).toHaveText('X');
});

test('a link opens in a new tab over the most recent session; that tab\'s later edits survive its reload', async ({ context }) => {
  const a = await context.newPage();
  await openApp(a);
  await stretchX(a, '1.5');
  await a.locator('.lil-controller', { hasText: 'Copy link' }).locator('button').click();
  await expect(a.locator('#status')).toContainText(/Link copied|the link is in the address bar/);
  const link = a.url();
  expect(link).toMatch(/#v\d\./);
  await stretchX(a, '3'); // the most recent session is now A's, stretched to 3
  await saved(a);

  const b = await context.newPage();
  await b.goto(link);
  await appStarted(b);
  await expect(stretchInput(b)).toHaveValue('1.5'); // the link, not the most recent session
  await stretchX(b, '2.5');
  const posed = await positions(b, 'cage');
  await saved(b);
  await reload(b); // the address still holds the link; this tab has opened it already
  await expect(stretchInput(b)).toHaveValue('2.5');
  expect(await positions(b, 'cage')).toEqual(posed);
  expect(b.url()).toBe(link);

  // The same link in yet another tab opens the link again.
  const c = await context.newPage();
  await c.goto(link);
  await appStarted(c);
  await expect(stretchInput(c)).toHaveValue('1.5');
});

test('a link opened again in the same tab (not a reload) opens the link, not the tab\'s later edits', async ({ page }) => {
  await openApp(page);
  await stretchX(page, '1.5');
  const link = await page.evaluate(() => window.cageApp.shareLink());
  await stretchX(page, '3');
  await saved(page);
  await page.goto('about:blank');
  await page.goto(link); // as if typed or pasted: the link's pose, although this tab consumed it
  await appStarted(page);
  await expect(stretchInput(page)).toHaveValue('1.5');
  await stretchX(page, '2');
  await saved(page);
  await reload(page); // a reload still restores the tab's edits
  await expect(stretchInput(page)).toHaveValue('2');
});

test('File → Recent sessions lists each session with its mesh, thumbnail and time, marks the open ones, opens and deletes', async ({ context }) => {
  const a = await context.newPage();
  await openApp(a);
  await pickSample(a, MAN, 'man.obj');
  await stretchX(a, '2');
  await saved(a);
  await pickSample(a, CAMEL, 'camel.obj'); // a new mesh: a new session; the man's stays
  await stretchX(a, '1.5');
  await saved(a);
  const b = await context.newPage();
  await openApp(b, '?sample=spot');
  await saved(b);

  await b.locator('.lil-controller', { hasText: 'Recent sessions' }).locator('button').click();
  const rows = b.locator('dialog.recent-sessions li');
  // The first spot session (A's start), the man, the camel, and B's spot.
  await expect(rows).toHaveCount(4);
  await expect(rows.nth(0)).toContainText('spot.obj');
  await expect(rows.nth(0)).toContainText('open in this tab');
  await expect(rows.nth(1)).toContainText('camel.obj');
  await expect(rows.nth(1)).toContainText('open in another tab');
  await expect(rows.nth(2)).toContainText('man.obj');
  await expect(rows.nth(2)).not.toContainText('open in');
  for (let i = 0; i < 4; i++) expect(await rows.nth(i).locator('img').getAttribute('src')).toMatch(/^data:image\/(jpeg|png);base64,/);
  // A time that reads as a date of today.
  await expect(rows.nth(2)).toContainText(String(new Date().getFullYear()));

  // A's list is open while B works; it follows B's saves (BroadcastChannel, no polling).
  await a.locator('.lil-controller', { hasText: 'Recent sessions' }).locator('button').click();
  const aRows = a.locator('dialog.recent-sessions li');
  await expect(aRows).toHaveCount(4);
  await expect(aRows.filter({ hasText: 'man.obj' })).not.toContainText('open in');

  // Delete the oldest (A's first spot), then open the man: B shows it as saved.
  await rows.nth(3).getByRole('button', { name: 'Delete' }).click();
  await expect(rows).toHaveCount(3);
  await rows.nth(2).getByRole('button', { name: 'Open' }).click();
  await b.waitForFunction(() => window.cageApp.state().mesh?.name === 'man.obj');
  await appStarted(b);
  await expect(stretchInput(b)).toHaveValue('2');
  await saved(b);
  await expect(aRows).toHaveCount(3);
  await expect(aRows.filter({ hasText: 'man.obj' })).toContainText('open in another tab');
});

test('only the 20 most recent sessions are kept: a new session\'s first save deletes the oldest, never one a tab has open', async ({ context }) => {
  const a = await context.newPage();
  await openApp(a);
  await saved(a);
  const aId = (await a.evaluate(() => window.cageApp.saved())).sessionId!;
  // 24 older sessions, as earlier visits left them (summaries and records; one with file bytes),
  // and A's session made the oldest of all.
  await a.evaluate(
    ({ aSavedAt, aId }) =>
      new Promise<void>((resolve, reject) => {
        const open = indexedDB.open('cagedeform');
        open.onerror = () => reject(open.error);
        open.onsuccess = () => {
          const transaction = open.result.transaction(['sessions', 'summaries', 'mesh-bytes'], 'readwrite');
          for (let i = 0; i < 24; i++) {
            const id = 'old-' + String(i).padStart(2, '0');
            const savedAt = aSavedAt - 1000 * (24 - i); // old-00 is the oldest; all older than A's
            transaction.objectStore('summaries').put({ id, meshName: `old${i}.obj`, savedAt }, id);
            transaction.objectStore('sessions').put({ version: 4, savedAt }, id);
            if (i === 0) transaction.objectStore('mesh-bytes').put(new ArrayBuffer(8), id);
          }
          const summaries = transaction.objectStore('summaries');
          const mine = summaries.get(aId);
          mine.onsuccess = () => summaries.put({ ...mine.result, savedAt: 1 }, aId);
          transaction.oncomplete = () => resolve();
          transaction.onerror = () => reject(transaction.error);
        };
      }),
    { aSavedAt: Date.now() - 60_000, aId },
  );
  // A new session in tab B: its first save prunes to 20. A's is the oldest, but A has it open: it stays.
  const b = await context.newPage();
  await openApp(b, '?sample=man');
  await saved(b);
  const bId = (await b.evaluate(() => window.cageApp.saved())).sessionId!;
  const stores = () =>
    b.evaluate(
      () =>
        new Promise<{ summaries: string[]; sessions: string[]; bytes: string[] }>((resolve, reject) => {
          const open = indexedDB.open('cagedeform');
          open.onerror = () => reject(open.error);
          open.onsuccess = () => {
            const transaction = open.result.transaction(['sessions', 'summaries', 'mesh-bytes'], 'readonly');
            const keys = (name: string) => transaction.objectStore(name).getAllKeys();
            const [summaries, sessions, bytes] = [keys('summaries'), keys('sessions'), keys('mesh-bytes')];
            transaction.oncomplete = () =>
              resolve({ summaries: summaries.result.map(String).sort(), sessions: sessions.result.map(String).sort(), bytes: bytes.result.map(String) });
          };
        }),
    );
  await expect.poll(async () => (await stores()).summaries.length).toBe(20);
  const kept = await stores();
  // 26 sessions: A's, B's and the 24 old ones; the 6 oldest old ones go.
  const expected = [aId, bId, ...Array.from({ length: 18 }, (_, i) => 'old-' + String(i + 6).padStart(2, '0'))].sort();
  expect(kept.summaries).toEqual(expected);
  expect(kept.sessions).toEqual(expected);
  expect(kept.bytes).not.toContain('old-00');
});
