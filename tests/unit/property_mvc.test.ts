// Property tests (fast-check, fixed seed) of the wasm mean value coordinates through
// web/core/mvc.ts: random closed cages (boxes, convex icospheres, star-shaped meshes, with
// degenerate, duplicate and unused extras) and query points exactly on cage vertices, edges
// and faces, in face planes, inside, outside and far away, at scales from 1e-6 to 1e6.
import fc from 'fast-check';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { computeWeights } from '../../web/core/mvc';
import { CoreError } from '../../web/core/status';
import type { CoreModule } from '../../web/core/wasm_module';
import { loadCoreForTests } from './support/load_core';
import { at, diagonal, icosphere, starShaped, transformed, unitBox, type Shape, type V3 } from './support/random_meshes';

const SEED = 20261214;
let core: CoreModule;
const casesRun: Record<string, number> = {};
const count = (name: string) => (casesRun[name] = (casesRun[name] ?? 0) + 1);

beforeAll(async () => {
  core = await loadCoreForTests();
});
afterAll(() => console.log('property_mvc fast-check cases:', JSON.stringify(casesRun)));

// ---- generated cases --------------------------------------------------------------------

type QueryKind = 'vertex' | 'edge' | 'face' | 'plane' | 'inside' | 'outside' | 'far';
interface QuerySpec {
  kind: QueryKind;
  index: number; // vertex or triangle, modulo the count
  u: number;
  v: number;
  s: number; // radial factor for inside / outside / far
}
interface CageSpec {
  shape: 'box' | 'sphere';
  subdivisions: number;
  radii: number[];
  axes: V3;
  degenerate: number; // extra zero-area triangles
  unused: boolean; // an extra vertex no triangle uses
  duplicate: boolean; // a face repeated (no longer a 2-manifold)
}

const axis = fc.double({ min: 0.05, max: 3, noNaN: true });
const cageSpec: fc.Arbitrary<CageSpec> = fc.record({
  shape: fc.constantFrom<'box' | 'sphere'>('box', 'sphere', 'sphere'),
  subdivisions: fc.integer({ min: 0, max: 2 }),
  // One radius: a convex ellipsoid-like polytope; many: star-shaped and non-convex.
  radii: fc.oneof(fc.constant<number[]>([1]), fc.array(fc.double({ min: 0.5, max: 1.5, noNaN: true }), { minLength: 2, maxLength: 162 })),
  axes: fc.tuple(axis, axis, axis),
  degenerate: fc.integer({ min: 0, max: 2 }),
  unused: fc.boolean(),
  duplicate: fc.boolean(),
});
const unit = fc.double({ min: 0, max: 1, noNaN: true });
const querySpec: fc.Arbitrary<QuerySpec> = fc.record({
  kind: fc.constantFrom<QueryKind>('vertex', 'edge', 'face', 'plane', 'inside', 'inside', 'outside', 'far'),
  index: fc.nat(),
  u: unit,
  v: unit,
  s: unit,
});
const scale = fc.constantFrom(1e-6, 1e-3, 1, 1e3, 1e6);
const offset = fc.tuple(
  fc.double({ min: -1, max: 1, noNaN: true }),
  fc.double({ min: -1, max: 1, noNaN: true }),
  fc.double({ min: -1, max: 1, noNaN: true }),
  fc.constantFrom(0, 1, 1e3, 1e6),
);

interface Cage extends Shape {
  /** Vertices of the closed base shape (extras come after). */
  baseVertices: number;
  baseTriangles: number;
  /** Vertices no non-degenerate triangle uses: their weight must be exactly 0. */
  idle: Set<number>;
  /** Closed 2-manifold without duplicates: linear precision and face barycentrics apply. */
  closed: boolean;
}

function buildCage(spec: CageSpec): Cage {
  const base = spec.shape === 'box' ? starShaped(unitBox(), [], spec.axes) : starShaped(icosphere(spec.subdivisions), spec.radii, spec.axes);
  const positions = Array.from(base.positions);
  const triangles = Array.from(base.triangles);
  const baseVertices = positions.length / 3, baseTriangles = triangles.length / 3;
  const idle = new Set<number>();
  for (let d = 0; d < spec.degenerate; d++) {
    const [a, b] = [triangles[3 * d], triangles[3 * d + 1]];
    if (d % 2 === 0) {
      triangles.push(a, a, b); // repeated corner
    } else {
      // Zero area: the midpoint of an edge, used by this triangle only.
      const m = positions.length / 3;
      positions.push(...at(positions, a).map((x, k) => (x + positions[3 * b + k]) / 2));
      triangles.push(a, m, b);
      idle.add(m);
    }
  }
  if (spec.unused) {
    idle.add(positions.length / 3);
    positions.push(0.25, -0.5, 0.125);
  }
  if (spec.duplicate) triangles.push(...triangles.slice(0, 3));
  return {
    positions: new Float64Array(positions),
    triangles: new Int32Array(triangles),
    baseVertices,
    baseTriangles,
    idle,
    closed: !spec.duplicate,
  };
}

interface Query {
  kind: QueryKind;
  p: V3;
  /** For vertex / edge / face queries: the expected weights, as (vertex, weight) pairs. */
  expected?: Array<[number, number]>;
}

function buildQuery(cage: Cage, q: QuerySpec): Query {
  const P = cage.positions, T = cage.triangles;
  if (q.kind === 'vertex') {
    const v = q.index % cage.baseVertices;
    return { kind: 'vertex', p: at(P, v), expected: [[v, 1]] };
  }
  const t = q.index % cage.baseTriangles;
  const [a, b, c] = [T[3 * t], T[3 * t + 1], T[3 * t + 2]];
  const point = (wa: number, wb: number, wc: number): V3 =>
    [0, 1, 2].map((k) => wa * P[3 * a + k] + wb * P[3 * b + k] + wc * P[3 * c + k]) as V3;
  if (q.kind === 'edge') return { kind: 'edge', p: point(1 - q.u, q.u, 0), expected: [[a, 1 - q.u], [b, q.u]] };
  // A uniform point of the triangle (folding the unit square onto it).
  let [u, v] = [q.u, q.v];
  if (u + v > 1) [u, v] = [1 - u, 1 - v];
  if (q.kind === 'face') return { kind: 'face', p: point(1 - u - v, u, v), expected: [[a, 1 - u - v], [b, u], [c, v]] };
  if (q.kind === 'plane') {
    // In the plane, outside the triangle: u, v in [-3, 3] with the triangle itself excluded.
    const [pu, pv] = [6 * q.u - 3, 6 * q.v - 3];
    if (pu >= 0 && pv >= 0 && pu + pv <= 1) return { kind: 'face', p: point(1 - pu - pv, pu, pv), expected: [[a, 1 - pu - pv], [b, pu], [c, pv]] };
    return { kind: 'plane', p: point(1 - pu - pv, pu, pv) };
  }
  // Along the ray from the star centre (the origin) through a surface point.
  const surface = point(1 - u - v, u, v);
  const s = q.kind === 'inside' ? 0.95 * q.s : q.kind === 'outside' ? 1.05 + 2 * q.s : 10 ** (3 + 3 * q.s);
  return { kind: q.kind, p: surface.map((x) => x * s) as V3 };
}

/** Weights of each query for `cage`, after scaling and moving cage and queries alike. */
function weightsOf(cage: Cage, queries: Query[], s = 1, o: V3 = [0, 0, 0]): { W: Float32Array; cageXyz: Float64Array; points: Float64Array } {
  const cageXyz = transformed(cage.positions, s, o);
  const points = transformed(new Float64Array(queries.flatMap((q) => q.p)), s, o);
  return { W: computeWeights(core, points, cageXyz, cage.triangles), cageXyz, points };
}

const onSurface = (k: QueryKind) => k === 'vertex' || k === 'edge' || k === 'face';
const bounded = (k: QueryKind) => onSurface(k) || k === 'inside';

// ---- properties ---------------------------------------------------------------------------

describe('mean value coordinates: properties on random cages (fast-check, seed 20261214)', () => {
  it('are finite, sum to 1, reproduce the point, and are exact on vertices, edges and faces', () => {
    let worstFarSum = 0;
    fc.assert(
      fc.property(cageSpec, fc.array(querySpec, { minLength: 1, maxLength: 24 }), scale, offset, (spec, specs, s, [ox, oy, oz, reach]) => {
        count('weights');
        const cage = buildCage(spec);
        const queries = specs.map((q) => buildQuery(cage, q));
        const o: V3 = [ox * reach * s, oy * reach * s, oz * reach * s];
        const { W, cageXyz, points } = weightsOf(cage, queries, s, o);
        const n = queries.length, c = cageXyz.length / 3, diag = diagonal(cageXyz);
        for (let p = 0; p < n; p++) {
          const q = queries[p];
          let sum = 0, magnitude = 0;
          const x = [0, 0, 0];
          for (let v = 0; v < c; v++) {
            const w = W[v * n + p];
            expect(Number.isFinite(w)).toBe(true);
            if (cage.idle.has(v)) expect(w).toBe(0);
            sum += w;
            magnitude += Math.abs(w);
            // Relative to the cage centre, so a 1e6 offset does not swamp the comparison.
            for (let k = 0; k < 3; k++) x[k] += w * (cageXyz[3 * v + k] - o[k]);
          }
          const error = Math.max(...[0, 1, 2].map((k) => Math.abs(x[k] - (points[3 * p + k] - o[k]))));
          if (q.kind === 'far') {
            // Exterior weights grow with the distance (they cancel to O(1/d³) before
            // normalizing), so float32 keeps the sum only relative to their magnitude.
            expect(Math.abs(sum - 1)).toBeLessThanOrEqual(1e-5 * Math.max(1, magnitude));
            worstFarSum = Math.max(worstFarSum, Math.abs(sum - 1));
            continue;
          }
          if (bounded(q.kind)) expect(Math.abs(sum - 1)).toBeLessThanOrEqual(1e-5);
          else expect(Math.abs(sum - 1)).toBeLessThanOrEqual(1e-5 * Math.max(1, magnitude));
          if (!cage.closed) continue;
          if (bounded(q.kind)) expect(error).toBeLessThanOrEqual(1e-5 * diag);
          else expect(error).toBeLessThanOrEqual(1e-5 * diag * Math.max(1, magnitude));
          if (q.expected) {
            // On the surface MVC reduce to the triangle's linear interpolation.
            const want = new Map(q.expected);
            for (let v = 0; v < c; v++) {
              const tolerance = q.kind === 'vertex' ? 1e-6 : 1e-5;
              expect(Math.abs(W[v * n + p] - (want.get(v) ?? 0))).toBeLessThanOrEqual(tolerance);
            }
          }
        }
      }),
      { seed: SEED, numRuns: 400 },
    );
    console.log('property_mvc: worst |Σw − 1| of points 1e3..1e6 radii away:', worstFarSum.toExponential(2));
  });

  it('do not change when cage and points are scaled and translated together', () => {
    fc.assert(
      fc.property(cageSpec, fc.array(querySpec, { minLength: 1, maxLength: 16 }), scale, offset, (spec, specs, s, [ox, oy, oz, reach]) => {
        count('invariance');
        const cage = buildCage(spec);
        const queries = specs.map((q) => buildQuery(cage, q)).filter((q) => q.kind !== 'far');
        if (queries.length === 0) return;
        const base = weightsOf(cage, queries).W;
        const moved = weightsOf(cage, queries, s, [ox * reach * s, oy * reach * s, oz * reach * s]).W;
        const n = queries.length, c = cage.positions.length / 3;
        for (let p = 0; p < n; p++) {
          let magnitude = 0;
          for (let v = 0; v < c; v++) magnitude += Math.abs(base[v * n + p]);
          const tolerance = bounded(queries[p].kind) ? 1e-5 : 1e-5 * Math.max(1, magnitude);
          for (let v = 0; v < c; v++) expect(Math.abs(moved[v * n + p] - base[v * n + p])).toBeLessThanOrEqual(tolerance);
        }
      }),
      { seed: SEED, numRuns: 250 },
    );
  });

  it('follow a relabeling of the cage vertices and a flip of every triangle', () => {
    fc.assert(
      fc.property(cageSpec, fc.array(querySpec, { minLength: 1, maxLength: 16 }), fc.nat(), (spec, specs, shuffleSeed) => {
        count('relabeling');
        const cage = buildCage(spec);
        const queries = specs.map((q) => buildQuery(cage, q)).filter((q) => q.kind !== 'far');
        if (queries.length === 0) return;
        const c = cage.positions.length / 3, n = queries.length;
        const label = permutation(c, shuffleSeed);
        const positions = new Float64Array(3 * c);
        for (let v = 0; v < c; v++) positions.set(at(cage.positions, v), 3 * label[v]);
        const triangles = new Int32Array(cage.triangles.length);
        for (let i = 0; i < triangles.length; i += 3) {
          triangles[i] = label[cage.triangles[i]];
          triangles[i + 1] = label[cage.triangles[i + 2]];
          triangles[i + 2] = label[cage.triangles[i + 1]];
        }
        const points = new Float64Array(queries.flatMap((q) => q.p));
        const a = computeWeights(core, points, cage.positions, cage.triangles);
        const b = computeWeights(core, points, positions, triangles);
        for (let p = 0; p < n; p++) {
          let magnitude = 0;
          for (let v = 0; v < c; v++) magnitude += Math.abs(a[v * n + p]);
          for (let v = 0; v < c; v++) expect(Math.abs(b[label[v] * n + p] - a[v * n + p])).toBeLessThanOrEqual(1e-6 * Math.max(1, magnitude));
        }
      }),
      { seed: SEED, numRuns: 200 },
    );
  });

  it('refuse broken input with the right CoreError status, never a crash', () => {
    const damage = fc.constantFrom('nan-point', 'inf-cage', 'index-high', 'index-negative', 'no-triangles', 'all-degenerate');
    fc.assert(
      fc.property(cageSpec, fc.array(querySpec, { minLength: 1, maxLength: 8 }), damage, fc.nat(), (spec, specs, kind, where) => {
        count('bad input');
        const cage = buildCage(spec);
        const points = new Float64Array(specs.flatMap((q) => buildQuery(cage, q).p));
        const positions = cage.positions.slice();
        let triangles = cage.triangles.slice();
        let status: number;
        if (kind === 'nan-point') {
          points[where % points.length] = NaN;
          status = 2;
        } else if (kind === 'inf-cage') {
          positions[where % positions.length] = -Infinity;
          status = 2;
        } else if (kind === 'index-high' || kind === 'index-negative') {
          triangles[where % triangles.length] = kind === 'index-high' ? positions.length / 3 + (where % 3) : -1 - (where % 3);
          status = 1;
        } else if (kind === 'no-triangles') {
          triangles = new Int32Array(0);
          status = 3;
        } else {
          // Every triangle collapsed onto its first corner: nothing usable is left.
          for (let i = 0; i < triangles.length; i += 3) triangles[i + 1] = triangles[i + 2] = triangles[i];
          status = 3;
        }
        let thrown: unknown;
        try {
          computeWeights(core, points, positions, triangles);
        } catch (error) {
          thrown = error;
        }
        expect(thrown).toBeInstanceOf(CoreError);
        expect((thrown as CoreError).status).toBe(status);
      }),
      { seed: SEED, numRuns: 200 },
    );
    // The module still works after every refusal.
    const box = unitBox();
    const w = computeWeights(core, new Float64Array([0, 0, 0]), box.positions, box.triangles);
    expect(w.reduce((a, b) => a + b, 0)).toBeCloseTo(1, 5);
  });
});

/** A permutation of [0, n) from a seed (mulberry32 + Fisher–Yates). */
function permutation(n: number, seed: number): number[] {
  let s = seed >>> 0;
  const random = () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = Math.imul(s ^ (s >>> 15), s | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const p = Array.from({ length: n }, (_, i) => i);
  for (let i = n - 1; i > 0; i--) {
    const j = Math.floor(random() * (i + 1));
    [p[i], p[j]] = [p[j], p[i]];
  }
  return p;
}
