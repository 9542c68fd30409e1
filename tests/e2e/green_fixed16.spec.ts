// Green coordinates in the fixed16 store through the real page: a 60k-vertex torus with a
// generated cage has more float32 Green coordinates than COMPACT_ABOVE_BYTES, so 'auto' binds it
// in fixed16 (16-bit fixed point, wasm/src/mvc/fixed16_weights.h) over the workers' chunks.
// The stretch set before the switch is kept, and the mesh is Σφ v' + Σψ s n' of the stored
// coordinates for it and for a stretch set afterwards, within fixed16's rounding.
import { expect, test, type Page } from '@playwright/test';
import { torusObj } from '../support/torus';
import { positions } from './support/page';
import { greenPositions } from './support/green_positions';
import { diagonal, maxAbsDiff } from './support/cage_gestures';
import { COMPACT_ABOVE_BYTES } from '../../web/core/weight_store';

const controller = (page: Page, name: string) => page.locator('.lil-controller', { hasText: name });

async function setStretchX(page: Page, value: string): Promise<void> {
  const stretch = controller(page, 'Stretch x').locator('input');
  await stretch.fill(value);
  await stretch.press('Enter');
}

test('a 60k-vertex mesh switched to Green binds in fixed16 and moves to Σφv\' + Σψ s n\' of its stored coordinates', async ({ page }) => {
  test.setTimeout(300_000);
  const around = 240, tube = 250;
  const obj = Buffer.from(torusObj(around, tube));
  await page.route('**/fixed16-test/torus60k.obj', (route) => route.fulfill({ body: obj, contentType: 'text/plain' }));
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('/');
  await page.waitForFunction(() => 'cageApp' in window);
  await page.evaluate(() => window.cageApp.ready());
  const target = controller(page, 'Target faces').locator('input');
  await target.fill('600');
  await target.press('Enter');
  const ok = await page.evaluate(async () => {
    const bytes = new Uint8Array(await (await fetch('/fixed16-test/torus60k.obj')).arrayBuffer());
    return window.cageApp.loadFile('torus60k.obj', bytes, 'mesh');
  });
  await page.evaluate(() => window.cageApp.ready());
  expect(ok, (await page.evaluate(() => window.cageApp.state())).error ?? '').toBe(true);
  const state = await page.evaluate(() => window.cageApp.state());
  const n = around * tube, c = state.cage!.vertexCount, t = state.cage!.triangleCount;
  expect(4 * n * (c + t)).toBeGreaterThan(COMPACT_ABOVE_BYTES); // so 'auto' picks the compact store

  const rest = await positions(page, 'cage');
  const diag = diagonal(rest);
  await setStretchX(page, '1.3');
  await expect.poll(() => positions(page, 'cage').then((p) => maxAbsDiff(p, rest))).toBeGreaterThan(1e-3 * diag);
  const posedCage = await positions(page, 'cage');

  await controller(page, 'Coordinates').locator('select').selectOption({ label: 'Green' });
  await expect.poll(() => page.evaluate(() => window.cageApp.coordinates()), { timeout: 120_000 }).toBe('green');
  await page.evaluate(() => window.cageApp.ready());
  await expect(page.locator('#status')).toContainText(/bound 60000×\d+, Green \([\d.]+ MiB, fixed16\)/);
  expect(await positions(page, 'cage')).toEqual(posedCage);
  const triangles = Array.from(await page.evaluate(() => window.cageApp.cageTriangles()));
  // fixed16 rounds each value to half a step of its block's largest (2^-16 of it): against the
  // full form Σφ̂ v' + Σψ̂ s n' of those values the displacement form differs by their linear
  // precision error, of that order times the cage's size (measured: 2.3e-5 of the diagonal).
  const tolerance = 1e-4 * diag;
  const stretched = maxAbsDiff(await positions(page, 'mesh'), await greenPositions(page, rest, triangles));
  expect(stretched).toBeLessThan(tolerance);

  await setStretchX(page, '0.8');
  await expect.poll(() => positions(page, 'cage').then((p) => maxAbsDiff(p, posedCage))).toBeGreaterThan(1e-3 * diag);
  await page.evaluate(() => window.cageApp.ready());
  const squeezed = maxAbsDiff(await positions(page, 'mesh'), await greenPositions(page, rest, triangles));
  expect(squeezed).toBeLessThan(tolerance);
  console.log(JSON.stringify({ fixed16: { points: n, cageVertices: c, cageTriangles: t, worstOverDiagonal: Math.max(stretched, squeezed) / diag } }));
  expect(errors).toEqual([]);
});
