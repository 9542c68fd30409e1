// Binds a mesh to a cage over the CLI's worker threads into an Interpolator (the same per-frame
// kernel the page uses), for the commands that deform: deform, animate.
import { availableParallelism } from 'node:os';
import { bindInChunks } from './bind_pool';
import { loadNodeCore } from './node_core';
import { Interpolator } from '../core/interpolator';

/** The caller disposes the interpolator. */
export async function bindInterpolator(
  points: Float64Array,
  cage: { positions: Float64Array; triangles: Int32Array },
): Promise<Interpolator> {
  const core = await loadNodeCore();
  const interpolator = new Interpolator(core, points, cage.positions);
  try {
    await bindInChunks(points, cage.positions, cage.triangles, Math.min(availableParallelism(), 8), 8192, (chunk) =>
      interpolator.setWeightColumns(chunk.firstPoint, chunk.weights, chunk.pointCount),
    );
  } catch (error) {
    interpolator.dispose();
    throw error;
  }
  return interpolator;
}
