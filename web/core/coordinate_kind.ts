// Which generalized barycentric coordinates bind the mesh to the cage: the one definition of
// the choice, its default, its parsing and the column count and bytes it implies.
//   mvc:   mean value coordinates (Ju et al. 2005), one weight per cage vertex — affine
//          invariant: x' = Σ w_c v'_c
//   green: Green coordinates (Lipman et al. 2008), one φ per cage vertex then one ψ per cage
//          face — conformal-ish, detail keeps its shape: x' = Σ φ_c v'_c + Σ ψ_t s_t n'_t
import { AUTO_WEIGHT_STORE, chooseWeightStore, weightBytes, type WeightStore, type WeightStoreChoice } from './weight_store';

export type CoordinateKind = 'mvc' | 'green';

export const COORDINATE_KINDS: readonly CoordinateKind[] = ['mvc', 'green'];
export const DEFAULT_COORDINATE_KIND: CoordinateKind = 'mvc';

/** Labels for the panel and messages. */
export const COORDINATE_LABELS: Readonly<Record<CoordinateKind, string>> = {
  mvc: 'mean value',
  green: 'Green',
};

export function isCoordinateKind(value: unknown): value is CoordinateKind {
  return value === 'mvc' || value === 'green';
}

/** Parses a user-given kind (CLI flag, link field); throws a readable RangeError otherwise. */
export function parseCoordinateKind(value: string): CoordinateKind {
  if (isCoordinateKind(value)) return value;
  throw new RangeError(`unknown coordinates "${value}" (expected ${COORDINATE_KINDS.join(' or ')})`);
}

/** Rows of the coordinate matrix per mesh point: C for MVC, C + T for Green. */
export function coordinateColumns(kind: CoordinateKind, cageVertexCount: number, cageTriangleCount: number): number {
  return kind === 'green' ? cageVertexCount + cageTriangleCount : cageVertexCount;
}

/**
 * Bytes of the coordinate matrix held for N points: every row in `store` (for Green, φ and ψ
 * share the store, green_interpolator.ts), fixed16 with its per-block scales.
 */
export function coordinateBytes(kind: CoordinateKind, pointCount: number, cageVertexCount: number, cageTriangleCount: number, store: WeightStore): number {
  return weightBytes(pointCount, coordinateColumns(kind, cageVertexCount, cageTriangleCount), store);
}

/**
 * The store for N points: 'auto' decides from all the kind's rows — float32 up to
 * COMPACT_ABOVE_BYTES, then fixed16 (weight_store.ts). A given store is taken as it is.
 */
export function chooseCoordinateStore(kind: CoordinateKind, pointCount: number, cageVertexCount: number, cageTriangleCount: number, weightStore: WeightStoreChoice = AUTO_WEIGHT_STORE): WeightStore {
  return chooseWeightStore(pointCount, coordinateColumns(kind, cageVertexCount, cageTriangleCount), weightStore);
}

/**
 * The store a worker sends bind chunks in for coordinates of `kind` held in `store`: its own
 * (float16 codes, or fixed16 chunks quantized where they were computed), except Green's
 * float16 store, whose ψ is scaled by the receiving interpolator (green_float_interpolator.ts),
 * so those come as float32.
 */
export function chunkStore(kind: CoordinateKind, store: WeightStore): WeightStore {
  return kind === 'green' && store === 'float16' ? 'float32' : store;
}
