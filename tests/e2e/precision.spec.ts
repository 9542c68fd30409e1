// The Deform folder's Precision (the weight store, weight_store.ts) through the real panel:
// each choice binds again keeping the pose, the status line names the store, the weights read
// back from the store differ from float32's by its rounding only, and the mesh shown is
// rest + Σ w_c (cage_c − rest_c) of those stored weights (computed here); a reload keeps the
// choice (the saved session records it).
import { expect, test, type Page } from '@playwright/test';
import { openApp, positions } from './support/page';
import { diagonal, maxAbsDiff } from './support/cage_gestures';

const controller = (page: Page, name: string) => page.locator('.lil-controller', { hasText: name });
const store = (page: Page) => page.evaluate(() => window.cageApp.weightStore());
const weights = (page: Page) => page.evaluate(() => Array.from(window.cageApp.coordinateValues()!.values));

/** rest + Σ_c w[c][p] (cage_c − restCage_c) for every point p. */
function displaced(rest: number[], w: number[], cage: number[], restCage: number[]): number[] {
  const n = rest.length / 3, c = cage.length / 3, out = rest.slice();
  for (let v = 0; v < c; v++) {
    const d = [0, 1, 2].map((k) => cage[3 * v + k] - restCage[3 * v + k]);
    for (let p = 0; p < n; p++) for (let k = 0; k < 3; k++) out[3 * p + k] += w[v * n + p] * d[k];
  }
  return out;
}

test('Precision binds again in the chosen store, keeps the pose, and the mesh follows the stored weights', async ({ page }) => {
  await openApp(page);
  expect(await store(page)).toBe('float32'); // Spot's 1.1 MiB: 'auto' keeps float32
  const restMesh = await positions(page, 'mesh');
  const restCage = await positions(page, 'cage');
  const float32 = await weights(page);
  const diag = diagonal(restMesh);

  const stretch = controller(page, 'Stretch y').locator('input');
  await stretch.fill('1.4');
  await stretch.press('Enter');
  await expect.poll(() => positions(page, 'cage').then((c) => maxAbsDiff(c, restCage))).toBeGreaterThan(1e-3 * diag);
  const posed = await positions(page, 'cage');

  for (const [label, name, rounding] of [['float16 (2 bytes)', 'float16', 2 ** -11], ['fixed16 (2 bytes)', 'fixed16', 2 ** -15], ['auto', 'float32', 0]] as const) {
    await controller(page, 'Precision').locator('select').selectOption({ label: label === 'auto' ? 'auto (fixed16 above 128 MiB)' : label });
    await expect.poll(() => store(page), { timeout: 30_000 }).toBe(name);
    await page.evaluate(() => window.cageApp.ready());
    await expect(page.locator('#status')).toContainText(new RegExp(`bound 2930×\\d+, mean value \\([\\d.]+ MiB, ${name}\\)`));
    expect(await positions(page, 'cage')).toEqual(posed);
    const stored = await weights(page);
    // float16 rounds each weight to 2^-11 of itself; fixed16 to half a step of its block's largest (≤ 1).
    const worst = maxAbsDiff(stored, float32);
    if (name === 'float32') expect(worst).toBe(0);
    else {
      expect(worst).toBeGreaterThan(0);
      expect(worst).toBeLessThanOrEqual(rounding * 1.01);
    }
    const shown = await positions(page, 'mesh'), expected = displaced(restMesh, stored, posed, restCage);
    if (name !== 'fixed16') expect(maxAbsDiff(shown, expected)).toBeLessThan(1e-6 * diag);
    else {
      // fixed16 also rounds each frame's coefficients: within the header's bound, point by point.
      const bounds = fixed16Bounds(stored, posed, restCage);
      const ratio = Math.max(...shown.map((x, i) => Math.abs(x - expected[i]) / (bounds[Math.floor(i / 3)] + 1e-6 * diag)));
      expect(ratio).toBeLessThanOrEqual(1);
    }
  }

  // The saved session keeps the choice: a reload binds in float16 again, and the panel says so.
  await controller(page, 'Precision').locator('select').selectOption({ label: 'float16 (2 bytes)' });
  await expect.poll(() => store(page), { timeout: 30_000 }).toBe('float16');
  await page.waitForTimeout(1000); // the session is saved 400 ms after the last change
  await page.reload();
  await page.waitForFunction(() => 'cageApp' in window);
  await page.evaluate(() => window.cageApp.ready());
  expect(await store(page)).toBe('float16');
  expect(await positions(page, 'cage')).toEqual(posed);
  await expect(controller(page, 'Precision').locator('select')).toHaveValue(/float16/);
});

/**
 * (2^-16 + 2^-13) · Σ_c M_c |cage_c − rest_c| per point (wasm/src/mvc/fixed16_weights.h), M_c
 * the largest |w_c| in the point's block of 1,024 points, with the largest axis of each move.
 */
function fixed16Bounds(w: number[], cage: number[], restCage: number[]): number[] {
  const c = cage.length / 3, n = w.length / c, block = 1024, bounds = new Array<number>(n).fill(0);
  for (let v = 0; v < c; v++) {
    const move = Math.max(...[0, 1, 2].map((k) => Math.abs(cage[3 * v + k] - restCage[3 * v + k])));
    for (let first = 0; first < n; first += block) {
      const end = Math.min(n, first + block);
      let largest = 0;
      for (let p = first; p < end; p++) largest = Math.max(largest, Math.abs(w[v * n + p]));
      for (let p = first; p < end; p++) bounds[p] += (2 ** -16 + 2 ** -13) * largest * move;
    }
  }
  return bounds;
}
