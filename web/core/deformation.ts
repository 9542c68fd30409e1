// What the page's per-frame code needs from a bound mesh, whichever coordinates bound it:
// Interpolator (MVC weights) and GreenInterpolator (Green φ and ψ) both provide it; bind.ts makes one.
import type { WeightStore } from './weight_store';

export interface Deformation {
  readonly pointCount: number;
  readonly cageVertexCount: number;
  /** The store the coordinates are held in (weight_store.ts). */
  readonly store: WeightStore;
  /** Bytes held in the wasm heap. */
  readonly heapBytes: number;
  /**
   * Copies the coordinates of points [firstPoint, firstPoint + blockPointCount) into place, as a
   * worker computed them for that range (rows × points: block[row · blockPointCount + p]), in
   * float32, or in the store's own format (float16 codes, a fixed16 chunk) where it takes it.
   */
  setCoordinateColumns(firstPoint: number, block: Float32Array | Uint16Array | Int16Array, blockPointCount: number): void;
  /** A copy of all coordinates as stored, rows × N (MVC: C weight rows; Green: φ rows then ψ rows): tests, the automation hook. */
  copyCoordinates(): Float32Array;
  /** Deformed positions for the whole cage (N×3 float32 heap view, see interpolator.ts). */
  full(cage: Float64Array): Float32Array;
  /** Starts a drag: the current positions for `cage` become the base of moved(). */
  beginMoved(cage: Float64Array): void;
  /** Positions after moving only `indices` to their places in `cage` (heap view). */
  moved(indices: Int32Array, cage: Float64Array): Float32Array;
  /** target[p] = Σ_k (weight or φ of cage vertex indices[k] at point p): the influence view. */
  sumColumns(indices: ArrayLike<number>, target: Float32Array): void;
  dispose(): void;
}
