// Per-frame deformation with Green coordinates in the fixed16 store (weight_store.ts,
// wasm/src/mvc/fixed16_weights.h, fixed16_rows.ts): φ rows (one per cage vertex) then ψ rows
// (one per cage face), R = C + T rows in 16-bit fixed point, and one pass per frame over the
// rows that moved:
//   x' = x + Σ_c φ_c (v'_c − v_c) + Σ_t ψ_t (s_t n'_t − n_t)
// (displacement form: the rest pose is the input positions bit for bit, and rounding errors
// scale with the motion). Row r's vector sits at vectors[3r..3r+2] in a full frame. During a
// drag only the moved vertices' rows and the rows of the faces around them are read (their row
// pairs), from the positions at beginMoved: the cost follows the moved count, as with the MVC
// Interpolator.
//
// Binding: chunks arrive quantized by the workers (or as float32 rows, quantized here), in
// whole FIXED16_BLOCK_POINTS blocks (or ending at N): bindChunkPoints (bind.ts)
// makes them so.
//
// Memory: fixed16Bytes(N, R) for the coordinates, 36·N for the rest, base and out positions,
// 72·C + 40·T + 52·ceil(R/2) bytes of small blocks, all allocated by the constructor; frames allocate nothing.
// Returned positions are heap views (see interpolator.ts: overwritten by the next call,
// detached when the wasm memory grows).
import type { CoreModule } from './wasm_module';
import { blockAllocator } from './wasm_heap';
import type { DragFrame } from './drag_frame';
import { FramePositions } from './frame_positions';
import { PendingPoints } from './pending_points';
import { Fixed16Rows } from './fixed16_rows';
import { GreenFaceTerms } from './green_face_terms';
import { cageDisplacements, type StoreCopy } from './store_copy';

export class GreenFixed16Interpolator {
  readonly store = 'fixed16' as const;
  readonly pointCount: number;
  readonly cageVertexCount: number;
  readonly cageTriangleCount: number;
  private readonly rowCount: number;
  private readonly store_: Fixed16Rows;
  /** The rest, base and out positions (frame_positions.ts). */
  private readonly positions: FramePositions;
  /** The per-face vectors of each frame (green_face_terms.ts). */
  private readonly faceTerms: GreenFaceTerms;
  private readonly restCage: Float64Array;
  /** The cage the out block holds and the one a drag began from. */
  private readonly frame: DragFrame;
  private disposed = false;
  /** Points still to be given by setCoordinateColumns (filledByBlocks): frames wait until none is left. */
  private readonly pending: PendingPoints;

  /**
   * @param rest           N×3 rest positions of the deformed points (kept as float32)
   * @param restCage       C×3, the cage the coordinates are computed for
   * @param cageTriangles  T×3, as given to the Green kernel
   * @param filledByBlocks every point's block comes before the first frame: the store is not
   *                       zeroed first, and frames asked for earlier throw (as Interpolator's)
   * @param rowOrder       the store's row order (row_pairing.ts), or null (InterpolatorOptions.rowOrder)
   * @throws CoreError (out of memory) when the heap cannot hold the blocks
   */
  constructor(
    private readonly core: CoreModule,
    rest: Float64Array | Float32Array,
    restCage: Float64Array,
    cageTriangles: Int32Array,
    filledByBlocks = false,
    rowOrder: Int32Array | null = null,
  ) {
    const n = (this.pointCount = rest.length / 3);
    const c = (this.cageVertexCount = restCage.length / 3);
    const t = (this.cageTriangleCount = cageTriangles.length / 3);
    const rows = (this.rowCount = c + t);
    const alloc = blockAllocator(core, 'the Green coordinates');
    // Zero coordinates until the blocks arrive: unbound points stay at rest (unless every
    // point's block is to come before any frame).
    this.store_ = new Fixed16Rows(core, n, rows, alloc, !filledByBlocks, rowOrder);
    this.positions = new FramePositions(core, rest, c, alloc);
    this.frame = this.positions.frame;
    this.faceTerms = new GreenFaceTerms(core, restCage, cageTriangles, alloc);
    this.pending = new PendingPoints(n, filledByBlocks);
    this.restCage = restCage.slice();
  }

  /** Bytes held in the wasm heap: the fixed16 store, the positions (36·N) and the small blocks. */
  get heapBytes(): number {
    const c = this.cageVertexCount, t = this.cageTriangleCount;
    return this.store_.heapBytes + FramePositions.heapBytes(this.pointCount) + GreenFaceTerms.heapBytes(c, t);
  }

  /**
   * Stores the coordinates of points [firstPoint, firstPoint + blockPointCount): a chunk a worker
   * quantized (Int16Array, weight_store.ts fixed16ChunkLayout), or their float32 values as a
   * worker computed them, (C + T) rows, block[row * blockPointCount + p], quantized here.
   * @throws RangeError when the range does not consist of whole FIXED16_BLOCK_POINTS blocks (or end at N)
   */
  setCoordinateColumns(firstPoint: number, block: Float32Array | Int16Array, blockPointCount: number): void {
    this.checkAlive();
    if (block instanceof Float32Array && block.length !== blockPointCount * this.rowCount) {
      throw new RangeError(`a block for ${blockPointCount} points, ${this.cageVertexCount} cage vertices and ${this.cageTriangleCount} faces needs ${blockPointCount * this.rowCount} values, got ${block.length}`);
    }
    this.store_.set(firstPoint, block, blockPointCount);
    this.frame.invalidate();
    this.pending.given(blockPointCount);
  }

  /** Deformed positions for `cage` (C×3), reading the rows of every vertex and face that moved. */
  full(cage: Float64Array): Float32Array {
    this.checkReady();
    this.checkCage(cage);
    const c = this.cageVertexCount;
    const store = this.store_, vectors = store.fullFrameVectors();
    for (let v = 0; v < c; v++) {
      const at = store.fullIndex(v);
      for (let k = 0; k < 3; k++) vectors[at + k] = cage[3 * v + k] - this.restCage[3 * v + k];
    }
    // ψ rows' vectors s n' − n, each where the store keeps its row.
    const faceVectors = this.faceTerms.full(cage);
    for (let f = 0; f < this.cageTriangleCount; f++) {
      const at = store.fullIndex(c + f);
      for (let k = 0; k < 3; k++) vectors[at + k] = faceVectors[3 * f + k];
    }
    // All rows: those whose vectors are 0 (nothing of them moved) are skipped in wasm.
    this.store_.addAll(this.positions.rest, this.positions.out);
    return this.positions.shown(cage);
  }

  /** What a copy elsewhere (the GPU) needs (store_copy.ts): φ rows' vectors v' − v, ψ rows' s n' − n. */
  storeForCopy(): StoreCopy {
    this.checkReady();
    const c = this.cageVertexCount, t = this.cageTriangleCount;
    return {
      rest: new Float32Array(this.core.HEAPU8.buffer, this.positions.rest, 3 * this.pointCount),
      rowCount: this.rowCount,
      rows: { kind: 'fixed16', ...this.store_.storeViews() },
      rowVectors: (cage, into) => {
        cageDisplacements(cage, this.restCage, into);
        const faces = this.faceTerms.full(cage);
        for (let i = 0; i < 3 * t; i++) into[3 * c + i] = faces[i];
      },
    };
  }

  /** Starts a drag from `cage`: the positions for it become the base of moved(). */
  beginMoved(cage: Float64Array): void {
    this.checkReady();
    this.checkCage(cage);
    this.positions.begin(cage, this);
    this.faceTerms.began(cage);
  }

  /**
   * Positions after moving only the cage vertices `indices` to their places in `cage` (the
   * others are taken to be where they were at beginMoved; repeated indices count once).
   * Calls beginMoved(cage) first if no drag was begun. N×3 float32 heap view.
   */
  moved(indices: Int32Array, cage: Float64Array): Float32Array {
    this.checkReady();
    this.checkCage(cage);
    if (!this.frame.dragging) this.beginMoved(cage);
    const c = this.cageVertexCount;
    // The cage of this frame: the snapshot with the moved vertices where `cage` has them.
    const frame = this.frame, movedCount = frame.collect(indices, cage), snapshot = frame.snapshot;
    // The faces around the moved vertices and their change of s n' since beginMoved.
    const faceCount = this.faceTerms.moved(frame, movedCount);
    const { faces, vectors: faceVectors } = this.faceTerms.views();
    // The rows of this frame: the moved vertices' φ rows, then the changed faces' ψ rows.
    const vectors = this.store_.vectorView();
    for (let j = 0; j < movedCount; j++) {
      const v = frame.moved[j], at = this.store_.listRow(v);
      for (let k = 0; k < 3; k++) vectors[at + k] = cage[3 * v + k] - snapshot[3 * v + k];
    }
    for (let j = 0; j < faceCount; j++) {
      const at = this.store_.listRow(c + faces[j]);
      for (let k = 0; k < 3; k++) vectors[at + k] = faceVectors[3 * j + k];
    }
    this.store_.addListed(this.positions.base, this.positions.out);
    return this.positions.current;
  }

  /** target[p] = Σ_k φ_{indices[k]}(p) as stored (the influence view), reading only those rows. */
  sumColumns(indices: ArrayLike<number>, target: Float32Array): void {
    this.checkReady();
    if (target.length !== this.pointCount) throw new RangeError(`expected ${this.pointCount} values, got ${target.length}`);
    target.fill(0);
    for (let k = 0; k < indices.length; k++) {
      const v = indices[k];
      if (!(v >= 0 && v < this.cageVertexCount)) throw new RangeError(`cage vertex index ${v} is outside 0..${this.cageVertexCount - 1}`);
      this.store_.addRowTo(v, target);
    }
  }

  /** A copy of all coordinates as stored, (C + T) rows of N: φ rows then ψ rows (tests, export). */
  copyCoordinates(): Float32Array {
    this.checkReady();
    return this.store_.copyRows();
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    for (const p of [...this.store_.blocks, ...this.positions.blocks, ...this.faceTerms.blocks]) {
      this.core._free(p);
    }
  }

  private checkCage(cage: Float64Array): void {
    if (cage.length !== 3 * this.cageVertexCount) throw new RangeError(`expected ${this.cageVertexCount} cage vertices, got ${cage.length / 3}`);
  }

  private checkAlive(): void {
    if (this.disposed) throw new Error('GreenInterpolator used after dispose()');
  }

  /** Before reading the coordinates: alive, and (filledByBlocks) every point's block given. */
  private checkReady(): void {
    this.checkAlive();
    this.pending.check('GreenInterpolator', 'coordinates');
  }
}
