// Mean value coordinates through the wasm core (wasm/src/mvc, wasm/bindings/mvc_api.cpp).
// Weights are CAGE-VERTEX-MAJOR: weights[c * pointCount + p] is cage vertex c's weight at
// point p; each point's weights sum to 1. Points are independent, so a worker can bind any
// sub-range of the points and the caller assembles the blocks (Interpolator.setWeightColumns).
import type { CoreModule } from './wasm_module';
import { check, readF32, readF64, withHeap } from './wasm_heap';

function checkShapes(points: Float64Array, cageVertices: Float64Array, cageTriangles: Int32Array): void {
  if (points.length % 3 !== 0 || cageVertices.length % 3 !== 0 || cageTriangles.length % 3 !== 0) {
    throw new RangeError('points, cage vertices and cage triangles must hold whole triples');
  }
}

/** Copies the inputs in, runs one of the two kernels (same C signature), copies the weights out. */
function runKernel<T extends Float32Array | Float64Array>(
  core: CoreModule,
  kernel: '_cd_mvc_weights' | '_cd_mvc_weights_reference',
  bytesPerWeight: 4 | 8,
  read: (core: CoreModule, pointer: number, count: number) => T,
  what: string,
  points: Float64Array,
  cageVertices: Float64Array,
  cageTriangles: Int32Array,
): T {
  checkShapes(points, cageVertices, cageTriangles);
  const pointCount = points.length / 3;
  const cageCount = cageVertices.length / 3;
  return withHeap(core, (heap) => {
    const out = heap.alloc(bytesPerWeight * pointCount * cageCount);
    check(
      core[kernel](
        heap.copyIn(points), pointCount, heap.copyIn(cageVertices), cageCount,
        heap.copyIn(cageTriangles), cageTriangles.length / 3, out,
      ),
      what,
    );
    return read(core, out, pointCount * cageCount);
  });
}

/**
 * Optimized MVC weights (float32) of every point with respect to a closed triangle cage.
 * @param points         #P×3 positions
 * @param cageVertices   #C×3 cage positions
 * @param cageTriangles  #T×3 0-based indices (either consistent orientation)
 * @returns #C×#P float32, weights[c * #P + p]
 * @throws CoreError on invalid input (index out of range, NaN/Inf, no triangles)
 */
export function computeWeights(
  core: CoreModule,
  points: Float64Array,
  cageVertices: Float64Array,
  cageTriangles: Int32Array,
): Float32Array {
  return runKernel(core, '_cd_mvc_weights', 4, readF32, 'computing mean value coordinates', points, cageVertices, cageTriangles);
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
  return runKernel(core, '_cd_mvc_weights_reference', 8, readF64, 'computing reference mean value coordinates', points, cageVertices, cageTriangles);
}
