// Regenerate region in edit cage mode: the selected faces subdivided (region_subdivide.ts), the
// region's inner vertices shrink-wrapped toward the mesh in a worker (shrink_region.ts), as one
// action of the task runner (progress in the status line, Esc / Cancel stops it and changes
// nothing). The caller applies the result as one undoable topology edit.
import { subdivideRegion, type RegionDensity } from '../../core/cage_edit/region_subdivide';
import type { CageGeometry, TopologyEdit } from '../../core/cage_edit/cage_topology_edit';
import type { CoreWorkerPool } from '../../core/worker_pool';
import type { ParsedMesh } from '../../core/mesh_types';
import type { ShrinkRegionResult } from '../../core/cage_edit/shrink_region';

export interface RegionWork {
  readonly pool: CoreWorkerPool;
  /** Runs `body` as the current action (TaskRunner.run); false when cancelled, superseded or failed. */
  run(what: string, body: (task: { check(): void }) => Promise<void>): Promise<boolean>;
  progress(text: string, fraction?: number): void;
}

/**
 * The selected `faces` of `cage` made `density` times denser and fitted to `mesh`, as a topology
 * edit (or refused with the reason); null when the action was cancelled or failed (the task
 * runner has said so).
 */
export async function regenerateRegion(work: RegionWork, mesh: ParsedMesh, cage: CageGeometry, faces: readonly number[], density: RegionDensity): Promise<TopologyEdit | null> {
  const sub = subdivideRegion(cage, faces, density);
  if (!sub.ok) return sub;
  const { result, regionFaces, movable } = sub.region;
  let shrunk: ShrinkRegionResult | null = null;
  const selected = new Set(faces).size;
  const done = await work.run(`Regenerating ${selected} cage faces ×${density}`, async (task) => {
    const slot = work.pool.size - 1; // slot 0 keeps the live check's mesh
    shrunk = await work.pool.request(
      'shrinkRegion',
      {
        meshPositions: mesh.positions.slice(), meshTriangles: mesh.triangles.slice(),
        cagePositions: result.cage.positions.slice(), cageTriangles: result.cage.triangles.slice(), movable: movable.slice(),
      },
      { slot, onProgress: (p) => work.progress('Regenerating the region (shrink-wrap)', p.fraction) },
    );
    task.check();
  });
  const answer = shrunk as ShrinkRegionResult | null;
  if (!done || !answer) return null;
  if (!answer.ok) return { ok: false, reason: answer.reason };
  let moved = 0;
  for (let v = 0; v < movable.length; v++)
    if (movable[v] && [0, 1, 2].some((k) => answer.positions[3 * v + k] !== result.cage.positions[3 * v + k])) moved++;
  const flips = answer.flips > 0 ? `, ${answer.flips} ${answer.flips === 1 ? 'edge' : 'edges'} flipped` : '';
  const summary = `regenerated ${selected} ${selected === 1 ? 'face' : 'faces'} ×${density}: ${regionFaces.length} faces there, ${moved} of ${movable.reduce((a, b) => a + b, 0)} inner vertices moved toward the mesh${flips}`;
  return { ok: true, result: { ...result, cage: { positions: answer.positions, triangles: answer.triangles }, summary } };
}
