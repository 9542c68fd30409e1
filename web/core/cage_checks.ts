// What makes a user's cage usable for mean value coordinates, shared by the page and the CLI.
import type { TopologyReport } from './topology';

/** A readable reason why the cage cannot be used, or null when it can. */
export function cageProblem(name: string, t: TopologyReport): string | null {
  if (t.boundaryEdges > 0) return `${name} is not a closed cage: it has ${t.boundaryEdges} boundary edges (holes).`;
  if (t.nonManifoldEdges > 0 || t.nonManifoldVertices > 0)
    return (
      `${name} is not a manifold cage: ${t.nonManifoldEdges} edges are shared by more than two faces, ` +
      `${t.nonManifoldVertices} vertices are pinched.`
    );
  if (t.inconsistentEdges > 0)
    return `${name} is not consistently oriented: ${t.inconsistentEdges} edges have neighbouring faces facing opposite ways.`;
  if (t.degenerateTriangles > 0) return `${name} has ${t.degenerateTriangles} faces that repeat a vertex.`;
  return null;
}

/** The triangles, flipped when the cage is consistently inward-oriented (negative volume). */
export function orientOutward(triangles: Int32Array, t: TopologyReport): Int32Array {
  const out = triangles.slice();
  if (t.volumeSign < 0) {
    for (let i = 0; i < out.length; i += 3) [out[i + 1], out[i + 2]] = [out[i + 2], out[i + 1]];
  }
  return out;
}
