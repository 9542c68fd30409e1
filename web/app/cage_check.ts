// The page's cage check (web/core/cage.ts evaluateCage) in the workers. Its two halves are
// single-threaded and independent, so they run on two workers at once and are merged into the
// report one evaluation gives (mergeCageQuality: the same figures, bit for bit). A cage the
// generator made for this very mesh, its bytes unchanged, is not tested again for what the
// generator guarantees (enclosure, no intersections: CageCheckOptions.generatedForMesh); any
// other cage (a file, a sample, a saved session's, an edited one) is checked in full. The
// generator also measures the cage side itself, through the tree of the mesh it already has
// (the same figures bit for bit: wasm/src/cage/generate_cage.h), so for its cage only the mesh
// side runs here: one worker, no tree of the mesh (0.14 GB and ~0.2 s at a million vertices).
import type { ParsedMesh } from '../core/mesh_types';
import type { CoreWorkerPool } from '../core/worker_pool';
import type { CageQualityReport } from '../core/worker_protocol';
import { mergeCageQuality, type CageQualityPart } from '../core/cage';
import { sameValues } from '../core/same_values';
import type { CageDocument, GeneratorProof } from './documents';

/** The proof for a cage just generated for `mesh` (copies of its arrays), with the cage side of its check when the generator measured it. */
export function generatorProof(mesh: ParsedMesh, positions: Float64Array, triangles: Int32Array, cageSide?: CageQualityReport): GeneratorProof {
  return { mesh, positions: positions.slice(), triangles: triangles.slice(), cageSide };
}

/** Whether checking `cage` against `mesh` is only the mesh side (the generator measured the cage side): no tree of the mesh is built. */
export function checkIsMeshSideOnly(mesh: ParsedMesh, cage: CageDocument): boolean {
  return generatedForMesh(mesh, cage) && !!cage.generatedFor!.cageSide;
}

/** Whether `cage` is, byte for byte, what the generator made for this very `mesh`. */
export function generatedForMesh(mesh: ParsedMesh, cage: Pick<CageDocument, 'positions' | 'triangles' | 'generatedFor'>): boolean {
  const proof = cage.generatedFor;
  return !!proof && proof.mesh === mesh && sameValues(proof.positions, cage.positions) && sameValues(proof.triangles, cage.triangles);
}

/**
 * Checks `cage` against `mesh` in the pool's workers: both halves at once, merged. With
 * `release`, both workers are stopped once done, so their heaps (a mesh copy each, and the
 * mesh's tree: 0.1 and 0.4 GB for a million vertices) are not held through what follows.
 */
export async function checkCage(pool: CoreWorkerPool, mesh: ParsedMesh, cage: CageDocument, release = false): Promise<CageQualityReport> {
  const generated = generatedForMesh(mesh, cage);
  const measured = generated ? cage.generatedFor!.cageSide : undefined;
  const half = (part: CageQualityPart) =>
    pool.request(
      'evaluateCage',
      {
        meshPositions: mesh.positions.slice(),
        meshTriangles: mesh.triangles.slice(),
        cagePositions: cage.positions.slice(),
        cageTriangles: cage.triangles.slice(),
        options: { part, generatedForMesh: generated },
      },
      { release },
    );
  const [cageSide, meshSide] = await Promise.all([measured ?? half('cage'), half('mesh')]);
  return mergeCageQuality(cageSide, meshSide);
}
