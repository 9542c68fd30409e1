// Property tests (fast-check, fixed seed) of the wasm cage generator through web/core/cage.ts:
// random closed, open, disconnected, very thin, non-manifold and degenerate meshes at scales
// from 1e-6 to 1e6 must give a closed, manifold, outward cage that holds every mesh vertex and
// meets neither the mesh nor itself (checked by evaluateCage and, independently, by the
// topology check); broken input must give a CoreError with the right status, never a crash.
import fc from 'fast-check';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { evaluateCage, generateCage, type CageSettings } from '../../web/core/cage';
import { CoreError } from '../../web/core/status';
import { analyzeTopology } from '../../web/core/topology';
import type { CoreModule } from '../../web/core/wasm_module';
import { loadCoreForTests } from './support/load_core';
import { icosphere, starShaped, transformed, unitBox, withPart, type Shape, type V3 } from './support/random_meshes';

const SEED = 20261214;
let core: CoreModule;
const casesRun: Record<string, number> = {};
const kindsRun: Record<string, number> = {};
const count = (name: string) => (casesRun[name] = (casesRun[name] ?? 0) + 1);

beforeAll(async () => {
  core = await loadCoreForTests();
});
afterAll(() => console.log('property_cage fast-check cases:', JSON.stringify(casesRun), 'meshes:', JSON.stringify(kindsRun)));

// ---- generated meshes -------------------------------------------------------------------

type Damage = 'none' | 'open' | 'fin' | 'pinch' | 'duplicate-faces' | 'degenerate' | 'split-vertices';
interface MeshSpec {
  shape: 'box' | 'sphere';
  subdivisions: number;
  radii: number[];
  axes: V3;
  second: null | { shape: 'box' | 'sphere'; offset: V3; size: number };
  damage: Damage;
  pick: number;
  scale: number;
  offset: V3;
}

const axis = fc.oneof(fc.double({ min: 0.2, max: 2, noNaN: true }), fc.constantFrom(1e-3, 1e-2)); // 1e-3: a very thin part
const shapeKind = fc.constantFrom<'box' | 'sphere'>('box', 'sphere', 'sphere');
const meshSpec: fc.Arbitrary<MeshSpec> = fc.record({
  shape: shapeKind,
  subdivisions: fc.integer({ min: 0, max: 2 }),
  radii: fc.oneof(fc.constant<number[]>([1]), fc.array(fc.double({ min: 0.6, max: 1.4, noNaN: true }), { minLength: 2, maxLength: 40 })),
  axes: fc.tuple(axis, axis, axis),
  // A second part: disjoint, touching or interpenetrating, depending on the offset.
  second: fc.option(
    fc.record({
      shape: shapeKind,
      offset: fc.tuple(fc.double({ min: -4, max: 4, noNaN: true }), fc.double({ min: -4, max: 4, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })),
      size: fc.double({ min: 0.05, max: 1, noNaN: true }),
    }),
    { freq: 3 },
  ),
  damage: fc.constantFrom<Damage>('none', 'none', 'open', 'fin', 'pinch', 'duplicate-faces', 'degenerate', 'split-vertices'),
  pick: fc.nat(),
  scale: fc.constantFrom(1e-6, 1, 1e6),
  offset: fc.tuple(fc.double({ min: -2, max: 2, noNaN: true }), fc.double({ min: -2, max: 2, noNaN: true }), fc.double({ min: -2, max: 2, noNaN: true })),
});
const params: fc.Arbitrary<CageSettings> = fc.oneof(
  fc.record({ kind: fc.constant('sparseness' as const), value: fc.constantFrom(0.2, 0.5, 1, 3) }),
  fc.record({ kind: fc.constant('faces' as const), value: fc.constantFrom(50, 120, 300) }),
);

function buildShape(kind: 'box' | 'sphere', subdivisions: number, radii: number[], axes: V3): Shape {
  return kind === 'box' ? starShaped(unitBox(), [], axes) : starShaped(icosphere(subdivisions), radii, axes);
}

function buildMesh(spec: MeshSpec): Shape {
  let mesh = buildShape(spec.shape, spec.subdivisions, spec.radii, spec.axes);
  if (spec.second) {
    const part = buildShape(spec.second.shape, 1, [spec.second.size], [spec.second.size, spec.second.size, spec.second.size]);
    mesh = withPart(mesh, part, spec.second.offset);
  }
  let positions = Array.from(mesh.positions);
  let triangles = Array.from(mesh.triangles);
  const nT = triangles.length / 3, nV = positions.length / 3;
  const t = spec.pick % nT;
  const [a, b, c] = triangles.slice(3 * t, 3 * t + 3);
  switch (spec.damage) {
    case 'open': // remove up to three triangles: one or several holes
      for (let k = 0; k < 1 + (spec.pick % 3); k++) triangles.splice(3 * ((spec.pick + 7 * k) % (triangles.length / 3)), 3);
      break;
    case 'fin': {
      // A third triangle on edge (a, b), sticking out: a non-manifold edge.
      const tip = nV;
      positions.push(...[0, 1, 2].map((k) => 1.5 * positions[3 * a + k] + 0.2));
      triangles.push(a, b, tip);
      break;
    }
    case 'pinch': {
      // A tetrahedron glued at vertex a only: a non-manifold vertex.
      const base = nV;
      const p = [0, 1, 2].map((k) => positions[3 * a + k]);
      positions.push(p[0] + 0.3, p[1], p[2], p[0], p[1] + 0.3, p[2], p[0], p[1], p[2] + 0.3);
      triangles.push(a, base, base + 1, a, base + 1, base + 2, a, base + 2, base, base, base + 2, base + 1);
      break;
    }
    case 'duplicate-faces':
      triangles.push(a, b, c, a, c, b); // the same face twice more, once flipped
      break;
    case 'degenerate':
      triangles.push(a, a, b, a, b, b);
      positions.push(...[0, 1, 2].map((k) => (positions[3 * a + k] + positions[3 * b + k]) / 2));
      triangles.push(a, nV, b); // zero area
      break;
    case 'split-vertices': {
      // Triangle t gets its own copies of its corners (same positions): cracks around it.
      const base = positions.length / 3;
      for (const v of [a, b, c]) positions.push(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
      triangles.splice(3 * t, 3, base, base + 1, base + 2);
      break;
    }
    case 'none':
      break;
  }
  kindsRun[spec.damage] = (kindsRun[spec.damage] ?? 0) + 1;
  const o: V3 = [spec.offset[0] * spec.scale, spec.offset[1] * spec.scale, spec.offset[2] * spec.scale];
  positions = Array.from(transformed(new Float64Array(positions), spec.scale, o));
  triangles = triangles.slice();
  return { positions: new Float64Array(positions), triangles: new Int32Array(triangles) };
}

// ---- properties ---------------------------------------------------------------------------

describe('cage generation: properties on random meshes (fast-check, seed 20261214)', () => {
  it('encloses closed, open, disconnected, thin and non-manifold meshes with a clean cage', () => {
    fc.assert(
      fc.property(meshSpec, params, (spec, p) => {
        count('valid meshes');
        const mesh = buildMesh(spec);
        const cage = generateCage(core, mesh.positions, mesh.triangles, p);
        const n = cage.positions.length / 3;
        expect(cage.triangles.length).toBeGreaterThan(0);
        expect(cage.positions.every(Number.isFinite)).toBe(true);
        expect(cage.triangles.every((i) => Number.isInteger(i) && i >= 0 && i < n)).toBe(true);
        for (const seconds of Object.values(cage.timings)) expect(Number.isFinite(seconds) && seconds >= 0).toBe(true);
        const quality = evaluateCage(core, mesh.positions, mesh.triangles, cage.positions, cage.triangles);
        expect(quality).toMatchObject({ closed: true, manifold: true, outward: true, insideFraction: 1, intersections: 0, selfIntersections: 0 });
        expect(Number.isFinite(quality.meanDistance)).toBe(true);
        const topology = analyzeTopology(core, cage.positions, cage.triangles);
        expect(topology).toMatchObject({ boundaryEdges: 0, nonManifoldEdges: 0, inconsistentEdges: 0, nonManifoldVertices: 0, degenerateTriangles: 0, volumeSign: 1 });
      }),
      { seed: SEED, numRuns: 200 },
    );
    // 200 generations with the tight target-face path: 17 s in a CI run, 88–160 s with the machine's
    // two cores loaded by other work, beyond the suite's 60 s default.
  }, 300_000);

  it('refuses broken input or parameters with the right CoreError status, never a crash', () => {
    type Broken = 'nan' | 'infinity' | 'index-high' | 'index-negative' | 'no-triangles' | 'no-vertices' | 'sparseness' | 'negative-target' | 'fractional-target';
    const broken = fc.constantFrom<Broken>('nan', 'infinity', 'index-high', 'index-negative', 'no-triangles', 'no-vertices', 'sparseness', 'negative-target', 'fractional-target');
    const badSparseness = fc.constantFrom(0, -0.5, NaN, Infinity, 101);
    fc.assert(
      fc.property(meshSpec, broken, fc.nat(), badSparseness, (spec, kind, where, sparseness) => {
        count('broken input');
        const mesh = buildMesh(spec);
        let positions = mesh.positions, triangles = mesh.triangles;
        let p: CageSettings = { kind: 'sparseness', value: 0.5 };
        const expected: Record<Broken, number> = {
          nan: 2, infinity: 2, 'index-high': 1, 'index-negative': 1, 'no-triangles': 3, 'no-vertices': 3,
          sparseness: 1, 'negative-target': 1, 'fractional-target': 1,
        };
        if (kind === 'nan') positions[where % positions.length] = NaN;
        if (kind === 'infinity') positions[where % positions.length] = -Infinity;
        if (kind === 'index-high') triangles[where % triangles.length] = positions.length / 3 + (where % 5);
        if (kind === 'index-negative') triangles[where % triangles.length] = -1 - (where % 5);
        if (kind === 'no-triangles') triangles = new Int32Array(0);
        if (kind === 'no-vertices') positions = new Float64Array(0);
        if (kind === 'sparseness') p = { kind: 'sparseness', value: sparseness };
        if (kind === 'negative-target') p = { kind: 'faces', value: -1 - (where % 100) };
        if (kind === 'fractional-target') p = { kind: 'faces', value: 10.5 };
        let thrown: unknown;
        try {
          generateCage(core, positions, triangles, p);
        } catch (error) {
          thrown = error;
        }
        expect(thrown).toBeInstanceOf(CoreError);
        expect((thrown as CoreError).status).toBe(expected[kind]);
      }),
      { seed: SEED, numRuns: 150 },
    );
    // The module still works after every refusal.
    const box = unitBox();
    expect(generateCage(core, box.positions, box.triangles).triangles.length).toBeGreaterThan(0);
  });
});
