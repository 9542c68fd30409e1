// The one copy-in / call / copy-out path of the per-point cage kernels (mean value and Green
// coordinates, fast and reference), which share one C signature:
//   kernel(points, pointCount, cageVertices, cageVertexCount, cageTriangles, cageTriangleCount, out)
// writing `rowsPerPoint(C, T)` rows of #P values, element-major; the float32 kernels can hand
// them back point-major instead (transposed in the wasm heap, cd_transpose_f32).
import type { CoreModule } from './wasm_module';
import { check, withHeap } from './wasm_heap';

export type CageKernel =
  | '_cd_mvc_weights'
  | '_cd_mvc_weights_reference'
  | '_cd_green_coordinates'
  | '_cd_green_coordinates_reference';

/**
 * @param rows          output rows for C cage vertices and T cage triangles (MVC: C; Green: C + T)
 * @param bytesPerValue 4 for the float32 kernels, 8 for the float64 references
 * @param pointMajor    return result[p * rows + row] instead of result[row * #P + p] (float32 only)
 * @throws RangeError when an array does not hold whole triples; CoreError from the kernel
 */
export function runCageKernel<T extends Float32Array | Float64Array>(
  core: CoreModule,
  kernel: CageKernel,
  rows: (cageVertexCount: number, cageTriangleCount: number) => number,
  bytesPerValue: 4 | 8,
  read: (core: CoreModule, pointer: number, count: number) => T,
  what: string,
  points: Float64Array,
  cageVertices: Float64Array,
  cageTriangles: Int32Array,
  pointMajor = false,
): T {
  if (points.length % 3 !== 0 || cageVertices.length % 3 !== 0 || cageTriangles.length % 3 !== 0) {
    throw new RangeError('points, cage vertices and cage triangles must hold whole triples');
  }
  const pointCount = points.length / 3;
  const cageVertexCount = cageVertices.length / 3;
  const cageTriangleCount = cageTriangles.length / 3;
  const rowCount = rows(cageVertexCount, cageTriangleCount);
  const values = pointCount * rowCount;
  if (pointMajor && bytesPerValue !== 4) throw new RangeError('point-major results are float32 only');
  return withHeap(core, (heap) => {
    const out = heap.alloc(bytesPerValue * values);
    check(
      core[kernel](
        heap.copyIn(points), pointCount, heap.copyIn(cageVertices), cageVertexCount,
        heap.copyIn(cageTriangles), cageTriangleCount, out,
      ),
      what,
    );
    if (!pointMajor) return read(core, out, values);
    const transposed = heap.alloc(4 * values);
    core._cd_transpose_f32(out, rowCount, pointCount, transposed);
    return read(core, transposed, values);
  });
}
