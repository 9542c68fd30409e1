// Mean value coordinates through the wasm core (wasm/src/mvc, wasm/bindings/mvc_api.cpp).
// Weights are CAGE-VERTEX-MAJOR: weights[c * pointCount + p] is cage vertex c's weight at
// point p; each point's weights sum to 1. Points are independent, so a worker can bind any
// sub-range of the points and the caller assembles the blocks (Interpolator.setCoordinateColumns).
import type { CoreModule } from './wasm_module';
import { readF32, readF64 } from './wasm_heap';
import { runCageKernel, runCageKernelEncoded } from './cage_kernel';
import type { BlockOrder } from './worker_protocol';

/** One row per cage vertex. */
const vertexRows = (cageVertexCount: number) => cageVertexCount;
/** The fast MVC kernel's part of every call. */
const MVC = { kernel: '_cd_mvc_weights', rows: vertexRows, what: 'computing mean value coordinates' } as const;

/**
 * Optimized MVC weights (float32) of every point with respect to a closed triangle cage.
 * @param points         #P×3 positions
 * @param cageVertices   #C×3 cage positions
 * @param cageTriangles  #T×3 0-based indices (either consistent orientation)
 * @param order          'element-major' (default) or 'point-major' (weights[p * #C + c], a file's rows)
 * @param into           a buffer to lay the weights in when it is large enough (a view of it is returned; wasm_heap.ts readInto)
 * @returns #C×#P float32, weights[c * #P + p]
 * @throws CoreError on invalid input (index out of range, NaN/Inf, no triangles)
 */
export function computeWeights(
  core: CoreModule,
  points: Float64Array,
  cageVertices: Float64Array,
  cageTriangles: Int32Array,
  order: BlockOrder = 'element-major',
  into?: ArrayBuffer,
): Float32Array {
  return runCageKernel(core, { ...MVC, bytesPerValue: 4, read: readF32, points, cageVertices, cageTriangles, pointMajor: order === 'point-major', into });
}

/**
 * The same weights as computeWeights, element-major, as the float16 store's 16-bit codes
 * (weight_store.ts), converted in the wasm heap: what a worker sends for a float16 store.
 */
export function computeWeights16(core: CoreModule, points: Float64Array, cageVertices: Float64Array, cageTriangles: Int32Array, into?: ArrayBuffer): Uint16Array {
  return runCageKernelEncoded(core, { ...MVC, store: 'float16', points, cageVertices, cageTriangles, into });
}

/**
 * The same weights as a chunk of the fixed16 store (weight_store.ts fixed16ChunkLayout),
 * quantized in the wasm heap: what a worker sends for a fixed16 store. The points must start a
 * scale block of the store they go to; `rowOrder` is that store's (fixed16_rows.ts).
 */
export function computeWeightsFixed16(core: CoreModule, points: Float64Array, cageVertices: Float64Array, cageTriangles: Int32Array, into?: ArrayBuffer, rowOrder?: Int32Array): Int16Array {
  return runCageKernelEncoded(core, { ...MVC, store: 'fixed16', points, cageVertices, cageTriangles, into, rowOrder });
}

/**
 * The same weights in double precision from the plain reference loop of Ju et al. 2005
 * (about 10× slower): the oracle for tests and the benchmark baseline.
 */
export function computeWeightsReference(
  core: CoreModule,
  points: Float64Array,
  cageVertices: Float64Array,
  cageTriangles: Int32Array,
): Float64Array {
  return runCageKernel(core, { kernel: '_cd_mvc_weights_reference', rows: vertexRows, what: 'computing reference mean value coordinates', bytesPerValue: 8, read: readF64, points, cageVertices, cageTriangles });
}
