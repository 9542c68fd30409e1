// Binds a mesh to a cage over the CLI's worker threads (core bind.ts, the path the page takes)
// into a Deformation, for the commands that deform: deform, animate.
import { nodeCorePool } from './node_endpoint';
import { loadNodeCore } from './node_core';
import { bindDeformation, type BindCage } from '../core/bind';
import type { Deformation } from '../core/deformation';
import type { CoordinateKind } from '../core/coordinate_kind';

/** The caller disposes the result; the threads are closed before it returns. */
export async function bindOnThreads(points: Float64Array, cage: BindCage, kind?: CoordinateKind): Promise<Deformation> {
  const core = await loadNodeCore();
  const pool = nodeCorePool();
  try {
    return await bindDeformation(core, pool, points, cage, { kind });
  } finally {
    pool.dispose();
  }
}
