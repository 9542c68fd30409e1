import { expect, test } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { appState, openApp, positions } from './support/page';
import { loadCoreModule } from '../../web/core/wasm_module';
import { evaluateCage, generateCage } from '../../web/core/cage';
import { readMeshFile } from '../support/read_mesh';

test('Generate cage builds an enclosing cage, binds it, and the mesh deforms with it', async ({ page }) => {
  await openApp(page);
  const rest = await positions(page, 'mesh');
  const targetFaces = page.locator('.lil-controller', { hasText: 'Target faces' }).locator('input');
  await targetFaces.fill('300');
  await targetFaces.press('Enter');
  await page.locator('.lil-controller', { hasText: 'Generate cage' }).locator('button').click();
  // The previous cage stays until the new one is ready.
  expect((await appState(page)).cage?.name).toBe('spot_cage200.obj');
  await page.waitForFunction(() => window.cageApp.state().cage?.source === 'generated');
  await page.evaluate(() => window.cageApp.ready());
  const state = await appState(page);
  expect(state.error).toBeNull();
  expect(state.cage!.triangleCount).toBeGreaterThan(150);
  expect(state.cage!.triangleCount).toBeLessThan(600);

  const report = page.locator('.cage-report');
  await expect(report).toContainText('closed yes · manifold yes · outward yes');
  await expect(report).toContainText('inside: 100.00% of 2930 mesh vertices');
  await expect(report).toContainText('cage–mesh intersecting pairs: 0');
  // Tightness figures: positive distances, the Hausdorff one above the mean, more volume than the mesh.
  const tight = (await report.innerText()).match(/mean distance ([\d.]+), Hausdorff ([\d.]+) of the diagonal; volume ×([\d.]+)/);
  expect(tight).not.toBeNull();
  const [mean, hausdorff, volume] = tight!.slice(1).map(Number);
  expect(mean).toBeGreaterThan(0);
  expect(hausdorff).toBeGreaterThan(mean);
  expect(volume).toBeGreaterThan(1);
  // The figures are those of the whole check, measured here in Node on the same mesh and cage
  // (the page takes the cage side from the generator's own measure and runs only the mesh side).
  const core = await loadCoreModule({ wasmBinary: readFileSync(fileURLToPath(new URL('../../web/core/generated/cagedeform_core.wasm', import.meta.url))) });
  const mesh = readMeshFile(fileURLToPath(new URL('../fixtures/spot.obj', import.meta.url)));
  const generated = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 300 });
  expect(Array.from(generated.positions)).toEqual(await page.evaluate(() => Array.from(window.cageApp.cagePositionsExact())));
  const whole = evaluateCage(core, mesh.positions, mesh.triangles, generated.positions, generated.triangles);
  expect([mean.toFixed(4), hausdorff.toFixed(4), volume.toFixed(2)]).toEqual([whole.meanDistance.toFixed(4), whole.hausdorff.toFixed(4), whole.volumeRatio.toFixed(2)]);

  // At rest the new binding reproduces the mesh; a stretch then moves it.
  const bound = await positions(page, 'mesh');
  let worst = 0;
  for (let i = 0; i < rest.length; i++) worst = Math.max(worst, Math.abs(rest[i] - bound[i]));
  expect(worst).toBeLessThan(1e-5 * 2);
  const stretch = page.locator('.lil-controller', { hasText: 'Stretch y' }).locator('input');
  await stretch.fill('1.5');
  await stretch.press('Enter');
  await expect.poll(async () => (await positions(page, 'mesh'))[1]).not.toBe(bound[1]);
});

test('the Cage folder shows one size field, the one Cage size by chooses', async ({ page }) => {
  await openApp(page);
  const field = (name: string) => page.locator('.lil-controller', { hasText: name }).filter({ has: page.locator('input') });
  const chooser = page.locator('.lil-controller', { hasText: 'Cage size by' }).locator('select');
  await expect(chooser).toBeVisible();
  await expect(field('Target faces')).toBeVisible();
  await expect(field('Sparseness s_F')).toBeHidden();
  await chooser.selectOption({ label: 'Sparseness s_F' });
  await expect(field('Sparseness s_F')).toBeVisible();
  await expect(field('Target faces')).toBeHidden();
  await chooser.selectOption({ label: 'Target faces' });
  await expect(field('Target faces')).toBeVisible();
  await expect(field('Sparseness s_F')).toBeHidden();
});

test('Symmetry Mirror X generates a cage whose vertices are mirrored about the mesh box centre plane', async ({ page }) => {
  await openApp(page);
  const mesh = await positions(page, 'mesh');
  const targetFaces = page.locator('.lil-controller', { hasText: 'Target faces' }).locator('input');
  await targetFaces.fill('300');
  await targetFaces.press('Enter');
  await page.locator('.lil-controller', { hasText: 'Symmetry' }).locator('select').selectOption({ label: 'Mirror X' });
  await page.locator('.lil-controller', { hasText: 'Generate cage' }).locator('button').click();
  await page.waitForFunction(() => window.cageApp.state().cage?.source === 'generated');
  await page.evaluate(() => window.cageApp.ready());
  expect((await appState(page)).error).toBeNull();
  const report = page.locator('.cage-report');
  await expect(report).toContainText('300 target faces, symmetric in x');
  await expect(report).toContainText('inside: 100.00% of 2930 mesh vertices');
  await expect(report).toContainText('cage–mesh intersecting pairs: 0');
  // Pairs are exact reflections across x = the centre of the mesh's box (up to rounding).
  let lo = Infinity, hi = -Infinity, diagonal = 0;
  const box = [0, 1, 2].map((k) => {
    let a = Infinity, b = -Infinity;
    for (let i = k; i < mesh.length; i += 3) { a = Math.min(a, mesh[i]); b = Math.max(b, mesh[i]); }
    return [a, b];
  });
  [lo, hi] = box[0];
  for (const [a, b] of box) diagonal += (b - a) ** 2;
  diagonal = Math.sqrt(diagonal);
  const cage = await positions(page, 'cage');
  const n = cage.length / 3;
  let paired = 0;
  for (let v = 0; v < n; v++) {
    const rx = lo + hi - cage[3 * v];
    let best = Infinity;
    for (let u = 0; u < n; u++) best = Math.min(best, Math.hypot(cage[3 * u] - rx, cage[3 * u + 1] - cage[3 * v + 1], cage[3 * u + 2] - cage[3 * v + 2]));
    if (best <= 1e-9 * diagonal) paired++;
  }
  expect(paired / n).toBeGreaterThanOrEqual(0.95);
});

test('the Generator list picks the version the next Generate cage uses: 7 gives generator 7 cage, bit for bit', async ({ page }) => {
  await openApp(page);
  const targetFaces = page.locator('.lil-controller', { hasText: 'Target faces' }).locator('input');
  await targetFaces.fill('300');
  await targetFaces.press('Enter');
  const generator = page.locator('.lil-controller', { hasText: 'Generator' }).locator('select');
  await expect(generator.locator('option:checked')).toHaveText('6 (standard)');
  await generator.selectOption({ label: '7 (tighter, about 2× slower)' });
  await page.locator('.lil-controller', { hasText: 'Generate cage' }).locator('button').click();
  await page.waitForFunction(() => window.cageApp.state().cage?.source === 'generated');
  await page.evaluate(() => window.cageApp.ready());
  expect((await appState(page)).error).toBeNull();
  await expect(page.locator('.cage-report')).toContainText('300 target faces, generator 7');
  const core = await loadCoreModule({ wasmBinary: readFileSync(fileURLToPath(new URL('../../web/core/generated/cagedeform_core.wasm', import.meta.url))) });
  const mesh = readMeshFile(fileURLToPath(new URL('../fixtures/spot.obj', import.meta.url)));
  const page7 = await page.evaluate(() => Array.from(window.cageApp.cagePositionsExact()));
  expect(page7).toEqual(Array.from(generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 300, generator: 7 }).positions));
  expect(page7).not.toEqual(Array.from(generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 300 }).positions));
});
