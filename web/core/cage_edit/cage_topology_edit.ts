// Topology edits of a closed, manifold, outward cage, each keeping it so (or refused with the
// reason): subdivide faces (1-to-4 midpoint split, neighbours split to stay conforming), split
// an edge, collapse an edge, dissolve a vertex of valence 3. Pure functions on typed arrays.
//
// Every edit keeps the order of what it leaves alone: the new cage's vertices are the kept old
// vertices in their old order, then the new ones; its triangles are the untouched old triangles
// in their old order, then the new ones. Links write an edited cage as a difference from the
// cage it came from (share_link_format/cage_edit_section.ts), which is short because of this.
//
// Each new-cage vertex v has parents: old vertices p_i with weights w_i (sum 1) such that
//   x_v = sum_i w_i x_{p_i}       (a midpoint: two parents of 1/2; a kept vertex: itself)
// so a displacement field d on the old cage (a pose, a key) carries over as d'_v = sum w_i d_{p_i}.
//
// Why each edit stays closed, manifold and outward:
// - midpoint splits replace each triangle by triangles that tile it with the same winding (the
//   surface, and so the enclosed volume, is unchanged);
// - collapsing (a, b) keeps a 2-manifold when a and b share exactly two neighbours (the link
//   condition) and the cage keeps more than 4 vertices; it is refused when a remaining
//   triangle would turn over (its normal reverses) or lose its area;
// - dissolving v of valence 3 replaces its three triangles by the one on its ring, refused when
//   that triangle exists already (a tetrahedron) or would face the other way.
// A collapse or dissolve moves the surface; whether it then meets the mesh is the live check's
// job (cage_live_check.ts), as for a vertex drag.

import type { VertexParents } from './vertex_parents';

export type { VertexParents };

export interface CageGeometry {
  positions: Float64Array;
  triangles: Int32Array;
}

export interface TopologyEditResult {
  cage: CageGeometry;
  /** Old index of each of the first keptVertices.length new vertices. */
  keptVertices: Int32Array;
  parents: VertexParents;
  /** What was done, for the status line ("subdivided 10 faces: +15 vertices, +30 triangles"). */
  summary: string;
}

export type TopologyEdit = { ok: true; result: TopologyEditResult } | { ok: false; reason: string };

const edgeKey = (a: number, b: number): number => (a < b ? a * 0x200000 + b : b * 0x200000 + a);

/** Triangles per undirected edge (two on a closed manifold). */
function edgeFaces(triangles: Int32Array): Map<number, number[]> {
  const map = new Map<number, number[]>();
  for (let t = 0; t < triangles.length / 3; t++) {
    for (let k = 0; k < 3; k++) {
      const key = edgeKey(triangles[3 * t + k], triangles[3 * t + ((k + 1) % 3)]);
      const list = map.get(key);
      if (list) list.push(t);
      else map.set(key, [t]);
    }
  }
  return map;
}

/** Builds a result from kept old vertices, new vertices (with parents) and kept / new triangles. */
class CageBuilder {
  private readonly remap: Int32Array;
  private readonly kept: number[] = [];
  private readonly positions: number[] = [];
  private readonly parentOffsets: number[] = [0];
  private readonly parentIndices: number[] = [];
  private readonly parentWeights: number[] = [];
  private readonly triangles: number[] = [];

  constructor(private readonly old: CageGeometry, removedVertices: ReadonlySet<number> = new Set()) {
    const n = old.positions.length / 3;
    this.remap = new Int32Array(n).fill(-1);
    for (let v = 0; v < n; v++) {
      if (removedVertices.has(v)) continue;
      this.remap[v] = this.kept.length;
      this.kept.push(v);
      this.positions.push(old.positions[3 * v], old.positions[3 * v + 1], old.positions[3 * v + 2]);
      this.parentIndices.push(v);
      this.parentWeights.push(1);
      this.parentOffsets.push(this.parentIndices.length);
    }
  }

  /** The new index of old vertex v. */
  index(v: number): number {
    return this.remap[v];
  }

  /** Gives kept vertex `v` (new index) other parents and the position they make. */
  reparent(v: number, parents: readonly number[], weights: readonly number[]): void {
    const rows = this.rows();
    rows[v] = { indices: [...parents], weights: [...weights] };
    this.setRows(rows);
    const p = this.mix(parents, weights);
    this.positions.splice(3 * v, 3, p[0], p[1], p[2]);
  }

  /** Appends a vertex made of old `parents`; returns its new index. */
  add(parents: readonly number[], weights: readonly number[]): number {
    const p = this.mix(parents, weights);
    this.positions.push(p[0], p[1], p[2]);
    this.parentIndices.push(...parents);
    this.parentWeights.push(...weights);
    this.parentOffsets.push(this.parentIndices.length);
    return this.positions.length / 3 - 1;
  }

  /** Appends a triangle of new indices. */
  triangle(a: number, b: number, c: number): void {
    this.triangles.push(a, b, c);
  }

  /** Keeps old triangle t (through the vertex remap). */
  keepTriangle(t: number): void {
    const T = this.old.triangles;
    this.triangles.push(this.remap[T[3 * t]], this.remap[T[3 * t + 1]], this.remap[T[3 * t + 2]]);
  }

  build(summary: string): TopologyEditResult {
    return {
      cage: { positions: Float64Array.from(this.positions), triangles: Int32Array.from(this.triangles) },
      keptVertices: Int32Array.from(this.kept),
      parents: {
        offsets: Int32Array.from(this.parentOffsets),
        indices: Int32Array.from(this.parentIndices),
        weights: Float64Array.from(this.parentWeights),
      },
      summary,
    };
  }

  private mix(parents: readonly number[], weights: readonly number[]): [number, number, number] {
    const P = this.old.positions;
    if (parents.length === 2 && weights[0] === 0.5 && weights[1] === 0.5) {
      // A midpoint exactly as (a + b) / 2, the same whichever end comes first.
      const [a, b] = parents;
      return [0, 1, 2].map((k) => (P[3 * a + k] + P[3 * b + k]) / 2) as [number, number, number];
    }
    const out: [number, number, number] = [0, 0, 0];
    for (let i = 0; i < parents.length; i++) for (let k = 0; k < 3; k++) out[k] += weights[i] * P[3 * parents[i] + k];
    return out;
  }

  private rows(): { indices: number[]; weights: number[] }[] {
    const rows = [];
    for (let v = 0; v + 1 < this.parentOffsets.length; v++) {
      const s = this.parentOffsets[v], e = this.parentOffsets[v + 1];
      rows.push({ indices: this.parentIndices.slice(s, e), weights: this.parentWeights.slice(s, e) });
    }
    return rows;
  }

  private setRows(rows: { indices: number[]; weights: number[] }[]): void {
    this.parentOffsets.length = 1;
    this.parentIndices.length = 0;
    this.parentWeights.length = 0;
    for (const row of rows) {
      this.parentIndices.push(...row.indices);
      this.parentWeights.push(...row.weights);
      this.parentOffsets.push(this.parentIndices.length);
    }
  }
}

const plural = (n: number, one: string, many: string): string => `${n} ${n === 1 ? one : many}`;

function checkFaces(cage: CageGeometry, faces: Iterable<number>): number[] | string {
  const count = cage.triangles.length / 3;
  const list = [...new Set(faces)].sort((a, b) => a - b);
  if (list.length === 0) return 'no faces are selected (select the vertices of at least one face)';
  for (const f of list) if (!Number.isInteger(f) || f < 0 || f >= count) return `there is no face ${f} (the cage has ${count})`;
  return list;
}

/**
 * Splits every selected face into four at its edge midpoints; a neighbour with one or two split
 * edges is split into two or three triangles (the shorter diagonal for a quad), one with three
 * into four, so no edge has a vertex in its middle.
 */
export function subdivideFaces(cage: CageGeometry, faces: Iterable<number>): TopologyEdit {
  const list = checkFaces(cage, faces);
  if (typeof list === 'string') return { ok: false, reason: list };
  const T = cage.triangles;
  const split = new Set<number>();
  for (const f of list) for (let k = 0; k < 3; k++) split.add(edgeKey(T[3 * f + k], T[3 * f + ((k + 1) % 3)]));
  const result = subdivideWithSplitEdges(cage, split);
  const vertices = result.cage.positions.length / 3 - cage.positions.length / 3;
  const triangles = result.cage.triangles.length / 3 - T.length / 3;
  result.summary = `subdivided ${plural(list.length, 'face', 'faces')}: +${plural(vertices, 'vertex', 'vertices')}, +${plural(triangles, 'triangle', 'triangles')}`;
  return { ok: true, result };
}

/** Writes the triangles replacing old triangle t, whose edges in `split` get their midpoints. */
function splitTriangle(b: CageBuilder, cage: CageGeometry, t: number, split: Set<number>, mid: (u: number, v: number) => number): void {
  const T = cage.triangles;
  const c = [T[3 * t], T[3 * t + 1], T[3 * t + 2]];
  const isSplit = [0, 1, 2].map((k) => split.has(edgeKey(c[k], c[(k + 1) % 3])));
  const n = isSplit.filter(Boolean).length;
  const v = c.map((x) => b.index(x));
  if (n === 3) {
    const m = [0, 1, 2].map((k) => mid(c[k], c[(k + 1) % 3]));
    b.triangle(v[0], m[0], m[2]);
    b.triangle(m[0], v[1], m[1]);
    b.triangle(m[2], m[1], v[2]);
    b.triangle(m[0], m[1], m[2]);
    return;
  }
  if (n === 1) {
    const k = isSplit.indexOf(true); // edge c[k] -> c[k+1]
    const m = mid(c[k], c[(k + 1) % 3]);
    b.triangle(v[k], m, v[(k + 2) % 3]);
    b.triangle(m, v[(k + 1) % 3], v[(k + 2) % 3]);
    return;
  }
  // Two split edges: the unsplit one is c[k] -> c[k+1]; the corner between the split ones is c[k+2].
  const k = isSplit.indexOf(false);
  const A = c[k], B = c[(k + 1) % 3], C = c[(k + 2) % 3];
  const mBC = mid(B, C), mCA = mid(C, A);
  b.triangle(mCA, mBC, b.index(C));
  // The quad A, B, mBC, mCA: cut along the shorter diagonal (A–mBC or B–mCA).
  const P = cage.positions;
  const d2 = (p: number, q: readonly number[]) => (P[3 * p] - q[0]) ** 2 + (P[3 * p + 1] - q[1]) ** 2 + (P[3 * p + 2] - q[2]) ** 2;
  const midOf = (u: number, w: number) => [0, 1, 2].map((i) => (P[3 * u + i] + P[3 * w + i]) / 2);
  if (d2(A, midOf(B, C)) <= d2(B, midOf(C, A))) {
    b.triangle(b.index(A), b.index(B), mBC);
    b.triangle(b.index(A), mBC, mCA);
  } else {
    b.triangle(b.index(A), b.index(B), mCA);
    b.triangle(b.index(B), mBC, mCA);
  }
}

function checkEdge(cage: CageGeometry, a: number, b: number, edges: Map<number, number[]>): string | null {
  const n = cage.positions.length / 3;
  if (!Number.isInteger(a) || !Number.isInteger(b) || a < 0 || b < 0 || a >= n || b >= n || a === b) return `there is no edge ${a}–${b}`;
  if ((edges.get(edgeKey(a, b))?.length ?? 0) !== 2) return `vertices ${a} and ${b} are not joined by an edge (select the two ends of one edge)`;
  return null;
}

/** Splits edge (a, b) at its midpoint; its two triangles become four. */
export function splitEdge(cage: CageGeometry, a: number, b: number): TopologyEdit {
  const edges = edgeFaces(cage.triangles);
  const problem = checkEdge(cage, a, b, edges);
  if (problem) return { ok: false, reason: problem };
  const result = subdivideWithSplitEdges(cage, new Set([edgeKey(a, b)]));
  result.summary = `split edge ${a}–${b}: +1 vertex, +2 triangles`;
  return { ok: true, result };
}

function subdivideWithSplitEdges(cage: CageGeometry, split: Set<number>): TopologyEditResult {
  const T = cage.triangles;
  const b = new CageBuilder(cage);
  const midpoint = new Map<number, number>();
  const mid = (u: number, v: number): number => {
    const key = edgeKey(u, v);
    let m = midpoint.get(key);
    if (m === undefined) midpoint.set(key, (m = b.add([Math.min(u, v), Math.max(u, v)], [0.5, 0.5])));
    return m;
  };
  const changed: number[] = [];
  for (let t = 0; t < T.length / 3; t++) {
    const touched = [0, 1, 2].some((k) => split.has(edgeKey(T[3 * t + k], T[3 * t + ((k + 1) % 3)])));
    if (touched) changed.push(t);
    else b.keepTriangle(t);
  }
  for (const t of changed) splitTriangle(b, cage, t, split, mid);
  return b.build('');
}

function ring(triangles: Int32Array, star: number[], v: number): Set<number> {
  const out = new Set<number>();
  for (const t of star) for (let k = 0; k < 3; k++) if (triangles[3 * t + k] !== v) out.add(triangles[3 * t + k]);
  return out;
}

function starOf(triangles: Int32Array, v: number): number[] {
  const out: number[] = [];
  for (let t = 0; t < triangles.length / 3; t++) if (triangles[3 * t] === v || triangles[3 * t + 1] === v || triangles[3 * t + 2] === v) out.push(t);
  return out;
}

function normal(P: Float64Array, a: number, b: number, c: number, pa?: readonly number[]): [number, number, number] {
  const A = pa ?? [P[3 * a], P[3 * a + 1], P[3 * a + 2]];
  const u = [P[3 * b] - A[0], P[3 * b + 1] - A[1], P[3 * b + 2] - A[2]];
  const w = [P[3 * c] - A[0], P[3 * c + 1] - A[1], P[3 * c + 2] - A[2]];
  return [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]];
}

const dot = (a: readonly number[], b: readonly number[]): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/**
 * Collapses edge (a, b) into one vertex at its midpoint (a stays, moved; b goes). Refused when
 * the ends share more than the two opposite vertices (the cage would pinch), when the cage has
 * only 4 vertices, or when a remaining triangle would turn over or lose its area.
 */
export function collapseEdge(cage: CageGeometry, a: number, b: number): TopologyEdit {
  const T = cage.triangles, P = cage.positions;
  const edges = edgeFaces(T);
  const problem = checkEdge(cage, a, b, edges);
  if (problem) return { ok: false, reason: problem };
  if (P.length / 3 <= 4) return { ok: false, reason: 'the cage has only 4 vertices; a collapse would flatten it' };
  const shared = edges.get(edgeKey(a, b))!;
  const starA = starOf(T, a), starB = starOf(T, b);
  const ringA = ring(T, starA, a), ringB = ring(T, starB, b);
  const common = [...ringA].filter((x) => ringB.has(x));
  if (common.length !== 2)
    return { ok: false, reason: `collapsing edge ${a}–${b} would pinch the cage (its ends share ${common.length} neighbours, not 2)` };
  const x = [0, 1, 2].map((k) => (P[3 * a + k] + P[3 * b + k]) / 2);
  // Each triangle around a or b that survives: does its normal keep its direction?
  for (const t of new Set([...starA, ...starB])) {
    if (shared.includes(t)) continue;
    const c = [T[3 * t], T[3 * t + 1], T[3 * t + 2]];
    const k = c.findIndex((v) => v === a || v === b);
    const before = normal(P, c[k], c[(k + 1) % 3], c[(k + 2) % 3]);
    const after = normal(P, c[k], c[(k + 1) % 3], c[(k + 2) % 3], x);
    const area2 = dot(after, after);
    if (!(dot(before, after) > 0) || !(area2 > 1e-24 * dot(before, before)))
      return { ok: false, reason: `collapsing edge ${a}–${b} would turn face ${t} over (the cage would fold into itself)` };
  }
  const builder = new CageBuilder(cage, new Set([b]));
  const na = builder.index(a);
  // Triangles around a alone keep their corners (a only moves); those around b are rewritten.
  const rewritten = new Set(starB);
  for (let t = 0; t < T.length / 3; t++) if (!rewritten.has(t)) builder.keepTriangle(t);
  for (const t of starB) {
    if (shared.includes(t)) continue;
    const c = [0, 1, 2].map((k) => (T[3 * t + k] === b ? na : builder.index(T[3 * t + k])));
    builder.triangle(c[0], c[1], c[2]);
  }
  builder.reparent(na, [Math.min(a, b), Math.max(a, b)], [0.5, 0.5]);
  return { ok: true, result: builder.build(`collapsed edge ${a}–${b}: −1 vertex, −2 triangles`) };
}

/**
 * Removes vertex v of valence 3: its three triangles become the one on its ring. Refused for
 * another valence, a 4-vertex cage, a ring triangle that exists already, or one facing inward.
 */
export function dissolveVertex(cage: CageGeometry, v: number): TopologyEdit {
  const T = cage.triangles, P = cage.positions;
  const n = P.length / 3;
  if (!Number.isInteger(v) || v < 0 || v >= n) return { ok: false, reason: `there is no vertex ${v}` };
  const star = starOf(T, v);
  if (star.length !== 3) return { ok: false, reason: `vertex ${v} has valence ${star.length}; only a vertex with 3 neighbours can be dissolved` };
  if (n <= 4) return { ok: false, reason: 'the cage has only 4 vertices; dissolving one would leave no volume' };
  // The ring in the winding order: each star triangle, rotated to start at v, is (v, p, q).
  const next = new Map<number, number>();
  const normals: number[][] = [];
  for (const t of star) {
    const c = [T[3 * t], T[3 * t + 1], T[3 * t + 2]];
    const k = c.indexOf(v);
    next.set(c[(k + 1) % 3], c[(k + 2) % 3]);
    normals.push(normal(P, c[0], c[1], c[2]));
  }
  const r0 = [...next.keys()][0];
  const r1 = next.get(r0)!, r2 = next.get(r1)!;
  if (next.size !== 3 || next.get(r2) !== r0) return { ok: false, reason: `the faces around vertex ${v} do not form a fan` };
  const edges = edgeFaces(T);
  const ringEdges = [edgeKey(r0, r1), edgeKey(r1, r2), edgeKey(r2, r0)];
  const opposite = ringEdges.map((key) => edges.get(key)!.find((t) => !star.includes(t))!);
  if (opposite[0] === opposite[1] && opposite[1] === opposite[2])
    return { ok: false, reason: `dissolving vertex ${v} would leave two faces back to back (the cage is a tetrahedron there)` };
  const nNew = normal(P, r0, r1, r2);
  const nOld = normals.reduce((s, x) => [s[0] + x[0], s[1] + x[1], s[2] + x[2]], [0, 0, 0]);
  if (!(dot(nNew, nOld) > 0)) return { ok: false, reason: `dissolving vertex ${v} would leave a face turned inward` };
  const builder = new CageBuilder(cage, new Set([v]));
  const inStar = new Set(star);
  for (let t = 0; t < T.length / 3; t++) if (!inStar.has(t)) builder.keepTriangle(t);
  builder.triangle(builder.index(r0), builder.index(r1), builder.index(r2));
  return { ok: true, result: builder.build(`dissolved vertex ${v}: −1 vertex, −2 triangles`) };
}

/** The faces whose three corners are all in `vertices` (what a vertex selection selects). */
export function facesOfVertices(triangles: Int32Array, vertices: Iterable<number>): number[] {
  const set = new Set(vertices);
  const out: number[] = [];
  for (let t = 0; t < triangles.length / 3; t++) if (set.has(triangles[3 * t]) && set.has(triangles[3 * t + 1]) && set.has(triangles[3 * t + 2])) out.push(t);
  return out;
}
