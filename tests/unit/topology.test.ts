import { describe, expect, it } from 'vitest';
import { TOPOLOGY_FIELDS, analyzeTopology } from '../../web/core/topology';
import { abiNames } from '../../web/core/abi_names';
import { CageRefusedError, prepareCage } from '../../web/core/cage_checks';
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
      degenerateTriangles: 0, components: 1, volumeSign: 1, zeroAreaTriangles: 0, unusedVertices: 0,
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

  it('reads exactly the fields the wasm reports, by name', async () => {
    const core = await loadCoreForTests();
    expect([...abiNames(core, 'topology_field')].sort()).toEqual([...TOPOLOGY_FIELDS].sort());
  });
});

// A tetrahedron's four faces, outward when vertex 3 is above the triangle 0 1 2.
const tetraFaces = new Int32Array([0, 2, 1, 0, 1, 3, 1, 2, 3, 2, 0, 3]);

describe('prepareCage (wasm)', () => {
  it('refuses a flat tetrahedron (no volume, a face without area) with the reason', async () => {
    const core = await loadCoreForTests();
    const flat = new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0.5, 0, 0]);
    expect(analyzeTopology(core, flat, tetraFaces)).toMatchObject({ boundaryEdges: 0, nonManifoldEdges: 0, volumeSign: 0, zeroAreaTriangles: 1 });
    expect(() => prepareCage(core, 'flat.obj', flat, tetraFaces)).toThrow(CageRefusedError);
    expect(() => prepareCage(core, 'flat.obj', flat, tetraFaces)).toThrow(
      'flat.obj encloses no volume (it is flat), and 1 of its faces have no area (their corners lie on one line), so it cannot be a cage.',
    );
    const planar = new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.3, 0]);
    expect(() => prepareCage(core, 'planar.obj', planar, tetraFaces)).toThrow('planar.obj encloses no volume (it is flat), so it cannot be a cage.');
  });

  it('accepts an upright tetrahedron, flips an inward one, and counts vertices in no face', async () => {
    const core = await loadCoreForTests();
    const upright = new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.3, 1, 9, 9, 9]);
    const ok = prepareCage(core, 'tetra.obj', upright, tetraFaces);
    expect(Array.from(ok.triangles)).toEqual(Array.from(tetraFaces));
    expect(ok.unusedVertices).toBe(1);
    const inward = tetraFaces.slice();
    for (let t = 0; t < inward.length; t += 3) [inward[t + 1], inward[t + 2]] = [inward[t + 2], inward[t + 1]];
    expect(Array.from(prepareCage(core, 'tetra.obj', upright, inward).triangles)).toEqual(Array.from(tetraFaces));
  });
});
