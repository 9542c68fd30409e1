// The same checks the page makes on a user's cage: closed and manifold or refused, flipped
// when consistently inward.
import type { ParsedMesh } from '../core/mesh_types';
import { analyzeTopology } from '../core/topology';
import { CliError, loadNodeCore } from './node_core';
import { cageProblem, orientOutward } from '../core/cage_checks';

export async function prepareCage(cage: ParsedMesh): Promise<{ positions: Float64Array; triangles: Int32Array }> {
  const core = await loadNodeCore();
  const topology = analyzeTopology(core, cage.positions, cage.triangles);
  const problem = cageProblem(cage.name, topology);
  if (problem) throw new CliError(problem);
  return { positions: cage.positions, triangles: orientOutward(cage.triangles, topology) };
}
