// Property tests (fast-check, fixed seed) of the cage topology edits: on star-shaped cages and a
// box, any selection subdivided, any edge split or collapsed, any valence-3 vertex dissolved
// gives a cage the wasm topology check (an independent implementation) finds closed, manifold
// and outward, with the Euler characteristic kept, the parents reproducing every position, and
// the untouched vertices and triangles first and in their old order. Refusals say why.
import fc from 'fast-check';
import { beforeAll, describe, expect, it } from 'vitest';
import {
  collapseEdge, dissolveVertex, facesOfVertices, splitEdge, subdivideFaces, type CageGeometry, type TopologyEditResult,
} from '../../web/core/cage_edit/cage_topology_edit';
import { carryField, carryPose, composeParents, identityParents } from '../../web/core/cage_edit/vertex_parents';
import { analyzeTopology } from '../../web/core/topology';
import type { CoreModule } from '../../web/core/wasm_module';
import { loadCoreForTests } from './support/load_core';
import { icosphere, starShaped, unitBox } from './support/random_meshes';

const SEED = 20261225;
let core: CoreModule;
beforeAll(async () => {
  core = await loadCoreForTests();
});

const cageArb: fc.Arbitrary<CageGeometry> = fc.oneof(
  fc.constant(unitBox()),
  fc.record({ sub: fc.integer({ min: 0, max: 2 }), radii: fc.array(fc.double({ min: 0.7, max: 1.3, noNaN: true }), { minLength: 1, maxLength: 30 }) })
    .map(({ sub, radii }) => starShaped(icosphere(sub), radii)),
);

function volume(c: CageGeometry): number {
  const P = c.positions, T = c.triangles;
  let v = 0;
  for (let t = 0; t < T.length; t += 3) {
    const [a, b, d] = [T[t], T[t + 1], T[t + 2]].map((i) => [P[3 * i], P[3 * i + 1], P[3 * i + 2]]);
    v += a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0]) + a[2] * (b[0] * d[1] - b[1] * d[0]);
  }
  return v / 6;
}

function edgesOf(T: Int32Array): [number, number][] {
  const seen = new Map<string, [number, number]>();
  for (let t = 0; t < T.length; t += 3)
    for (let k = 0; k < 3; k++) {
      const a = T[t + k], b = T[t + ((k + 1) % 3)];
      seen.set(`${Math.min(a, b)},${Math.max(a, b)}`, [Math.min(a, b), Math.max(a, b)]);
    }
  return [...seen.values()];
}

/** The invariants every accepted edit keeps. */
function expectValidEdit(before: CageGeometry, r: TopologyEditResult): void {
  const after = r.cage;
  const t = analyzeTopology(core, after.positions, after.triangles);
  expect(t).toMatchObject({ boundaryEdges: 0, nonManifoldEdges: 0, inconsistentEdges: 0, nonManifoldVertices: 0, degenerateTriangles: 0, volumeSign: 1, unusedVertices: 0, components: 1 });
  const V = after.positions.length / 3, F = after.triangles.length / 3;
  expect(V - edgesOf(after.triangles).length + F).toBe(2);
  // Parents reproduce every position (exact for kept vertices and midpoints).
  const n = r.parents.offsets.length - 1;
  expect(n).toBe(V);
  const again = carryField(r.parents, before.positions);
  for (let i = 0; i < again.length; i++) expect(again[i]).toBeCloseTo(after.positions[i], 12);
  // Kept vertices first, in their old order.
  for (let i = 1; i < r.keptVertices.length; i++) expect(r.keptVertices[i]).toBeGreaterThan(r.keptVertices[i - 1]);
  // Untouched triangles first, in their old order: a subsequence of the old ones through the kept map.
  const oldToNew = new Map<number, number>();
  r.keptVertices.forEach((old, i) => oldToNew.set(old, i));
  let j = 0;
  const T0 = before.triangles, T1 = after.triangles;
  let kept = 0;
  for (let t = 0; t < T0.length / 3 && j < F; t++) {
    const mapped = [0, 1, 2].map((k) => oldToNew.get(T0[3 * t + k]));
    if (mapped.every((x, k) => x === T1[3 * j + k])) { j++; kept++; }
  }
  // ...and every old triangle found anywhere in the new cage is among those first ones.
  const newSet = new Set<string>();
  for (let t = 0; t < F; t++) newSet.add([0, 1, 2].map((k) => T1[3 * t + k]).join(','));
  let found = 0;
  for (let t = 0; t < T0.length / 3; t++) if (newSet.has([0, 1, 2].map((k) => oldToNew.get(T0[3 * t + k])).join(','))) found++;
  expect(kept).toBe(found);
}

describe('subdivideFaces', () => {
  it('keeps any cage closed, manifold and outward, with its volume, for any selection', () => {
    fc.assert(
      fc.property(cageArb, fc.array(fc.nat(), { minLength: 1, maxLength: 12 }), (cage, picks) => {
        const F = cage.triangles.length / 3;
        const faces = picks.map((p) => p % F);
        const edit = subdivideFaces(cage, faces);
        if (!edit.ok) throw new Error(edit.reason);
        expectValidEdit(cage, edit.result);
        expect(volume(edit.result.cage)).toBeCloseTo(volume(cage), 10);
        // Every selected face became four: at least 3 new triangles per distinct face.
        const distinct = new Set(faces).size;
        expect(edit.result.cage.triangles.length / 3 - F).toBeGreaterThanOrEqual(3 * distinct);
        // New vertices are the edge midpoints of the selected faces, no more.
        const midpoints = new Set<string>();
        for (const f of new Set(faces)) for (let k = 0; k < 3; k++) {
          const a = cage.triangles[3 * f + k], b = cage.triangles[3 * f + ((k + 1) % 3)];
          midpoints.add(`${Math.min(a, b)},${Math.max(a, b)}`);
        }
        expect(edit.result.cage.positions.length / 3 - cage.positions.length / 3).toBe(midpoints.size);
        // The old vertices keep their positions bit for bit.
        expect([...edit.result.cage.positions.subarray(0, cage.positions.length)]).toEqual([...cage.positions]);
      }),
      { seed: SEED, numRuns: 60 },
    );
  });

  it('refuses an empty selection and faces that do not exist', () => {
    expect(subdivideFaces(unitBox(), [])).toEqual({ ok: false, reason: 'no faces are selected (select the vertices of at least one face)' });
    expect(subdivideFaces(unitBox(), [12])).toEqual({ ok: false, reason: 'there is no face 12 (the cage has 12)' });
  });

  it('reports the counts it added', () => {
    const edit = subdivideFaces(icosphere(1), [0]);
    expect(edit.ok && edit.result.summary).toBe('subdivided 1 face: +3 vertices, +6 triangles');
  });
});

describe('splitEdge and collapseEdge', () => {
  it('split then collapse of any edge keeps the cage valid', () => {
    fc.assert(
      fc.property(cageArb, fc.nat(), (cage, pick) => {
        const edges = edgesOf(cage.triangles);
        const [a, b] = edges[pick % edges.length];
        const split = splitEdge(cage, a, b);
        if (!split.ok) throw new Error(split.reason);
        expectValidEdit(cage, split.result);
        expect(split.result.cage.positions.length / 3).toBe(cage.positions.length / 3 + 1);
        expect(split.result.cage.triangles.length / 3).toBe(cage.triangles.length / 3 + 2);
        const collapse = collapseEdge(cage, a, b);
        if (collapse.ok) {
          expectValidEdit(cage, collapse.result);
          expect(collapse.result.cage.triangles.length / 3).toBe(cage.triangles.length / 3 - 2);
        } else expect(collapse.reason).toMatch(/pinch|turn face/);
      }),
      { seed: SEED, numRuns: 80 },
    );
  });

  it('refuses a collapse that would pinch (a bipyramid equator edge) or flatten a tetrahedron, and a non-edge', () => {
    // Triangular bipyramid: equator 0 1 2, poles 3 (up) and 4 (down).
    const bipyramid: CageGeometry = {
      positions: new Float64Array([1, 0, 0, -0.5, 0.87, 0, -0.5, -0.87, 0, 0, 0, 1, 0, 0, -1]),
      triangles: new Int32Array([0, 1, 3, 1, 2, 3, 2, 0, 3, 1, 0, 4, 2, 1, 4, 0, 2, 4]),
    };
    expect(analyzeTopology(core, bipyramid.positions, bipyramid.triangles).volumeSign).toBe(1);
    expect(collapseEdge(bipyramid, 0, 1)).toEqual({ ok: false, reason: 'collapsing edge 0–1 would pinch the cage (its ends share 3 neighbours, not 2)' });
    const tetra: CageGeometry = { positions: new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]), triangles: new Int32Array([0, 2, 1, 0, 1, 3, 1, 2, 3, 2, 0, 3]) };
    expect(collapseEdge(tetra, 0, 1).ok).toBe(false);
    expect(collapseEdge(unitBox(), 0, 6)).toEqual({ ok: false, reason: 'vertices 0 and 6 are not joined by an edge (select the two ends of one edge)' });
  });
});

describe('dissolveVertex', () => {
  it('undoes a split of a triangle: a vertex added in a face comes back out', () => {
    fc.assert(
      fc.property(cageArb, fc.nat(), (cage, pick) => {
        // Split a face at its centroid (a valence-3 vertex), then dissolve it.
        const F = cage.triangles.length / 3, f = pick % F, n = cage.positions.length / 3;
        const T = cage.triangles;
        const [a, b, c] = [T[3 * f], T[3 * f + 1], T[3 * f + 2]];
        const positions = new Float64Array([...cage.positions, ...[0, 1, 2].map((k) => (cage.positions[3 * a + k] + cage.positions[3 * b + k] + cage.positions[3 * c + k]) / 3)]);
        const rest = [...T.subarray(0, 3 * f), ...T.subarray(3 * f + 3)];
        const withCentre: CageGeometry = { positions, triangles: new Int32Array([...rest, a, b, n, b, c, n, c, a, n]) };
        const edit = dissolveVertex(withCentre, n);
        if (!edit.ok) throw new Error(edit.reason);
        expectValidEdit(withCentre, edit.result);
        expect([...edit.result.cage.positions]).toEqual([...cage.positions]);
        expect(edit.result.cage.triangles.length).toBe(T.length);
      }),
      { seed: SEED, numRuns: 40 },
    );
  });

  it('refuses another valence and a tetrahedron', () => {
    expect(dissolveVertex(icosphere(0), 0)).toEqual({ ok: false, reason: 'vertex 0 has valence 5; only a vertex with 3 neighbours can be dissolved' });
    const tetra: CageGeometry = { positions: new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]), triangles: new Int32Array([0, 2, 1, 0, 1, 3, 1, 2, 3, 2, 0, 3]) };
    expect(dissolveVertex(tetra, 3).ok).toBe(false);
  });
});

describe('facesOfVertices and carryField', () => {
  it('selects the faces with all corners selected, and carries midpoints as averages', () => {
    expect(facesOfVertices(unitBox().triangles, [0, 1, 2, 3])).toEqual([0, 1]);
    const cage = icosphere(0);
    const edit = splitEdge(cage, 0, 11);
    if (!edit.ok) throw new Error(edit.reason);
    const field = new Float64Array(cage.positions.length).map((_, i) => i);
    const carried = carryField(edit.result.parents, field);
    expect([...carried.subarray(36, 39)]).toEqual([0, 1, 2].map((k) => (field[k] + field[33 + k]) / 2));
  });
});

describe('carryPose and composeParents', () => {
  it('keeps every displacement through two edits, and a pose at rest stays at rest', () => {
    fc.assert(
      fc.property(cageArb, fc.nat(), fc.nat(), (cage, f, e) => {
        const first = subdivideFaces(cage, [f % (cage.triangles.length / 3)]);
        if (!first.ok) throw new Error(first.reason);
        const mid = first.result.cage;
        const edges = edgesOf(mid.triangles);
        const [a, b] = edges[e % edges.length];
        const second = splitEdge(mid, a, b);
        if (!second.ok) throw new Error(second.reason);
        const parents = composeParents(first.result.parents, second.result.parents);
        const newRest = second.result.cage.positions;
        // A rigid translation of the old pose carries over as the same translation.
        const pose = cage.positions.map((x, i) => x + [0.1, -0.2, 0.3][i % 3]);
        const carried = carryPose(cage.positions, pose, newRest, parents);
        for (let i = 0; i < carried.length; i++) expect(carried[i] - newRest[i]).toBeCloseTo([0.1, -0.2, 0.3][i % 3], 12);
        expect([...carryPose(cage.positions, cage.positions, newRest, parents)]).toEqual([...newRest]);
        // The composed parents still reproduce the positions.
        const again = carryField(parents, cage.positions);
        for (let i = 0; i < again.length; i++) expect(again[i]).toBeCloseTo(newRest[i], 12);
        expect([...carryField(identityParents(cage.positions.length / 3), cage.positions)]).toEqual([...cage.positions]);
      }),
      { seed: SEED, numRuns: 30 },
    );
  });
});
