// Green coordinates through the wasm module in Node, on every fixture pair: Σφ = 1 inside,
// linear precision, similarity reproduction, less angle distortion than MVC under a 2×
// stretch, finite values next to faces, the optimized kernel against the paper's Algorithm 1,
// and the worker handler's sliced binding against one call.
import { describe, expect, it } from 'vitest';
import { computeGreenCoordinates, computeGreenCoordinatesReference, greenFaceVectors } from '../../web/core/green';
import { computeWeights } from '../../web/core/mvc';
import { bindPoints } from '../../web/core/core_handlers';
import { GreenInterpolator } from '../../web/core/green_interpolator';
import { pairedRowOrder } from '../../web/core/row_pairing';
import { ALL_WEIGHT_STORES, FIXED16_BLOCK_POINTS } from '../../web/core/weight_store';
import { fixturePath, loadCoreForTests } from './support/load_core';
import { readMeshFile } from '../support/read_mesh';

const PAIRS = [
  ['spot', 'spot_cage200'], ['cow', 'cow_lazycage200'], ['camel', 'camel_lazycage500'],
  ['man', 'man_cage320'], ['diplodocus', 'diplodocus_cage200'], ['bunny', 'bunny_cage200'],
] as const;

function diagonal(xyz: Float64Array): number {
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < xyz.length; i++) {
    lo[i % 3] = Math.min(lo[i % 3], xyz[i]);
    hi[i % 3] = Math.max(hi[i % 3], xyz[i]);
  }
  return Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

/** Every `step`-th vertex. */
function every(xyz: Float64Array, step: number): Float64Array {
  const out: number[] = [];
  for (let p = 0; p < xyz.length / 3; p += step) out.push(xyz[3 * p], xyz[3 * p + 1], xyz[3 * p + 2]);
  return new Float64Array(out);
}

/** Generalized winding number > 1/2 (sum of Van Oosterom–Strackee solid angles), in plain JS. */
function inside(points: Float64Array, cage: Float64Array, triangles: Int32Array): boolean[] {
  const out: boolean[] = [];
  for (let p = 0; p < points.length; p += 3) {
    let total = 0;
    for (let t = 0; t < triangles.length; t += 3) {
      const a = [0, 1, 2].map((k) => cage[3 * triangles[t] + k] - points[p + k]);
      const b = [0, 1, 2].map((k) => cage[3 * triangles[t + 1] + k] - points[p + k]);
      const c = [0, 1, 2].map((k) => cage[3 * triangles[t + 2] + k] - points[p + k]);
      const la = Math.hypot(...a), lb = Math.hypot(...b), lc = Math.hypot(...c);
      const det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
      const dot = (u: number[], v: number[]) => u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
      total += 2 * Math.atan2(det, la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb);
    }
    out.push(Math.abs(total / (4 * Math.PI)) > 0.5);
  }
  return out;
}

/** Σ φ v + Σ ψ f for every point. */
function combine(w: ArrayLike<number>, n: number, cageXyz: Float64Array, faces: Float64Array): Float64Array {
  const out = new Float64Array(3 * n);
  const c = cageXyz.length / 3;
  const rows = [...Array.from({ length: c }, (_, v) => cageXyz.subarray(3 * v, 3 * v + 3)),
    ...Array.from({ length: faces.length / 3 }, (_, t) => faces.subarray(3 * t, 3 * t + 3))];
  rows.forEach((vector, r) => {
    for (let p = 0; p < n; p++) {
      const wi = w[r * n + p];
      for (let k = 0; k < 3; k++) out[3 * p + k] += wi * vector[k];
    }
  });
  return out;
}

function worstDifference(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let worst = 0;
  for (let i = 0; i < a.length; i++) worst = Math.max(worst, Math.abs(a[i] - b[i]));
  return worst;
}

function mapAll(xyz: Float64Array, map: (x: number[]) => number[]): Float64Array {
  const out = new Float64Array(xyz.length);
  for (let i = 0; i < xyz.length; i += 3) out.set(map([xyz[i], xyz[i + 1], xyz[i + 2]]), i);
  return out;
}

/** Mean |θ' − θ| over the corners of the mesh triangles whose corners are all in `keep`, degrees. */
function meanAngleDistortion(before: Float64Array, after: Float64Array, triangles: Int32Array): number {
  const angle = (xyz: Float64Array, o: number, a: number, b: number) => {
    const e = [0, 1, 2].map((k) => xyz[3 * a + k] - xyz[3 * o + k]);
    const f = [0, 1, 2].map((k) => xyz[3 * b + k] - xyz[3 * o + k]);
    const cross = [e[1] * f[2] - e[2] * f[1], e[2] * f[0] - e[0] * f[2], e[0] * f[1] - e[1] * f[0]];
    return Math.atan2(Math.hypot(...cross), e[0] * f[0] + e[1] * f[1] + e[2] * f[2]);
  };
  let total = 0, count = 0;
  for (let t = 0; t < triangles.length; t += 3) {
    for (let i = 0; i < 3; i++) {
      const [o, a, b] = [triangles[t + i], triangles[t + ((i + 1) % 3)], triangles[t + ((i + 2) % 3)]];
      const d = Math.abs(angle(after, o, a, b) - angle(before, o, a, b));
      if (Number.isFinite(d)) total += d, count++;
    }
  }
  return (total / count) * (180 / Math.PI);
}

describe.each(PAIRS)('Green coordinates (wasm) on %s + %s', (meshName, cageName) => {
  const mesh = readMeshFile(fixturePath(meshName + '.obj'));
  const cage = readMeshFile(fixturePath(cageName + '.obj'));
  const c = cage.positions.length / 3;
  const meshDiagonal = diagonal(mesh.positions);

  it('has Σφ = 1 inside, reproduces every mesh vertex and moves with a similarity of the cage', async () => {
    const core = await loadCoreForTests();
    const points = every(mesh.positions, 3);
    const n = points.length / 3;
    const w = computeGreenCoordinates(core, points, cage.positions, cage.triangles);
    expect(w.length).toBe(n * (c + cage.triangles.length / 3));
    expect(w.every(Number.isFinite)).toBe(true);
    const isInside = inside(points, cage.positions, cage.triangles);
    let worstSum = 0;
    for (let p = 0; p < n; p++) {
      if (!isInside[p]) continue;
      let sum = 0;
      for (let v = 0; v < c; v++) sum += w[v * n + p];
      worstSum = Math.max(worstSum, Math.abs(sum - 1));
    }
    expect(isInside.filter(Boolean).length).toBeGreaterThan(n / 2);
    expect(worstSum).toBeLessThan(1e-5);
    const normals = greenFaceVectors(core, cage.positions, cage.positions, cage.triangles);
    expect(worstDifference(combine(w, n, cage.positions, normals), points)).toBeLessThan(1e-5 * meshDiagonal);

    const s = 0.6, cs = Math.cos(1.1), sn = Math.sin(1.1);
    const similarity = ([x, y, z]: number[]) => [s * (cs * x - sn * y) + 3, s * (sn * x + cs * y) - 7, s * z + 0.5];
    const moved = mapAll(cage.positions, similarity);
    const faces = greenFaceVectors(core, cage.positions, moved, cage.triangles);
    expect(worstDifference(combine(w, n, moved, faces), mapAll(points, similarity))).toBeLessThan(1e-5 * s * meshDiagonal);
  });

  it('stays within 1e-4 of the diagonal of float64 in every store for cage moves up to 20% of it', async () => {
    const core = await loadCoreForTests();
    const points = every(mesh.positions, 5);
    const n = points.length / 3;
    const w32 = computeGreenCoordinates(core, points, cage.positions, cage.triangles);
    const w64 = computeGreenCoordinatesReference(core, points, cage.positions, cage.triangles);
    let seed = 4242;
    const next = () => ((seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0) / 4294967296);
    // Every cage vertex moved by up to 0.2 d in a random direction (faces flip and stretch).
    const posed = cage.positions.slice();
    for (let v = 0; v < c; v++) {
      const z = 2 * next() - 1, a = 2 * Math.PI * next(), r = Math.sqrt(1 - z * z), m = 0.2 * meshDiagonal * next();
      posed[3 * v] += m * r * Math.cos(a), posed[3 * v + 1] += m * r * Math.sin(a), posed[3 * v + 2] += m * z;
    }
    const truth = combine(w64, n, posed, greenFaceVectors(core, cage.positions, posed, cage.triangles));
    const worst: Record<string, number> = {};
    for (const store of ALL_WEIGHT_STORES) {
      const interpolator = new GreenInterpolator(core, points, cage.positions, cage.triangles, { store });
      try {
        expect(interpolator.store).toBe(store);
        interpolator.setCoordinateColumns(0, w32, n);
        worst[store] = worstDifference(interpolator.full(posed), truth);
        // A drag of a few vertices from the rest cage to their posed places: the moved() path.
        const moved = Int32Array.from([0, 5, 11].filter((v) => v < c));
        const dragged = cage.positions.slice();
        for (const v of moved) for (let k = 0; k < 3; k++) dragged[3 * v + k] = posed[3 * v + k];
        interpolator.beginMoved(cage.positions);
        const during = interpolator.moved(moved, dragged);
        const dragTruth = combine(w64, n, dragged, greenFaceVectors(core, cage.positions, dragged, cage.triangles));
        worst[store] = Math.max(worst[store], worstDifference(during, dragTruth));
      } finally {
        interpolator.dispose();
      }
    }
    const figure = (store: string) => `${store} ${(worst[store] / meshDiagonal).toExponential(2)}`;
    console.log(`${cageName}: worst error vs float64 / diagonal: ${ALL_WEIGHT_STORES.map(figure).join(', ')}`);
    for (const store of ALL_WEIGHT_STORES) expect(worst[store]).toBeLessThan(1e-4 * meshDiagonal);
    // The compact stores do lose precision (they are not silently float32).
    expect(worst.float16).toBeGreaterThan(worst.float32);
    expect(worst.fixed16).toBeGreaterThan(worst.float32);
  });

  it('keeps angles better than MVC under a 2× stretch along x', async () => {
    const core = await loadCoreForTests();
    const n = mesh.positions.length / 3;
    const green = computeGreenCoordinates(core, mesh.positions, cage.positions, cage.triangles);
    const mvc = computeWeights(core, mesh.positions, cage.positions, cage.triangles);
    const stretched = mapAll(cage.positions, ([x, y, z]) => [2 * x, y, z]);
    const byGreen = combine(green, n, stretched, greenFaceVectors(core, cage.positions, stretched, cage.triangles));
    const byMvc = combine(mvc, n, stretched, new Float64Array(0));
    const g = meanAngleDistortion(mesh.positions, byGreen, mesh.triangles);
    const m = meanAngleDistortion(mesh.positions, byMvc, mesh.triangles);
    console.log(`${cageName}: mean angle distortion under 2x stretch: MVC ${m.toFixed(3)} deg, Green ${g.toFixed(3)} deg`);
    expect(g).toBeLessThan(0.8 * m);
  });
});

describe('Green coordinates (wasm), special cases and oracle', () => {
  const cage = readMeshFile(fixturePath('spot_cage200.obj'));
  const c = cage.positions.length / 3;
  const t = cage.triangles.length / 3;

  it('agrees with the paper\'s Algorithm 1 on random interior points, seed 5151', async () => {
    const core = await loadCoreForTests();
    let seed = 5151;
    const next = () => ((seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0) / 4294967296);
    const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < cage.positions.length; i++) lo[i % 3] = Math.min(lo[i % 3], cage.positions[i]), hi[i % 3] = Math.max(hi[i % 3], cage.positions[i]);
    const box = new Float64Array(3 * 600).map((_, i) => lo[i % 3] + next() * (hi[i % 3] - lo[i % 3]));
    const keep = inside(box, cage.positions, cage.triangles);
    const points = new Float64Array(box.filter((_, i) => keep[Math.floor(i / 3)]));
    const n = points.length / 3;
    expect(n).toBeGreaterThan(100);
    const fast = computeGreenCoordinates(core, points, cage.positions, cage.triangles);
    const reference = computeGreenCoordinatesReference(core, points, cage.positions, cage.triangles);
    const d = diagonal(cage.positions);
    let worstPhi = 0, worstPsi = 0;
    for (let p = 0; p < n; p++) {
      let scale = 0;
      for (let v = 0; v < c; v++) scale += Math.abs(reference[v * n + p]);
      for (let v = 0; v < c; v++) worstPhi = Math.max(worstPhi, Math.abs(fast[v * n + p] - reference[v * n + p]) / scale);
      for (let f = 0; f < t; f++) worstPsi = Math.max(worstPsi, Math.abs(fast[(c + f) * n + p] - reference[(c + f) * n + p]) / d);
    }
    expect(worstPhi).toBeLessThan(5e-7);
    expect(worstPsi).toBeLessThan(5e-7);
  });

  it('gives finite coordinates that still reproduce points 1e-6 … 1e-12 diagonals inside a face', async () => {
    const core = await loadCoreForTests();
    const normals = greenFaceVectors(core, cage.positions, cage.positions, cage.triangles);
    const d = diagonal(cage.positions);
    const points: number[] = [];
    for (let f = 0; f < t; f += 5) {
      for (const depth of [1e-6, 1e-9, 1e-12]) {
        for (let k = 0; k < 3; k++) {
          const centroid = [0, 1, 2].reduce((sum, i) => sum + cage.positions[3 * cage.triangles[3 * f + i] + k], 0) / 3;
          points.push(centroid - depth * d * normals[3 * f + k]);
        }
      }
    }
    const p = new Float64Array(points);
    const w = computeGreenCoordinates(core, p, cage.positions, cage.triangles);
    expect(w.every(Number.isFinite)).toBe(true);
    expect(worstDifference(combine(w, p.length / 3, cage.positions, normals), p)).toBeLessThan(1e-5 * d);
  });

  it('binds in worker slices exactly as in one call', async () => {
    const core = await loadCoreForTests();
    const points = every(readMeshFile(fixturePath('spot.obj')).positions, 2);
    const whole = computeGreenCoordinates(core, points, cage.positions, cage.triangles);
    const sliced = await bindPoints(core, points, cage.positions, cage.triangles, () => {}, 'green', 'element-major', 256);
    expect(sliced.length).toBe(whole.length);
    expect(worstDifference(sliced, whole)).toBe(0);
  });
});

// float32 within float32 rounding of Σφv' + Σψ s n'; fixed16 within its rounding (the bound in
// wasm/src/mvc/fixed16_weights.h; 2e-5 of the diagonal on the fixtures' random poses).
// 'fixed16, paired': the store's rows in the order the page gives them (row_pairing.ts).
describe.each([['float32', 1e-5, false], ['fixed16', 1e-4, false], ['fixed16', 1e-4, true]] as const)('GreenInterpolator (wasm, %s, paired rows: %s) on spot + spot_cage200', (store, tolerance, paired) => {
  const mesh = readMeshFile(fixturePath('spot.obj'));
  const cage = readMeshFile(fixturePath('spot_cage200.obj'));
  const n = mesh.positions.length / 3;
  const d = diagonal(mesh.positions);
  const rowOrder = paired ? pairedRowOrder(cage.positions.length / 3, cage.triangles, true) : undefined;

  it('gives Σφv\' + Σψ s n\' for a posed cage, and the same through a drag of a few vertices', async () => {
    const core = await loadCoreForTests();
    const w = computeGreenCoordinates(core, mesh.positions, cage.positions, cage.triangles);
    const interpolator = new GreenInterpolator(core, mesh.positions, cage.positions, cage.triangles, { store, rowOrder });
    try {
      // In two blocks, as the workers deliver them (whole fixed16 blocks: the page's chunks are).
      const half = FIXED16_BLOCK_POINTS * Math.floor(n / 2 / FIXED16_BLOCK_POINTS), rows = w.length / n;
      for (const [first, count] of [[0, half], [half, n - half]]) {
        const block = new Float32Array(rows * count);
        for (let r = 0; r < rows; r++) block.set(w.subarray(r * n + first, r * n + first + count), r * count);
        interpolator.setCoordinateColumns(first, block, count);
      }
      // The rest pose is the input positions (as float32) bit for bit.
      expect(Array.from(interpolator.full(cage.positions))).toEqual(Array.from(new Float32Array(mesh.positions)));
      const posed = mapAll(cage.positions, ([x, y, z]) => [1.3 * x, y + 0.1 * x, 0.8 * z]);
      const expected = combine(w, n, posed, greenFaceVectors(core, cage.positions, posed, cage.triangles));
      expect(worstDifference(interpolator.full(posed), expected)).toBeLessThan(tolerance * d);

      interpolator.beginMoved(posed);
      const dragged = posed.slice();
      const moved = Int32Array.from([3, 17, 40, 41]);
      for (let step = 1; step <= 3; step++) {
        for (const v of moved) dragged[3 * v] += 0.02 * d, dragged[3 * v + 2] -= 0.01 * d;
        const during = interpolator.moved(moved, dragged).slice();
        const truth = combine(w, n, dragged, greenFaceVectors(core, cage.positions, dragged, cage.triangles));
        expect(worstDifference(during, truth)).toBeLessThan(tolerance * d);
      }
      // A bad index anywhere in the list is refused before anything changes: the next frame
      // of the same vertices is still right.
      const c = cage.positions.length / 3;
      expect(() => interpolator.moved(Int32Array.from([3, 17, c]), dragged)).toThrow(RangeError);
      for (const v of moved) dragged[3 * v] += 0.02 * d;
      const afterRefusal = interpolator.moved(moved, dragged).slice();
      expect(worstDifference(afterRefusal, combine(w, n, dragged, greenFaceVectors(core, cage.positions, dragged, cage.triangles)))).toBeLessThan(tolerance * d);
      // A full update of a pose that moved a few vertices of the rest cage (the faces around
      // them only have s n' − n ≠ 0; the others are skipped) is still Σφv' + Σψ s n'.
      const partly = cage.positions.slice();
      for (const v of moved) partly[3 * v + 1] += 0.05 * d;
      const partlyTruth = combine(w, n, partly, greenFaceVectors(core, cage.positions, partly, cage.triangles));
      expect(worstDifference(interpolator.full(partly), partlyTruth)).toBeLessThan(tolerance * d);
      expect(worstDifference(interpolator.full(partly), mesh.positions)).toBeGreaterThan(1e-3 * d);
    } finally {
      interpolator.dispose();
    }
  });
});

describe('GreenInterpolator fixed16 store on spot + spot_cage200', () => {
  const mesh = readMeshFile(fixturePath('spot.obj'));
  const cage = readMeshFile(fixturePath('spot_cage200.obj'));
  const n = mesh.positions.length / 3, c = cage.positions.length / 3;

  it('reads back within half a step of each block\'s scale, sums φ rows for the influence view, and refuses split blocks', async () => {
    const core = await loadCoreForTests();
    const w = computeGreenCoordinates(core, mesh.positions, cage.positions, cage.triangles);
    const rows = w.length / n;
    const interpolator = new GreenInterpolator(core, mesh.positions, cage.positions, cage.triangles, { store: 'fixed16' });
    try {
      const block = w.slice(0, rows * 0); // an empty block is fine; a misaligned one is not
      interpolator.setCoordinateColumns(0, block, 0);
      const split = new Float32Array(rows * 100);
      expect(() => interpolator.setCoordinateColumns(FIXED16_BLOCK_POINTS / 2, split, 100)).toThrow(/whole blocks of 1024 points/);
      expect(() => interpolator.setCoordinateColumns(0, split, 100)).toThrow(/whole blocks of 1024 points/);
      interpolator.setCoordinateColumns(0, w, n);
      const stored = interpolator.copyCoordinates();
      let worstSteps = 0;
      for (let r = 0; r < rows; r++) {
        for (let first = 0; first < n; first += FIXED16_BLOCK_POINTS) {
          const end = Math.min(n, first + FIXED16_BLOCK_POINTS);
          let largest = 0;
          for (let p = first; p < end; p++) largest = Math.max(largest, Math.abs(w[r * n + p]));
          const step = largest / 32767;
          for (let p = first; p < end; p++) worstSteps = Math.max(worstSteps, step > 0 ? Math.abs(stored[r * n + p] - w[r * n + p]) / step : 0);
        }
      }
      expect(worstSteps).toBeLessThanOrEqual(0.5 + 1e-3);
      expect(worstSteps).toBeGreaterThan(0.4); // it is rounded, not a float copy
      const selection = [0, 7, c - 1];
      const sum = new Float32Array(n);
      interpolator.sumColumns(selection, sum);
      for (let p = 0; p < n; p++) {
        const expected = selection.reduce((total, v) => total + stored[v * n + p], 0);
        expect(Math.abs(sum[p] - expected)).toBeLessThan(1e-6);
      }
      // Rows kept in the paired order store every value as they are stored without it.
      const paired = new GreenInterpolator(core, mesh.positions, cage.positions, cage.triangles, { store: 'fixed16', rowOrder: pairedRowOrder(c, cage.triangles, true) });
      paired.setCoordinateColumns(0, w, n);
      expect(paired.copyCoordinates()).toEqual(stored);
      const pairedSum = new Float32Array(n);
      paired.sumColumns(selection, pairedSum);
      expect(pairedSum).toEqual(sum);
      paired.dispose();
    } finally {
      interpolator.dispose();
    }
  });

  it('with filledByBlocks refuses frames until every point\'s block was given, then matches a zeroed store, in dirty memory', async () => {
    const core = await loadCoreForTests();
    const w = computeGreenCoordinates(core, mesh.positions, cage.positions, cage.triangles);
    const rows = w.length / n;
    // Dirty the heap where the store will likely land: free a block full of junk first.
    const junk = core._malloc(4 * rows * n) >>> 0;
    core.HEAPU8.fill(0x5a, junk, junk + 4 * rows * n);
    core._free(junk);
    const filled = new GreenInterpolator(core, mesh.positions, cage.positions, cage.triangles, { store: 'fixed16', filledByBlocks: true });
    const zeroed = new GreenInterpolator(core, mesh.positions, cage.positions, cage.triangles, { store: 'fixed16' });
    try {
      const posed = mapAll(cage.positions, ([x, y, z]) => [1.2 * x, y, z + 0.05 * y]);
      const first = FIXED16_BLOCK_POINTS;
      const block = (from: number, count: number) => {
        const out = new Float32Array(rows * count);
        for (let r = 0; r < rows; r++) out.set(w.subarray(r * n + from, r * n + from + count), r * count);
        return out;
      };
      filled.setCoordinateColumns(0, block(0, first), first);
      expect(() => filled.full(posed)).toThrow(/before the coordinates of \d+ of its \d+ points were given/);
      filled.setCoordinateColumns(first, block(first, n - first), n - first);
      zeroed.setCoordinateColumns(0, block(0, n), n);
      expect(Array.from(filled.full(posed))).toEqual(Array.from(zeroed.full(posed)));
    } finally {
      filled.dispose();
      zeroed.dispose();
    }
  });
});
