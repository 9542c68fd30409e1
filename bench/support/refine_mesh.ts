// Dense test meshes for benchmarks: every triangle of a closed mesh split into k² flat ones
// (new vertices shared along edges, so the result stays closed and lies on the original surface).

/** Vertices after refine(…, k) of a closed mesh with V vertices and F triangles (E = 3F/2). */
export function refinedVertexCount(V: number, F: number, k: number): number {
  return V + ((3 * F) / 2) * (k - 1) + (F * (k - 1) * (k - 2)) / 2;
}

/** Splits every triangle into k² (flat), sharing the new edge vertices between neighbours. */
export function refine(positions: number[], triangles: number[], k: number): { positions: number[]; triangles: number[] } {
  const out = positions.slice();
  const edgeVertex = new Map<string, number>();
  const tris: number[] = [];
  const point = (corner: number[], weight: number[]) => {
    const used = corner.map((c, i) => [c, weight[i]]).filter(([, w]) => w > 0).sort((a, b) => a[0] - b[0]);
    if (used.length === 1) return used[0][0];
    let key: string | null = null;
    if (used.length === 2) {
      key = `${used[0][0]}:${used[1][0]}:${used[0][1]}`;
      const known = edgeVertex.get(key);
      if (known !== undefined) return known;
    }
    const index = out.length / 3;
    for (let a = 0; a < 3; a++) {
      let s = 0;
      for (const [c, w] of used) s += (w / k) * positions[3 * c + a];
      out.push(s);
    }
    if (key) edgeVertex.set(key, index);
    return index;
  };
  for (let t = 0; t < triangles.length; t += 3) {
    const corner = [triangles[t], triangles[t + 1], triangles[t + 2]];
    const grid = new Map<number, number>();
    const at = (i: number, j: number) => {
      const key = i * (k + 1) + j;
      let v = grid.get(key);
      if (v === undefined) grid.set(key, (v = point(corner, [k - i - j, i, j])));
      return v;
    };
    for (let i = 0; i < k; i++)
      for (let j = 0; i + j < k; j++) {
        tris.push(at(i, j), at(i + 1, j), at(i, j + 1));
        if (i + j + 2 <= k) tris.push(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
  }
  return { positions: out, triangles: tris };
}

export function toObj(mesh: { positions: number[]; triangles: number[] }): string {
  const lines: string[] = [];
  for (let i = 0; i < mesh.positions.length; i += 3) lines.push(`v ${mesh.positions[i]} ${mesh.positions[i + 1]} ${mesh.positions[i + 2]}`);
  for (let i = 0; i < mesh.triangles.length; i += 3) lines.push(`f ${mesh.triangles[i] + 1} ${mesh.triangles[i + 1] + 1} ${mesh.triangles[i + 2] + 1}`);
  return lines.join('\n') + '\n';
}
