// The parents of an edited cage's vertices (cage_topology_edit.ts): each vertex v of the new
// cage is x_v = Σ_i w_i x_{p_i} over old vertices p_i, so any per-vertex field carries over
// the same way, and two edits in a row compose. Poses and keys carry over as displacements
// from the rest cage (carryPose).

/** Parents of every new-cage vertex as compressed rows: vertex v's are offsets[v]..offsets[v+1]. */
export interface VertexParents {
  offsets: Int32Array;
  indices: Int32Array;
  weights: Float64Array;
}

/** Carries a per-vertex field (3 numbers each) of the old cage to the new one through the parents. */
export function carryField(parents: VertexParents, field: Float64Array): Float64Array {
  const n = parents.offsets.length - 1;
  const out = new Float64Array(3 * n);
  for (let v = 0; v < n; v++) {
    const s = parents.offsets[v], e = parents.offsets[v + 1];
    if (e - s === 1 && parents.weights[s] === 1) {
      const p = parents.indices[s];
      out[3 * v] = field[3 * p]; out[3 * v + 1] = field[3 * p + 1]; out[3 * v + 2] = field[3 * p + 2];
      continue;
    }
    for (let i = s; i < e; i++) for (let k = 0; k < 3; k++) out[3 * v + k] += parents.weights[i] * field[3 * parents.indices[i] + k];
  }
  return out;
}

/**
 * The kept vertices of two edits in a row, relative to the cage before the first: `first`'s
 * kept map, then `second`'s (old indices into first's result). A vertex the first edit added is
 * not kept from the original, and neither is any after it (they are in order).
 */
export function composeKept(first: Int32Array, second: Int32Array): Int32Array {
  let n = 0;
  while (n < second.length && second[n] < first.length) n++;
  return second.subarray(0, n).map((v) => first[v]);
}

/** Parents of n vertices that are themselves (no edit yet). */
export function identityParents(n: number): VertexParents {
  return { offsets: Int32Array.from({ length: n + 1 }, (_, i) => i), indices: Int32Array.from({ length: n }, (_, i) => i), weights: new Float64Array(n).fill(1) };
}

/** Parents of `second`'s vertices in terms of the vertices `first`'s parents refer to (two edits in a row). */
export function composeParents(first: VertexParents, second: VertexParents): VertexParents {
  const offsets = [0], indices: number[] = [], weights: number[] = [];
  for (let v = 0; v + 1 < second.offsets.length; v++) {
    const row = new Map<number, number>();
    for (let i = second.offsets[v]; i < second.offsets[v + 1]; i++) {
      const p = second.indices[i], w = second.weights[i];
      for (let j = first.offsets[p]; j < first.offsets[p + 1]; j++) row.set(first.indices[j], (row.get(first.indices[j]) ?? 0) + w * first.weights[j]);
    }
    for (const [p, w] of [...row].sort((a, b) => a[0] - b[0])) { indices.push(p); weights.push(w); }
    offsets.push(indices.length);
  }
  return { offsets: Int32Array.from(offsets), indices: Int32Array.from(indices), weights: Float64Array.from(weights) };
}

/**
 * A pose of the old rest cage carried onto an edited rest cage: each vertex keeps its
 * displacement from rest, d = pose − rest, through the parents (see the top of this file):
 *   pose'_v = rest'_v + Σ_i w_i (pose_{p_i} − rest_{p_i}).
 * A vertex only moved in the rest cage keeps its displacement, so a key made on the old cage
 * moves the edited one the same way.
 */
export function carryPose(oldRest: Float64Array, pose: Float64Array, newRest: Float64Array, parents: VertexParents): Float64Array {
  const d = new Float64Array(pose.length);
  for (let i = 0; i < pose.length; i++) d[i] = pose[i] - oldRest[i];
  const carried = carryField(parents, d);
  for (let i = 0; i < carried.length; i++) carried[i] += newRest[i];
  return carried;
}
