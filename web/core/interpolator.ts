// Per-frame deformation on the main thread: the MVC weights live in one wasm heap block and
// each frame is one call into the SIMD kernels of wasm/src/mvc/interpolate.h.
//
// Memory: 4·N·C bytes of float32 weights (N points, C cage vertices; 100k × 300 = 120 MB),
// plus 24·N bytes for the base and out positions and 52·C bytes of per-frame scratch. All of
// it is allocated by the constructor; frames allocate nothing.
//
// Returned positions are VIEWS of the heap out block: they are overwritten by the next call
// and detached when the wasm memory grows (any allocation in the core may grow it). Copy
// them (.slice()) to keep them, and re-read them after any call.
import type { CoreModule } from './wasm_module';
import { CoreError } from './status';

export class Interpolator {
  private readonly weights: number;
  private readonly base: number;
  private readonly out: number;
  private readonly cageBlock: number;
  private readonly delta: number;
  private readonly indices: number;
  /** The cage the out block currently corresponds to, and whether it is valid. */
  private readonly outCage: Float64Array;
  private outValid = false;
  /** The cage at beginMoved (the base block's cage). */
  private readonly snapshot: Float64Array;
  private snapshotValid = false;
  private readonly seen: Uint8Array;
  private disposed = false;
  /** Views of the heap blocks, rebuilt only when memory growth replaces the buffer. */
  private views?: { buffer: ArrayBufferLike; out: Float32Array; cage: Float64Array; delta: Float64Array; indices: Int32Array; weights: Float32Array };

  /**
   * @param pointCount       N, the deformed points
   * @param cageVertexCount  C
   * @throws CoreError (out of memory) when the heap cannot hold the blocks
   */
  constructor(
    private readonly core: CoreModule,
    readonly pointCount: number,
    readonly cageVertexCount: number,
  ) {
    if (!Number.isInteger(pointCount) || !Number.isInteger(cageVertexCount) || pointCount < 0 || cageVertexCount < 0) {
      throw new RangeError('point and cage vertex counts must be non-negative integers');
    }
    const n = pointCount;
    const c = cageVertexCount;
    const blocks: number[] = [];
    const alloc = (bytes: number): number => {
      // >>> 0: heap addresses above 2 GB come back from wasm as negative int32.
      const pointer = core._malloc(Math.max(bytes, 16)) >>> 0;
      if (pointer === 0) {
        for (const p of blocks) core._free(p);
        throw new CoreError(6, 'allocating ' + bytes + ' bytes for the deformation weights');
      }
      blocks.push(pointer);
      return pointer;
    };
    this.weights = alloc(4 * n * c);
    this.base = alloc(12 * n);
    this.out = alloc(12 * n);
    this.cageBlock = alloc(24 * c);
    this.delta = alloc(24 * c);
    this.indices = alloc(4 * c);
    new Float32Array(core.HEAPU8.buffer, this.weights, n * c).fill(0);
    this.outCage = new Float64Array(3 * c);
    this.snapshot = new Float64Array(3 * c);
    this.seen = new Uint8Array(c);
  }

  /** Bytes held in the wasm heap: 4·N·C for the weights plus the small blocks. */
  get heapBytes(): number {
    return 4 * this.pointCount * this.cageVertexCount + 24 * this.pointCount + 52 * this.cageVertexCount;
  }

  /**
   * Copies the weights of points [firstPoint, firstPoint + blockPointCount) into place, as
   * computed (e.g. by a worker) for that range: block[c * blockPointCount + p].
   */
  setWeightColumns(firstPoint: number, block: Float32Array, blockPointCount: number): void {
    this.checkAlive();
    const n = this.pointCount;
    const c = this.cageVertexCount;
    if (!Number.isInteger(firstPoint) || firstPoint < 0 || blockPointCount < 0 || firstPoint + blockPointCount > n) {
      throw new RangeError(`points ${firstPoint}..${firstPoint + blockPointCount} are outside 0..${n}`);
    }
    if (block.length !== blockPointCount * c) {
      throw new RangeError(`a block for ${blockPointCount} points and ${c} cage vertices needs ${blockPointCount * c} weights, got ${block.length}`);
    }
    const heap = new Float32Array(this.core.HEAPU8.buffer, this.weights, n * c);
    for (let v = 0; v < c; v++) {
      heap.set(block.subarray(v * blockPointCount, (v + 1) * blockPointCount), v * n + firstPoint);
    }
    this.outValid = false;
    this.snapshotValid = false;
  }

  /**
   * Deformed positions for `cage` (C×3): out = W · cage, reading every weight.
   * @returns N×3 float32 view of the heap (see the note at the top of this file)
   */
  full(cage: Float64Array): Float32Array {
    this.checkAlive();
    this.checkCage(cage);
    this.heapViews().cage.set(cage);
    this.core._cd_interpolate_full(this.weights, this.pointCount, this.cageVertexCount, this.cageBlock, this.out);
    this.outCage.set(cage);
    this.outValid = true;
    return this.outView();
  }

  /**
   * Starts a drag: the current positions become the base for moved(), and `cage` the cage
   * they belong to. Recomputes them with full(cage) first unless the last result already
   * corresponds to exactly this cage.
   */
  beginMoved(cage: Float64Array): void {
    this.checkAlive();
    this.checkCage(cage);
    if (!this.outValid || !sameValues(this.outCage, cage)) this.full(cage);
    this.core.HEAPU8.copyWithin(this.base, this.out, this.out + 12 * this.pointCount);
    this.snapshot.set(cage);
    this.snapshotValid = true;
  }

  /**
   * Positions after moving only the cage vertices `indices` to their places in `cage`:
   * out = base + Σ_k W[:, k] · (cage_k − snapshot_k). Cost follows indices.length; other
   * vertices of `cage` are taken to be where they were at beginMoved. Repeated indices count
   * once. Calls beginMoved(cage) first if no drag was begun.
   * @returns N×3 float32 view of the heap (see the note at the top of this file)
   */
  moved(indices: Int32Array, cage: Float64Array): Float32Array {
    this.checkAlive();
    this.checkCage(cage);
    if (!this.snapshotValid) this.beginMoved(cage);
    const c = this.cageVertexCount;
    const { indices: heapIndices, delta: heapDelta } = this.heapViews();
    this.outCage.set(this.snapshot);
    let count = 0;
    for (let j = 0; j < indices.length; j++) {
      const v = indices[j];
      if (!(v >= 0 && v < c)) throw new RangeError(`cage vertex index ${v} is outside 0..${c - 1}`);
      if (this.seen[v]) continue;
      this.seen[v] = 1;
      heapIndices[count] = v;
      for (let k = 0; k < 3; k++) {
        heapDelta[3 * count + k] = cage[3 * v + k] - this.snapshot[3 * v + k];
        this.outCage[3 * v + k] = cage[3 * v + k];
      }
      count++;
    }
    for (let j = 0; j < count; j++) this.seen[heapIndices[j]] = 0;
    this.core._cd_interpolate_moved(
      this.weights, this.pointCount, c, this.indices, count, this.delta, this.base, this.out,
    );
    this.outValid = true;
    return this.outView();
  }

  /**
   * target[p] = Σ_k W[indices[k]][p]: the summed weight of some cage vertices at every point
   * (the influence view), reading only those columns. Repeated indices count each time.
   * @param target  N float32, overwritten
   */
  sumColumns(indices: ArrayLike<number>, target: Float32Array): void {
    this.checkAlive();
    const n = this.pointCount;
    if (target.length !== n) throw new RangeError(`expected ${n} values, got ${target.length}`);
    target.fill(0);
    const weights = this.heapViews().weights;
    for (let k = 0; k < indices.length; k++) {
      const v = indices[k];
      if (!(v >= 0 && v < this.cageVertexCount)) throw new RangeError(`cage vertex index ${v} is outside 0..${this.cageVertexCount - 1}`);
      const column = v * n;
      for (let p = 0; p < n; p++) target[p] += weights[column + p];
    }
  }

  /** Frees the heap blocks; the object is unusable afterwards. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    for (const p of [this.weights, this.base, this.out, this.cageBlock, this.delta, this.indices]) this.core._free(p);
  }

  private outView(): Float32Array {
    return this.heapViews().out;
  }

  private heapViews() {
    const buffer = this.core.HEAPU8.buffer;
    if (this.views?.buffer !== buffer) {
      const c = this.cageVertexCount;
      this.views = {
        buffer,
        out: new Float32Array(buffer, this.out, 3 * this.pointCount),
        cage: new Float64Array(buffer, this.cageBlock, 3 * c),
        delta: new Float64Array(buffer, this.delta, 3 * c),
        indices: new Int32Array(buffer, this.indices, c),
        weights: new Float32Array(buffer, this.weights, this.pointCount * c),
      };
    }
    return this.views;
  }

  private checkCage(cage: Float64Array): void {
    if (cage.length !== 3 * this.cageVertexCount) {
      throw new RangeError(`expected ${this.cageVertexCount} cage vertices, got ${cage.length / 3}`);
    }
  }

  private checkAlive(): void {
    if (this.disposed) throw new Error('Interpolator used after dispose()');
  }
}

function sameValues(a: Float64Array, b: Float64Array): boolean {
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}
