// Joint and group selection on the cage (pure, no three.js).
//
// The group handle of a drag is the set of cage vertices reached from the vertex nearest to the
// click point C_S by walking cage edges, visiting only vertices closer to C_S than the joint is:
//   G = connected component of { v : |v − C_S| < d_max },  d_max = |C_S − C_J|,
// containing nearest(C_S). Walking edges (not a plain ball) keeps a bent limb from grabbing the
// neighbouring limb that happens to lie within the same distance.

export type Vec3 = readonly [number, number, number];

/** Compressed vertex adjacency of a triangle mesh: neighbours of v are `neighbours[offsets[v] .. offsets[v+1])`. */
export interface VertexAdjacency {
  offsets: Int32Array;
  neighbours: Int32Array;
}

/**
 * Vertex adjacency over the undirected edges of a triangle mesh, each edge once per endpoint.
 * @param[in] triangles  #F×3 vertex indices (0-based)
 * @param[in] vertexCount  #V
 */
export function vertexAdjacency(triangles: ArrayLike<number>, vertexCount: number): VertexAdjacency {
  const sets: Set<number>[] = Array.from({ length: vertexCount }, () => new Set<number>());
  for (let t = 0; t + 2 < triangles.length; t += 3) {
    for (let k = 0; k < 3; k++) {
      const a = triangles[t + k];
      const b = triangles[t + ((k + 1) % 3)];
      if (a === b) continue;
      sets[a].add(b);
      sets[b].add(a);
    }
  }
  const offsets = new Int32Array(vertexCount + 1);
  for (let v = 0; v < vertexCount; v++) offsets[v + 1] = offsets[v] + sets[v].size;
  const neighbours = new Int32Array(offsets[vertexCount]);
  for (let v = 0; v < vertexCount; v++) {
    let i = offsets[v];
    for (const n of [...sets[v]].sort((x, y) => x - y)) neighbours[i++] = n;
  }
  return { offsets, neighbours };
}

/** |v − p| (hypot, so tiny and huge coordinates neither underflow nor overflow). */
export function distance(positions: ArrayLike<number>, v: number, p: Vec3): number {
  return Math.hypot(positions[3 * v] - p[0], positions[3 * v + 1] - p[1], positions[3 * v + 2] - p[2]);
}

/**
 * Index of the vertex nearest to `p` (the lowest index on ties), or -1 when there is none.
 * @param[in] positions  #V×3 flat coordinates
 */
export function nearestVertex(positions: ArrayLike<number>, p: Vec3): number {
  let best = -1;
  let bestD = Infinity;
  for (let v = 0; 3 * v + 2 < positions.length; v++) {
    const d = distance(positions, v, p);
    if (d < bestD) {
      bestD = d;
      best = v;
    }
  }
  return best;
}

export interface GroupResult {
  /** Selected vertices, ascending. Never contains the joint. */
  vertices: number[];
  /** The vertex the growth started from (nearest to C_S). */
  start: number;
  /** |C_S − C_J|. */
  dMax: number;
}

/**
 * The group handle for a click at C_S with joint vertex `joint`.
 * @param[in] positions  #V×3 displayed cage coordinates
 * @param[in] adjacency  cage vertex adjacency
 * @param[in] joint  index of the joint vertex C_J
 * @param[in] clickPoint  C_S in world coordinates
 * @returns the connected set within d_max (empty when even the start vertex is not closer to
 *   C_S than the joint, e.g. when the click is at the joint)
 */
export function growGroup(positions: ArrayLike<number>, adjacency: VertexAdjacency, joint: number, clickPoint: Vec3): GroupResult {
  const dMax = distance(positions, joint, clickPoint);
  const start = nearestVertex(positions, clickPoint);
  const inside = (v: number) => v !== joint && distance(positions, v, clickPoint) < dMax;
  if (start < 0 || !inside(start)) return { vertices: [], start, dMax };
  const visited = new Uint8Array(positions.length / 3);
  const stack = [start];
  visited[start] = 1;
  const out: number[] = [];
  while (stack.length > 0) {
    const v = stack.pop()!;
    out.push(v);
    for (let i = adjacency.offsets[v]; i < adjacency.offsets[v + 1]; i++) {
      const n = adjacency.neighbours[i];
      if (visited[n]) continue;
      visited[n] = 1;
      if (inside(n)) stack.push(n);
    }
  }
  out.sort((a, b) => a - b);
  return { vertices: out, start, dMax };
}
