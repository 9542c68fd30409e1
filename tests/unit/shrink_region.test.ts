// Regenerate region through the wasm core in Node, as a worker runs it (region_subdivide.ts, then
// shrink_region.ts), on the sample Man and its 320-face nested cage: the vertices off the mask
// keep their positions bit for bit and the faces with no masked corner their corners, evaluateCage finds the result closed, manifold, outward,
// enclosing and free of intersections, ×16 moves inner vertices closer to the mesh, and a region
// touching the mesh or a cage leaving the mesh outside is refused with the reason.
import { readFileSync } from 'node:fs';
import { beforeAll, expect, it } from 'vitest';
import { evaluateCage } from '../../web/core/cage';
import { subdivideRegion, type RegionDensity } from '../../web/core/cage_edit/region_subdivide';
import { shrinkRegion } from '../../web/core/cage_edit/shrink_region';
import type { CageGeometry } from '../../web/core/cage_edit/cage_topology_edit';
import { parseObj } from '../../web/core/obj_parser';
import type { CoreModule } from '../../web/core/wasm_module';
import { loadCoreForTests } from './support/load_core';

const sample = (name: string) => parseObj(name, readFileSync(new URL('../../public/samples/' + name, import.meta.url)));
const mesh = sample('man.obj');
const cage: CageGeometry = (({ positions, triangles }) => ({ positions, triangles }))(sample('man_cage320.obj'));
let core: CoreModule;
beforeAll(async () => {
  core = await loadCoreForTests();
});

/** The faces spanned by the cage vertices nearest the one farthest along +x (the tip of an arm). */
function armTip(c: CageGeometry, want: number): number[] {
  const n = c.positions.length / 3;
  let tip = 0;
  for (let v = 1; v < n; v++) if (c.positions[3 * v] > c.positions[3 * tip]) tip = v;
  const d = (v: number) => Math.hypot(...[0, 1, 2].map((k) => c.positions[3 * v + k] - c.positions[3 * tip + k]));
  const order = Array.from({ length: n }, (_, v) => v).sort((a, b) => d(a) - d(b));
  for (let m = 3; ; m++) {
    const set = new Set(order.slice(0, m));
    const faces = [];
    for (let t = 0; t < c.triangles.length / 3; t++) if ([0, 1, 2].every((k) => set.has(c.triangles[3 * t + k]))) faces.push(t);
    if (faces.length >= want) return faces;
  }
}

function regenerate(c: CageGeometry, faces: number[], density: RegionDensity) {
  const sub = subdivideRegion(c, faces, density);
  if (!sub.ok) throw new Error(sub.reason);
  const { result, movable } = sub.region;
  const request = { meshPositions: mesh.positions, meshTriangles: mesh.triangles, cagePositions: result.cage.positions, cageTriangles: result.cage.triangles, movable };
  return { subdivided: result.cage, movable, shrunk: shrinkRegion(core, request) };
}

it.each([4, 16] as const)('×%i moves only the inner vertices, and the cage keeps every promise', (density) => {
  const { subdivided, movable, shrunk } = regenerate(cage, armTip(cage, 12), density);
  if (!shrunk.ok) throw new Error(shrunk.reason);
  let moved = 0;
  for (let v = 0; v < movable.length; v++) {
    const same = [0, 1, 2].every((k) => Object.is(shrunk.positions[3 * v + k], subdivided.positions[3 * v + k]));
    if (!movable[v]) expect(same).toBe(true);
    else if (!same) moved++;
  }
  expect(moved).toBeGreaterThan(0);
  expect(shrunk.moves).toBeGreaterThanOrEqual(moved);
  // Faces with no movable corner: the same corners in the same slot (flips only rewrite faces around movable vertices).
  const T = subdivided.triangles;
  expect(shrunk.triangles.length).toBe(T.length);
  for (let t = 0; t < T.length / 3; t++)
    if (!movable[T[3 * t]] && !movable[T[3 * t + 1]] && !movable[T[3 * t + 2]]) expect(Array.from(shrunk.triangles.subarray(3 * t, 3 * t + 3))).toEqual(Array.from(T.subarray(3 * t, 3 * t + 3)));
  const q = evaluateCage(core, mesh.positions, mesh.triangles, shrunk.positions, shrunk.triangles);
  expect(q).toMatchObject({ closed: true, manifold: true, outward: true, insideFraction: 1, intersections: 0, selfIntersections: 0 });
});

it('refuses a region that touches the mesh, and a cage that leaves the mesh outside, with nothing moved', () => {
  const faces = armTip(cage, 12);
  const sub = subdivideRegion(cage, faces, 16);
  if (!sub.ok) throw new Error(sub.reason);
  const { result, movable } = sub.region;
  const touching = result.cage.positions.slice();
  const v = movable.indexOf(1);
  touching.set(mesh.positions.subarray(0, 3), 3 * v); // an inner cage vertex on a mesh vertex
  const request = { meshPositions: mesh.positions, meshTriangles: mesh.triangles, cagePositions: touching, cageTriangles: result.cage.triangles, movable };
  const refused = shrinkRegion(core, request);
  expect(refused.ok).toBe(false);
  if (!refused.ok) expect(refused.reason).toMatch(/^\d+ of the region's faces touch or cross the mesh/);
  const away = result.cage.positions.map((x, i) => (i % 3 === 0 ? x + 10 : x));
  const outside = shrinkRegion(core, { ...request, cagePositions: away });
  expect(outside.ok).toBe(false);
  if (!outside.ok) expect(outside.reason).toContain('outside the cage');
  expect(() => shrinkRegion(core, { ...request, movable: movable.subarray(1) })).toThrow(/mask entries/);
});
