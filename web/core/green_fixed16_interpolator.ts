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
import { DragFrame } from './drag_frame';
import { PendingPoints } from './pending_points';
import { Fixed16Rows } from './fixed16_rows';
import { CageFaces } from './cage_faces';

export class GreenFixed16Interpolator {
  readonly store = 'fixed16' as const;
  readonly pointCount: number;
  readonly cageVertexCount: number;
  readonly cageTriangleCount: number;
  private readonly rowCount: number;
  private readonly store_: Fixed16Rows;
  private readonly restPositions: number;
  private readonly base: number;
  private readonly out: number;
  private readonly restCageBlock: number;
  private readonly triangles: number;
  private readonly cageBlock: number;
  private readonly referenceBlock: number;
  private readonly faces: number;
  private readonly faceVectors: number;
  private readonly orientation: number;
  private readonly restCage: Float64Array;
  /** The cage the out block holds and the one a drag began from. */
  private readonly frame: DragFrame;
  /** The faces a drag changes (those around the moved vertices). */
  private readonly cageFaces: CageFaces;
  private disposed = false;
  /** Points still to be given by setCoordinateColumns (filledByBlocks): frames wait until none is left. */
  private readonly pending: PendingPoints;
  private views?: {
    buffer: ArrayBufferLike;
    out: Float32Array;
    cage: Float64Array;
    faces: Int32Array;
    faceVectors: Float64Array;
  };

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
    this.restPositions = alloc(12 * n);
    this.base = alloc(12 * n);
    this.out = alloc(12 * n);
    this.restCageBlock = alloc(24 * c);
    this.triangles = alloc(12 * t);
    this.cageBlock = alloc(24 * c);
    this.referenceBlock = alloc(24 * c);
    this.faces = alloc(4 * t);
    this.faceVectors = alloc(24 * t);
    this.pending = new PendingPoints(n, filledByBlocks);
    new Float32Array(core.HEAPU8.buffer, this.restPositions, 3 * n).set(rest);
    new Float64Array(core.HEAPU8.buffer, this.restCageBlock, 3 * c).set(restCage);
    new Int32Array(core.HEAPU8.buffer, this.triangles, 3 * t).set(cageTriangles);
    this.orientation = core._cd_green_orientation(this.restCageBlock, this.triangles, t);
    this.restCage = restCage.slice();
    this.frame = new DragFrame(c);
    this.cageFaces = new CageFaces(c, cageTriangles);
  }

  /** Bytes held in the wasm heap: the fixed16 store, the positions (36·N) and the small blocks. */
  get heapBytes(): number {
    const c = this.cageVertexCount, t = this.cageTriangleCount;
    return this.store_.heapBytes + 36 * this.pointCount + 72 * c + 40 * t;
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
    const views = this.heapViews();
    const c = this.cageVertexCount;
    const store = this.store_, vectors = store.fullFrameVectors();
    for (let v = 0; v < c; v++) {
      const at = store.fullIndex(v);
      for (let k = 0; k < 3; k++) vectors[at + k] = cage[3 * v + k] - this.restCage[3 * v + k];
    }
    views.cage.set(cage);
    // ψ rows' vectors s n' − n, each where the store keeps its row.
    this.core._cd_green_face_vectors(this.restCageBlock, this.cageBlock, this.restCageBlock, this.triangles, this.orientation, 0, this.cageTriangleCount, this.faceVectors);
    for (let f = 0; f < this.cageTriangleCount; f++) {
      const at = store.fullIndex(c + f);
      for (let k = 0; k < 3; k++) vectors[at + k] = views.faceVectors[3 * f + k];
    }
    // All rows: those whose vectors are 0 (nothing of them moved) are skipped in wasm.
    this.store_.addAll(this.restPositions, this.out);
    this.frame.shown(cage);
    return views.out;
  }

  /** Starts a drag from `cage`: the positions for it become the base of moved(). */
  beginMoved(cage: Float64Array): void {
    this.checkReady();
    this.checkCage(cage);
    if (!this.frame.shows(cage)) this.full(cage);
    this.core.HEAPU8.copyWithin(this.base, this.out, this.out + 12 * this.pointCount);
    new Float64Array(this.core.HEAPU8.buffer, this.referenceBlock, 3 * this.cageVertexCount).set(cage);
    this.frame.began(cage);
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
    const views = this.heapViews();
    // The cage of this frame: the snapshot with the moved vertices where `cage` has them.
    const frame = this.frame, movedCount = frame.collect(indices, cage), snapshot = frame.snapshot;
    const faceCount = this.cageFaces.around(frame.moved, movedCount, views.faces);
    views.cage.set(frame.outCage);
    // The faces' change of s n' since beginMoved.
    this.core._cd_green_face_vectors(this.restCageBlock, this.cageBlock, this.referenceBlock, this.triangles, this.orientation, this.faces, faceCount, this.faceVectors);
    // The rows of this frame: the moved vertices' φ rows, then the changed faces' ψ rows.
    const vectors = this.store_.vectorView();
    for (let j = 0; j < movedCount; j++) {
      const v = frame.moved[j], at = this.store_.listRow(v);
      for (let k = 0; k < 3; k++) vectors[at + k] = cage[3 * v + k] - snapshot[3 * v + k];
    }
    for (let j = 0; j < faceCount; j++) {
      const f = views.faces[j], at = this.store_.listRow(c + f);
      for (let k = 0; k < 3; k++) vectors[at + k] = views.faceVectors[3 * j + k];
    }
    this.store_.addListed(this.base, this.out);
    return views.out;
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
    for (const p of [...this.store_.blocks, this.restPositions, this.base, this.out, this.restCageBlock, this.triangles, this.cageBlock, this.referenceBlock, this.faces, this.faceVectors]) {
      this.core._free(p);
    }
  }

  private heapViews() {
    const buffer = this.core.HEAPU8.buffer;
    if (this.views?.buffer !== buffer) {
      const n = this.pointCount, c = this.cageVertexCount, t = this.cageTriangleCount;
      this.views = {
        buffer,
        out: new Float32Array(buffer, this.out, 3 * n),
        cage: new Float64Array(buffer, this.cageBlock, 3 * c),
        faces: new Int32Array(buffer, this.faces, t),
        faceVectors: new Float64Array(buffer, this.faceVectors, 3 * t),
      };
    }
    return this.views;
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
