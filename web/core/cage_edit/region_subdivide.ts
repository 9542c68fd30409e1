// The first half of Regenerate region (edit cage mode): the selected faces are subdivided 1-to-4
// once per level (subdivideFaces, neighbours split to stay conforming), and the vertices that
// only region faces share are marked movable; the worker then shrink-wraps exactly those toward
// the mesh (wasm/src/cage/shrink_region.h). So:
//  - a face that shares no edge with the region is kept as it was (corners bit for bit);
//  - a neighbour sharing an edge is split at that edge's midpoint, which stays fixed (it is on
//    a face outside the region), so the neighbour's pieces tile it exactly;
//  - the region's faces are the 4^levels children of each selected face.
// Which new faces are the children follows from subdivideFaces' order: the untouched faces
// first, in their order, then for each changed face in order its pieces (4 for a face with
// three split edges, 2 or 3 for one with one or two).
import { subdivideFaces, type CageGeometry, type TopologyEditResult } from './cage_topology_edit';
import { composeKept, composeParents } from './vertex_parents';

/** How many faces Regenerate region makes of each selected face (4 per subdivision level). */
export const REGION_DENSITIES = [4, 16] as const;
export type RegionDensity = (typeof REGION_DENSITIES)[number];
export const DEFAULT_REGION_DENSITY: RegionDensity = 4;

export function isRegionDensity(value: unknown): value is RegionDensity {
  return (REGION_DENSITIES as readonly unknown[]).includes(value);
}

export interface RegionSubdivision {
  /** The subdivided cage relative to the one before (kept vertices and parents composed over the levels). */
  result: TopologyEditResult;
  /** The new cage's faces tiling the selected ones (density of them per selected face), ascending. */
  regionFaces: Int32Array;
  /** Per new vertex: 1 when every face around it is a region face (the shrink-wrap may move it). */
  movable: Uint8Array;
}

export type RegionSubdivide = { ok: true; region: RegionSubdivision } | { ok: false; reason: string };

const edgeKey = (a: number, b: number): number => (a < b ? a * 0x200000 + b : b * 0x200000 + a);

/** The faces `subdivideFaces(cage, faces)` made of `faces` (their 1-to-4 children), ascending. */
function childrenOf(cage: CageGeometry, faces: readonly number[], subdivided: Int32Array): number[] {
  const T = cage.triangles;
  const split = new Set<number>();
  for (const f of faces) for (let k = 0; k < 3; k++) split.add(edgeKey(T[3 * f + k], T[3 * f + ((k + 1) % 3)]));
  const selected = new Set(faces);
  const count = T.length / 3;
  let next = 0;
  const pieces: { face: number; splitEdges: number }[] = [];
  for (let t = 0; t < count; t++) {
    let n = 0;
    for (let k = 0; k < 3; k++) if (split.has(edgeKey(T[3 * t + k], T[3 * t + ((k + 1) % 3)]))) n++;
    if (n === 0) next++;
    else pieces.push({ face: t, splitEdges: n });
  }
  const children: number[] = [];
  for (const { face, splitEdges } of pieces) {
    if (selected.has(face)) children.push(next, next + 1, next + 2, next + 3);
    next += 1 + splitEdges;
  }
  if (next !== subdivided.length / 3) throw new Error(`region subdivision: ${next} faces expected, ${subdivided.length / 3} made`);
  return children;
}

/** Vertices every face around which is in `faces`. */
function innerVertices(triangles: Int32Array, vertexCount: number, faces: readonly number[]): Uint8Array {
  const inRegion = new Uint8Array(triangles.length / 3);
  for (const f of faces) inRegion[f] = 1;
  const movable = new Uint8Array(vertexCount).fill(1);
  const seen = new Uint8Array(vertexCount);
  for (let t = 0; t < triangles.length / 3; t++)
    for (let k = 0; k < 3; k++) {
      const v = triangles[3 * t + k];
      seen[v] = 1;
      if (!inRegion[t]) movable[v] = 0;
    }
  for (let v = 0; v < vertexCount; v++) movable[v] &= seen[v];
  return movable;
}

/** Subdivides the selected faces for Regenerate region (see the top of this file), or says why not. */
export function subdivideRegion(cage: CageGeometry, faces: readonly number[], density: RegionDensity): RegionSubdivide {
  if (!isRegionDensity(density)) return { ok: false, reason: `the region density must be one of ${REGION_DENSITIES.map((d) => '×' + d).join(', ')}` };
  const levels = Math.round(Math.log(density) / Math.log(4));
  let current = cage, region = [...new Set(faces)].sort((a, b) => a - b);
  let total: TopologyEditResult | null = null;
  for (let level = 0; level < levels; level++) {
    const edit = subdivideFaces(current, region);
    if (!edit.ok) return edit;
    const r = edit.result;
    region = childrenOf(current, region, r.cage.triangles);
    total = total
      ? { ...r, keptVertices: composeKept(total.keptVertices, r.keptVertices), parents: composeParents(total.parents, r.parents) }
      : r;
    current = r.cage;
  }
  if (!total) return { ok: false, reason: 'nothing to subdivide' };
  const movable = innerVertices(total.cage.triangles, total.cage.positions.length / 3, region);
  return { ok: true, region: { result: total, regionFaces: Int32Array.from(region), movable } };
}
