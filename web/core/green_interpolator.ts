// Per-frame deformation with Green coordinates on the main thread,
//   x' = Σ_c φ_c v'_c + Σ_t ψ_t s_t n'_t,
// in the store chooseCoordinateStore gives (coordinate_kind.ts; 'auto' from all C + T rows):
// float32 or float16 (green_float_interpolator.ts: the MVC Interpolator on the φ block, then the
// ψ pass) or fixed16 (green_fixed16_interpolator.ts: φ and ψ rows in 16-bit fixed point, one
// pass of integer dot products). This class picks one and forwards to it, so callers hold one
// type whatever the store.
import type { CoreModule } from './wasm_module';
import { chooseCoordinateStore } from './coordinate_kind';
import type { WeightStore, WeightStoreChoice } from './weight_store';
import { GreenFloatInterpolator } from './green_float_interpolator';
import { GreenFixed16Interpolator } from './green_fixed16_interpolator';
import type { StoreCopy } from './store_copy';

export interface GreenInterpolatorOptions {
  /** AUTO_WEIGHT_STORE (the default): float32, or fixed16 for large coordinate blocks (weight_store.ts). */
  store?: WeightStoreChoice;
  /** Every point's block comes before the first frame: nothing is zeroed first, and a frame asked for earlier throws (as InterpolatorOptions.filledByBlocks). */
  filledByBlocks?: boolean;
  /** fixed16 only: the store's row order over φ then ψ rows (InterpolatorOptions.rowOrder; row_pairing.ts). */
  rowOrder?: Int32Array;
}

export class GreenInterpolator {
  private readonly impl: GreenFloatInterpolator | GreenFixed16Interpolator;

  /**
   * @param rest           N×3 rest positions of the deformed points
   * @param restCage       C×3, the cage the coordinates are computed for
   * @param cageTriangles  T×3, as given to the Green kernel
   * @throws CoreError (out of memory) when the heap cannot hold the blocks
   */
  constructor(core: CoreModule, rest: Float64Array | Float32Array, restCage: Float64Array, cageTriangles: Int32Array, options: GreenInterpolatorOptions = {}) {
    const store = chooseCoordinateStore('green', rest.length / 3, restCage.length / 3, cageTriangles.length / 3, options.store);
    this.impl =
      store === 'fixed16'
        ? new GreenFixed16Interpolator(core, rest, restCage, cageTriangles, options.filledByBlocks, options.rowOrder ?? null)
        : new GreenFloatInterpolator(core, rest, restCage, cageTriangles, store, options.filledByBlocks);
  }

  get store(): WeightStore {
    return this.impl.store;
  }
  get pointCount(): number {
    return this.impl.pointCount;
  }
  get cageVertexCount(): number {
    return this.impl.cageVertexCount;
  }
  get cageTriangleCount(): number {
    return this.impl.cageTriangleCount;
  }
  /** Bytes held in the wasm heap (the coordinate store, positions and small blocks). */
  get heapBytes(): number {
    return this.impl.heapBytes;
  }

  /**
   * Copies the coordinates of points [firstPoint, firstPoint + blockPointCount) into place, as
   * a worker computed them for that range: (C + T) rows, block[row * blockPointCount + p], or
   * (fixed16 store only) a chunk a worker quantized. In fixed16 the range must be whole blocks
   * of FIXED16_BLOCK_POINTS (or end at N).
   */
  setCoordinateColumns(firstPoint: number, block: Float32Array | Uint16Array | Int16Array, blockPointCount: number): void {
    if (block instanceof Uint16Array) throw new RangeError('Green coordinates take float32 blocks or fixed16 chunks, not float16 codes');
    if (this.impl instanceof GreenFloatInterpolator) {
      if (!(block instanceof Float32Array)) throw new RangeError(`a fixed16 chunk needs the fixed16 store (this one is ${this.impl.store})`);
      this.impl.setCoordinateColumns(firstPoint, block, blockPointCount);
    } else this.impl.setCoordinateColumns(firstPoint, block, blockPointCount);
  }

  /** Deformed positions for `cage` (C×3). N×3 float32 heap view (see interpolator.ts). */
  full(cage: Float64Array): Float32Array {
    return this.impl.full(cage);
  }

  /** What a copy elsewhere (the GPU, web/app/gpu_frames.ts) needs: φ then ψ rows (store_copy.ts). */
  storeForCopy(): StoreCopy {
    return this.impl.storeForCopy();
  }

  /** Starts a drag from `cage`: positions are recomputed for it and become the base. */
  beginMoved(cage: Float64Array): void {
    this.impl.beginMoved(cage);
  }

  /**
   * Positions after moving only the cage vertices `indices` to their places in `cage` (the
   * others are where they were at beginMoved). N×3 float32 heap view.
   */
  moved(indices: Int32Array, cage: Float64Array): Float32Array {
    return this.impl.moved(indices, cage);
  }

  /** target[p] = Σ_k φ_{indices[k]}(p) (the influence view), reading only those columns. */
  sumColumns(indices: ArrayLike<number>, target: Float32Array): void {
    this.impl.sumColumns(indices, target);
  }

  /** A copy of all coordinates as stored, (C + T) rows of N: φ rows then ψ rows (tests, export). */
  copyCoordinates(): Float32Array {
    return this.impl.copyCoordinates();
  }

  dispose(): void {
    this.impl.dispose();
  }
}
