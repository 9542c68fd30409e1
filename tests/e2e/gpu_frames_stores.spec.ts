// GPU frames (web/app/gpu_frames.ts) for every coordinate type and store besides MVC in fixed16
// (gpu_frames.spec.ts): MVC in float32 and float16, Green in float32, float16 and fixed16, on
// Spot (UV seams: the view has seam copies) in SwiftShader; and Green in float32 on man, whose
// 482 rows × 17,495 points span 3 texture layers (the uploads and reads across layer bounds). Each opened with ?frames=gpu, the
// Coordinates and Precision menus set (real input), two keys (support/gpu_frames.ts). At 5 times
// between the keys the read-back mesh is compared with one computed here in Node, in float64:
//   MVC:   rest + Σ_c W_c (v'_c − v_c), W the wasm kernel's MVC weights of the file's points;
//   Green: rest + Σ_c φ_c (v'_c − v_c) + Σ_t ψ_t (s_t n'_t − n_t), φ and ψ the wasm kernel's
//          Green coordinates, s n' written here from Lipman et al. 2008 (not the app's code),
// within 1e-4 of the diagonal; the mesh did move, and the GPU normals are vertex_normals.ts's
// of the read-back positions.
import { expect, test } from '@playwright/test';
import { diagonal } from './support/cage_gestures';
import { TIMES, coreWasm, frameAt, maxNormalAngle, openWithTwoKeys, sampleBytes, type Binding } from './support/gpu_frames';
import { loadCoreModule } from '../../web/core/wasm_module';
import { computeWeights } from '../../web/core/mvc';
import { computeGreenCoordinates } from '../../web/core/green';
import { parseObj } from '../../web/core/obj_parser';
import { computeVertexNormals } from '../../web/core/vertex_normals';

const MESHES = { spot: ['spot.obj', 'spot_cage200.obj'], man: ['man.obj', 'man_cage320.obj'] } as const;
type Parsed = ReturnType<typeof parseObj>;

type V = [number, number, number];
const sub = (p: ArrayLike<number>, i: number, j: number): V => [p[3 * i] - p[3 * j], p[3 * i + 1] - p[3 * j + 1], p[3 * i + 2] - p[3 * j + 2]];
const dot = (a: V, b: V) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: V, b: V): V => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

/** s_t n'_t of every face for `posed` (outward unit normal, Lipman et al.'s stretch s), T×3. */
function stretchedNormals(cage: Parsed, rest: ArrayLike<number>, posed: ArrayLike<number>): Float64Array {
  const t = cage.triangles, faces = t.length / 3, out = new Float64Array(3 * faces);
  let volume = 0;
  for (let f = 0; f < faces; f++) volume += dot(sub(rest, t[3 * f], 0), cross(sub(rest, t[3 * f + 1], t[3 * f]), sub(rest, t[3 * f + 2], t[3 * f])));
  const sign = volume > 0 ? 1 : -1;
  for (let f = 0; f < faces; f++) {
    const [a, b, cc] = [t[3 * f], t[3 * f + 1], t[3 * f + 2]];
    const u = sub(rest, b, a), v = sub(rest, cc, a), u2 = sub(posed, b, a), v2 = sub(posed, cc, a);
    const area = Math.hypot(...cross(u, v)) / 2;
    const s = Math.sqrt(dot(u2, u2) * dot(v, v) - 2 * dot(u2, v2) * dot(u, v) + dot(v2, v2) * dot(u, u)) / (Math.sqrt(8) * area);
    const normal = cross(u2, v2), length = Math.hypot(...normal);
    for (let k = 0; k < 3; k++) out[3 * f + k] = (sign * s * normal[k]) / length;
  }
  return out;
}

const CASES: (Binding & { sample: keyof typeof MESHES })[] = [
  { sample: 'spot', coordinates: 'MVC', precision: 'float32 (4 bytes)' },
  { sample: 'spot', coordinates: 'MVC', precision: 'float16 (2 bytes)' },
  { sample: 'spot', coordinates: 'Green', precision: 'float32 (4 bytes)' },
  { sample: 'spot', coordinates: 'Green', precision: 'float16 (2 bytes)' },
  { sample: 'spot', coordinates: 'Green', precision: 'fixed16 (2 bytes)' },
  { sample: 'man', coordinates: 'Green', precision: 'float32 (4 bytes)' },
];

for (const binding of CASES) {
  test(`GPU frames of ${binding.coordinates} in ${binding.precision.split(' ')[0]} on ${binding.sample} read back within 1e-4 of the diagonal at 5 times between two keys`, async ({ page }) => {
    test.setTimeout(240_000);
    const [mesh, cage] = MESHES[binding.sample].map((f) => parseObj(f, sampleBytes(f)));
    const n = mesh.positions.length / 3, c = cage.positions.length / 3, faces = cage.triangles.length / 3;
    await openWithTwoKeys(page, binding.sample, 'gpu', binding);
    expect(await page.evaluate(() => window.cageApp.coordinates())).toBe(binding.coordinates.toLowerCase());
    const core = await loadCoreModule({ wasmBinary: coreWasm() });
    const green = binding.coordinates === 'Green';
    // Rows × N, element-major: MVC C weight rows; Green φ rows then ψ rows.
    const rows = green ? computeGreenCoordinates(core, mesh.positions, cage.positions, cage.triangles) : computeWeights(core, mesh.positions, cage.positions, cage.triangles);
    const diag = diagonal(mesh.positions), restFaces = green ? stretchedNormals(cage, cage.positions, cage.positions) : null;
    const ofGpu = new Float32Array(3 * n);
    let movedMost = 0;
    for (const t of TIMES) {
      const { positions: gpu, normals, cage: posed, path } = await frameAt(page, t);
      expect(path).toBe('GPU');
      const vectors = new Float64Array(3 * (green ? c + faces : c));
      for (let i = 0; i < 3 * c; i++) vectors[i] = posed[i] - cage.positions[i];
      if (restFaces) {
        const now = stretchedNormals(cage, cage.positions, posed);
        for (let i = 0; i < 3 * faces; i++) vectors[3 * c + i] = now[i] - restFaces[i];
      }
      let worst = 0, moved = 0;
      for (let p = 0; p < n; p++) {
        for (let k = 0; k < 3; k++) {
          let e = mesh.positions[3 * p + k];
          for (let r = 0; r < vectors.length / 3; r++) e += rows[r * n + p] * vectors[3 * r + k];
          worst = Math.max(worst, Math.abs(gpu[3 * p + k] - e));
          moved = Math.max(moved, Math.abs(gpu[3 * p + k] - mesh.positions[3 * p + k]));
        }
      }
      computeVertexNormals(gpu, mesh.triangles, ofGpu);
      const normalsPass = maxNormalAngle(normals, ofGpu);
      console.log(JSON.stringify({ ...binding, t, gpuVsCpuOverDiagonal: worst / diag, movedOverDiagonal: moved / diag, normalsPassRad: normalsPass }));
      expect(worst).toBeLessThan(1e-4 * diag);
      expect(moved).toBeGreaterThan(1e-3 * diag);
      expect(normalsPass).toBeLessThan(1e-5);
      movedMost = Math.max(movedMost, moved);
    }
    expect(movedMost).toBeGreaterThan(0.05 * diag);
  });
}
