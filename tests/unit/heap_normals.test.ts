// The wasm normals pass (HeapNormals, wasm/src/common/vertex_normals.h) against the JavaScript
// one (vertex_normals.ts, summed in double), on star-shaped meshes with fast-check-chosen radii
// and with positions read in place from an interpolator's heap block or copied in; the bounds
// are the positions' box; a vertex no face uses gets a zero normal; frames allocate nothing
// (the heap does not grow, the result views stay the same objects).
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { HeapNormals } from '../../web/core/heap_normals';
import { Interpolator } from '../../web/core/interpolator';
import { computeVertexNormals } from '../../web/core/vertex_normals';
import { loadCoreForTests } from './support/load_core';
import { icosphere, starShaped } from './support/random_meshes';

const core = await loadCoreForTests();

function largestDifference(a: Float32Array, b: Float32Array): number {
  let worst = 0;
  for (let i = 0; i < a.length; i++) worst = Math.max(worst, Math.abs(a[i] - b[i]));
  return worst;
}

describe('HeapNormals', () => {
  it('matches vertex_normals.ts on star-shaped meshes, and the bounds are the positions box', () => {
    const base = icosphere(3);
    fc.assert(
      fc.property(fc.array(fc.double({ min: 0.3, max: 2, noNaN: true }), { minLength: 1, maxLength: 40 }), (radii) => {
        const shape = starShaped(base, radii, [1.5, 1, 0.7]);
        const positions = Float32Array.from(shape.positions);
        const expected = new Float32Array(positions.length);
        computeVertexNormals(positions, shape.triangles, expected);
        const normals = new HeapNormals(core, positions.length / 3, shape.triangles);
        try {
          const result = normals.compute(positions);
          // float32 cross products of thin triangles (spiky radii) against double: a few 1e-5.
          expect(largestDifference(result.normals, expected)).toBeLessThan(1e-4);
          for (let k = 0; k < 3; k++) {
            let lo = Infinity, hi = -Infinity;
            for (let i = k; i < positions.length; i += 3) (lo = Math.min(lo, positions[i])), (hi = Math.max(hi, positions[i]));
            expect(result.bounds[k]).toBe(lo);
            expect(result.bounds[3 + k]).toBe(hi);
          }
        } finally {
          normals.dispose();
        }
      }),
      { numRuns: 25 },
    );
  });

  it('reads an interpolator frame in place, gives zero for an unused vertex, and allocates nothing per frame', () => {
    const shape = icosphere(2);
    // One vertex no triangle uses, far out (it counts for the bounds only).
    const rest = Float64Array.from([...shape.positions, 4, -5, 6]);
    const n = rest.length / 3;
    const cage = Float64Array.from([-3, -3, -3, 7, -3, -3, -3, 7, -3, -3, -3, 7]);
    const interpolator = new Interpolator(core, rest, cage, { store: 'float32' });
    const normals = new HeapNormals(core, n, shape.triangles);
    try {
      const weights = new Float32Array(4 * n);
      for (let p = 0; p < n; p++) weights[p] = 1; // every point follows cage vertex 0
      interpolator.setCoordinateColumns(0, weights, n);
      const heapBytes = core.HEAPU8.byteLength;
      let first: Float32Array | null = null;
      for (const shift of [0, 0.5, -1.25]) {
        const moved = cage.slice();
        moved[0] += shift;
        const frame = interpolator.full(moved);
        expect(frame.buffer).toBe(core.HEAPU8.buffer); // a heap view: read in place
        const result = normals.compute(frame);
        first ??= result.normals;
        expect(result.normals).toBe(first);
        const expected = new Float32Array(3 * n);
        computeVertexNormals(frame, shape.triangles, expected);
        expect(largestDifference(result.normals, expected)).toBeLessThan(1e-5);
        expect(Array.from(result.normals.subarray(3 * (n - 1)))).toEqual([0, 0, 0]);
        expect(result.bounds[3]).toBe(4 + shift);
      }
      expect(core.HEAPU8.byteLength).toBe(heapBytes);
    } finally {
      normals.dispose();
      interpolator.dispose();
    }
  });

  it('refuses triangles that name a vertex it does not have, and positions of another size', () => {
    expect(() => new HeapNormals(core, 3, new Int32Array([0, 1, 3]))).toThrow(/vertex 3 of 3/);
    const normals = new HeapNormals(core, 3, new Int32Array([0, 1, 2]));
    expect(() => normals.compute(new Float32Array(12))).toThrow(/expected 3 positions, got 4/);
    normals.dispose();
  });
});
