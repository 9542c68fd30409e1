// Green coordinates through the wasm core (wasm/src/green, wasm/bindings/green_api.cpp).
// Layout: (C + T) rows of #P float32, CAGE-ELEMENT-MAJOR, φ rows then ψ rows:
// coords[c * P + p] = φ_c(p) for c < C, coords[(C + t) * P + p] = ψ_t(p) for t < T, with
//   x = Σ_c φ_c v_c + Σ_t ψ_t n_t    and, for a deformed cage,    x' = Σ φ v' + Σ ψ_t s_t n'_t
// (n_t the outward unit normal, s_t the paper's stretch factor; greenFaceVectors).
// Points are independent, so workers bind sub-ranges and the caller assembles the blocks.
import type { CoreModule } from './wasm_module';
import { readF32, readF64, withHeap } from './wasm_heap';
import { runCageKernel, runCageKernelEncoded } from './cage_kernel';
import type { BlockOrder } from './worker_protocol';

/** One φ row per cage vertex, then one ψ row per cage triangle. */
const elementRows = (cageVertexCount: number, cageTriangleCount: number) => cageVertexCount + cageTriangleCount;
/** The fast Green kernel's part of every call. */
const GREEN = { kernel: '_cd_green_coordinates', rows: elementRows, what: 'computing Green coordinates' } as const;

/**
 * Optimized Green coordinates (float32) of every point with respect to a closed,
 * consistently oriented triangle cage (either orientation).
 * @param into  a buffer to lay the result in when it is large enough (a view of it is returned; wasm_heap.ts readInto)
 * @returns (#C + #T)×#P float32: φ rows then ψ rows
 * @throws CoreError on invalid input (index out of range, NaN/Inf, no triangles)
 */
export function computeGreenCoordinates(
  core: CoreModule,
  points: Float64Array,
  cageVertices: Float64Array,
  cageTriangles: Int32Array,
  order: BlockOrder = 'element-major',
  into?: ArrayBuffer,
): Float32Array {
  return runCageKernel(core, { ...GREEN, bytesPerValue: 4, read: readF32, points, cageVertices, cageTriangles, pointMajor: order === 'point-major', into });
}

/** The same as a chunk of the fixed16 store (φ rows then ψ rows; mvc.ts computeWeightsFixed16). */
export function computeGreenCoordinatesFixed16(core: CoreModule, points: Float64Array, cageVertices: Float64Array, cageTriangles: Int32Array, into?: ArrayBuffer, rowOrder?: Int32Array): Int16Array {
  return runCageKernelEncoded(core, { ...GREEN, store: 'fixed16', points, cageVertices, cageTriangles, into, rowOrder });
}

/** The same in double from the paper's Algorithm 1 (interior points only): the test oracle. */
export function computeGreenCoordinatesReference(
  core: CoreModule,
  points: Float64Array,
  cageVertices: Float64Array,
  cageTriangles: Int32Array,
): Float64Array {
  return runCageKernel(core, { kernel: '_cd_green_coordinates_reference', rows: elementRows, what: 'computing reference Green coordinates', bytesPerValue: 8, read: readF64, points, cageVertices, cageTriangles });
}

/**
 * s_t n'_t of every face of `cage` (rest cage `restCage`), minus the same for `reference`
 * when given (reference = restCage: the displacement form s n' − n). T×3 doubles.
 */
export function greenFaceVectors(
  core: CoreModule,
  restCage: Float64Array,
  cage: Float64Array,
  cageTriangles: Int32Array,
  reference: Float64Array | null = null,
): Float64Array {
  const faceCount = cageTriangles.length / 3;
  return withHeap(core, (heap) => {
    const triangles = heap.copyIn(cageTriangles);
    const rest = heap.copyIn(restCage);
    const orientation = core._cd_green_orientation(rest, triangles, faceCount);
    const out = heap.alloc(24 * faceCount);
    core._cd_green_face_vectors(rest, heap.copyIn(cage), reference ? heap.copyIn(reference) : 0, triangles, orientation, 0, faceCount, out);
    return readF64(core, out, 3 * faceCount);
  });
}
