// How the deformation weights are stored: the one owner of the store type, its automatic
// choice and its footprint. The kernels are in wasm/src/mvc/interpolate.h, the 16-bit float
// format and its rounding bound in wasm/src/mvc/float16_weights.h.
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

/** 'auto' picks float16 once float32 coordinates (all columns: C for MVC, C + T for Green)
 *  would exceed this (MVC at 100k × 300 stays float32; Green there, 358 MB, does not). */
export const COMPACT_ABOVE_BYTES = 128 * 2 ** 20;

export function bytesPerWeight(store: WeightStore): 2 | 4 {
  return store === 'float16' ? 2 : 4;
}

/** Bytes of the weight matrix for N points and C cage vertices in `store`. */
export function weightBytes(pointCount: number, cageVertexCount: number, store: WeightStore): number {
  return bytesPerWeight(store) * pointCount * cageVertexCount;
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
