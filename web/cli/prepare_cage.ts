// The same checks the page makes on a user's cage (web/core/cage_checks.ts): closed, manifold,
// with volume and faces with area, or refused; flipped when consistently inward.
import type { ParsedMesh } from '../core/mesh_types';
import { CageRefusedError, prepareCage as checkCage } from '../core/cage_checks';
import { CliError, loadNodeCore } from './node_core';

export async function prepareCage(cage: ParsedMesh): Promise<{ positions: Float64Array; triangles: Int32Array }> {
  const core = await loadNodeCore();
  try {
    return { positions: cage.positions, triangles: checkCage(core, cage.name, cage.positions, cage.triangles).triangles };
  } catch (error) {
    throw error instanceof CageRefusedError ? new CliError(error.message) : error;
  }
}
