import { expect, test, type Page } from '@playwright/test';
import { readFileSync, readdirSync } from 'node:fs';
import { appState, openApp, positions } from './support/page';
import { dropAs, dropFile, fixture, relativeDifference } from './support/files';
import { parseObj } from '../../web/core/obj_parser';
import { sealPayload } from '../../web/core/share_link';
import { clickableVertices, projectCage, view } from './support/cage_gestures';

/** Drags one cage vertex (the nearest clickable one) by (dx, dy) pixels with the mouse. */
async function dragOneCageVertex(page: Page, dx: number, dy: number) {
  const cage = await positions(page, 'cage');
  const screen = await projectCage(page);
  const { eye } = await view(page);
  const size = page.viewportSize()!;
  const v = clickableVertices(cage, screen, eye, size.width, size.height)[0];
  await page.mouse.move(screen[v].x, screen[v].y);
  await page.mouse.down();
  for (let i = 1; i <= 5; i++) await page.mouse.move(screen[v].x + (dx * i) / 5, screen[v].y + (dy * i) / 5);
  await page.mouse.up();
}

async function stretchX(page: Page, value: string) {
  const input = page.locator('.lil-controller', { hasText: 'Stretch x' }).locator('input');
  await input.fill(value);
  await input.press('Enter');
}

test('drop a mesh, get a generated cage, pose it, share the link, reopen it elsewhere', async ({ page, browser }) => {
  await openApp(page);
  await dropFile(page, fixture('bunny-small.obj'));
  await page.locator('dialog button[data-role="mesh"]').click();
  await page.waitForFunction(() => window.cageApp.state().mesh?.name === 'bunny-small.obj');
  await page.evaluate(() => window.cageApp.ready());
  let state = await appState(page);
  expect(state.mesh).toEqual({ name: 'bunny-small.obj', vertexCount: 1839, triangleCount: 3674 });
  expect(state.cage?.source).toBe('generated');
  expect(state.error).toBeNull();

  const restCage = await positions(page, 'cage');
  await dragOneCageVertex(page, 40, -30);
  await expect.poll(async () => (await positions(page, 'cage')).some((x, i) => x !== restCage[i])).toBe(true);
  await stretchX(page, '1.6'); // moves every cage vertex; the link carries it as one factor
  await expect.poll(async () => (await appState(page)).busy).toBe(false);
  const mesh = await positions(page, 'mesh');
  const cage = await positions(page, 'cage');
  const link = await page.evaluate(() => window.cageApp.shareLink());
  expect(link.length).toBeLessThan(2000);

  // A fresh browser context: no saved session, nothing loaded but what the link names.
  const context = await browser.newContext();
  const other = await context.newPage();
  await other.goto(link.replace(/^https?:\/\/[^/]+/, ''));
  await expect(other.locator('#message')).toContainText('Drop it on the page');
  await dropFile(other, fixture('spot.obj'), 'bunny-small.obj'); // the wrong file under the right name
  await expect(other.locator('#message')).toContainText('SHA-256 differs');
  await dropFile(other, fixture('bunny-small.obj'));
  await other.waitForFunction(() => window.cageApp.state().mesh?.name === 'bunny-small.obj');
  await other.evaluate(() => window.cageApp.ready());
  state = await appState(other);
  expect(state.cage?.source).toBe('generated');
  expect(relativeDifference(cage, await positions(other, 'cage'))).toBeLessThan(1e-4);
  expect(relativeDifference(mesh, await positions(other, 'mesh'))).toBeLessThan(1e-4);
  await expect(other.locator('.lil-controller', { hasText: 'Stretch x' }).locator('input')).toHaveValue('1.6');
  await context.close();
});

test('exporting the rest pose reproduces every v, vt and f record of the input OBJ', async ({ page }) => {
  await openApp(page);
  const original = parseObj('spot.obj', readFileSync(fixture('spot.obj')));
  const exported = parseObj('export.obj', await page.evaluate(() => window.cageApp.exportObj('mesh')));
  // The export writes W·cage, which reproduces the rest vertices to float32 precision.
  expect(relativeDifference(original.positions, exported.positions)).toBeLessThan(1e-5);
  expect(Array.from(exported.triangles)).toEqual(Array.from(original.triangles));
  expect(Array.from(exported.obj!.cornerTexcoord)).toEqual(Array.from(original.obj!.cornerTexcoord));
  expect(Array.from(exported.obj!.texcoords)).toEqual(Array.from(original.obj!.texcoords));
  const cage = parseObj('cage.obj', await page.evaluate(() => window.cageApp.exportObj('cage')));
  expect(cage.positions.length).toBe(3 * 102);
});

test('a dropped cage file replaces the cage; an open one is refused with the reason', async ({ page }) => {
  await openApp(page);
  const before = await positions(page, 'mesh');
  // Remove the last face of the sample cage: it is no longer closed.
  const text = readFileSync(fixture('spot_cage200.obj'), 'utf8').trimEnd().split('\n');
  const lastFace = text.map((l) => l.startsWith('f ')).lastIndexOf(true);
  text.splice(lastFace, 1);
  await dropAs(page, 'open_cage.obj', Buffer.from(text.join('\n')), 'cage');
  await expect.poll(async () => (await appState(page)).error).toMatch(/open_cage\.obj is not a closed cage: it has 3 boundary edges/);
  expect((await appState(page)).cage?.name).toBe('spot_cage200.obj');
  expect(await positions(page, 'mesh')).toEqual(before);

  await dropFile(page, fixture('spot_cage500.obj'));
  await page.locator('dialog button[data-role="cage"]').click();
  await page.waitForFunction(() => window.cageApp.state().cage?.name === 'spot_cage500.obj');
  await page.evaluate(() => window.cageApp.ready());
  expect((await appState(page)).cage).toMatchObject({ vertexCount: 252, source: 'file' });
  expect((await appState(page)).error).toBeNull();
});

test('every malformed file gets its message and the mesh shown stays', async ({ page }) => {
  await openApp(page);
  const before = await positions(page, 'mesh');
  const expected = JSON.parse(readFileSync(fixture('malformed/EXPECTED.json'), 'utf8')) as Record<string, { message: string }>;
  const names = readdirSync(fixture('malformed')).filter((n) => n in expected);
  expect(names.length).toBeGreaterThanOrEqual(30);
  for (const name of names) {
    await dropAs(page, name, readFileSync(fixture('malformed/' + name)), 'mesh');
    await expect.poll(async () => (await appState(page)).error ?? '', name).toContain(name);
    const state = await appState(page);
    expect(state.error, name).toContain(name);
    expect(state.error, name).toContain(expected[name].message);
    expect(state.mesh?.name, name).toBe('spot.obj');
  }
  await expect(page.locator('#message')).toBeVisible();
  expect(await positions(page, 'mesh')).toEqual(before);
});

test('malformed, tampered and oversized links are refused and the scene stays', async ({ page }) => {
  await openApp(page);
  await stretchX(page, '1.3');
  const good = (await page.evaluate(() => window.cageApp.shareLink())).split('#')[1];
  const body = good.slice(3);
  const flip = (s: string, i: number) => s.slice(0, i) + (s[i] === 'A' ? 'B' : 'A') + s.slice(i + 1);
  const bad: Array<[string, RegExp]> = [
    ['v1.', /too short|empty|missing/],
    ['hello', /not a pose link/],
    ['v9.' + body, /newer version/],
    ['v1.' + body.slice(0, 12) + '*' + body.slice(13), /not a base64url character/],
    ['v1.' + body.slice(0, body.length - 6), /checksum|missing/],
    ['v1.' + flip(body, Math.floor(body.length / 2)), /checksum/],
    ['v1.' + flip(body, 3), /checksum/],
    ['v1.AAAA', /too short/],
    [await sealPayload(new Uint8Array(10 << 20)), /too large/],
    [await sealPayload(new Uint8Array([7, 1, 2, 3])), /unknown mesh kind|ends early/],
    [await sealPayload(new Uint8Array(0)), /ends early|empty|too short/],
  ];
  const cage = await positions(page, 'cage');
  const mesh = await positions(page, 'mesh');
  for (const [fragment, message] of bad) {
    await page.evaluate(() => window.cageApp.ready());
    await page.evaluate((f) => (location.hash = f), fragment);
    await expect.poll(async () => (await appState(page)).error ?? '', fragment.slice(0, 30)).toMatch(message);
    expect((await appState(page)).mesh?.name).toBe('spot.obj');
    expect(await positions(page, 'cage')).toEqual(cage);
    expect(await positions(page, 'mesh')).toEqual(mesh);
    // A successful action (Copy link) clears the error, so the next case is seen afresh.
    await page.locator('.lil-controller', { hasText: 'Copy link' }).locator('button').click();
    await expect.poll(async () => (await appState(page)).error).toBeNull();
  }
});

test('a reload after a drag restores the mesh, cage and pose', async ({ page }) => {
  await openApp(page);
  await stretchX(page, '2');
  await expect.poll(async () => (await appState(page)).busy).toBe(false);
  const stretched = await positions(page, 'cage');
  await dragOneCageVertex(page, -35, 25); // the drag is the last edit before the reload
  await expect.poll(async () => (await positions(page, 'cage')).some((x, i) => x !== stretched[i])).toBe(true);
  await expect.poll(async () => (await appState(page)).busy).toBe(false);
  const cage = await positions(page, 'cage');
  const mesh = await positions(page, 'mesh');
  await page.waitForTimeout(1000); // the session is saved 400 ms after the last change
  await page.reload();
  await page.waitForFunction(() => 'cageApp' in window);
  await page.evaluate(() => window.cageApp.ready());
  expect(await positions(page, 'cage')).toEqual(cage);
  expect(await positions(page, 'mesh')).toEqual(mesh);
  const stretch = page.locator('.lil-controller', { hasText: 'Stretch x' }).locator('input');
  await expect(stretch).toHaveValue('2');
});

test('a session restored from a dropped file keeps its bytes without writing them again, and a later reload still opens it', async ({ page }) => {
  // Every put into the page's IndexedDB, by object store, counted in each page load.
  await page.addInitScript(() => {
    const counts: Record<string, number> = {};
    (window as unknown as { storePuts: Record<string, number> }).storePuts = counts;
    const put = IDBObjectStore.prototype.put;
    IDBObjectStore.prototype.put = function (this: IDBObjectStore, value: unknown, key?: IDBValidKey) {
      counts[this.name] = (counts[this.name] ?? 0) + 1;
      return put.call(this, value, key);
    };
  });
  const puts = () => page.evaluate(() => ({ ...(window as unknown as { storePuts: Record<string, number> }).storePuts }));
  await openApp(page);
  await dropAs(page, 'bunny-small.obj', readFileSync(fixture('bunny-small.obj')), 'mesh');
  await page.waitForFunction(() => window.cageApp.state().mesh?.name === 'bunny-small.obj');
  await page.evaluate(() => window.cageApp.ready());
  await expect.poll(async () => (await puts())['mesh-bytes'] ?? 0).toBe(1); // the dropped file, once
  await page.reload();
  await page.waitForFunction(() => 'cageApp' in window);
  await page.evaluate(() => window.cageApp.ready());
  expect((await appState(page)).mesh?.name).toBe('bunny-small.obj');
  // An edit after the restore saves the session, but not the file's bytes again.
  const rest = await positions(page, 'cage');
  const before = (await puts())['sessions'] ?? 0;
  await dragOneCageVertex(page, 40, -30);
  await expect.poll(async () => (await positions(page, 'cage')).some((x, i) => x !== rest[i])).toBe(true);
  const posed = await positions(page, 'cage');
  await page.waitForTimeout(1000); // the session is saved 400 ms after the last change
  expect((await puts())['sessions'] ?? 0).toBeGreaterThan(before);
  expect((await puts())['mesh-bytes'] ?? 0).toBe(0);
  // The bytes are still in the store: the next reload opens the file with the pose.
  await page.reload();
  await page.waitForFunction(() => 'cageApp' in window);
  await page.evaluate(() => window.cageApp.ready());
  expect((await appState(page)).mesh?.name).toBe('bunny-small.obj');
  expect(relativeDifference(posed, await positions(page, 'cage'))).toBeLessThan(1e-6);
});

/**
 * Drags one cage vertex, copies the link (the address bar then holds it), waits for the
 * session to be saved and reloads the page; returns the cage shown before the reload.
 */
async function poseCopyLinkAndReload(page: Page): Promise<number[]> {
  const rest = await positions(page, 'cage');
  await dragOneCageVertex(page, 40, -30);
  await expect.poll(async () => (await positions(page, 'cage')).some((x, i) => x !== rest[i])).toBe(true);
  await page.locator('.lil-controller', { hasText: 'Copy link' }).locator('button').click();
  await expect(page.locator('#status')).toContainText(/Link copied|the link is in the address bar/);
  expect(page.url()).toMatch(/#v\d\./); // the address now holds the link
  const cage = await positions(page, 'cage');
  await page.waitForTimeout(1000); // the session is saved 400 ms after the last change
  await page.reload();
  await page.waitForFunction(() => 'cageApp' in window);
  await page.evaluate(() => window.cageApp.ready());
  return cage;
}

test('reloading a page whose address holds a link made from a dropped file opens it with the saved file, without asking for it', async ({ page }) => {
  await openApp(page);
  await dropAs(page, 'bunny-small.obj', readFileSync(fixture('bunny-small.obj')), 'mesh');
  await page.waitForFunction(() => window.cageApp.state().mesh?.name === 'bunny-small.obj');
  await page.evaluate(() => window.cageApp.ready());
  const cage = await poseCopyLinkAndReload(page);
  const state = await appState(page);
  expect(state.mesh?.name).toBe('bunny-small.obj');
  expect(state.error).toBeNull();
  await expect(page.locator('#message')).not.toContainText('Drop it on the page');
  expect(relativeDifference(cage, await positions(page, 'cage'))).toBeLessThan(1e-4);
});

test('reloading a link whose cage is a dropped file opens it with the saved cage, without asking for the file', async ({ page }) => {
  await openApp(page);
  await dropAs(page, 'spot_cage500.obj', readFileSync(fixture('spot_cage500.obj')), 'cage');
  await page.waitForFunction(() => window.cageApp.state().cage?.name === 'spot_cage500.obj');
  await page.evaluate(() => window.cageApp.ready());
  const cage = await poseCopyLinkAndReload(page);
  const state = await appState(page);
  expect(state.cage?.name).toBe('spot_cage500.obj');
  expect(state.error).toBeNull();
  await expect(page.locator('#message')).not.toContainText('Drop it on the page');
  expect(relativeDifference(cage, await positions(page, 'cage'))).toBeLessThan(1e-4);
});
