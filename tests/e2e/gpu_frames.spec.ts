// GPU frames (web/app/gpu_frames.ts) in SwiftShader's WebGL2: man (no texture coordinates, so
// no seam copies: GPU-drawable; Spot's UV seams keep it on the CPU) opened with ?frames=gpu, the
// Precision menu set to fixed16 (real input), two keys (the rest pose at 0 s; at 2 s the cage
// stretched along x by the Stretch x field and one vertex dragged with the mouse). At 5 times
// between the keys the mesh the GPU evaluated is read back (cageApp.meshPositions) and compared
// with the CPU mesh computed here, in Node, independently: rest + W · (cage(t) − restCage) with
// W the wasm kernel's MVC weights of the file's points and cage (float64), cage(t) the page's
// displayed cage. Agreement within 1e-4 of the diagonal (the fixed16 store's own error is
// ≈ 1.4e-4 of the cage's displacement); the mesh did move; the picture is drawn.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { expect, test } from '@playwright/test';
import { openApp, nonBackgroundFraction } from './support/page';
import { clickableVertices, diagonal, projectCage, view } from './support/cage_gestures';
import { loadCoreModule } from '../../web/core/wasm_module';
import { computeWeights } from '../../web/core/mvc';
import { parseObj } from '../../web/core/obj_parser';

const sample = (f: string) => fileURLToPath(new URL('../../public/samples/' + f, import.meta.url));

test('GPU frames read back agree with the CPU mesh within 1e-4 of the diagonal at 5 times between two keys', async ({ page }) => {
  test.setTimeout(180_000);
  await openApp(page, '?sample=man&frames=gpu');
  await page.locator('.lil-controller', { hasText: 'Precision' }).locator('select').selectOption({ label: 'fixed16 (2 bytes)' });
  await page.waitForFunction(() => window.cageApp.weightStore() === 'fixed16' && !window.cageApp.state().busy);
  expect(await page.evaluate(() => window.cageApp.framePath())).toBe('GPU');

  const core = await loadCoreModule({ wasmBinary: readFileSync(fileURLToPath(new URL('../../web/core/generated/cagedeform_core.wasm', import.meta.url))) });
  const mesh = parseObj('man.obj', readFileSync(sample('man.obj')));
  const cage = parseObj('man_cage320.obj', readFileSync(sample('man_cage320.obj')));
  const n = mesh.positions.length / 3, c = cage.positions.length / 3;
  const W = computeWeights(core, mesh.positions, cage.positions, cage.triangles); // W[v * n + p]
  const diag = diagonal(mesh.positions);
  const restShown = await page.evaluate(() => Array.from(window.cageApp.meshPositions()));
  expect(restShown).toEqual(Array.from(Float32Array.from(mesh.positions))); // the rest pose, bit for bit

  await page.mouse.move(20, 20);
  await page.keyboard.press('k');
  await page.evaluate(() => window.cageApp.setTime(2));
  const field = page.locator('.lil-controller', { hasText: 'Stretch x' }).locator('input');
  await field.click();
  await field.press('Control+a');
  await field.pressSequentially('1.5');
  await field.press('Enter');
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  const shown = await page.evaluate(() => Array.from(window.cageApp.cagePositions()));
  const screen = await projectCage(page);
  const { eye } = await view(page);
  const size = page.viewportSize()!;
  const v = clickableVertices(shown, screen, eye, size.width, size.height)[0];
  await page.mouse.move(screen[v].x, screen[v].y);
  await page.mouse.down();
  await page.mouse.move(screen[v].x + 50, screen[v].y - 35, { steps: 4 });
  await page.mouse.up();
  await page.mouse.move(20, 20);
  await page.keyboard.press('k');
  expect(await page.evaluate(() => window.cageApp.keys().length)).toBe(2);

  let movedMost = 0;
  for (const t of [0.3, 0.7, 1, 1.37, 1.85]) {
    await page.evaluate((time) => window.cageApp.setTime(time), t);
    const { gpu, cageAt, path } = await page.evaluate(() => {
      const positions = Array.from(window.cageApp.meshPositions());
      return { gpu: positions, cageAt: Array.from(window.cageApp.cagePositions()), path: window.cageApp.framePath() };
    });
    expect(path).toBe('GPU');
    let worst = 0, moved = 0;
    for (let p = 0; p < n; p++) {
      for (let k = 0; k < 3; k++) {
        let expected = mesh.positions[3 * p + k];
        for (let u = 0; u < c; u++) expected += W[u * n + p] * (cageAt[3 * u + k] - cage.positions[3 * u + k]);
        worst = Math.max(worst, Math.abs(gpu[3 * p + k] - expected));
        moved = Math.max(moved, Math.abs(gpu[3 * p + k] - mesh.positions[3 * p + k]));
      }
    }
    console.log(JSON.stringify({ t, gpuVsCpuOverDiagonal: worst / diag, movedOverDiagonal: moved / diag }));
    expect(worst).toBeLessThan(1e-4 * diag);
    expect(moved).toBeGreaterThan(1e-3 * diag); // the curve eases out of the rest key: little at first
    movedMost = Math.max(movedMost, moved);
  }
  expect(movedMost).toBeGreaterThan(0.05 * diag);
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  expect(await nonBackgroundFraction(page)).toBeGreaterThan(0.02);
});
