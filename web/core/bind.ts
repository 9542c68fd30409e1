// Binding: a mesh's points and a cage become a Deformation, its coordinates computed in the
// pool's workers chunk by chunk and copied into the interpolator on this thread as they
// arrive. The one bind path of the page (web/app/scene_builder.ts) and the CLI (deform,
// animate), with the one chunk rule (bindChunkPoints) and the one worker-count rule
// (worker_pool.ts defaultPoolSize).
//
// The chunks go out first, so the workers start while this thread sets up the interpolator;
// each chunk is taken as it arrives, in the coordinates' own store (converted or quantized in
// the workers: half the bytes in flight, and this thread only copies them into place): nothing
// waits for the whole matrix and no copy of it is ever held.
import type { CoreModule } from './wasm_module';
import type { BlockValues, CoreWorkerPool } from './worker_pool';
import { Interpolator } from './interpolator';
import { GreenInterpolator } from './green_interpolator';
import type { Deformation } from './deformation';
import { AUTO_WEIGHT_STORE, FIXED16_BLOCK_POINTS, type WeightStore, type WeightStoreChoice } from './weight_store';
import { pairedRowOrder } from './row_pairing';
import { DEFAULT_COORDINATE_KIND, chooseCoordinateStore, chunkStore, type CoordinateKind } from './coordinate_kind';

/**
 * The most points per bind request: a worker's kernel writes its chunk's rows in its heap
 * before they are copied or quantized, and above ~8 MB of them (8,192 points × 200 cage
 * vertices: 6.5 MB) the rows leave the caches while being written — in Node on 131k points ×
 * 296 cage vertices, 32,768-point chunks cost 1.2× the kernel time of 8,192-point ones.
 */
export const MAX_BIND_CHUNK_POINTS = 8192;

/** The fewest points per bind request (each request has a fixed cost), unless the mesh has fewer. */
export const MIN_BIND_CHUNK_POINTS = 1024;

/** Bind requests per worker at least, for steady progress and an even finish. */
export const BIND_CHUNKS_PER_WORKER = 8;

/** Name of the performance.measure entry each bind leaves (from the request to the last block). */
export const BIND_MEASURE = 'cagedeform bind';

/**
 * Points per bind request for N points over `workers`: chunks of MIN_BIND_CHUNK_POINTS to
 * MAX_BIND_CHUNK_POINTS points, as many as a multiple of the workers and at least
 * BIND_CHUNKS_PER_WORKER each, of equal size (an odd count or a short tail leaves one worker
 * idle at the end: 7% of a 43k-vertex bind with 2 workers; 164,000 points in 8,192-point chunks
 * were 20 full ones and one of 16 points). For the fixed16 store (`wholeBlocks`) in whole
 * FIXED16_BLOCK_POINTS blocks (rounded down), since a worker quantizes each block from its own values.
 */
export function bindChunkPoints(pointCount: number, workers: number, wholeBlocks = false): number {
  const perWorker = Math.max(BIND_CHUNKS_PER_WORKER, Math.ceil(pointCount / (MAX_BIND_CHUNK_POINTS * workers)));
  const points = Math.max(MIN_BIND_CHUNK_POINTS, Math.ceil(pointCount / (perWorker * workers)));
  if (!wholeBlocks) return points;
  return Math.max(1, Math.floor(points / FIXED16_BLOCK_POINTS)) * FIXED16_BLOCK_POINTS;
}

export interface BindCage {
  readonly positions: Float64Array;
  /** T×3, as prepared for the kernels (cage_checks.ts prepareCage). */
  readonly triangles: Int32Array;
}

export interface DeformationOptions {
  weightStore?: WeightStoreChoice;
  /** Every point's columns come from setCoordinateColumns before the first frame (InterpolatorOptions.filledByBlocks). */
  filledByBlocks?: boolean;
  /** fixed16 only: the store's row order (row_pairing.ts). */
  rowOrder?: Int32Array;
}

/** An empty Deformation of `kind` for `points` and the rest cage (coordinates to be set by setCoordinateColumns). */
export function createDeformation(core: CoreModule, kind: CoordinateKind, points: Float64Array, cage: BindCage, options: DeformationOptions = {}): Deformation {
  const { weightStore: store, filledByBlocks, rowOrder } = options;
  return kind === 'green'
    ? new GreenInterpolator(core, points, cage.positions, cage.triangles, { store, filledByBlocks, rowOrder })
    : new Interpolator(core, points, cage.positions, { store, filledByBlocks, rowOrder });
}

export interface BindOptions {
  kind?: CoordinateKind;
  /** The store asked for (the panel's Precision); AUTO_WEIGHT_STORE by size (weight_store.ts). */
  weightStore?: WeightStoreChoice;
  /** The fraction of the points bound, after each chunk. */
  onProgress?: (fraction: number) => void;
  /** Checked before each chunk is taken and at the end: its throwIfAborted() stops the bind (an AbortSignal, or anything shaped so). */
  signal?: { throwIfAborted(): void };
}

/** The store a bind of `points` to `cage` holds its coordinates in. */
export function bindStore(kind: CoordinateKind, pointCount: number, cage: BindCage, weightStore: WeightStoreChoice = AUTO_WEIGHT_STORE): WeightStore {
  return chooseCoordinateStore(kind, pointCount, cage.positions.length / 3, cage.triangles.length / 3, weightStore);
}

/**
 * Binds `points` (N×3) to `cage` over the pool's workers; the caller disposes the result. On a
 * failure or an abort nothing is kept: the workers are stopped and the interpolator disposed.
 * Leaves a BIND_MEASURE performance entry.
 */
export async function bindDeformation(core: CoreModule, pool: CoreWorkerPool, points: Float64Array, cage: BindCage, options: BindOptions = {}): Promise<Deformation> {
  const { kind = DEFAULT_COORDINATE_KIND, onProgress, signal } = options;
  const pointCount = points.length / 3;
  const store = bindStore(kind, pointCount, cage, options.weightStore);
  const start = performance.now();
  // fixed16 keeps edge-adjacent rows side by side, so a drag of connected vertices reads fewer row pairs.
  const rowOrder = store === 'fixed16' ? pairedRowOrder(cage.positions.length / 3, cage.triangles, kind === 'green') : undefined;
  let deformation: Deformation | undefined;
  const binding = pool.bindChunks<BlockValues>(points, cage.positions, cage.triangles, {
    kind,
    rowOrder,
    store: chunkStore(kind, store),
    chunkPoints: bindChunkPoints(pointCount, pool.size, store === 'fixed16'),
    reuseBlocks: true, // each block is copied into the interpolator's heap
    // A chunk arrives in a later task, after the constructor below has run.
    consume: (block) => {
      signal?.throwIfAborted();
      deformation!.setCoordinateColumns(block.firstPoint, block.weights, block.pointCount);
    },
    onProgress,
  });
  binding.catch(() => undefined); // awaited below
  try {
    deformation = createDeformation(core, kind, points, cage, { weightStore: store, filledByBlocks: true, rowOrder });
    await binding;
    signal?.throwIfAborted();
    // The binding itself (workers computing, blocks arriving) as a User Timing entry, so tools
    // and tests can tell what the main thread did meanwhile (e.g. 'longtask' entries).
    performance.measure(BIND_MEASURE, { start, end: performance.now() });
    return deformation;
  } catch (error) {
    if (!deformation) pool.cancelAll('binding failed'); // its heap blocks could not be had: stop the workers
    deformation?.dispose(); // the coordinates are the largest block of the heap
    throw error;
  }
}
