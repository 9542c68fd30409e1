// How the deformation weights are stored: the one owner of the store types, their automatic
// choice and their footprint. The float kernels are in wasm/src/mvc/interpolate.h, the 16-bit
// float format and its rounding bound in wasm/src/mvc/float16_weights.h, the fixed16 store and
// its bound in wasm/src/mvc/fixed16_weights.h (below).
//
// float16 (binary16's sign and 10-bit mantissa, exponent range 2^-25..2^7) halves the bytes a
// frame reads. Its weight error |δw| ≤ max(2^-11·|w|, 2^-25); in the displacement form
// mesh = rest + W·(cage − cage_rest) that moves a point by at most
// Σ_c |δw_c|·|cage_c − rest_c| ≤ (2^-11 · Σ_c |w_c| + C·2^-25) · max_c |cage_c − rest_c|:
// for a cage moved by up to 20% of the diagonal, Σ|w| = 1 (all weights positive) and C = 200
// that is ≤ 0.98e-4 + 1.2e-6 of the diagonal; the rest pose stays exact (docs/memory-and-precision.md;
// measured on the fixtures: ≤ 6.2e-5).

import type { CoreModule } from './wasm_module';
import { withHeap } from './wasm_heap';

/** The float stores' codes for the float kernels: the values match cagedeform::WeightStore in wasm/src/mvc/interpolate.h. */
export const WEIGHT_STORES = { float32: 0, float16: 1 } as const;
export type FloatWeightStore = keyof typeof WEIGHT_STORES;

/**
 * Every store of coordinate rows (MVC: one row per cage vertex; Green: φ rows then ψ rows, all
 * in the one store): the two float stores and fixed16 — every row as 16-bit fixed point with
 * one float scale per (block of FIXED16_BLOCK_POINTS points, row), read by integer dot
 * products two rows at a time (wasm/src/mvc/fixed16_weights.h). fixed16's error is at most
 * (2^-16 + 2^-13) · Σ_r M_r · |vector_r| per coordinate (M_r the largest |value| of row r in
 * the point's block; the bound and why at the top of the header), the rest pose stays exact,
 * and a frame costs about half of float16's instructions in as many bytes, so it is what
 * 'auto' picks for large blocks.
 */
export type WeightStore = FloatWeightStore | 'fixed16';
/** 'auto': the store chooseWeightStore picks for the size (the default of every choice). */
export const AUTO_WEIGHT_STORE = 'auto';
export type WeightStoreChoice = WeightStore | typeof AUTO_WEIGHT_STORE;
/** Whether `value` names a choice (a stored session's field, a hook's argument): the one check of it. */
export function isWeightStoreChoice(value: unknown): value is WeightStoreChoice {
  return typeof value === 'string' && Object.hasOwn(WEIGHT_STORE_CHOICE_LABELS, value);
}

/** Every store (benches and tests go through them all). */
export const ALL_WEIGHT_STORES: readonly WeightStore[] = ['float32', 'float16', 'fixed16'];

/** The choices as the panel names them (its Precision menu), with what a weight costs. */
export const WEIGHT_STORE_CHOICE_LABELS: Readonly<Record<WeightStoreChoice, string>> = {
  auto: 'auto (fixed16 above 128 MiB)',
  float32: 'float32 (4 bytes)',
  float16: 'float16 (2 bytes)',
  fixed16: 'fixed16 (2 bytes)',
};

/** 'auto' picks the compact store (fixed16) once float32 coordinates (all rows: C for MVC,
 *  C + T for Green) would exceed this (MVC at 100k × 300 stays float32; Green there, 358 MB,
 *  does not). */
export const COMPACT_ABOVE_BYTES = 128 * 2 ** 20;

export function bytesPerWeight(store: FloatWeightStore): 2 | 4 {
  return store === 'float16' ? 2 : 4;
}

/** Points per fixed16 scale block (kFixed16BlockPoints): bind chunks come in multiples of it. */
export const FIXED16_BLOCK_POINTS = 1024;

/** Bytes of the fixed16 store of N points and R rows: the codes of ceil(R/2) row pairs and the scales (a chunk of all N points, fixed16ChunkLayout). */
export function fixed16Bytes(pointCount: number, rowCount: number): number {
  return fixed16ChunkLayout(pointCount, rowCount).bytes;
}

/** Bytes of the rows of N points in `store` (R rows: C cage vertices for MVC, C + T for Green). */
export function weightBytes(pointCount: number, rowCount: number, store: WeightStore): number {
  return store === 'fixed16' ? fixed16Bytes(pointCount, rowCount) : bytesPerWeight(store) * pointCount * rowCount;
}

export function chooseWeightStore(pointCount: number, rowCount: number, choice: WeightStoreChoice = AUTO_WEIGHT_STORE): WeightStore {
  if (choice !== AUTO_WEIGHT_STORE) return choice;
  return weightBytes(pointCount, rowCount, 'float32') > COMPACT_ABOVE_BYTES ? 'fixed16' : 'float32';
}

/**
 * A chunk of the fixed16 store as a worker sends it, quantized where it was computed (its
 * first point starts a scale block, so its scales are its own): one buffer holding the codes of
 * the ceil(R/2) row pairs for its `count` points (pair q: codes[q · 2count + 2i + j], as in the
 * store), then, from `scaleOffset` bytes, the ceil(count / FIXED16_BLOCK_POINTS) × R scales
 * (scales[b · R + r], as in the store).
 */
export function fixed16ChunkLayout(pointCount: number, rowCount: number): { scaleOffset: number; scaleCount: number; bytes: number } {
  const scaleOffset = 4 * Math.ceil(rowCount / 2) * pointCount;
  const scaleCount = Math.ceil(pointCount / FIXED16_BLOCK_POINTS) * rowCount;
  return { scaleOffset, scaleCount, bytes: scaleOffset + 4 * scaleCount };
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
