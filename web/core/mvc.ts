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
  checkShapes(points, cageVertices, cageTriangles);
  const pointCount = points.length / 3;
  const cageCount = cageVertices.length / 3;
  return withHeap(core, (heap) => {
    const out = heap.alloc(4 * pointCount * cageCount);
    check(
      core._cd_mvc_weights(
        heap.copyIn(points), pointCount, heap.copyIn(cageVertices), cageCount,
        heap.copyIn(cageTriangles), cageTriangles.length / 3, out,
      ),
      'computing mean value coordinates',
    );
    return readF32(core, out, pointCount * cageCount);
  });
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
  checkShapes(points, cageVertices, cageTriangles);
  const pointCount = points.length / 3;
  const cageCount = cageVertices.length / 3;
  return withHeap(core, (heap) => {
    const out = heap.alloc(8 * pointCount * cageCount);
    check(
      core._cd_mvc_weights_reference(
        heap.copyIn(points), pointCount, heap.copyIn(cageVertices), cageCount,
        heap.copyIn(cageTriangles), cageTriangles.length / 3, out,
      ),
      'computing reference mean value coordinates',
    );
    return readF64(core, out, pointCount * cageCount);
  });
}
