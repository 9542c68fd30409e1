// How the deformation weights are stored: the one owner of the store types, their automatic
// choice and their footprint. The kernels are in wasm/src/mvc/interpolate.h, the 16-bit float
// format and its rounding bound in wasm/src/mvc/float16_weights.h; Green coordinates have a
// third store, fixed16 (wasm/src/green/fixed16_coordinates.h, below).
//
// float16 (binary16's sign and 10-bit mantissa, exponent range 2^-25..2^7) halves the bytes a
// frame reads. Its weight error |δw| ≤ max(2^-11·|w|, 2^-25); in the displacement form
// mesh = rest + W·(cage − cage_rest) that moves a point by at most
// Σ_c |δw_c|·|cage_c − rest_c| ≤ (2^-11 · Σ_c |w_c| + C·2^-25) · max_c |cage_c − rest_c|:
// for a cage moved by up to 20% of the diagonal, Σ|w| = 1 (all weights positive) and C = 200
// that is ≤ 0.98e-4 + 1.2e-6 of the diagonal; the rest pose stays exact (README "Memory and
// limits"; measured on the fixtures: ≤ 6.2e-5).

import type { CoreModule } from './wasm_module';
import { withHeap } from './wasm_heap';

/** The values match cagedeform::WeightStore in wasm/src/mvc/interpolate.h. */
export const WEIGHT_STORES = { float32: 0, float16: 1 } as const;
export type WeightStore = keyof typeof WEIGHT_STORES;
export type WeightStoreChoice = WeightStore | 'auto';

/** 'auto' picks a compact store (float16 for MVC, fixed16 for Green) once float32 coordinates
 *  (all columns: C for MVC, C + T for Green) would exceed this (MVC at 100k × 300 stays
 *  float32; Green there, 358 MB, does not). */
export const COMPACT_ABOVE_BYTES = 128 * 2 ** 20;

export function bytesPerWeight(store: WeightStore): 2 | 4 {
  return store === 'float16' ? 2 : 4;
}

/** Bytes of the weight matrix for N points and C cage vertices in `store`. */
export function weightBytes(pointCount: number, cageVertexCount: number, store: WeightStore): number {
  return bytesPerWeight(store) * pointCount * cageVertexCount;
}

/**
 * The stores of Green coordinates: MVC's two (φ in the weights' store, ψ beside it) and
 * fixed16 — every row (φ and ψ) as 16-bit fixed point with one float scale per (block of
 * FIXED16_BLOCK_POINTS points, row), read by integer dot products two rows at a time. Its
 * error is at most (2^-16 + 2^-11) · Σ_r M_r · |vector_r| per coordinate (M_r the largest
 * |value| of row r in the point's block; the bound and why at the top of the header), the
 * rest pose stays exact, and 'auto' picks it for Green where MVC gets float16.
 */
export type CoordinateStore = WeightStore | 'fixed16';
/** Every store Green coordinates can be held in (benches and tests go through them all). */
export const COORDINATE_STORES: readonly CoordinateStore[] = ['float32', 'float16', 'fixed16'];
export type CoordinateStoreChoice = CoordinateStore | 'auto';

/** Points per fixed16 scale block (kFixed16BlockPoints): bind chunks come in multiples of it. */
export const FIXED16_BLOCK_POINTS = 1024;

/** Bytes of the fixed16 store of N points and R rows: the codes of ceil(R/2) row pairs and the scales. */
export function fixed16Bytes(pointCount: number, rowCount: number): number {
  return 4 * Math.ceil(rowCount / 2) * pointCount + 4 * Math.ceil(pointCount / FIXED16_BLOCK_POINTS) * rowCount;
}

export function chooseWeightStore(pointCount: number, cageVertexCount: number, choice: WeightStoreChoice = 'auto'): WeightStore {
  if (choice !== 'auto') return choice;
  return weightBytes(pointCount, cageVertexCount, 'float32') > COMPACT_ABOVE_BYTES ? 'float16' : 'float32';
}

/**
 * The float16 store's codes of `values` (wasm/src/mvc/float16_weights.h, converted in wasm), so
 * a worker can send a block in the store's own format: half the bytes, nothing to convert on
 * the receiving thread.
 */
export function encodeWeights16(core: CoreModule, values: Float32Array): Uint16Array {
  return withHeap(core, (heap) => {
    const input = heap.copyIn(values);
    const output = heap.alloc(2 * values.length);
    core._cd_floats_to_weights16(input, values.length, output);
    return new Uint16Array(core.HEAPU8.buffer, output, values.length).slice();
  });
}
