// The last cage check's report, by mesh and cage geometry. The check (evaluateCage in
// web/core/cage.ts) is deterministic and costs about as much as binding itself, so binding the
// same pair again (another coordinate kind, the same cage opened again) reuses the report
// instead of taking a worker away from the binding.
import type { ParsedMesh } from '../core/mesh_types';
import type { CageQualityReport } from '../core/worker_protocol';
import { sameValues } from '../core/same_values';

interface CageGeometry {
  positions: Float64Array;
  triangles: Int32Array;
}

export class CageCheckCache {
  private last: { mesh: ParsedMesh; cage: CageGeometry; report: CageQualityReport } | null = null;

  /** The report for this mesh (the same object) and a cage with exactly these positions and triangles, or null. */
  find(mesh: ParsedMesh, cage: CageGeometry): CageQualityReport | null {
    const last = this.last;
    if (!last || last.mesh !== mesh) return null;
    return sameValues(last.cage.positions, cage.positions) && sameValues(last.cage.triangles, cage.triangles) ? last.report : null;
  }

  remember(mesh: ParsedMesh, cage: CageGeometry, report: CageQualityReport): void {
    this.last = { mesh, cage: { positions: cage.positions.slice(), triangles: cage.triangles.slice() }, report };
  }
}
