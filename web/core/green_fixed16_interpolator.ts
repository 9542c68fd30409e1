// Per-frame deformation with Green coordinates in the fixed16 store (weight_store.ts,
// wasm/src/green/fixed16_coordinates.h): φ rows (one per cage vertex) then ψ rows (one per cage
// face), R = C + T rows in 16-bit fixed point, and one pass per frame over the rows that moved:
//   x' = x + Σ_c φ_c (v'_c − v_c) + Σ_t ψ_t (s_t n'_t − n_t)
// (displacement form: the rest pose is the input positions bit for bit, and rounding errors
// scale with the motion). Row r's vector sits at vectors[3r..3r+2], so pair q's six numbers are
// contiguous and a full frame passes the vector block as it is. During a drag only the moved
// vertices' rows and the rows of the faces around them are read (their pairs), from the
// positions at beginMoved: the cost follows the moved count, as with the MVC Interpolator.
//
// Binding: blocks arrive as float32 (C + T rows of their points) and are quantized into place
// in wasm, FIXED16_BLOCK_POINTS points at a time, so a block must start at a multiple of it and
// hold a multiple of it (or end at N): bindChunkPoints (web/app/scene_builder.ts) makes them so.
//
// Memory: fixed16Bytes(N, R) for the coordinates, 36·N for the rest, base and out positions,
// 72·C + 40·T + 52·ceil(R/2) bytes of small blocks, all allocated by the constructor; frames allocate nothing.
// Returned positions are heap views (see interpolator.ts: overwritten by the next call,
// detached when the wasm memory grows).
import type { CoreModule } from './wasm_module';
import { CoreError } from './status';
import { blockAllocator, zeroNewBlock } from './wasm_heap';
import { FIXED16_BLOCK_POINTS, fixed16Bytes } from './weight_store';
import { sameValues } from './same_values';
import { PendingPoints } from './pending_points';

/** Rows quantized per wasm call while binding (a scratch of ROWS_PER_CALL · block points floats). */
const ROWS_PER_CALL = 16;

export class GreenFixed16Interpolator {
  readonly store = 'fixed16' as const;
  readonly pointCount: number;
  readonly cageVertexCount: number;
  readonly cageTriangleCount: number;
  private readonly rowCount: number;
  private readonly pairCount: number;
  private readonly codes: number;
  private readonly scales: number;
  private readonly restPositions: number;
  private readonly base: number;
  private readonly out: number;
  private readonly restCageBlock: number;
  private readonly triangles: number;
  private readonly cageBlock: number;
  private readonly referenceBlock: number;
  private readonly faces: number;
  private readonly faceVectors: number;
  private readonly pairs: number;
  private readonly vectors: number;
  private readonly orientation: number;
  private readonly restCage: Float64Array;
  /** The cage the out block corresponds to, and whether it is valid. */
  private readonly outCage: Float64Array;
  private outValid = false;
  /** The cage at beginMoved (the base block's cage). */
  private readonly snapshot: Float64Array;
  private snapshotValid = false;
  /** Faces around each cage vertex (CSR), for the faces a drag changes. */
  private readonly faceStart: Int32Array;
  private readonly faceList: Int32Array;
  private readonly vertexSeen: Uint8Array;
  private readonly faceSeen: Uint8Array;
  private readonly movedVertices: Int32Array;
  /** Slot of each pair in this frame's pair list, −1 when not in it, and the list's length. */
  private readonly pairSlot: Int32Array;
  private framePairs = 0;
  private disposed = false;
  /** Points still to be given by setCoordinateColumns (filledByBlocks): frames wait until none is left. */
  private readonly pending: PendingPoints;
  private views?: {
    buffer: ArrayBufferLike;
    out: Float32Array;
    cage: Float64Array;
    faces: Int32Array;
    faceVectors: Float64Array;
    pairs: Int32Array;
    vectors: Float64Array;
    codes: Int16Array;
    scales: Float32Array;
  };

  /**
   * @param rest           N×3 rest positions of the deformed points (kept as float32)
   * @param restCage       C×3, the cage the coordinates are computed for
   * @param cageTriangles  T×3, as given to the Green kernel
   * @param filledByBlocks every point's block comes before the first frame: the store is not
   *                       zeroed first, and frames asked for earlier throw (as Interpolator's)
   * @throws CoreError (out of memory) when the heap cannot hold the blocks
   */
  constructor(
    private readonly core: CoreModule,
    rest: Float64Array | Float32Array,
    restCage: Float64Array,
    cageTriangles: Int32Array,
    filledByBlocks = false,
  ) {
    const n = (this.pointCount = rest.length / 3);
    const c = (this.cageVertexCount = restCage.length / 3);
    const t = (this.cageTriangleCount = cageTriangles.length / 3);
    const rows = (this.rowCount = c + t);
    const pairs = (this.pairCount = Math.ceil(rows / 2));
    const alloc = blockAllocator(core, 'the Green coordinates');
    const codeBytes = 2 * core._cd_fixed16_code_count(n, rows), scaleBytes = 4 * core._cd_fixed16_scale_count(n, rows);
    if (codeBytes + scaleBytes !== fixed16Bytes(n, rows) || core._cd_fixed16_block_points() !== FIXED16_BLOCK_POINTS) {
      throw new Error('weight_store.ts disagrees with the wasm core about the fixed16 store');
    }
    const heapBefore = core.HEAPU8.byteLength;
    this.codes = alloc(codeBytes);
    this.scales = alloc(scaleBytes);
    this.restPositions = alloc(12 * n);
    this.base = alloc(12 * n);
    this.out = alloc(12 * n);
    this.restCageBlock = alloc(24 * c);
    this.triangles = alloc(12 * t);
    this.cageBlock = alloc(24 * c);
    this.referenceBlock = alloc(24 * c);
    this.faces = alloc(4 * t);
    this.faceVectors = alloc(24 * t);
    this.pairs = alloc(4 * pairs);
    this.vectors = alloc(48 * pairs);
    // Zero coordinates until the blocks arrive (codes and scales 0): unbound points stay at rest
    // (unless every point's block is to come before any frame).
    this.pending = new PendingPoints(n, filledByBlocks);
    if (!filledByBlocks) {
      zeroNewBlock(core, this.codes, codeBytes, heapBefore);
      zeroNewBlock(core, this.scales, scaleBytes, heapBefore);
    }
    new Float32Array(core.HEAPU8.buffer, this.restPositions, 3 * n).set(rest);
    new Float64Array(core.HEAPU8.buffer, this.restCageBlock, 3 * c).set(restCage);
    new Int32Array(core.HEAPU8.buffer, this.triangles, 3 * t).set(cageTriangles);
    new Float64Array(core.HEAPU8.buffer, this.vectors, 6 * pairs).fill(0); // an odd R's padding stays 0
    this.orientation = core._cd_green_orientation(this.restCageBlock, this.triangles, t);
    this.restCage = restCage.slice();
    this.outCage = new Float64Array(3 * c);
    this.snapshot = new Float64Array(3 * c);

    this.faceStart = new Int32Array(c + 1);
    for (const v of cageTriangles) this.faceStart[v + 1]++;
    for (let v = 0; v < c; v++) this.faceStart[v + 1] += this.faceStart[v];
    this.faceList = new Int32Array(3 * t);
    const fill = this.faceStart.slice(0, c);
    for (let f = 0; f < t; f++) for (let k = 0; k < 3; k++) this.faceList[fill[cageTriangles[3 * f + k]]++] = f;
    this.vertexSeen = new Uint8Array(c);
    this.faceSeen = new Uint8Array(t);
    this.movedVertices = new Int32Array(c);
    this.pairSlot = new Int32Array(pairs).fill(-1);
  }

  /** Bytes held in the wasm heap: the fixed16 store, the positions (36·N) and the small blocks. */
  get heapBytes(): number {
    const c = this.cageVertexCount, t = this.cageTriangleCount;
    return fixed16Bytes(this.pointCount, this.rowCount) + 36 * this.pointCount + 72 * c + 40 * t + 52 * this.pairCount;
  }

  /**
   * Quantizes the coordinates of points [firstPoint, firstPoint + blockPointCount) into place,
   * as a worker computed them for that range: (C + T) rows, block[row * blockPointCount + p].
   * @throws RangeError when the range does not consist of whole FIXED16_BLOCK_POINTS blocks
   */
  setCoordinateColumns(firstPoint: number, block: Float32Array, blockPointCount: number): void {
    this.checkAlive();
    const n = this.pointCount, rows = this.rowCount;
    if (block.length !== blockPointCount * rows) {
      throw new RangeError(`a block for ${blockPointCount} points, ${this.cageVertexCount} cage vertices and ${this.cageTriangleCount} faces needs ${blockPointCount * rows} values, got ${block.length}`);
    }
    const end = firstPoint + blockPointCount;
    if (!Number.isInteger(firstPoint) || firstPoint < 0 || end > n || firstPoint % FIXED16_BLOCK_POINTS !== 0 || (blockPointCount % FIXED16_BLOCK_POINTS !== 0 && end !== n)) {
      throw new RangeError(`fixed16 coordinates come in whole blocks of ${FIXED16_BLOCK_POINTS} points; got points ${firstPoint}..${end} of ${n}`);
    }
    this.outValid = false;
    this.snapshotValid = false;
    this.pending.given(blockPointCount);
    const scratchFloats = Math.min(ROWS_PER_CALL, rows) * blockPointCount;
    const scratch = this.core._malloc(Math.max(4 * scratchFloats, 16)) >>> 0;
    if (scratch === 0) throw new CoreError(6, 'allocating ' + 4 * scratchFloats + ' bytes to convert Green coordinates');
    try {
      for (let first = 0; first < rows; first += ROWS_PER_CALL) {
        const count = Math.min(ROWS_PER_CALL, rows - first);
        new Float32Array(this.core.HEAPU8.buffer, scratch, count * blockPointCount).set(block.subarray(first * blockPointCount, (first + count) * blockPointCount));
        if (!this.core._cd_fixed16_quantize(scratch, blockPointCount, first, count, firstPoint, blockPointCount, n, rows, this.codes, this.scales)) {
          throw new RangeError(`the wasm core refused fixed16 rows ${first}..${first + count} of points ${firstPoint}..${end}`);
        }
      }
    } finally {
      this.core._free(scratch);
    }
  }

  /** Deformed positions for `cage` (C×3), reading the rows of every vertex and face that moved. */
  full(cage: Float64Array): Float32Array {
    this.checkReady();
    this.checkCage(cage);
    const views = this.heapViews();
    const c = this.cageVertexCount;
    for (let i = 0; i < 3 * c; i++) views.vectors[i] = cage[i] - this.restCage[i];
    views.vectors.fill(0, 3 * this.rowCount); // an odd R's padding (moved() uses the block too)
    views.cage.set(cage);
    // ψ rows' vectors s n' − n straight after the φ rows' (row C + t at 3(C + t)).
    this.core._cd_green_face_vectors(this.restCageBlock, this.cageBlock, this.restCageBlock, this.triangles, this.orientation, 0, this.cageTriangleCount, this.vectors + 24 * c);
    // All pairs: those whose vectors are all 0 (nothing of them moved) are skipped in wasm.
    this.core._cd_fixed16_add_pairs(this.codes, this.scales, this.pointCount, this.rowCount, 0, this.pairCount, this.vectors, this.restPositions, this.out);
    this.outCage.set(cage);
    this.outValid = true;
    return views.out;
  }

  /** Starts a drag from `cage`: the positions for it become the base of moved(). */
  beginMoved(cage: Float64Array): void {
    this.checkReady();
    this.checkCage(cage);
    if (!this.outValid || !sameValues(this.outCage, cage)) this.full(cage);
    this.core.HEAPU8.copyWithin(this.base, this.out, this.out + 12 * this.pointCount);
    this.snapshot.set(cage);
    new Float64Array(this.core.HEAPU8.buffer, this.referenceBlock, 3 * this.cageVertexCount).set(cage);
    this.snapshotValid = true;
  }

  /**
   * Positions after moving only the cage vertices `indices` to their places in `cage` (the
   * others are taken to be where they were at beginMoved; repeated indices count once).
   * Calls beginMoved(cage) first if no drag was begun. N×3 float32 heap view.
   */
  moved(indices: Int32Array, cage: Float64Array): Float32Array {
    this.checkReady();
    this.checkCage(cage);
    if (!this.snapshotValid) this.beginMoved(cage);
    const c = this.cageVertexCount;
    const views = this.heapViews();
    // The cage of this frame: the snapshot with the moved vertices where `cage` has them.
    this.outCage.set(this.snapshot);
    let movedCount = 0, faceCount = 0;
    for (let j = 0; j < indices.length; j++) {
      const v = indices[j];
      if (!(v >= 0 && v < c)) throw new RangeError(`cage vertex index ${v} is outside 0..${c - 1}`);
      if (this.vertexSeen[v]) continue;
      this.vertexSeen[v] = 1;
      this.movedVertices[movedCount++] = v;
      for (let k = 0; k < 3; k++) this.outCage[3 * v + k] = cage[3 * v + k];
      for (let k = this.faceStart[v]; k < this.faceStart[v + 1]; k++) {
        const f = this.faceList[k];
        if (this.faceSeen[f]) continue;
        this.faceSeen[f] = 1;
        views.faces[faceCount++] = f;
      }
    }
    views.cage.set(this.outCage);
    // The faces' change of s n' since beginMoved.
    this.core._cd_green_face_vectors(this.restCageBlock, this.cageBlock, this.referenceBlock, this.triangles, this.orientation, this.faces, faceCount, this.faceVectors);
    this.framePairs = 0;
    for (let j = 0; j < movedCount; j++) {
      const v = this.movedVertices[j];
      const at = this.slotOf(v, views.pairs, views.vectors);
      for (let k = 0; k < 3; k++) views.vectors[at + k] = cage[3 * v + k] - this.snapshot[3 * v + k];
      this.vertexSeen[v] = 0;
    }
    for (let j = 0; j < faceCount; j++) {
      const f = views.faces[j];
      const at = this.slotOf(c + f, views.pairs, views.vectors);
      for (let k = 0; k < 3; k++) views.vectors[at + k] = views.faceVectors[3 * j + k];
      this.faceSeen[f] = 0;
    }
    const pairCount = this.framePairs;
    for (let j = 0; j < pairCount; j++) this.pairSlot[views.pairs[j]] = -1;
    this.core._cd_fixed16_add_pairs(this.codes, this.scales, this.pointCount, this.rowCount, this.pairs, pairCount, this.vectors, this.base, this.out);
    this.outValid = true;
    return views.out;
  }

  /**
   * Where row `row`'s vector goes in this frame's pair list: its pair is added (vectors zeroed)
   * the first time one of its rows is asked for. A method, not a closure, so moved() allocates nothing.
   */
  private slotOf(row: number, pairs: Int32Array, vectors: Float64Array): number {
    const q = row >> 1;
    if (this.pairSlot[q] < 0) {
      const slot = this.framePairs++;
      this.pairSlot[q] = slot;
      pairs[slot] = q;
      vectors.fill(0, 6 * slot, 6 * slot + 6);
    }
    return 6 * this.pairSlot[q] + 3 * (row & 1);
  }

  /** target[p] = Σ_k φ_{indices[k]}(p) as stored (the influence view), reading only those rows. */
  sumColumns(indices: ArrayLike<number>, target: Float32Array): void {
    this.checkReady();
    const n = this.pointCount, rows = this.rowCount;
    if (target.length !== n) throw new RangeError(`expected ${n} values, got ${target.length}`);
    target.fill(0);
    const { codes, scales } = this.heapViews();
    for (let k = 0; k < indices.length; k++) {
      const v = indices[k];
      if (!(v >= 0 && v < this.cageVertexCount)) throw new RangeError(`cage vertex index ${v} is outside 0..${this.cageVertexCount - 1}`);
      const row = (v >> 1) * 2 * n + (v & 1);
      for (let first = 0, b = 0; first < n; first += FIXED16_BLOCK_POINTS, b++) {
        const scale = scales[b * rows + v], end = Math.min(n, first + FIXED16_BLOCK_POINTS);
        for (let p = first; p < end; p++) target[p] += codes[row + 2 * p] * scale;
      }
    }
  }

  /** A copy of all coordinates as stored, (C + T) rows of N: φ rows then ψ rows (tests, export). */
  copyCoordinates(): Float32Array {
    this.checkReady();
    const n = this.pointCount, rows = this.rowCount;
    const out = new Float32Array(n * rows);
    const scratch = this.core._malloc(Math.max(4 * n * Math.min(ROWS_PER_CALL, rows), 16)) >>> 0;
    if (scratch === 0) throw new CoreError(6, 'allocating ' + 4 * n * ROWS_PER_CALL + ' bytes to read Green coordinates');
    try {
      for (let first = 0; first < rows; first += ROWS_PER_CALL) {
        const count = Math.min(ROWS_PER_CALL, rows - first);
        this.core._cd_fixed16_dequantize(this.codes, this.scales, n, rows, first, count, scratch);
        out.set(new Float32Array(this.core.HEAPU8.buffer, scratch, count * n), first * n);
      }
    } finally {
      this.core._free(scratch);
    }
    return out;
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    for (const p of [this.codes, this.scales, this.restPositions, this.base, this.out, this.restCageBlock, this.triangles, this.cageBlock, this.referenceBlock, this.faces, this.faceVectors, this.pairs, this.vectors]) {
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
        pairs: new Int32Array(buffer, this.pairs, this.pairCount),
        vectors: new Float64Array(buffer, this.vectors, 6 * this.pairCount),
        codes: new Int16Array(buffer, this.codes, 2 * this.pairCount * n),
        scales: new Float32Array(buffer, this.scales, Math.ceil(n / FIXED16_BLOCK_POINTS) * this.rowCount),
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
