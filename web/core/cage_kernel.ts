// The one copy-in / call / copy-out path of the per-point cage kernels (mean value and Green
// coordinates, fast and reference), which share one C signature:
//   kernel(points, pointCount, cageVertices, cageVertexCount, cageTriangles, cageTriangleCount, out[, rowStride])
// writing `rowsPerPoint(C, T)` rows of #P values, element-major; the float32 kernels can hand
// them back point-major instead (transposed in the wasm heap, cd_transpose_f32). The fast
// kernels take a row stride too, and every result of theirs is computed with a padded one
// (paddedRowStride) before it is copied out, converted, quantized or transposed.
import type { CoreModule } from './wasm_module';
import { check, readInto, withHeap, type HeapScope } from './wasm_heap';
import { fixed16ChunkLayout } from './weight_store';

export type CageKernel =
  | '_cd_mvc_weights'
  | '_cd_mvc_weights_reference'
  | '_cd_green_coordinates'
  | '_cd_green_coordinates_reference';

/** A call of a cage kernel: which, on what, and where its result may go. */
export interface CageKernelRun {
  kernel: CageKernel;
  /** Output rows for C cage vertices and T cage triangles (MVC: C; Green: C + T). */
  rows: (cageVertexCount: number, cageTriangleCount: number) => number;
  /** What the call does, for messages ('computing Green coordinates'). */
  what: string;
  points: Float64Array;
  cageVertices: Float64Array;
  cageTriangles: Int32Array;
  /** A buffer to lay the result in when it is large enough (wasm_heap.ts readInto; float32 results only). */
  into?: ArrayBuffer;
}

/** How a float result is read out: 4-byte values for the float32 kernels, 8 for the float64 references. */
export interface FloatResult<T extends Float32Array | Float64Array> {
  bytesPerValue: 4 | 8;
  read: (core: CoreModule, pointer: number, count: number) => T;
  /** Return result[p * rows + row] instead of result[row * #P + p] (float32 only). */
  pointMajor?: boolean;
}

/**
 * Runs the kernel and reads its result as floats.
 * @throws RangeError when an array does not hold whole triples; CoreError from the kernel
 */
export function runCageKernel<T extends Float32Array | Float64Array>(core: CoreModule, run: CageKernelRun & FloatResult<T>): T {
  const { bytesPerValue, read, pointMajor = false, into } = run;
  if ((pointMajor || into) && bytesPerValue !== 4) throw new RangeError('point-major results and results into a given buffer are float32 only');
  const take = (pointer: number, values: number) => (into ? (readInto(core, Float32Array, pointer, values, into) as T) : read(core, pointer, values));
  return callKernel(core, run, bytesPerValue, (heap, out, values, rowCount, pointCount, stride) => {
    if (pointMajor) {
      const transposed = heap.alloc(4 * values);
      core._cd_transpose_f32(out, rowCount, pointCount, transposed, stride);
      return take(transposed, values);
    }
    return stride === pointCount ? take(out, values) : (readRowsInto(core, out, rowCount, pointCount, stride, into) as T);
  });
}

/**
 * The row stride (in floats) the fast kernels write a block of `pointCount` points with, when
 * the block stays in the heap: at least pointCount, and an odd number of 64-byte lines. The
 * kernel writes each 2–4-point tile to every row, so rows a multiple of 4 KiB apart (any
 * multiple of 1,024 points: every fixed16 chunk) all land in the same cache sets and evict each
 * other; with an odd number of lines consecutive rows walk through all the sets. Measured in
 * Node on 131k points × 588 cage triangles: 32,768-point chunks 1.22× and 8,192-point chunks
 * 1.38× slower packed than padded.
 */
export function paddedRowStride(pointCount: number): number {
  const lines = Math.ceil(pointCount / 16);
  return 16 * (lines % 2 === 0 ? lines + 1 : lines);
}

function isFastKernel(kernel: CageKernel): kernel is '_cd_mvc_weights' | '_cd_green_coordinates' {
  return kernel === '_cd_mvc_weights' || kernel === '_cd_green_coordinates';
}

/** Rows of `pointCount` floats, `stride` apart in the heap, packed into `into` (when large enough) or a new array. */
function readRowsInto(core: CoreModule, pointer: number, rowCount: number, pointCount: number, stride: number, into?: ArrayBuffer): Float32Array {
  const values = rowCount * pointCount;
  const target = into && into.byteLength >= 4 * values ? new Float32Array(into, 0, values) : new Float32Array(values);
  const heap = core.HEAPF32;
  for (let r = 0, from = pointer >>> 2; r < rowCount; r++, from += stride) target.set(heap.subarray(from, from + pointCount), r * pointCount);
  return target;
}

/**
 * A float32 kernel's element-major result in a compact store, converted in the wasm heap right
 * after the call, so the float32 block is never copied out (half the bytes leave the heap):
 * 'float16', the float16 store's codes; 'fixed16', a chunk of the fixed16 store
 * (weight_store.ts fixed16ChunkLayout: codes, then the scales of its own blocks — so the points
 * must start a scale block in the caller's store: the caller's chunks are block-aligned; its
 * rows in `rowOrder`, the store's, when given: row_pairing.ts). Laid in `into` when it is large
 * enough (readInto).
 */
export function runCageKernelEncoded<S extends 'float16' | 'fixed16'>(
  core: CoreModule,
  run: CageKernelRun & { kernel: '_cd_mvc_weights' | '_cd_green_coordinates'; store: S; rowOrder?: Int32Array },
): S extends 'float16' ? Uint16Array : Int16Array {
  type Result = S extends 'float16' ? Uint16Array : Int16Array;
  const { store, into, rowOrder } = run;
  return callKernel(core, run, 4, (heap, out, values, rowCount, pointCount, stride) => {
    if (store === 'fixed16') return quantizeInHeap(core, heap, out, stride, rowCount, pointCount, into, rowOrder) as Result;
    const codes = heap.alloc(2 * values);
    for (let r = 0; r < rowCount; r++) core._cd_floats_to_weights16(out + 4 * r * stride, pointCount, codes + 2 * r * pointCount);
    return readInto(core, Uint16Array, codes, values, into) as Result;
  });
}

/** The fixed16 chunk (as runCageKernelEncoded gives it) of float32 rows already computed: R rows of `pointCount`, element-major. */
export function quantizeChunk(core: CoreModule, values: Float32Array, rowCount: number, pointCount: number, into?: ArrayBuffer, rowOrder?: Int32Array): Int16Array {
  if (values.length !== rowCount * pointCount) throw new RangeError(`${rowCount} rows of ${pointCount} points need ${rowCount * pointCount} values, got ${values.length}`);
  return withHeap(core, (heap) => quantizeInHeap(core, heap, heap.copyIn(values), pointCount, rowCount, pointCount, into, rowOrder));
}

/** Quantizes `rowCount` rows of `pointCount` floats at `values`, `stride` floats apart. */
function quantizeInHeap(core: CoreModule, heap: HeapScope, values: number, stride: number, rowCount: number, pointCount: number, into?: ArrayBuffer, rowOrder?: Int32Array): Int16Array {
  if (rowOrder && rowOrder.length !== rowCount) throw new RangeError(`a row order for ${rowCount} rows has ${rowOrder.length}`);
  const layout = fixed16ChunkLayout(pointCount, rowCount);
  const chunk = heap.alloc(layout.bytes);
  // The order is trusted by the wasm core: web/core/fixed16_rows.ts checks it is a permutation where the store is made.
  const order = rowOrder ? heap.copyIn(rowOrder) : 0;
  core._cd_fixed16_quantize(values, stride, 0, rowCount, rowCount, pointCount, chunk, 2 * pointCount, chunk + layout.scaleOffset, rowCount, order);
  return readInto(core, Int16Array, chunk, layout.bytes / 2, into);
}

/** Copies the inputs in, runs the kernel into a heap block and lets `take` read it, all in one heap scope. */
function callKernel<R>(
  core: CoreModule,
  run: CageKernelRun,
  bytesPerValue: 4 | 8,
  take: (heap: HeapScope, out: number, values: number, rowCount: number, pointCount: number, stride: number) => R,
): R {
  const { kernel, points, cageVertices, cageTriangles } = run;
  if (points.length % 3 !== 0 || cageVertices.length % 3 !== 0 || cageTriangles.length % 3 !== 0) {
    throw new RangeError('points, cage vertices and cage triangles must hold whole triples');
  }
  const pointCount = points.length / 3;
  const cageVertexCount = cageVertices.length / 3;
  const cageTriangleCount = cageTriangles.length / 3;
  const rowCount = run.rows(cageVertexCount, cageTriangleCount);
  const values = pointCount * rowCount;
  // Only the fast kernels take a stride (their 8th argument); the references write packed rows.
  const stride = isFastKernel(kernel) ? paddedRowStride(pointCount) : pointCount;
  return withHeap(core, (heap) => {
    const out = heap.alloc(bytesPerValue * rowCount * stride);
    check(
      core[kernel](
        heap.copyIn(points), pointCount, heap.copyIn(cageVertices), cageVertexCount,
        heap.copyIn(cageTriangles), cageTriangleCount, out, stride,
      ),
      run.what,
    );
    return take(heap, out, values, rowCount, pointCount, stride);
  });
}
