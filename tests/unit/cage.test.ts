import { describe, expect, it } from 'vitest';
import { evaluateCage, generateCage } from '../../web/core/cage';
import { analyzeTopology } from '../../web/core/topology';
import { fixturePath, loadCoreForTests } from './support/load_core';
import { readMeshFile } from '../support/read_mesh';

const readObj = (name: string) => readMeshFile(fixturePath(name));


describe('generateCage (wasm)', () => {
  for (const [name, params] of [
    ['spot.obj', { kind: 'sparseness', value: 0.5 }],
    ['spot.obj', { kind: 'faces', value: 300 }],
    ['chinese-dragon.obj', { kind: 'sparseness', value: 0.5 }],
    ['chinese-dragon.obj', { kind: 'faces', value: 500 }],
  ] as const) {
    it(`encloses ${name} with ${JSON.stringify(params)}`, async () => {
      const core = await loadCoreForTests();
      const mesh = readObj(name);
      const steps = new Set<string>();
      const cage = generateCage(core, mesh.positions, mesh.triangles, params, (step, fraction) => {
        expect(fraction).toBeGreaterThanOrEqual(0);
        expect(fraction).toBeLessThanOrEqual(1);
        steps.add(step);
        return true;
      });
      expect(steps.has('voxelize') && steps.has('smooth') && steps.has('enclose')).toBe(true);
      expect(cage.triangles.length / 3).toBeGreaterThan(0);
      if (params.kind === 'faces') expect(cage.triangles.length / 3).toBeLessThanOrEqual(params.value);
      const q = evaluateCage(core, mesh.positions, mesh.triangles, cage.positions, cage.triangles);
      expect(q).toMatchObject({ closed: true, manifold: true, outward: true, insideFraction: 1, intersections: 0, selfIntersections: 0 });
      expect(q.meanDistance).toBeGreaterThan(0);
      expect(q.meanDistance).toBeLessThan(0.1);
      // The topology check is independent of the cage module.
      const topo = analyzeTopology(core, cage.positions, cage.triangles);
      expect(topo).toMatchObject({ boundaryEdges: 0, nonManifoldEdges: 0, inconsistentEdges: 0, components: 1, volumeSign: 1 });
      expect(Object.keys(cage.timings)).toEqual(['pca', 'voxelize', 'floodFill', 'extract', 'smooth', 'enclose', 'simplify', 'total']);
      expect(cage.timings.total).toBeGreaterThanOrEqual(cage.timings.voxelize);
    });
  }

  it('gives byte-identical cages for the same input', async () => {
    const core = await loadCoreForTests();
    const mesh = readObj('spot.obj');
    const a = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 400 });
    const b = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 400 });
    expect(Buffer.from(b.positions.buffer).equals(Buffer.from(a.positions.buffer))).toBe(true);
    expect(Array.from(b.triangles)).toEqual(Array.from(a.triangles));
  });

  it('sees a shrunken cage cut through the mesh', async () => {
    const core = await loadCoreForTests();
    const mesh = readObj('spot.obj');
    const cage = generateCage(core, mesh.positions, mesh.triangles, { kind: 'sparseness', value: 0.5 });
    const shrunk = cage.positions.slice();
    const n = shrunk.length / 3;
    for (let axis = 0; axis < 3; ++axis) {
      let c = 0;
      for (let v = 0; v < n; ++v) c += shrunk[3 * v + axis] / n;
      for (let v = 0; v < n; ++v) shrunk[3 * v + axis] = c + 0.8 * (shrunk[3 * v + axis] - c);
    }
    const q = evaluateCage(core, mesh.positions, mesh.triangles, shrunk, cage.triangles);
    expect(q.intersections).toBeGreaterThan(0);
    expect(q.insideFraction).toBeLessThan(1);
  });

  it('reports tightness: a copy of the mesh scaled by s about its box centre has volume ratio s^3', async () => {
    const core = await loadCoreForTests();
    const mesh = readObj('spot.obj');
    const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < mesh.positions.length; ++i) {
      lo[i % 3] = Math.min(lo[i % 3], mesh.positions[i]);
      hi[i % 3] = Math.max(hi[i % 3], mesh.positions[i]);
    }
    const s = 1.2;
    const scaled = mesh.positions.map((x, i) => (lo[i % 3] + hi[i % 3]) / 2 + s * (x - (lo[i % 3] + hi[i % 3]) / 2));
    const q = evaluateCage(core, mesh.positions, mesh.triangles, scaled, mesh.triangles);
    expect(q.volumeRatio).toBeCloseTo(s ** 3, 9);
    expect(q.hausdorff).toBeGreaterThan(q.meanDistance);
    // No point moved farther than 0.2 of the half diagonal.
    expect(q.hausdorff).toBeLessThanOrEqual(0.1 + 1e-9);
    const generated = generateCage(core, mesh.positions, mesh.triangles, { kind: 'faces', value: 500 });
    const g = evaluateCage(core, mesh.positions, mesh.triangles, generated.positions, generated.triangles);
    expect(g.volumeRatio).toBeGreaterThan(1);
    expect(g.hausdorff).toBeGreaterThan(g.meanDistance);
  });

  it('cancels when the progress callback says so', async () => {
    const core = await loadCoreForTests();
    const mesh = readObj('bunny-small.obj');
    expect(() => generateCage(core, mesh.positions, mesh.triangles, { kind: 'sparseness', value: 0.5 }, (step) => step !== 'smooth')).toThrow(/cancelled/);
    // The hook is removed afterwards, and the module still works.
    expect((core as unknown as Record<string, unknown>).onCageProgress).toBeUndefined();
    expect(generateCage(core, mesh.positions, mesh.triangles).triangles.length).toBeGreaterThan(0);
  });

  it('refuses bad input with readable errors', async () => {
    const core = await loadCoreForTests();
    const tri = new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    expect(() => generateCage(core, tri, new Int32Array([0, 1, 3]))).toThrow(/generating a cage: .*index out of range/);
    expect(() => generateCage(core, new Float64Array([0, 0, NaN, 1, 0, 0, 0, 1, 0]), new Int32Array([0, 1, 2]))).toThrow(/NaN/);
    expect(() => generateCage(core, tri, new Int32Array([]))).toThrow(/no vertices or no triangles/);
    expect(() => generateCage(core, tri, new Int32Array([0, 1, 2]), { kind: 'sparseness', value: -1 })).toThrow(/invalid argument/);
    expect(() => evaluateCage(core, tri, new Int32Array([0, 1, 2]), tri, new Int32Array([0, 1, 5]))).toThrow(/evaluating a cage/);
  });

  it('encloses a single triangle and two distant pieces with one closed cage', async () => {
    const core = await loadCoreForTests();
    const tri = new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 5, 5, 6, 5, 5, 5, 6, 5]);
    const faces = new Int32Array([0, 1, 2, 3, 4, 5]);
    const cage = generateCage(core, tri, faces, { kind: 'sparseness', value: 8 });
    const q = evaluateCage(core, tri, faces, cage.positions, cage.triangles);
    expect(q).toMatchObject({ closed: true, manifold: true, outward: true, insideFraction: 1, intersections: 0 });
    expect(analyzeTopology(core, cage.positions, cage.triangles).components).toBe(1);
  });
});
