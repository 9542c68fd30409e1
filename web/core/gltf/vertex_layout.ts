// Vertices for glTF, where each vertex has one UV: an OBJ vertex used with several texture
// coordinates (a UV seam) is split. The first N glTF vertices are the source vertices in their
// order (so the file keeps the original vertex order); each further (vertex, UV) pair becomes a
// copy appended after them, remembered in `seamSource` so that reading restores the source mesh.
import type { ParsedMesh } from '../mesh_types';

export interface GltfVertexLayout {
  /** Source vertex of glTF vertex N + i (the first N are the source vertices themselves). */
  seamSource: Int32Array;
  /** Two numbers per glTF vertex in glTF's convention (v runs down: v_gltf = 1 − v_obj), or null. */
  uv: Float32Array | null;
  /** Three glTF vertex indices per triangle, the source triangles in order. */
  indices: Uint32Array;
}

/** Source vertex of glTF vertex i. */
export function sourceOf(layout: GltfVertexLayout, vertexCount: number, i: number): number {
  return i < vertexCount ? i : layout.seamSource[i - vertexCount];
}

/**
 * @param mesh  a parsed mesh; texture coordinates come from its OBJ records, when it has any
 */
export function layoutForGltf(mesh: ParsedMesh): GltfVertexLayout {
  const n = mesh.positions.length / 3;
  const T = mesh.triangles;
  const obj = mesh.obj;
  if (!obj || obj.texcoordOffsets.length <= 1) return { seamSource: new Int32Array(0), uv: null, indices: Uint32Array.from(T) };

  const { faceOffsets, cornerVertex, cornerTexcoord, texcoords, texcoordOffsets } = obj;
  const texcoordCount = texcoordOffsets.length - 1;
  const primary = new Int32Array(n).fill(-2); // texcoord of the first use of each vertex (−1: none)
  const copies = new Map<number, number>();
  const seamSource: number[] = [];
  const cornerUv: number[] = []; // texcoord index of each appended copy
  const indices = new Uint32Array(T.length);
  let t = 0;
  for (let f = 0; f + 1 < faceOffsets.length; f++) {
    const first = faceOffsets[f], end = faceOffsets[f + 1];
    // The triangulation writes count − 2 triangles per face, in face order (polygon_triangulation.ts).
    for (let tri = 0; tri < end - first - 2; tri++, t++) {
      for (let c = 0; c < 3; c++) {
        const v = T[3 * t + c];
        let tc = -1;
        for (let j = first; j < end; j++) if (cornerVertex[j] === v) { tc = cornerTexcoord[j]; break; }
        if (primary[v] === -2) primary[v] = tc;
        if (primary[v] === tc) { indices[3 * t + c] = v; continue; }
        const key = v * (texcoordCount + 1) + (tc + 1);
        let copy = copies.get(key);
        if (copy === undefined) {
          copy = n + seamSource.length;
          copies.set(key, copy);
          seamSource.push(v);
          cornerUv.push(tc);
        }
        indices[3 * t + c] = copy;
      }
    }
  }
  const uv = new Float32Array(2 * (n + seamSource.length));
  const put = (i: number, tc: number) => {
    if (tc < 0) return; // no texture coordinate: (0, 0)
    const o = texcoordOffsets[tc];
    const count = texcoordOffsets[tc + 1] - o;
    uv[2 * i] = texcoords[o];
    uv[2 * i + 1] = 1 - (count > 1 ? texcoords[o + 1] : 0);
  };
  for (let v = 0; v < n; v++) put(v, primary[v]);
  cornerUv.forEach((tc, i) => put(n + i, tc));
  return { seamSource: Int32Array.from(seamSource), uv, indices };
}
