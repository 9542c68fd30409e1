// Which generalized barycentric coordinates bind the mesh to the cage: the one definition of
// the choice, its default, its parsing and the column count and bytes it implies.
//   mvc:   mean value coordinates (Ju et al. 2005), one weight per cage vertex — affine
//          invariant: x' = Σ w_c v'_c
//   green: Green coordinates (Lipman et al. 2008), one φ per cage vertex then one ψ per cage
//          face — conformal-ish, detail keeps its shape: x' = Σ φ_c v'_c + Σ ψ_t s_t n'_t
import { COMPACT_ABOVE_BYTES, bytesPerWeight, chooseWeightStore, fixed16Bytes, type CoordinateStore, type CoordinateStoreChoice, type WeightStore } from './weight_store';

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
 * Bytes of the coordinate matrix held for N points: every row in `store` — for Green, φ and ψ
 * share the store (green_interpolator.ts), so float16 and fixed16 halve both blocks; fixed16
 * adds its per-block scales. MVC has no fixed16 store.
 */
export function coordinateBytes(kind: CoordinateKind, pointCount: number, cageVertexCount: number, cageTriangleCount: number, store: CoordinateStore): number {
  const rows = coordinateColumns(kind, cageVertexCount, cageTriangleCount);
  if (store !== 'fixed16') return bytesPerWeight(store) * pointCount * rows;
  if (kind !== 'green') throw new RangeError('the fixed16 store is for Green coordinates only');
  return fixed16Bytes(pointCount, rows);
}

/**
 * The store for N points: 'auto' decides from all the kind's columns — float32 up to
 * COMPACT_ABOVE_BYTES, then float16 for MVC and fixed16 for Green (the faster compact store,
 * weight_store.ts). A given store is taken as it is (fixed16 only for Green).
 */
export function chooseCoordinateStore(kind: CoordinateKind, pointCount: number, cageVertexCount: number, cageTriangleCount: number, choice: CoordinateStoreChoice = 'auto'): CoordinateStore {
  if (kind === 'mvc') {
    if (choice === 'fixed16') throw new RangeError('the fixed16 store is for Green coordinates only');
    return chooseWeightStore(pointCount, cageVertexCount, choice);
  }
  if (choice !== 'auto') return choice;
  const rows = coordinateColumns(kind, cageVertexCount, cageTriangleCount);
  return bytesPerWeight('float32') * pointCount * rows > COMPACT_ABOVE_BYTES ? 'fixed16' : 'float32';
}

/** The MVC weights' store for a choice made by chooseCoordinateStore('mvc', …). */
export function mvcWeightStore(store: CoordinateStore): WeightStore {
  if (store === 'fixed16') throw new RangeError('the fixed16 store is for Green coordinates only');
  return store;
}
