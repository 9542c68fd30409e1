// The order of the fixed16 store's rows (wasm/src/mvc/fixed16_weights.h): rows sit two by two,
// interleaved per point, and a frame reads a pair's codes if either of its rows moved. A drag
// moves edge-connected cage vertices (an S-group, a box selection, a vertex and the faces
// around it), so pairing each vertex with a neighbour — and, for Green coordinates, each face
// with a face across one of its edges — lets a connected drag read close to one row's bytes per
// moved row instead of two (a scattered one reads two either way).
//
// Greedy maximal matching: elements in index order, each unmatched one taking the unmatched
// neighbour that has the fewest unmatched neighbours left (the usual heuristic that leaves few
// elements single); the singles follow, paired among themselves.

/**
 * Store row → source row (a permutation of C rows for MVC, C + T for Green: vertices first,
 * then faces as C + t). Consecutive store rows 2q, 2q + 1 are adjacent where a partner was found.
 */
export function pairedRowOrder(cageVertexCount: number, cageTriangles: Int32Array, withFaces: boolean): Int32Array {
  const c = cageVertexCount, t = cageTriangles.length / 3;
  const order = new Int32Array(withFaces ? c + t : c);
  const vertexNeighbours = adjacency(c, vertexEdges(cageTriangles));
  let at = matchInto(vertexNeighbours, order, 0, 0);
  if (withFaces) {
    // The face pairs must start at an even position: an odd count of vertex rows ends with a
    // single, which moves to the very end.
    const single = at % 2 === 1 ? order[--at] : -1;
    at = matchInto(adjacency(t, faceEdges(cageTriangles)), order, at, c);
    if (single >= 0) order[at++] = single;
  }
  if (at !== order.length) throw new Error('row pairing lost rows');
  return order;
}

/** How many of the order's pairs are adjacent (tests and benches: the quality of the matching). */
export function adjacentPairCount(order: Int32Array, cageVertexCount: number, cageTriangles: Int32Array): number {
  const vertex = new Set(vertexEdges(cageTriangles).map(([a, b]) => key(a, b)));
  const face = new Set(faceEdges(cageTriangles).map(([a, b]) => key(a + cageVertexCount, b + cageVertexCount)));
  let count = 0;
  for (let q = 0; 2 * q + 1 < order.length; q++) {
    const k = key(order[2 * q], order[2 * q + 1]);
    if (vertex.has(k) || face.has(k)) count++;
  }
  return count;
}

const key = (a: number, b: number) => (a < b ? `${a} ${b}` : `${b} ${a}`);

/** The cage's edges as vertex pairs (each once). */
function vertexEdges(triangles: Int32Array): [number, number][] {
  const seen = new Set<string>(), edges: [number, number][] = [];
  for (let i = 0; i < triangles.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      const a = triangles[i + k], b = triangles[i + ((k + 1) % 3)], id = key(a, b);
      if (!seen.has(id)) seen.add(id), edges.push([a, b]);
    }
  }
  return edges;
}

/** Pairs of faces that share an edge. */
function faceEdges(triangles: Int32Array): [number, number][] {
  const firstFace = new Map<string, number>(), edges: [number, number][] = [];
  for (let f = 0; 3 * f < triangles.length; f++) {
    for (let k = 0; k < 3; k++) {
      const id = key(triangles[3 * f + k], triangles[3 * f + ((k + 1) % 3)]);
      const other = firstFace.get(id);
      if (other === undefined) firstFace.set(id, f);
      else if (other !== f) edges.push([other, f]);
    }
  }
  return edges;
}

function adjacency(count: number, edges: [number, number][]): number[][] {
  const neighbours: number[][] = Array.from({ length: count }, () => []);
  for (const [a, b] of edges) if (a !== b) neighbours[a].push(b), neighbours[b].push(a);
  return neighbours;
}

/** Writes the matched pairs, then the singles, of elements 0..n−1 (plus `offset`) into order from `at`. */
function matchInto(neighbours: number[][], order: Int32Array, at: number, offset: number): number {
  const n = neighbours.length, matched = new Uint8Array(n);
  const free = neighbours.map((list) => list.length);
  const take = (v: number) => {
    matched[v] = 1;
    for (const u of neighbours[v]) free[u]--;
  };
  for (let v = 0; v < n; v++) {
    if (matched[v]) continue;
    let partner = -1;
    for (const u of neighbours[v]) if (!matched[u] && (partner < 0 || free[u] < free[partner])) partner = u;
    if (partner < 0) continue; // a single, placed after the pairs
    take(v), take(partner);
    order[at++] = v + offset;
    order[at++] = partner + offset;
  }
  for (let v = 0; v < n; v++) if (!matched[v]) order[at++] = v + offset;
  return at;
}
