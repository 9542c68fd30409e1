// Property tests (fast-check, fixed seed) of Regenerate region's subdivision
// (web/core/cage_edit/region_subdivide.ts) on star-shaped cages and a box: for any selection and
// density, the cage stays closed, manifold and outward (the wasm topology check), each selected
// face is tiled by exactly `density` region faces (same plane, same area, centroids inside it),
// every face sharing no edge with the selection is kept with its corners bit for bit, and the
// movable vertices are exactly those that only region faces share: none of them is on a face
// outside the region, so the shrink-wrap cannot move the rest of the cage.
import fc from 'fast-check';
import { beforeAll, expect, it } from 'vitest';
import { type CageGeometry } from '../../web/core/cage_edit/cage_topology_edit';
import { REGION_DENSITIES, subdivideRegion, type RegionDensity } from '../../web/core/cage_edit/region_subdivide';
import { carryField } from '../../web/core/cage_edit/vertex_parents';
import { analyzeTopology } from '../../web/core/topology';
import type { CoreModule } from '../../web/core/wasm_module';
import { loadCoreForTests } from './support/load_core';
import { icosphere, starShaped, unitBox } from './support/random_meshes';

const SEED = 20261226;
let core: CoreModule;
beforeAll(async () => {
  core = await loadCoreForTests();
});

const cageArb: fc.Arbitrary<CageGeometry> = fc.oneof(
  fc.constant(unitBox()),
  fc.record({ sub: fc.integer({ min: 0, max: 1 }), radii: fc.array(fc.double({ min: 0.7, max: 1.3, noNaN: true }), { minLength: 1, maxLength: 20 }) })
    .map(({ sub, radii }) => starShaped(icosphere(sub), radii)),
);

type V3 = [number, number, number];
const corner = (c: CageGeometry, t: number, k: number): V3 => {
  const v = c.triangles[3 * t + k];
  return [c.positions[3 * v], c.positions[3 * v + 1], c.positions[3 * v + 2]];
};
const sub = (a: V3, b: V3): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const cross = (a: V3, b: V3): V3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const dot = (a: V3, b: V3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const areaOf = (c: CageGeometry, t: number): number => Math.hypot(...cross(sub(corner(c, t, 1), corner(c, t, 0)), sub(corner(c, t, 2), corner(c, t, 0)))) / 2;
const faceKey = (c: CageGeometry, t: number): string => [0, 1, 2].map((k) => corner(c, t, k).join(',')).join(' ');

/** Whether p lies in old triangle t (barycentric coordinates in [−ε, 1 + ε], distance to its plane ≈ 0). */
function inside(c: CageGeometry, t: number, p: V3): boolean {
  const a = corner(c, t, 0), e1 = sub(corner(c, t, 1), a), e2 = sub(corner(c, t, 2), a), d = sub(p, a);
  const n = cross(e1, e2), nn = dot(n, n);
  if (Math.abs(dot(d, n)) > 1e-9 * Math.sqrt(nn) * Math.sqrt(dot(e1, e1))) return false;
  const u = dot(cross(d, e2), n) / nn, v = dot(cross(e1, d), n) / nn;
  return u >= -1e-9 && v >= -1e-9 && u + v <= 1 + 1e-9;
}

const selectionArb = fc.record({ cage: cageArb, pick: fc.array(fc.nat(), { minLength: 1, maxLength: 8 }), density: fc.constantFrom(...REGION_DENSITIES) });

it('tiles each selected face by density region faces, keeps the faces away from it and moves nothing outside it', () => {
  fc.assert(
    fc.property(selectionArb, ({ cage, pick, density }) => {
      const count = cage.triangles.length / 3;
      const faces = [...new Set(pick.map((p) => p % count))];
      const edit = subdivideRegion(cage, faces, density as RegionDensity);
      if (!edit.ok) throw new Error(edit.reason);
      const { result, regionFaces, movable } = edit.region;
      const after = result.cage;
      expect(analyzeTopology(core, after.positions, after.triangles)).toMatchObject({
        boundaryEdges: 0, nonManifoldEdges: 0, inconsistentEdges: 0, nonManifoldVertices: 0, degenerateTriangles: 0, volumeSign: 1, components: 1,
      });
      expect(regionFaces.length).toBe(density * faces.length);
      // Each region face lies in exactly one selected face; their areas add up to its area.
      const area = new Map<number, number>(faces.map((f) => [f, 0]));
      for (const r of regionFaces) {
        const centroid = [0, 1, 2].map((i) => (corner(after, r, 0)[i] + corner(after, r, 1)[i] + corner(after, r, 2)[i]) / 3) as V3;
        const home = faces.filter((f) => [0, 1, 2].every((k) => inside(cage, f, corner(after, r, k))) && inside(cage, f, centroid));
        expect(home.length).toBe(1);
        area.set(home[0], area.get(home[0])! + areaOf(after, r));
      }
      for (const f of faces) expect(area.get(f)!).toBeCloseTo(areaOf(cage, f), 12);
      // Faces sharing no edge with the selection: kept, corners bit for bit.
      const edges = new Set<string>();
      const edgeKeys = (c: CageGeometry, t: number) => [0, 1, 2].map((k) => [c.triangles[3 * t + k], c.triangles[3 * t + ((k + 1) % 3)]].sort((x, y) => x - y).join('-'));
      for (const f of faces) for (const e of edgeKeys(cage, f)) edges.add(e);
      const shown = new Set(Array.from({ length: after.triangles.length / 3 }, (_, t) => faceKey(after, t)));
      for (let t = 0; t < count; t++) if (!edgeKeys(cage, t).some((e) => edges.has(e))) expect(shown.has(faceKey(cage, t))).toBe(true);
      // Movable: exactly the vertices all of whose faces are region faces.
      const inRegion = new Set(regionFaces);
      const outsideVertex = new Set<number>();
      for (let t = 0; t < after.triangles.length / 3; t++) if (!inRegion.has(t)) for (let k = 0; k < 3; k++) outsideVertex.add(after.triangles[3 * t + k]);
      for (let v = 0; v < movable.length; v++) expect(movable[v]).toBe(outsideVertex.has(v) ? 0 : 1);
      // The parents reproduce every position (the pose carries over).
      const again = carryField(result.parents, cage.positions);
      for (let i = 0; i < again.length; i++) expect(again[i]).toBeCloseTo(after.positions[i], 12);
    }),
    { seed: SEED, numRuns: 60 },
  );
});

it('a ×16 region has inner vertices to move even for one selected face; ×4 of one face has none', () => {
  const box = unitBox();
  const four = subdivideRegion(box, [0], 4), sixteen = subdivideRegion(box, [0], 16);
  if (!four.ok || !sixteen.ok) throw new Error('refused');
  expect(four.region.movable.reduce((a, b) => a + b, 0)).toBe(0);
  expect(sixteen.region.movable.reduce((a, b) => a + b, 0)).toBe(3);
});

it('refuses an empty selection and a density it does not offer, with the reason', () => {
  const box = unitBox();
  const none = subdivideRegion(box, [], 4);
  expect(none.ok).toBe(false);
  if (!none.ok) expect(none.reason).toContain('no faces are selected');
  const odd = subdivideRegion(box, [0], 8 as RegionDensity);
  expect(odd.ok).toBe(false);
  if (!odd.ok) expect(odd.reason).toContain('×4, ×16');
});
