// The one copy-in / call / copy-out path of the per-point cage kernels (mean value and Green
// coordinates, fast and reference), which share one C signature:
//   kernel(points, pointCount, cageVertices, cageVertexCount, cageTriangles, cageTriangleCount, out)
// writing `rowsPerPoint(C, T)` rows of #P values, element-major; the float32 kernels can hand
// them back point-major instead (transposed in the wasm heap, cd_transpose_f32).
import type { CoreModule } from './wasm_module';
import { check, readInto, withHeap, type HeapScope } from './wasm_heap';

export type CageKernel =
  | '_cd_mvc_weights'
  | '_cd_mvc_weights_reference'
  | '_cd_green_coordinates'
  | '_cd_green_coordinates_reference';

/**
 * @param rows          output rows for C cage vertices and T cage triangles (MVC: C; Green: C + T)
 * @param bytesPerValue 4 for the float32 kernels, 8 for the float64 references
 * @param pointMajor    return result[p * rows + row] instead of result[row * #P + p] (float32 only)
 * @param into          float32 only: a buffer to lay the result in when it is large enough (wasm_heap.ts readInto)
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
  into?: ArrayBuffer,
): T {
  if ((pointMajor || into) && bytesPerValue !== 4) throw new RangeError('point-major results and results into a given buffer are float32 only');
  const take = (pointer: number, values: number) => (into ? (readInto(core, Float32Array, pointer, values, into) as T) : read(core, pointer, values));
  return callKernel(core, kernel, rows, bytesPerValue, what, points, cageVertices, cageTriangles, (heap, out, values, rowCount, pointCount) => {
    if (!pointMajor) return take(out, values);
    const transposed = heap.alloc(4 * values);
    core._cd_transpose_f32(out, rowCount, pointCount, transposed);
    return take(transposed, values);
  });
}

/**
 * A float32 kernel's element-major result as the float16 weight store's codes
 * (weight_store.ts), converted in the wasm heap right after the call, so the float32 block is
 * never copied out (half the bytes leave the heap); laid in `into` when it is large enough (readInto).
 */
export function runCageKernel16(
  core: CoreModule,
  kernel: '_cd_mvc_weights' | '_cd_green_coordinates',
  rows: (cageVertexCount: number, cageTriangleCount: number) => number,
  what: string,
  points: Float64Array,
  cageVertices: Float64Array,
  cageTriangles: Int32Array,
  into?: ArrayBuffer,
): Uint16Array {
  return callKernel(core, kernel, rows, 4, what, points, cageVertices, cageTriangles, (heap, out, values) => {
    const codes = heap.alloc(2 * values);
    core._cd_floats_to_weights16(out, values, codes);
    return readInto(core, Uint16Array, codes, values, into);
  });
}

/** Copies the inputs in, runs the kernel into a heap block and lets `take` read it, all in one heap scope. */
function callKernel<R>(
  core: CoreModule,
  kernel: CageKernel,
  rows: (cageVertexCount: number, cageTriangleCount: number) => number,
  bytesPerValue: 4 | 8,
  what: string,
  points: Float64Array,
  cageVertices: Float64Array,
  cageTriangles: Int32Array,
  take: (heap: HeapScope, out: number, values: number, rowCount: number, pointCount: number) => R,
): R {
  if (points.length % 3 !== 0 || cageVertices.length % 3 !== 0 || cageTriangles.length % 3 !== 0) {
    throw new RangeError('points, cage vertices and cage triangles must hold whole triples');
  }
  const pointCount = points.length / 3;
  const cageVertexCount = cageVertices.length / 3;
  const cageTriangleCount = cageTriangles.length / 3;
  const rowCount = rows(cageVertexCount, cageTriangleCount);
  const values = pointCount * rowCount;
  return withHeap(core, (heap) => {
    const out = heap.alloc(bytesPerValue * values);
    check(
      core[kernel](
        heap.copyIn(points), pointCount, heap.copyIn(cageVertices), cageVertexCount,
        heap.copyIn(cageTriangles), cageTriangleCount, out,
      ),
      what,
    );
    return take(heap, out, values, rowCount, pointCount);
  });
}
