import { describe, expect, it } from 'vitest';
import { analyzeTopology } from '../../web/core/topology';
import { loadCoreForTests } from './support/load_core';

// A unit cube, 8 vertices, 12 outward triangles.
const cube = new Float64Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1]);
const cubeFaces = new Int32Array([
  0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7,
]);

describe('analyzeTopology (wasm)', () => {
  it('reports a closed, manifold, outward cube', async () => {
    const core = await loadCoreForTests();
    const r = analyzeTopology(core, cube, cubeFaces);
    expect(r).toEqual({
      boundaryEdges: 0, nonManifoldEdges: 0, inconsistentEdges: 0, nonManifoldVertices: 0,
      degenerateTriangles: 0, components: 1, volumeSign: 1,
    });
  });

  it('sees an inward cube, and an open one after removing a face', async () => {
    const core = await loadCoreForTests();
    const flipped = cubeFaces.slice();
    for (let t = 0; t < flipped.length; t += 3) [flipped[t + 1], flipped[t + 2]] = [flipped[t + 2], flipped[t + 1]];
    expect(analyzeTopology(core, cube, flipped).volumeSign).toBe(-1);
    const open = analyzeTopology(core, cube, cubeFaces.slice(3));
    expect(open.boundaryEdges).toBe(3);
  });

  it('refuses indices out of range with a readable error', async () => {
    const core = await loadCoreForTests();
    expect(() => analyzeTopology(core, cube, new Int32Array([0, 1, 8]))).toThrow(/index out of range/);
  });
});
