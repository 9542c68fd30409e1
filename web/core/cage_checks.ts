// What makes a user's cage usable for mean value coordinates, shared by the page (through a
// worker request) and the CLI.
import type { CoreModule } from './wasm_module';
import { analyzeTopology, type TopologyReport } from './topology';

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
  const flatFaces = t.zeroAreaTriangles > 0 ? `${t.zeroAreaTriangles} of its faces have no area (their corners lie on one line)` : '';
  if (t.volumeSign === 0) return `${name} encloses no volume (it is flat)${flatFaces ? ', and ' + flatFaces : ''}, so it cannot be a cage.`;
  if (flatFaces) return `${name} cannot be a cage: ${flatFaces}.`;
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

export interface PreparedCage {
  /** The faces, oriented outward. */
  triangles: Int32Array;
  /** Vertices no face uses: they can be moved but move nothing. */
  unusedVertices: number;
}

/** A cage refused for a reason the user can act on (the message says which). */
export class CageRefusedError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'CageRefusedError';
  }
}

/** Checks a user's cage and orients it outward; throws a CageRefusedError saying what is wrong. */
export function prepareCage(core: CoreModule, name: string, positions: Float64Array, triangles: Int32Array): PreparedCage {
  const topology = analyzeTopology(core, positions, triangles);
  const problem = cageProblem(name, topology);
  if (problem) throw new CageRefusedError(problem);
  return { triangles: orientOutward(triangles, topology), unusedVertices: topology.unusedVertices };
}
