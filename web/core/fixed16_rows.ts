// The fixed16 store in a wasm heap (wasm/src/mvc/fixed16_weights.h): R rows of N points as
// int16 codes, two rows interleaved per pair (codes[q · 2N + 2p + j] is row 2q + j), with one
// float scale per (block of FIXED16_BLOCK_POINTS points, row). One owner for the MVC
// Interpolator and the Green fixed16 interpolator: filling it (float32 rows quantized here, or
// chunks a worker quantized), the per-frame pass, and reading rows back.
//
// Rows are the owner's (cage vertices, then for Green cage faces); the store may keep them in
// another order (`order`, row_pairing.ts: edge-adjacent rows side by side, so a connected drag
// reads fewer pairs). A frame gives one vector per row it moves: a full frame writes row r's at
// fullIndex(r) and runs all pairs; a partial one lists its rows (listRow), which gathers them by
// pair — the pass reads a pair's codes if either row moved.
//
// Memory: fixed16Bytes(N, R) for the store, 52·ceil(R/2) bytes for the pair list, its vectors
// and the slot table, all from the owner's allocator (the owner frees `blocks`); filling and
// frames allocate nothing (filling from float32 takes a scratch of ROWS_PER_CALL rows of the block).
import type { CoreModule } from './wasm_module';
import { withHeap, zeroNewBlock } from './wasm_heap';
import { FIXED16_BLOCK_POINTS, fixed16Bytes, fixed16ChunkLayout } from './weight_store';

/** Rows quantized per wasm call when filling from float32 (the scratch holds that many rows of a block). */
const ROWS_PER_CALL = 16;

export class Fixed16Rows {
  private readonly codes: number;
  private readonly scales: number;
  private readonly pairs: number;
  private readonly vectors: number;
  readonly pairCount: number;
  private readonly blockCount: number;
  /** Slot of each pair in this frame's list, −1 when not in it, and the list's length. */
  private readonly pairSlot: Int32Array;
  private listed = 0;
  /** Store row → the owner's row, and back (null: the same). */
  private readonly order: Int32Array | null;
  private readonly rowOf: Int32Array | null;
  private views?: { buffer: ArrayBufferLike; codes: Int16Array; scales: Float32Array; pairs: Int32Array; vectors: Float64Array };

  /**
   * @param alloc  the owner's block allocator (wasm_heap.ts blockAllocator): the owner frees
   *               `blocks` with its other blocks
   * @param zero   zero the store (unbound points stay at rest) unless every point's chunk
   *               comes before the first frame (filledByBlocks)
   * @param order  store row → the owner's row (a permutation of 0..R−1), or null; chunks from
   *               workers must have been quantized with the same order
   */
  constructor(
    private readonly core: CoreModule,
    readonly pointCount: number,
    readonly rowCount: number,
    alloc: (bytes: number) => number,
    zero: boolean,
    order: Int32Array | null = null,
  ) {
    if (order) {
      const rowOf = new Int32Array(rowCount).fill(-1);
      if (order.length !== rowCount) throw new RangeError(`a row order for ${rowCount} rows has ${order.length}`);
      for (let r = 0; r < rowCount; r++) {
        const row = order[r];
        if (!(row >= 0 && row < rowCount) || rowOf[row] >= 0) throw new RangeError('a row order must be a permutation of the rows');
        rowOf[row] = r;
      }
      this.order = order.slice();
      this.rowOf = rowOf;
    } else this.order = this.rowOf = null;
    const codeBytes = 2 * core._cd_fixed16_code_count(pointCount, rowCount);
    const scaleBytes = 4 * core._cd_fixed16_scale_count(pointCount, rowCount);
    if (codeBytes + scaleBytes !== fixed16Bytes(pointCount, rowCount) || core._cd_fixed16_block_points() !== FIXED16_BLOCK_POINTS) {
      throw new Error('weight_store.ts disagrees with the wasm core about the fixed16 store');
    }
    this.pairCount = Math.ceil(rowCount / 2);
    this.blockCount = Math.ceil(pointCount / FIXED16_BLOCK_POINTS);
    const heapBefore = core.HEAPU8.byteLength;
    this.codes = alloc(codeBytes);
    this.scales = alloc(scaleBytes);
    this.pairs = alloc(4 * this.pairCount);
    this.vectors = alloc(48 * this.pairCount);
    if (zero) {
      zeroNewBlock(core, this.codes, codeBytes, heapBefore);
      zeroNewBlock(core, this.scales, scaleBytes, heapBefore);
    }
    this.pairSlot = new Int32Array(this.pairCount).fill(-1);
  }

  /** The heap blocks, for the owner to free. */
  get blocks(): number[] {
    return [this.codes, this.scales, this.pairs, this.vectors];
  }

  /** Heap bytes: the store plus the per-frame pair list and vectors. */
  get heapBytes(): number {
    return fixed16Bytes(this.pointCount, this.rowCount) + 52 * this.pairCount;
  }

  /**
   * Stores the rows of points [firstPoint, firstPoint + count): `block` is either their float32
   * values (R rows of `count`, block[r · count + i], quantized here) or a chunk a worker
   * quantized (fixed16ChunkLayout, as an Int16Array over the whole chunk).
   * @throws RangeError unless the range is whole FIXED16_BLOCK_POINTS blocks (or ends at N) and the block fits it
   */
  set(firstPoint: number, block: Float32Array | Int16Array, count: number): void {
    const n = this.pointCount, end = firstPoint + count;
    if (!Number.isInteger(firstPoint) || firstPoint < 0 || count < 0 || end > n || firstPoint % FIXED16_BLOCK_POINTS !== 0 || (count % FIXED16_BLOCK_POINTS !== 0 && end !== n)) {
      throw new RangeError(`fixed16 rows come in whole blocks of ${FIXED16_BLOCK_POINTS} points; got points ${firstPoint}..${end} of ${n}`);
    }
    if (block instanceof Int16Array) this.setQuantized(firstPoint, block, count);
    else this.quantize(firstPoint, block, count);
  }

  private setQuantized(firstPoint: number, chunk: Int16Array, count: number): void {
    const n = this.pointCount, rows = this.rowCount;
    const layout = fixed16ChunkLayout(count, rows);
    if (chunk.byteLength < layout.bytes) throw new RangeError(`a fixed16 chunk of ${count} points and ${rows} rows needs ${layout.bytes} bytes, got ${chunk.byteLength}`);
    const { codes, scales } = this.heapViews();
    for (let q = 0; q < this.pairCount; q++) codes.set(chunk.subarray(2 * q * count, 2 * (q + 1) * count), 2 * (q * n + firstPoint));
    scales.set(new Float32Array(chunk.buffer, chunk.byteOffset + layout.scaleOffset, layout.scaleCount), (firstPoint / FIXED16_BLOCK_POINTS) * rows);
  }

  private quantize(firstPoint: number, block: Float32Array, count: number): void {
    const n = this.pointCount, rows = this.rowCount;
    if (block.length !== count * rows) throw new RangeError(`a block for ${count} points and ${rows} rows needs ${count * rows} values, got ${block.length}`);
    const scratchFloats = Math.min(ROWS_PER_CALL, rows) * count;
    withHeap(this.core, (heap) => {
      const scratch = heap.alloc(4 * scratchFloats, 'to quantize coordinates');
      const scales = this.scales + 4 * (firstPoint / FIXED16_BLOCK_POINTS) * rows;
      for (let first = 0; first < rows; first += ROWS_PER_CALL) {
        const k = Math.min(ROWS_PER_CALL, rows - first);
        const into = new Float32Array(this.core.HEAPU8.buffer, scratch, k * count);
        for (let j = 0; j < k; j++) {
          const row = this.order ? this.order[first + j] : first + j;
          into.set(block.subarray(row * count, (row + 1) * count), j * count);
        }
        this.core._cd_fixed16_quantize(scratch, count, first, k, rows, count, this.codes + 4 * firstPoint, 2 * n, scales, rows, 0);
      }
    });
  }

  /**
   * The store as it lies in the heap, for a copy elsewhere (the GPU's textures): the codes of
   * every pair (codes[q · 2N + 2p + j] is store row 2q + j), the scales (scales[b · R + r]) and
   * store row → the owner's row (null: the same). Heap views: copy them before the next allocation.
   */
  storeViews(): { codes: Int16Array; scales: Float32Array; order: Int32Array | null } {
    const { codes, scales } = this.heapViews();
    return { codes, scales, order: this.order };
  }

  /** Where a full frame puts row `row`'s vector in vectorView(). */
  fullIndex(row: number): number {
    return 3 * (this.rowOf ? this.rowOf[row] : row);
  }

  /** The per-frame vectors: a full frame's row r at fullIndex(r), a partial frame's where listRow says. */
  vectorView(): Float64Array {
    return this.heapViews().vectors;
  }

  /** Starts a full frame: the list is emptied and an odd R's padding row set to 0; returns vectorView(). */
  fullFrameVectors(): Float64Array {
    const vectors = this.heapViews().vectors;
    this.clearList();
    vectors.fill(0, 3 * this.rowCount);
    return vectors;
  }

  /** out = base + Σ over every row of value_r · its vector (fullIndex): rows whose vectors are 0 are not read. */
  addAll(base: number, out: number): void {
    this.core._cd_fixed16_add_pairs(this.codes, this.scales, this.pointCount, this.rowCount, 0, this.pairCount, this.vectors, base, out);
  }

  /**
   * Where row `row`'s vector goes in this partial frame (an index into vectorView()):
   * its pair joins the list, with both vectors 0, the first time one of its rows is asked for.
   * Each row once per frame; addListed ends the frame.
   */
  listRow(row: number): number {
    const { pairs, vectors } = this.heapViews();
    const at = this.rowOf ? this.rowOf[row] : row, q = at >> 1;
    if (this.pairSlot[q] < 0) {
      const slot = this.listed++;
      this.pairSlot[q] = slot;
      pairs[slot] = q;
      vectors.fill(0, 6 * slot, 6 * slot + 6);
    }
    return 6 * this.pairSlot[q] + 3 * (at & 1);
  }

  /** out = base + Σ over the rows listed since the last frame; the list is then empty again. */
  addListed(base: number, out: number): void {
    const count = this.listed;
    this.clearList();
    this.core._cd_fixed16_add_pairs(this.codes, this.scales, this.pointCount, this.rowCount, this.pairs, count, this.vectors, base, out);
  }

  /** Empties the partial frame's pair list (the heap list itself is overwritten by the next one). */
  private clearList(): void {
    const pairs = this.heapViews().pairs;
    for (let k = 0; k < this.listed; k++) this.pairSlot[pairs[k]] = -1;
    this.listed = 0;
  }

  /** target[p] += the stored value of row `row` at every point (the influence view). */
  addRowTo(row: number, target: Float32Array): void {
    const n = this.pointCount, rows = this.rowCount;
    const { codes, scales } = this.heapViews();
    const at = this.rowOf ? this.rowOf[row] : row, start = (at >> 1) * 2 * n + (at & 1);
    for (let b = 0, first = 0; b < this.blockCount; b++, first += FIXED16_BLOCK_POINTS) {
      const scale = scales[b * rows + at], end = Math.min(n, first + FIXED16_BLOCK_POINTS);
      for (let p = first; p < end; p++) target[p] += codes[start + 2 * p] * scale;
    }
  }

  /** A copy of every row as stored, in the owner's order: R rows of N float32 (tests, export). */
  copyRows(): Float32Array {
    const n = this.pointCount, rows = this.rowCount;
    const out = new Float32Array(n * rows);
    withHeap(this.core, (heap) => {
      const scratch = heap.alloc(4 * n * Math.min(ROWS_PER_CALL, rows), 'to read coordinates');
      for (let first = 0; first < rows; first += ROWS_PER_CALL) {
        const k = Math.min(ROWS_PER_CALL, rows - first);
        this.core._cd_fixed16_dequantize(this.codes, this.scales, n, rows, first, k, scratch);
        const stored = new Float32Array(this.core.HEAPU8.buffer, scratch, k * n);
        for (let j = 0; j < k; j++) {
          const row = this.order ? this.order[first + j] : first + j;
          out.set(stored.subarray(j * n, (j + 1) * n), row * n);
        }
      }
    });
    return out;
  }

  private heapViews() {
    const buffer = this.core.HEAPU8.buffer;
    if (this.views?.buffer !== buffer) {
      this.views = {
        buffer,
        codes: new Int16Array(buffer, this.codes, 2 * this.pairCount * this.pointCount),
        scales: new Float32Array(buffer, this.scales, this.blockCount * this.rowCount),
        pairs: new Int32Array(buffer, this.pairs, this.pairCount),
        vectors: new Float64Array(buffer, this.vectors, 6 * this.pairCount),
      };
    }
    return this.views;
  }
}
