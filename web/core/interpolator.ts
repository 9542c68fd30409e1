// Per-frame deformation on the main thread: the weights live in one wasm heap block and each
// frame is one call into the SIMD kernels of wasm/src/mvc/interpolate.h, in displacement form
//
//     mesh = rest + W · (cage − restCage)
//
// so the rest pose is the input positions bit for bit (as float32) in every weight store, and
// weight rounding errors grow with how far the cage moved, not with where it is
// (weight_store.ts states the float16 and fixed16 bounds). The float kernels' pass is generic —
// out = base + M · V over the columns of a coefficient block — so a second block (another
// coordinate type's per-face terms) can be added after the weight pass with base = out; the
// fixed16 store (fixed16_rows.ts) has its own pass over a list of rows, the same contract.
//
// Memory: weightBytes(N, C, store) for the weights (N points, C cage vertices; 1M × 200 in
// float16 or fixed16 ≈ 400 MB), 36·N bytes for the rest, base and out positions and 28·C bytes
// of per-frame scratch (fixed16: 52·ceil(C/2), fixed16_rows.ts). All of it is allocated by the
// constructor; frames allocate nothing.
//
// Returned positions are VIEWS of the heap out block: they are overwritten by the next call
// and detached when the wasm memory grows (any allocation in the core may grow it). Copy
// them (.slice()) to keep them, and re-read them after any call.
import type { CoreModule } from './wasm_module';
import { blockAllocator, heapViews, withHeap, zeroNewBlock } from './wasm_heap';
import { WEIGHT_STORES, chooseWeightStore, weightBytes, type FloatWeightStore, type WeightStore, type WeightStoreChoice } from './weight_store';
import { cageDisplacements, type StoreCopy } from './store_copy';
import { Fixed16Rows } from './fixed16_rows';
import type { DragFrame } from './drag_frame';
import { FramePositions } from './frame_positions';
import { PendingPoints } from './pending_points';

export interface InterpolatorOptions {
  /** The weight store; AUTO_WEIGHT_STORE (the default) picks fixed16 for large matrices (weight_store.ts). */
  store?: WeightStoreChoice;
  /**
   * Every point's columns will be given by setCoordinateColumns before the first frame (a chunked
   * bind, each point once): the weights are then not zeroed first (for 1M × 200 that is 381 MB
   * written on the caller's thread for nothing), and a frame asked for before all the points
   * were given throws instead of reading what the heap held.
   */
  filledByBlocks?: boolean;
  /**
   * fixed16 only: the store's row order (row_pairing.ts pairedRowOrder: edge-adjacent cage
   * vertices side by side, so a drag of connected vertices reads fewer row pairs). Chunks from
   * workers must be quantized in it (ChunkedBindOptions.rowOrder). Ignored by the float stores.
   */
  rowOrder?: Int32Array;
}

export class Interpolator {
  readonly pointCount: number;
  readonly cageVertexCount: number;
  readonly store: WeightStore;
  /** The float kernels' store code (−1 for fixed16). */
  private readonly storeCode: number;
  /** The float stores' weights block (0 for fixed16). */
  private readonly weights: number;
  private readonly fixed16: Fixed16Rows | null;
  /** The rest, base and out positions (frame_positions.ts). */
  private readonly positions: FramePositions;
  private readonly vectors: number;
  private readonly indices: number;
  private readonly restCage: Float64Array;
  /** The cage the out block holds and the one a drag began from. */
  private readonly frame: DragFrame;
  private disposed = false;
  /** Points still to be given by setCoordinateColumns (filledByBlocks): frames wait until none is left. */
  private readonly pending: PendingPoints;
  /** Views of the heap blocks, rebuilt only when memory growth replaces the buffer. */
  private readonly heapViews: () => { vectors: Float64Array; indices: Int32Array; weights: Float32Array | Uint16Array };
  /** Value of every 16-bit weight code, built on first use by sumColumns (256 KB). */
  private decodeTable?: Float32Array;

  /**
   * @param rest      N×3 rest positions of the deformed points (kept as float32)
   * @param restCage  C×3 cage positions the weights were computed for
   * @throws CoreError (out of memory) when the heap cannot hold the blocks
   */
  constructor(
    private readonly core: CoreModule,
    rest: Float64Array | Float32Array,
    restCage: Float64Array,
    options: InterpolatorOptions = {},
  ) {
    if (rest.length % 3 !== 0 || restCage.length % 3 !== 0) {
      throw new RangeError('rest positions and rest cage must hold whole xyz triples');
    }
    const n = (this.pointCount = rest.length / 3);
    const c = (this.cageVertexCount = restCage.length / 3);
    const store = (this.store = chooseWeightStore(n, c, options.store));
    const alloc = blockAllocator(core, 'the deformation weights');
    // Zero weights until the blocks arrive: unbound points stay at rest (unless every point's
    // block is to come before any frame).
    const zero = !options.filledByBlocks;
    if (store === 'fixed16') {
      this.storeCode = -1;
      this.weights = 0;
      this.fixed16 = new Fixed16Rows(core, n, c, alloc, zero, options.rowOrder ?? null);
    } else {
      this.storeCode = WEIGHT_STORES[store];
      const bytes = weightBytes(n, c, store);
      const heapBefore = core.HEAPU8.byteLength;
      this.weights = alloc(bytes);
      this.fixed16 = null;
      if (zero) zeroNewBlock(core, this.weights, bytes, heapBefore);
    }
    this.positions = new FramePositions(core, rest, c, alloc);
    this.frame = this.positions.frame;
    // The float kernels' per-frame vectors and indices (fixed16 keeps its own, by row pair).
    this.vectors = alloc(this.fixed16 ? 0 : 24 * c);
    this.indices = alloc(this.fixed16 ? 0 : 4 * c);
    this.pending = new PendingPoints(n, options.filledByBlocks ?? false);
    this.restCage = restCage.slice();
    this.heapViews = heapViews(core, (buffer) => ({
      vectors: new Float64Array(buffer, this.vectors, this.fixed16 ? 0 : 3 * c),
      indices: new Int32Array(buffer, this.indices, this.fixed16 ? 0 : c),
      // The float stores' block (fixed16 reads through Fixed16Rows).
      weights: store === 'float16' ? new Uint16Array(buffer, this.weights, n * c) : new Float32Array(buffer, this.weights, store === 'float32' ? n * c : 0),
    }));
  }

  /** What a copy of the deformation elsewhere (the GPU, web/app/gpu_frames.ts) needs (store_copy.ts). */
  storeForCopy(): StoreCopy {
    this.checkReady();
    const n = this.pointCount, c = this.cageVertexCount, buffer = this.core.HEAPU8.buffer;
    return {
      rest: new Float32Array(buffer, this.positions.rest, 3 * n),
      rowCount: c,
      rows: this.fixed16 ? { kind: 'fixed16', ...this.fixed16.storeViews() } : { kind: this.store as FloatWeightStore, blocks: [{ values: this.heapViews().weights, rows: c, factor: 1 }] },
      rowVectors: (cage, into) => cageDisplacements(cage, this.restCage, into),
    };
  }

  /** Bytes held in the wasm heap: the weights in their store plus the position and per-frame blocks (28·C; fixed16: 52·ceil(C/2)). */
  get heapBytes(): number {
    const weights = this.fixed16 ? this.fixed16.heapBytes : weightBytes(this.pointCount, this.cageVertexCount, this.store) + 28 * this.cageVertexCount;
    return weights + FramePositions.heapBytes(this.pointCount);
  }

  /**
   * Copies the weights of points [firstPoint, firstPoint + blockPointCount) into place, as
   * computed (e.g. by a worker) for that range: block[c * blockPointCount + p]. A float32
   * block is converted to the store (in wasm); a Uint16Array block holds binary16 weights and
   * needs the float16 store; an Int16Array block is a chunk of the fixed16 store as a worker
   * quantized it (weight_store.ts fixed16ChunkLayout) and needs that store. In fixed16 the range
   * must be whole FIXED16_BLOCK_POINTS blocks (or end at N).
   */
  setCoordinateColumns(firstPoint: number, block: Float32Array | Uint16Array | Int16Array, blockPointCount: number): void {
    this.checkAlive();
    const n = this.pointCount;
    const c = this.cageVertexCount;
    if (!Number.isInteger(firstPoint) || firstPoint < 0 || blockPointCount < 0 || firstPoint + blockPointCount > n) {
      throw new RangeError(`points ${firstPoint}..${firstPoint + blockPointCount} are outside 0..${n}`);
    }
    // Every refusal comes before anything changes (the pending count, the frame).
    if (block instanceof Int16Array && !this.fixed16) throw new RangeError('a fixed16 chunk needs the fixed16 weight store');
    if (block instanceof Uint16Array && this.store !== 'float16') throw new RangeError('a float16 block needs the float16 weight store');
    if (!(block instanceof Int16Array) && block.length !== blockPointCount * c) {
      throw new RangeError(`a block for ${blockPointCount} points and ${c} cage vertices needs ${blockPointCount * c} weights, got ${block.length}`);
    }
    if (this.fixed16) this.fixed16.set(firstPoint, block as Float32Array | Int16Array, blockPointCount); // checks the block alignment first
    this.frame.invalidate();
    this.pending.given(blockPointCount);
    if (this.fixed16) return;
    if (block instanceof Uint16Array) {
      const heap = new Uint16Array(this.core.HEAPU8.buffer, this.weights, n * c);
      for (let v = 0; v < c; v++) heap.set(block.subarray(v * blockPointCount, (v + 1) * blockPointCount), v * n + firstPoint);
      return;
    }
    if (this.store === 'float32') {
      const heap = new Float32Array(this.core.HEAPU8.buffer, this.weights, n * c);
      for (let v = 0; v < c; v++) heap.set(block.subarray(v * blockPointCount, (v + 1) * blockPointCount), v * n + firstPoint);
      return;
    }
    // float32 → float16 one column at a time through a scratch block (bind time, not per frame).
    withHeap(this.core, (heap) => {
      const scratch = heap.alloc(4 * blockPointCount, 'to convert weights');
      for (let v = 0; v < c; v++) {
        new Float32Array(this.core.HEAPU8.buffer, scratch, blockPointCount).set(block.subarray(v * blockPointCount, (v + 1) * blockPointCount));
        this.core._cd_floats_to_weights16(scratch, blockPointCount, this.weights + 2 * (v * n + firstPoint));
      }
    });
  }

  /**
   * Deformed positions for `cage` (C×3): out = rest + W · (cage − restCage), reading the
   * weight columns of every cage vertex that is not at its rest position.
   * @returns N×3 float32 view of the heap (see the note at the top of this file)
   */
  full(cage: Float64Array): Float32Array {
    this.checkReady();
    this.checkCage(cage);
    if (this.fixed16) {
      const fixed16 = this.fixed16, vectors = fixed16.fullFrameVectors();
      for (let v = 0; v < this.cageVertexCount; v++) {
        const at = fixed16.fullIndex(v);
        for (let k = 0; k < 3; k++) vectors[at + k] = cage[3 * v + k] - this.restCage[3 * v + k];
      }
      fixed16.addAll(this.positions.rest, this.positions.out);
    } else {
      const vectors = this.heapViews().vectors;
      for (let i = 0; i < vectors.length; i++) vectors[i] = cage[i] - this.restCage[i];
      this.core._cd_interpolate_full(this.weights, this.storeCode, this.pointCount, this.cageVertexCount, this.vectors, this.positions.rest, this.positions.out);
    }
    return this.positions.shown(cage);
  }

  /**
   * Starts a drag: the current positions become the base for moved(), and `cage` the cage
   * they belong to. Recomputes them with full(cage) first unless the last result already
   * corresponds to exactly this cage.
   */
  beginMoved(cage: Float64Array): void {
    this.checkReady();
    this.checkCage(cage);
    this.positions.begin(cage, this);
  }

  /**
   * Positions after moving only the cage vertices `indices` to their places in `cage`:
   * out = base + Σ_k W[:, k] · (cage_k − snapshot_k). Cost follows indices.length; other
   * vertices of `cage` are taken to be where they were at beginMoved. Repeated indices count
   * once. Calls beginMoved(cage) first if no drag was begun.
   * @returns N×3 float32 view of the heap (see the note at the top of this file)
   */
  moved(indices: Int32Array, cage: Float64Array): Float32Array {
    this.checkReady();
    this.checkCage(cage);
    if (!this.frame.dragging) this.beginMoved(cage);
    const { indices: heapIndices, vectors: floatDelta } = this.heapViews();
    const fixed16 = this.fixed16, heapDelta = fixed16 ? fixed16.vectorView() : floatDelta;
    const frame = this.frame, count = frame.collect(indices, cage), snapshot = frame.snapshot;
    for (let j = 0; j < count; j++) {
      const v = frame.moved[j];
      // fixed16: the slot of v's row in its pair; float stores: the next index.
      const at = fixed16 ? fixed16.listRow(v) : 3 * j;
      if (!fixed16) heapIndices[j] = v;
      for (let k = 0; k < 3; k++) heapDelta[at + k] = cage[3 * v + k] - snapshot[3 * v + k];
    }
    const { base, out } = this.positions;
    if (fixed16) fixed16.addListed(base, out);
    else this.core._cd_interpolate_moved(this.weights, this.storeCode, this.pointCount, this.indices, count, this.vectors, base, out);
    return this.positions.current;
  }

  /**
   * target[p] = Σ_k W[indices[k]][p]: the summed weight of some cage vertices at every point
   * (the influence view), reading only those columns. Repeated indices count each time.
   * @param target  N float32, overwritten
   */
  sumColumns(indices: ArrayLike<number>, target: Float32Array): void {
    this.checkReady();
    const n = this.pointCount;
    if (target.length !== n) throw new RangeError(`expected ${n} values, got ${target.length}`);
    target.fill(0);
    const weights = this.heapViews().weights;
    const table = weights instanceof Uint16Array ? this.weight16Values() : null;
    for (let k = 0; k < indices.length; k++) {
      const v = indices[k];
      if (!(v >= 0 && v < this.cageVertexCount)) throw new RangeError(`cage vertex index ${v} is outside 0..${this.cageVertexCount - 1}`);
      if (this.fixed16) {
        this.fixed16.addRowTo(v, target);
        continue;
      }
      const column = v * n;
      if (table) for (let p = 0; p < n; p++) target[p] += table[weights[column + p]];
      else for (let p = 0; p < n; p++) target[p] += weights[column + p];
    }
  }

  /** A copy of all weights as stored (decoded to float32), C rows of N: row v is cage vertex v's column. */
  copyCoordinates(): Float32Array {
    const n = this.pointCount;
    const values = new Float32Array(n * this.cageVertexCount);
    for (let v = 0; v < this.cageVertexCount; v++) this.sumColumns([v], values.subarray(v * n, (v + 1) * n));
    return values;
  }

  /** The float value of each of the 65,536 codes of the float16 store, decoded by the wasm kernel. */
  private weight16Values(): Float32Array {
    if (this.decodeTable) return this.decodeTable;
    const table = new Float32Array(65536);
    withHeap(this.core, (heap) => {
      const codes = heap.alloc(2 * 65536, 'for the weight decoding table');
      const values = heap.alloc(4 * 65536, 'for the weight decoding table');
      const heapCodes = new Uint16Array(this.core.HEAPU8.buffer, codes, 65536);
      for (let i = 0; i < 65536; i++) heapCodes[i] = i;
      this.core._cd_weights16_to_floats(codes, 65536, values);
      table.set(new Float32Array(this.core.HEAPU8.buffer, values, 65536));
    });
    return (this.decodeTable = table);
  }

  /** Frees the heap blocks; the object is unusable afterwards. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    const blocks = [...this.positions.blocks, this.vectors, this.indices];
    if (this.fixed16) blocks.push(...this.fixed16.blocks);
    else blocks.push(this.weights);
    for (const p of blocks) this.core._free(p);
  }

  private checkCage(cage: Float64Array): void {
    if (cage.length !== 3 * this.cageVertexCount) {
      throw new RangeError(`expected ${this.cageVertexCount} cage vertices, got ${cage.length / 3}`);
    }
  }

  private checkAlive(): void {
    if (this.disposed) throw new Error('Interpolator used after dispose()');
  }

  /** Before reading the weights: alive, and (filledByBlocks) every point's columns given. */
  private checkReady(): void {
    this.checkAlive();
    this.pending.check('Interpolator', 'weights');
  }
}
