// The threaded core (wasm_module.ts, wasm/build.sh's -pthread module): the cross-origin-isolated
// page (vite preview) plays its full frames on one thread per core, the same built page on a
// plain static server (no isolation) on one, and both deform the Man sample (17,495 vertices:
// 9 point blocks of the MVC pass, 18 of fixed16) to the same bits after the same real input —
// a typed Stretch x — in float32, fixed16 and Green coordinates.
import { expect, test, type Page } from '@playwright/test';
import { serveDist, type StaticServer } from './support/static_server';
import { appState, cpuFramePath, positions, stretchX } from './support/page';

let server: StaticServer;
test.beforeAll(async () => {
  server = await serveDist('/cagedeform/');
});
test.afterAll(async () => {
  await server.close();
});

async function open(page: Page, url: string): Promise<string[]> {
  const errors: string[] = [];
  page.on('pageerror', (error) => errors.push(error.message));
  await page.goto(url + '?sample=man');
  await page.waitForFunction(() => 'cageApp' in window, null, { timeout: 60_000 });
  await page.evaluate(() => window.cageApp.ready());
  await page.waitForFunction(() => window.cageApp.state().mesh?.name === 'man.obj', null, { timeout: 60_000 });
  await page.evaluate(() => window.cageApp.ready());
  return errors;
}

async function choose(page: Page, controller: string, label: string): Promise<void> {
  await page.locator('.lil-controller', { hasText: controller }).locator('select').selectOption({ label });
  await expect.poll(async () => (await appState(page)).busy, { timeout: 60_000 }).toBe(false);
  await page.evaluate(() => window.cageApp.ready());
}

/** Stretched meshes: the default store, fixed16, then Green coordinates (each rebinds, the stretch is kept). */
interface Deformed {
  store: string | null;
  coordinates: string | null;
  mesh: number[];
}

async function deformations(page: Page): Promise<Deformed[]> {
  const rest = await positions(page, 'mesh');
  await stretchX(page, '1.5');
  const out: Deformed[] = [];
  const record = async () =>
    out.push({ store: await page.evaluate(() => window.cageApp.weightStore()), coordinates: await page.evaluate(() => window.cageApp.coordinates()), mesh: await positions(page, 'mesh') });
  await record();
  await choose(page, 'Precision', 'fixed16 (2 bytes)');
  await record();
  await choose(page, 'Coordinates', 'Green');
  await record();
  for (const d of out) expect(d.mesh.some((x, i) => Math.abs(x - rest[i]) > 1e-3), `${d.store} ${d.coordinates} stretched`).toBe(true);
  return out;
}

test('isolated, full frames run on every core and equal the one-thread page bit for bit', async ({ page, browser }) => {
  test.setTimeout(300_000);
  const errors = await open(page, '/');
  expect(await page.evaluate(() => crossOriginIsolated)).toBe(true);
  expect(await page.evaluate(() => window.cageApp.framePath())).toBe(await cpuFramePath(page)); // 'CPU, 2 threads' on 2 cores
  const threaded = await deformations(page);
  expect(errors).toEqual([]);

  const plain = await browser.newPage();
  const plainErrors = await open(plain, server.url);
  expect(await plain.evaluate(() => crossOriginIsolated)).toBe(false);
  expect(await plain.evaluate(() => window.cageApp.framePath())).toBe('CPU, 1 thread');
  const single = await deformations(plain);
  expect(plainErrors).toEqual([]);
  await plain.close();

  expect(threaded.map((d) => [d.store, d.coordinates])).toEqual([['float32', 'mvc'], ['fixed16', 'mvc'], ['fixed16', 'green']]);
  expect(single.map((d) => [d.store, d.coordinates])).toEqual(threaded.map((d) => [d.store, d.coordinates]));
  for (let k = 0; k < threaded.length; k++) {
    const mismatch = threaded[k].mesh.findIndex((x, i) => !Object.is(x, single[k].mesh[i]));
    expect(mismatch, `${threaded[k].store} ${threaded[k].coordinates}: first differing coordinate`).toBe(-1);
    expect(threaded[k].mesh.length).toBe(3 * 17_495);
  }
});
