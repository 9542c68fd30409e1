// Binds a mesh to a cage over the CLI's worker threads into an Interpolator (the same per-frame
// kernel the page uses), for the commands that deform: deform, animate.
import { availableParallelism } from 'node:os';
import { nodeCorePool } from './node_endpoint';
import type { BlockValues } from '../core/worker_pool';
import { chunkStore } from '../core/coordinate_kind';
import { loadNodeCore } from './node_core';
import { Interpolator } from '../core/interpolator';

/** The caller disposes the interpolator. */
export async function bindInterpolator(
  points: Float64Array,
  cage: { positions: Float64Array; triangles: Int32Array },
): Promise<Interpolator> {
  const core = await loadNodeCore();
  const interpolator = new Interpolator(core, points, cage.positions, { filledByBlocks: true });
  const pool = nodeCorePool(Math.min(availableParallelism(), 8));
  try {
    await pool.bindChunks<BlockValues>(points, cage.positions, cage.triangles, {
      chunkPoints: 8192, // whole fixed16 blocks
      store: chunkStore('mvc', interpolator.store), // compact chunks are converted in the workers
      reuseBlocks: true, // copied into the interpolator's heap
      consume: (chunk) => interpolator.setWeightColumns(chunk.firstPoint, chunk.weights, chunk.pointCount),
    });
  } catch (error) {
    interpolator.dispose();
    throw error;
  } finally {
    pool.dispose();
  }
  return interpolator;
}
