// GPU frames (web/app/gpu_frames.ts) in SwiftShader's WebGL2, on man (no texture coordinates)
// and on Spot (its UV seams split vertices for the view: the GPU pass evaluates the seam copies
// too). Each opened with ?frames=gpu, the Precision menu set to fixed16 (real input), two keys
// (the rest pose at 0 s; at 2 s the cage stretched along x by the Stretch x field and one vertex
// dragged with the mouse). At 5 times between the keys the mesh the GPU evaluated is read back
// (cageApp.meshPositions: the N mesh vertices in file order) and compared with the CPU mesh
// computed here, in Node, independently: rest + W · (cage(t) − restCage) with W the wasm
// kernel's MVC weights of the file's points and cage (float64), cage(t) the page's displayed
// cage. Agreement within 1e-4 of the diagonal (the fixed16 store's own error is ≈ 1.4e-4 of the
// cage's displacement); the mesh did move; the picture is drawn. For Spot the picture is also
// compared with the same steps played on the CPU path (?frames=cpu): the covered pixels must
// match and few pixels' shades may differ much (flat against vertex-normal shading), which
// fails when a seam copy is left behind (its triangles stretch to where it stays).
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { expect, test, type Page } from '@playwright/test';
import { openApp, nonBackgroundFraction } from './support/page';
import { clickableVertices, diagonal, projectCage, view } from './support/cage_gestures';
import { loadCoreModule } from '../../web/core/wasm_module';
import { computeWeights } from '../../web/core/mvc';
import { parseObj } from '../../web/core/obj_parser';
import { layoutForGltf } from '../../web/core/gltf/vertex_layout';

const sample = (f: string) => fileURLToPath(new URL('../../public/samples/' + f, import.meta.url));
const TIMES = [0.3, 0.7, 1, 1.37, 1.85];

/** Opens `sampleId` on `frames`, sets fixed16 and makes the two keys (see the top); returns the rest mesh shown before them. */
async function openWithTwoKeys(page: Page, sampleId: string, frames: 'gpu' | 'cpu'): Promise<number[]> {
  await openApp(page, `?sample=${sampleId}&frames=${frames}`);
  await page.locator('.lil-controller', { hasText: 'Precision' }).locator('select').selectOption({ label: 'fixed16 (2 bytes)' });
  await page.waitForFunction(() => window.cageApp.weightStore() === 'fixed16' && !window.cageApp.state().busy);
  expect(await page.evaluate(() => window.cageApp.framePath())).toBe(frames === 'gpu' ? 'GPU' : 'CPU, 1 thread');
  const rest = await page.evaluate(() => Array.from(window.cageApp.meshPositions()));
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
  return rest;
}

/**
 * Plays `page` (opened by openWithTwoKeys on the GPU) to each of TIMES and checks the read-back
 * mesh against rest + W · (cage(t) − restCage) computed here from the files.
 */
async function checkReadBack(page: Page, meshFile: string, cageFile: string): Promise<void> {
  const core = await loadCoreModule({ wasmBinary: readFileSync(fileURLToPath(new URL('../../web/core/generated/cagedeform_core.wasm', import.meta.url))) });
  const mesh = parseObj(meshFile, readFileSync(sample(meshFile)));
  const cage = parseObj(cageFile, readFileSync(sample(cageFile)));
  const n = mesh.positions.length / 3, c = cage.positions.length / 3;
  const W = computeWeights(core, mesh.positions, cage.positions, cage.triangles); // W[v * n + p]
  const diag = diagonal(mesh.positions);
  let movedMost = 0;
  for (const t of TIMES) {
    await page.evaluate((time) => window.cageApp.setTime(time), t);
    const { gpu, cageAt, path } = await page.evaluate(() => {
      const positions = Array.from(window.cageApp.meshPositions());
      return { gpu: positions, cageAt: Array.from(window.cageApp.cagePositions()), path: window.cageApp.framePath() };
    });
    expect(path).toBe('GPU');
    expect(gpu.length).toBe(3 * n); // the mesh's own vertices, not the view's seam copies
    let worst = 0, moved = 0;
    for (let p = 0; p < n; p++) {
      for (let k = 0; k < 3; k++) {
        let expected = mesh.positions[3 * p + k];
        for (let u = 0; u < c; u++) expected += W[u * n + p] * (cageAt[3 * u + k] - cage.positions[3 * u + k]);
        worst = Math.max(worst, Math.abs(gpu[3 * p + k] - expected));
        moved = Math.max(moved, Math.abs(gpu[3 * p + k] - mesh.positions[3 * p + k]));
      }
    }
    console.log(JSON.stringify({ mesh: meshFile, t, gpuVsCpuOverDiagonal: worst / diag, movedOverDiagonal: moved / diag }));
    expect(worst).toBeLessThan(1e-4 * diag);
    expect(moved).toBeGreaterThan(1e-3 * diag); // the curve eases out of the rest key: little at first
    movedMost = Math.max(movedMost, moved);
  }
  expect(movedMost).toBeGreaterThan(0.05 * diag);
}

/** The canvas after two frames, one byte a pixel: 0 the background (the corner's colour), else 1 + luminance / 2. */
async function coverage(page: Page): Promise<Uint8Array> {
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const base64 = await page.evaluate(() => {
    const source = document.querySelector('#viewport canvas') as HTMLCanvasElement;
    const copy = document.createElement('canvas');
    copy.width = source.width;
    copy.height = source.height;
    const context = copy.getContext('2d')!;
    context.drawImage(source, 0, 0);
    const { data } = context.getImageData(0, 0, copy.width, copy.height);
    const out = new Uint8Array(data.length / 4);
    for (let i = 0; i < out.length; i++) {
      const [r, g, b] = [data[4 * i], data[4 * i + 1], data[4 * i + 2]];
      const background = Math.abs(r - data[0]) + Math.abs(g - data[1]) + Math.abs(b - data[2]) <= 24;
      out[i] = background ? 0 : 1 + Math.round((0.3 * r + 0.59 * g + 0.11 * b) / 2);
    }
    let text = '';
    for (let i = 0; i < out.length; i += 0x8000) text += String.fromCharCode(...out.subarray(i, i + 0x8000));
    return btoa(text);
  });
  return new Uint8Array(Buffer.from(base64, 'base64'));
}

test('GPU frames read back agree with the CPU mesh within 1e-4 of the diagonal at 5 times between two keys', async ({ page }) => {
  test.setTimeout(180_000);
  const rest = await openWithTwoKeys(page, 'man', 'gpu');
  expect(rest).toEqual(Array.from(Float32Array.from(parseObj('man.obj', readFileSync(sample('man.obj'))).positions))); // bit for bit
  await checkReadBack(page, 'man.obj', 'man_cage320.obj');
  expect(await nonBackgroundFraction(page)).toBeGreaterThan(0.02);
});

test('GPU frames draw a view split at UV seams (Spot): read back within 1e-4, the picture covers what the CPU path draws', async ({ page, browser }) => {
  test.setTimeout(240_000);
  const spot = parseObj('spot.obj', readFileSync(sample('spot.obj')));
  expect(layoutForGltf(spot).seamSource.length).toBeGreaterThan(100); // the view has seam copies
  const gpuPage = page;
  expect(await openWithTwoKeys(gpuPage, 'spot', 'gpu')).toEqual(Array.from(Float32Array.from(spot.positions))); // rest, bit for bit, file order
  await checkReadBack(gpuPage, 'spot.obj', 'spot_cage200.obj');
  const cpuPage = await browser.newPage();
  await openWithTwoKeys(cpuPage, 'spot', 'cpu');
  for (const t of [1, 1.85]) {
    await gpuPage.evaluate((time) => window.cageApp.setTime(time), t);
    await cpuPage.evaluate((time) => window.cageApp.setTime(time), t);
    const [gpu, cpu] = [await coverage(gpuPage), await coverage(cpuPage)];
    let covered = 0, differing = 0, both = 0, shadedApart = 0;
    for (let i = 0; i < cpu.length; i++) {
      if (cpu[i]) covered++;
      if (!cpu[i] !== !gpu[i]) differing++;
      else if (cpu[i] && (both++, Math.abs(cpu[i] - gpu[i]) > 16)) shadedApart++; // luminance 32 of 255 apart
    }
    const figures = { t, cpuCovered: covered / cpu.length, coverageMismatchOverCovered: differing / covered, shadedApartOverBoth: shadedApart / both };
    console.log(JSON.stringify(figures));
    expect(figures.cpuCovered).toBeGreaterThan(0.02);
    expect(figures.coverageMismatchOverCovered).toBeLessThan(0.01);
    // Flat (GPU) against vertex-normal (CPU) shading: 0.11–0.14% of the pixels here; seam copies
    // left at rest (the pass run over the N points only) stretch their triangles: 1.9–2.7%.
    expect(figures.shadedApartOverBoth).toBeLessThan(0.006);
  }
  await cpuPage.close();
});
