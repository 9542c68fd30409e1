// Mean value coordinates and the Interpolator through the wasm module, on spot + spot_cage200:
// the key invariants, the optimized kernel against the reference loop, and full/moved
// consistency of the per-frame interpolation.
import { describe, expect, it } from 'vitest';
import { Interpolator } from '../../web/core/interpolator';
import { chooseWeightStore, encodeWeights16, weightBytes } from '../../web/core/weight_store';
import { computeWeights, computeWeights16, computeWeightsFixed16, computeWeightsReference } from '../../web/core/mvc';
import { pairedRowOrder } from '../../web/core/row_pairing';
import { paddedRowStride } from '../../web/core/cage_kernel';
import { fixturePath, loadCoreForTests } from './support/load_core';
import { readMeshFile } from '../support/read_mesh';

const readObj = (name: string) => readMeshFile(fixturePath(name));


const mesh = readObj('spot.obj');
const cage = readObj('spot_cage200.obj');
const n = mesh.positions.length / 3;
const c = cage.positions.length / 3;

function diagonal(xyz: Float64Array): number {
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < xyz.length; i++) {
    lo[i % 3] = Math.min(lo[i % 3], xyz[i]);
    hi[i % 3] = Math.max(hi[i % 3], xyz[i]);
  }
  return Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}
const meshDiagonal = diagonal(mesh.positions);

/** Σ_c w[c][p] · cage_c for every point, in double. */
function combine(w: ArrayLike<number>, points: number, cageXyz: Float64Array): Float64Array {
  const out = new Float64Array(3 * points);
  for (let v = 0; v < cageXyz.length / 3; v++) {
    for (let p = 0; p < points; p++) {
      const wi = w[v * points + p];
      for (let k = 0; k < 3; k++) out[3 * p + k] += wi * cageXyz[3 * v + k];
    }
  }
  return out;
}

function maxAbsDifference(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let worst = 0;
  for (let i = 0; i < a.length; i++) worst = Math.max(worst, Math.abs(a[i] - b[i]));
  return worst;
}

/** Small seeded PRNG (mulberry32), so failures reproduce. */
function random(seed: number): () => number {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

describe('computeWeights (wasm) on spot + spot_cage200', () => {
  it('gives finite weights that sum to one and reproduce every mesh vertex', async () => {
    const core = await loadCoreForTests();
    const w = computeWeights(core, mesh.positions, cage.positions, cage.triangles);
    expect(w.length).toBe(n * c);
    let worstSum = 0;
    let nonFinite = 0;
    for (let p = 0; p < n; p++) {
      let sum = 0;
      for (let v = 0; v < c; v++) {
        if (!Number.isFinite(w[v * n + p])) nonFinite++;
        sum += w[v * n + p];
      }
      worstSum = Math.max(worstSum, Math.abs(sum - 1));
    }
    expect(nonFinite).toBe(0);
    expect(worstSum).toBeLessThan(1e-5);
    expect(maxAbsDifference(combine(w, n, cage.positions), mesh.positions)).toBeLessThan(1e-5 * meshDiagonal);
  });

  it('moves the mesh by the same affine map as the cage', async () => {
    const core = await loadCoreForTests();
    const w = computeWeights(core, mesh.positions, cage.positions, cage.triangles);
    const map = (x: number, y: number, z: number) => [0.8 * x - 0.6 * y + 0.3 * z + 12, 0.6 * x + 0.8 * y - 5, 1.5 * z + 0.2 * x];
    const mapAll = (xyz: Float64Array) => {
      const out = new Float64Array(xyz.length);
      for (let i = 0; i < xyz.length; i += 3) out.set(map(xyz[i], xyz[i + 1], xyz[i + 2]), i);
      return out;
    };
    expect(maxAbsDifference(combine(w, n, mapAll(cage.positions)), mapAll(mesh.positions))).toBeLessThan(1e-5 * meshDiagonal);
  });

  it('gives each cage vertex weight one at itself', async () => {
    const core = await loadCoreForTests();
    const w = computeWeights(core, cage.positions, cage.positions, cage.triangles);
    let wrong = 0;
    for (let p = 0; p < c; p++) for (let v = 0; v < c; v++) if (w[v * c + p] !== (v === p ? 1 : 0)) wrong++;
    expect(wrong).toBe(0);
  });

  it('does not depend on the orientation of the cage', async () => {
    const core = await loadCoreForTests();
    const flipped = cage.triangles.slice();
    for (let t = 0; t < flipped.length; t += 3) [flipped[t + 1], flipped[t + 2]] = [flipped[t + 2], flipped[t + 1]];
    const a = computeWeights(core, mesh.positions, cage.positions, cage.triangles);
    const b = computeWeights(core, mesh.positions, cage.positions, flipped);
    expect(maxAbsDifference(a, b)).toBeLessThan(1e-6);
  });

  it('agrees with the reference loop on random points, seed 4242', async () => {
    const core = await loadCoreForTests();
    const next = random(4242);
    const lo = [Infinity, Infinity, Infinity];
    const hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < cage.positions.length; i++) {
      lo[i % 3] = Math.min(lo[i % 3], cage.positions[i]);
      hi[i % 3] = Math.max(hi[i % 3], cage.positions[i]);
    }
    const points: number[] = [];
    const corner = (t: number, i: number, k: number) => cage.positions[3 * cage.triangles[3 * t + i] + k];
    for (let s = 0; s < 400; s++) {
      const t = Math.floor(next() * (cage.triangles.length / 3));
      const kind = s % 4;
      let u = next();
      let v = next();
      if (u + v > 1) [u, v] = [1 - u, 1 - v];
      for (let k = 0; k < 3; k++) {
        const a = corner(t, 0, k);
        const b = corner(t, 1, k);
        const cc = corner(t, 2, k);
        if (kind === 0) points.push(lo[k] + (3 * next() - 1) * (hi[k] - lo[k])); // in and around the cage
        else if (kind === 1) points.push(a); // on a vertex
        else if (kind === 2) points.push(a + u * (b - a)); // on an edge
        else points.push(a + u * (b - a) + v * (cc - a)); // on a face
      }
    }
    const p = new Float64Array(points);
    const count = p.length / 3;
    const fast = computeWeights(core, p, cage.positions, cage.triangles);
    const reference = computeWeightsReference(core, p, cage.positions, cage.triangles);
    let worst = 0;
    for (let q = 0; q < count; q++) {
      let scale = 0;
      let diff = 0;
      for (let v = 0; v < c; v++) {
        scale += Math.abs(reference[v * count + q]);
        diff = Math.max(diff, Math.abs(fast[v * count + q] - reference[v * count + q]));
      }
      worst = Math.max(worst, diff / scale);
    }
    expect(worst).toBeLessThan(5e-7);
  });

  it('gives, through computeWeights16, the float16 codes of its float32 weights (converted in the heap), bit for bit', async () => {
    const core = await loadCoreForTests();
    const codes = computeWeights16(core, mesh.positions, cage.positions, cage.triangles);
    expect(codes).toBeInstanceOf(Uint16Array);
    expect(codes).toEqual(encodeWeights16(core, computeWeights(core, mesh.positions, cage.positions, cage.triangles)));
  });

  it('computes blocks with a padded row stride (an odd number of cache lines) and hands back the packed rows, bit for bit', async () => {
    for (const points of [1, 15, 16, 17, 1024, 2048, 2730, 8192]) {
      const stride = paddedRowStride(points);
      expect(stride).toBeGreaterThanOrEqual(points);
      expect(stride).toBeLessThan(points + 32);
      expect((stride / 16) % 2).toBe(1);
    }
    // 2,048 points: packed rows 8 KiB apart, so the padding is in use; the result must not show it.
    const core = await loadCoreForTests();
    const points = mesh.positions.subarray(0, 3 * 2048);
    const packed = new Float32Array(c * 2048);
    const heap = { p: core._malloc(points.byteLength), v: core._malloc(cage.positions.byteLength), t: core._malloc(cage.triangles.byteLength), out: core._malloc(packed.byteLength) };
    try {
      core.HEAPF64.set(points, heap.p >>> 3);
      core.HEAPF64.set(cage.positions, heap.v >>> 3);
      core.HEAP32.set(cage.triangles, heap.t >>> 2);
      expect(core._cd_mvc_weights(heap.p, 2048, heap.v, c, heap.t, cage.triangles.length / 3, heap.out, 0)).toBe(0);
      packed.set(core.HEAPF32.subarray(heap.out >>> 2, (heap.out >>> 2) + packed.length));
    } finally {
      for (const pointer of Object.values(heap)) core._free(pointer);
    }
    expect(computeWeights(core, points, cage.positions, cage.triangles)).toEqual(packed);
  });

  it('refuses bad input with a readable error', async () => {
    const core = await loadCoreForTests();
    const bad = cage.triangles.slice();
    bad[7] = c;
    expect(() => computeWeights(core, mesh.positions, cage.positions, bad)).toThrow(/index out of range/);
    const nan = mesh.positions.slice(0, 9);
    nan[4] = NaN;
    expect(() => computeWeights(core, nan, cage.positions, cage.triangles)).toThrow(/NaN or infinite/);
    expect(() => computeWeightsReference(core, nan, cage.positions, new Int32Array(0))).toThrow(/no vertices or no triangles|NaN/);
  });
});

describe.each(['float32', 'float16', 'fixed16'] as const)('Interpolator (wasm), %s store', (store) => {
  it('assembles blocks from point ranges and gives the input positions bit for bit at rest', async () => {
    const core = await loadCoreForTests();
    const interpolator = new Interpolator(core, mesh.positions, cage.positions, { store });
    try {
      expect(interpolator.store).toBe(store);
      // Two ranges, as two workers would bind them (fixed16: whole 1,024-point blocks).
      const split = store === 'fixed16' ? 2048 : 1234;
      for (const [first, count] of [[0, split], [split, n - split]]) {
        const block = computeWeights(core, mesh.positions.subarray(3 * first, 3 * (first + count)), cage.positions, cage.triangles);
        interpolator.setCoordinateColumns(first, block, count);
      }
      const rest = interpolator.full(cage.positions);
      expect(rest.length).toBe(3 * n);
      expect(Buffer.from(rest.buffer, rest.byteOffset, rest.byteLength).equals(Buffer.from(Float32Array.from(mesh.positions).buffer))).toBe(true);
      // A small move of every cage vertex reads every weight: the mesh moves by about as much.
      const nudged = cage.positions.map((x) => x + 1e-3 * meshDiagonal);
      const moved = interpolator.full(nudged);
      expect(maxAbsDifference(moved, mesh.positions.map((x) => x + 1e-3 * meshDiagonal))).toBeLessThan(2e-6 * meshDiagonal);
      expect(interpolator.heapBytes).toBeGreaterThanOrEqual((store === 'float32' ? 4 : 2) * n * c);
    } finally {
      interpolator.dispose();
    }
  });

  it('moved() after beginMoved() matches full() and the float64 reference within 1e-4 of the diagonal', async () => {
    const core = await loadCoreForTests();
    const weights = computeWeights(core, mesh.positions, cage.positions, cage.triangles);
    const reference = computeWeightsReference(core, mesh.positions, cage.positions, cage.triangles);
    const interpolator = new Interpolator(core, mesh.positions, cage.positions, { store });
    // float32 weights agree with the kernel's own weights to float rounding; float16 and fixed16 to the bounds of weight_store.ts.
    const tolerance = store === 'float32' ? 2e-6 : 1e-4;
    try {
      interpolator.setCoordinateColumns(0, weights, n);
      const next = random(77);
      const indices = new Int32Array([3, 10, 11, 57, 99, 10]); // 10 twice: counts once
      interpolator.beginMoved(cage.positions);
      const posed = cage.positions.slice();
      for (let frame = 0; frame < 3; frame++) {
        for (const v of indices) for (let k = 0; k < 3; k++) posed[3 * v + k] += 0.1 * (next() - 0.5) * meshDiagonal;
        const moved = interpolator.moved(indices, posed).slice();
        expect(maxAbsDifference(moved, combine(reference, n, posed))).toBeLessThan(tolerance * meshDiagonal);
      }
      const full = interpolator.full(posed).slice();
      expect(maxAbsDifference(full, combine(reference, n, posed))).toBeLessThan(tolerance * meshDiagonal);
      // A new drag from the posed cage starts from the current positions.
      interpolator.beginMoved(posed);
      const again = interpolator.moved(new Int32Array([5]), posed);
      expect(maxAbsDifference(again, full)).toBe(0);
      // A bad index anywhere in the list is refused before anything changes: vertex 5 before
      // it still moves in the next frame (it used to stay marked as seen, and be skipped).
      expect(() => interpolator.moved(new Int32Array([5, c]), posed)).toThrow(RangeError);
      const nudged = posed.slice();
      nudged[15] += 0.02 * meshDiagonal;
      const afterRefusal = interpolator.moved(new Int32Array([5]), nudged).slice();
      expect(maxAbsDifference(afterRefusal, combine(reference, n, nudged))).toBeLessThan(tolerance * meshDiagonal);
      expect(maxAbsDifference(afterRefusal, full)).toBeGreaterThan(1e-3 * meshDiagonal);
      // Back at rest: exact again.
      expect(interpolator.full(cage.positions)).toEqual(Float32Array.from(mesh.positions));
    } finally {
      interpolator.dispose();
    }
    expect(() => interpolator.full(cage.positions)).toThrow(/dispose/);
  });
});

describe('weight store choice', () => {
  it('keeps float32 up to 128 MiB of float32 weights and picks fixed16 above, unless told', () => {
    expect(chooseWeightStore(100_000, 300)).toBe('float32');
    expect(chooseWeightStore(1_000_000, 200)).toBe('fixed16');
    expect(chooseWeightStore(1_000_000, 200, 'float32')).toBe('float32');
    expect(chooseWeightStore(10, 10, 'float16')).toBe('float16');
    expect(weightBytes(1_000_000, 200, 'float16')).toBe(400_000_000);
    expect(weightBytes(1_000_000, 200, 'fixed16')).toBe(400_000_000 + 4 * 977 * 200);
  });

  it('stores float16 blocks as given and refuses them for a float32 store', async () => {
    const core = await loadCoreForTests();
    const f16 = new Interpolator(core, mesh.positions, cage.positions, { store: 'float16' });
    const f32 = new Interpolator(core, mesh.positions, cage.positions, { store: 'float32' });
    try {
      const weights = computeWeights(core, mesh.positions, cage.positions, cage.triangles);
      f16.setCoordinateColumns(0, weights, n);
      const fromFloats = f16.full(cage.positions.map((x, i) => x + (i % 7) * 0.01)).slice();
      // 16-bit codes of the same weights, converted in wasm, as a worker would send them.
      const codes = new Uint16Array(n * c);
      const src = core._malloc(4 * n * c) >>> 0;
      const dst = core._malloc(2 * n * c) >>> 0;
      new Float32Array(core.HEAPU8.buffer, src, n * c).set(weights);
      core._cd_floats_to_weights16(src, n * c, dst);
      codes.set(new Uint16Array(core.HEAPU8.buffer, dst, n * c));
      core._free(src);
      core._free(dst);
      f16.setCoordinateColumns(0, codes, n);
      expect(f16.full(cage.positions.map((x, i) => x + (i % 7) * 0.01))).toEqual(fromFloats);
      expect(() => f32.setCoordinateColumns(0, codes, n)).toThrow(/float16/);
    } finally {
      f16.dispose();
      f32.dispose();
    }
  });

  it('stores fixed16 chunks quantized where they were computed exactly as float32 blocks quantized in place', async () => {
    const core = await loadCoreForTests();
    const inPlace = new Interpolator(core, mesh.positions, cage.positions, { store: 'fixed16' });
    const fromChunks = new Interpolator(core, mesh.positions, cage.positions, { store: 'fixed16', filledByBlocks: true });
    const f16 = new Interpolator(core, mesh.positions, cage.positions, { store: 'float16' });
    try {
      inPlace.setCoordinateColumns(0, computeWeights(core, mesh.positions, cage.positions, cage.triangles), n);
      // Three chunks as workers send them: two whole blocks, then the partial last one.
      for (const [first, count] of [[0, 1024], [1024, 1024], [2048, n - 2048]]) {
        const chunk = computeWeightsFixed16(core, mesh.positions.subarray(3 * first, 3 * (first + count)), cage.positions, cage.triangles);
        expect(chunk).toBeInstanceOf(Int16Array);
        fromChunks.setCoordinateColumns(first, chunk, count);
      }
      const posed = cage.positions.map((x, i) => x + (i % 7) * 0.01);
      expect(fromChunks.full(posed)).toEqual(inPlace.full(posed).slice());
      // Rows paired by cage adjacency (row_pairing.ts): chunks quantized in that order give the
      // store quantized in place in it; each weight is stored exactly as without the order (the
      // influence view reads the same values), and a drag still gives the reference mesh.
      const rowOrder = pairedRowOrder(c, cage.triangles, false);
      const pairedInPlace = new Interpolator(core, mesh.positions, cage.positions, { store: 'fixed16', rowOrder });
      const paired = new Interpolator(core, mesh.positions, cage.positions, { store: 'fixed16', filledByBlocks: true, rowOrder });
      try {
        pairedInPlace.setCoordinateColumns(0, computeWeights(core, mesh.positions, cage.positions, cage.triangles), n);
        for (const [first, count] of [[0, 2048], [2048, n - 2048]]) {
          paired.setCoordinateColumns(first, computeWeightsFixed16(core, mesh.positions.subarray(3 * first, 3 * (first + count)), cage.positions, cage.triangles, undefined, rowOrder), count);
        }
        expect(paired.full(posed)).toEqual(pairedInPlace.full(posed).slice());
        const columns = [0, 7, c - 1], a = new Float32Array(n), b = new Float32Array(n);
        paired.sumColumns(columns, a);
        inPlace.sumColumns(columns, b);
        expect(a).toEqual(b);
        const reference = computeWeightsReference(core, mesh.positions, cage.positions, cage.triangles);
        expect(maxAbsDifference(paired.full(posed), combine(reference, n, posed))).toBeLessThan(1e-4 * meshDiagonal);
        paired.beginMoved(posed);
        const dragged = posed.slice();
        const group = Int32Array.from([rowOrder[0], rowOrder[1], rowOrder[2], 11]);
        for (const v of group) dragged[3 * v + 1] += 0.05 * meshDiagonal;
        expect(maxAbsDifference(paired.moved(group, dragged), combine(reference, n, dragged))).toBeLessThan(1e-4 * meshDiagonal);
        expect(() => new Interpolator(core, mesh.positions, cage.positions, { store: 'fixed16', rowOrder: new Int32Array(c) })).toThrow(/permutation/);
      } finally {
        pairedInPlace.dispose();
        paired.dispose();
      }
      // A chunk must start a block and be whole blocks unless it ends the mesh; the float16 store takes no chunks.
      const chunk = computeWeightsFixed16(core, mesh.positions.subarray(3 * 1000, 3 * 2024), cage.positions, cage.triangles);
      expect(() => inPlace.setCoordinateColumns(1000, chunk, 1024)).toThrow(/whole blocks of 1024/);
      expect(() => f16.setCoordinateColumns(0, computeWeightsFixed16(core, mesh.positions, cage.positions, cage.triangles), n)).toThrow(/fixed16/);
    } finally {
      inPlace.dispose();
      fromChunks.dispose();
      f16.dispose();
    }
  });
});
