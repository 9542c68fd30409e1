// The faces around every vertex, as the GPU normals pass (gpu_normals.ts) gathers them: for
// vertex a, the list corners[2i], corners[2i + 1] for i in [firsts[a], firsts[a + 1]) holds the
// other two corners (b, c) of each triangle at a, rotated so that (b − a) × (c − a) is the
// triangle's own (i, j, k) → (j − i) × (k − i) (a cyclic rotation keeps the cross product), in
// increasing triangle order: the terms and the order in which vertex_normals.ts sums them.
// A triangle that names a vertex twice is listed at each of its corners, as the CPU adds it.

export interface VertexCorners {
  /** N + 1 offsets into the list (in corner pairs). */
  firsts: Int32Array;
  /** 2 · 3T: per listed corner, its triangle's next two corners. */
  corners: Int32Array;
}

/** @throws RangeError when a triangle names a vertex outside 0..vertexCount−1 */
export function vertexCorners(vertexCount: number, triangles: ArrayLike<number>): VertexCorners {
  const firsts = new Int32Array(vertexCount + 1);
  for (let i = 0; i < triangles.length; i++) {
    const v = triangles[i];
    if (!(v >= 0 && v < vertexCount)) throw new RangeError(`triangle corner ${i} names vertex ${v} of ${vertexCount}`);
    firsts[v + 1]++;
  }
  for (let v = 0; v < vertexCount; v++) firsts[v + 1] += firsts[v];
  const next = firsts.slice(0, vertexCount), corners = new Int32Array(2 * triangles.length);
  for (let t = 0; t < triangles.length; t += 3) {
    for (let k = 0; k < 3; k++) {
      const a = triangles[t + k], at = 2 * next[a]++;
      corners[at] = triangles[t + ((k + 1) % 3)];
      corners[at + 1] = triangles[t + ((k + 2) % 3)];
    }
  }
  return { firsts, corners };
}
