// GPU frames (web/app/gpu_frames.ts) in SwiftShader's WebGL2, MVC weights in the fixed16 store,
// on man (no texture coordinates) and on Spot (its UV seams split vertices for the view: both
// GPU passes evaluate the seam copies too). Each opened with ?frames=gpu, fixed16 chosen in the
// Precision menu, two keys made by real input (support/gpu_frames.ts). At 5 times between the
// keys the mesh the GPU evaluated is read back (cageApp.meshPositions: the N mesh vertices in
// file order) and compared with the mesh computed here, in Node, independently: rest +
// W · (cage(t) − restCage) with W the wasm kernel's MVC weights of the file's points and cage
// (float64), cage(t) the page's displayed cage. Agreement within 1e-4 of the diagonal (the
// fixed16 store's own error is ≈ 1.4e-4 of the cage's displacement); the mesh did move.
// The GPU's normals (cageApp.meshNormals, read back) are compared with vertex_normals.ts (the
// CPU's definition) of the read-back positions — the normals pass alone, to float32 rounding —
// and of the Node mesh — what the CPU path would shade, where the fixed16 store's position
// error tilts small triangles. Spot is also played on the CPU path (?frames=cpu): its mesh and
// normals (the CPU's fixed16 pass, the wasm normals) against the GPU's, and the pictures, lit by
// each path's own normals: the covered pixels and their colours must match, which fails with
// flat shading (0.11% of the pixels 32 of 255 apart) and when a seam copy is left behind.
import { expect, test, type Page } from '@playwright/test';
import { canvasPixels, isBackground, nonBackgroundFraction } from './support/page';
import { diagonal, maxAbsDiff } from './support/cage_gestures';
import { TIMES, coreWasm, frameAt, maxNormalAngle, openWithTwoKeys, sampleBytes } from './support/gpu_frames';
import { loadCoreModule } from '../../web/core/wasm_module';
import { computeWeights } from '../../web/core/mvc';
import { parseObj } from '../../web/core/obj_parser';
import { computeVertexNormals } from '../../web/core/vertex_normals';
import { layoutForGltf } from '../../web/core/gltf/vertex_layout';

const FIXED16 = { coordinates: 'MVC', precision: 'fixed16 (2 bytes)' } as const;

/**
 * Plays `page` (opened by openWithTwoKeys on the GPU) to each of TIMES and checks the read-back
 * mesh and normals against rest + W · (cage(t) − restCage) computed here from the files.
 */
async function checkReadBack(page: Page, meshFile: string, cageFile: string): Promise<void> {
  const core = await loadCoreModule({ wasmBinary: coreWasm() });
  const mesh = parseObj(meshFile, sampleBytes(meshFile));
  const cage = parseObj(cageFile, sampleBytes(cageFile));
  const n = mesh.positions.length / 3, c = cage.positions.length / 3;
  const W = computeWeights(core, mesh.positions, cage.positions, cage.triangles); // W[v * n + p]
  const diag = diagonal(mesh.positions);
  const expected = new Float64Array(3 * n), ofGpu = new Float32Array(3 * n), ofExpected = new Float32Array(3 * n);
  let movedMost = 0;
  for (const t of TIMES) {
    const { positions: gpu, normals, cage: cageAt, path } = await frameAt(page, t);
    expect(path).toBe('GPU');
    expect(gpu.length).toBe(3 * n); // the mesh's own vertices, not the view's seam copies
    let worst = 0, moved = 0;
    for (let p = 0; p < n; p++) {
      for (let k = 0; k < 3; k++) {
        let e = mesh.positions[3 * p + k];
        for (let u = 0; u < c; u++) e += W[u * n + p] * (cageAt[3 * u + k] - cage.positions[3 * u + k]);
        expected[3 * p + k] = e;
        worst = Math.max(worst, Math.abs(gpu[3 * p + k] - e));
        moved = Math.max(moved, Math.abs(gpu[3 * p + k] - mesh.positions[3 * p + k]));
      }
    }
    computeVertexNormals(gpu, mesh.triangles, ofGpu);
    computeVertexNormals(expected, mesh.triangles, ofExpected);
    const normalsPass = maxNormalAngle(normals, ofGpu), againstCpuMesh = maxNormalAngle(normals, ofExpected);
    console.log(JSON.stringify({ mesh: meshFile, t, gpuVsCpuOverDiagonal: worst / diag, movedOverDiagonal: moved / diag, normalsPassRad: normalsPass, normalsVsCpuMeshRad: againstCpuMesh }));
    expect(worst).toBeLessThan(1e-4 * diag);
    expect(moved).toBeGreaterThan(1e-3 * diag); // the curve eases out of the rest key: little at first
    expect(normalsPass).toBeLessThan(1e-5); // measured ≤ 6e-7
    expect(againstCpuMesh).toBeLessThan(2e-2); // measured ≤ 1.05e-2 on man (small triangles), 8.1e-4 on Spot
    movedMost = Math.max(movedMost, moved);
  }
  expect(movedMost).toBeGreaterThan(0.05 * diag);
}

test('GPU frames read back agree with the CPU mesh within 1e-4 of the diagonal at 5 times between two keys, normals too', async ({ page }) => {
  test.setTimeout(180_000);
  const rest = await openWithTwoKeys(page, 'man', 'gpu', FIXED16);
  expect(rest).toEqual(Array.from(Float32Array.from(parseObj('man.obj', sampleBytes('man.obj')).positions))); // bit for bit
  await checkReadBack(page, 'man.obj', 'man_cage320.obj');
  expect(await nonBackgroundFraction(page)).toBeGreaterThan(0.02);
});

test('GPU frames draw a view split at UV seams (Spot): read back within 1e-4, lit like the CPU path, pixel for pixel', async ({ page, browser }) => {
  test.setTimeout(240_000);
  const spot = parseObj('spot.obj', sampleBytes('spot.obj'));
  expect(layoutForGltf(spot).seamSource.length).toBeGreaterThan(100); // the view has seam copies
  const gpuPage = page;
  expect(await openWithTwoKeys(gpuPage, 'spot', 'gpu', FIXED16)).toEqual(Array.from(Float32Array.from(spot.positions))); // rest, bit for bit, file order
  await checkReadBack(gpuPage, 'spot.obj', 'spot_cage200.obj');
  const cpuPage = await browser.newPage();
  await openWithTwoKeys(cpuPage, 'spot', 'cpu', FIXED16);
  const diag = diagonal(spot.positions);
  for (const t of [1, 1.85]) {
    // The CPU path's own mesh and normals (its fixed16 pass, the wasm normals) against the GPU's.
    const [onGpu, onCpu] = [await frameAt(gpuPage, t), await frameAt(cpuPage, t)];
    const meshes = { t, positionsApartOverDiagonal: maxAbsDiff(onGpu.positions, onCpu.positions) / diag, normalsApartRad: maxNormalAngle(onGpu.normals, onCpu.normals) };
    console.log(JSON.stringify(meshes));
    expect(meshes.positionsApartOverDiagonal).toBeLessThan(1e-4);
    expect(meshes.normalsApartRad).toBeLessThan(5e-4); // measured ≤ 8.6e-5
    const [gpu, cpu] = [await canvasPixels(gpuPage), await canvasPixels(cpuPage)];
    let covered = 0, differing = 0, both = 0, apart = 0, worst = 0;
    for (let i = 0; i < cpu.length; i += 4) {
      const inCpu = !isBackground(cpu, i), inGpu = !isBackground(gpu, i);
      if (inCpu) covered++;
      if (inCpu !== inGpu) differing++;
      else if (inCpu) {
        both++;
        const d = Math.max(Math.abs(cpu[i] - gpu[i]), Math.abs(cpu[i + 1] - gpu[i + 1]), Math.abs(cpu[i + 2] - gpu[i + 2]));
        worst = Math.max(worst, d);
        if (d > 8) apart++;
      }
    }
    const figures = { t, cpuCovered: covered / (cpu.length / 4), coverageMismatchOverCovered: differing / covered, colourApartOverBoth: apart / both, worstChannelDifference: worst };
    console.log(JSON.stringify(figures));
    expect(figures.cpuCovered).toBeGreaterThan(0.02);
    expect(figures.coverageMismatchOverCovered).toBeLessThan(0.01);
    expect(figures.colourApartOverBoth).toBeLessThan(0.001);
  }
  await cpuPage.close();
});
