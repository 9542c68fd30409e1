// Per-frame deformation with Green coordinates on the main thread, in the float32 and float16
// stores (green_interpolator.ts chooses; fixed16 is green_fixed16_interpolator.ts):
//   x' = Σ_c φ_c v'_c + Σ_t ψ_t s_t n'_t,
// evaluated in displacement form x' = x + Σ_c φ_c (v'_c − v_c) + Σ_t ψ_t (s_t n'_t − n_t)
// (equal, since x = Σ φ_c v_c + Σ ψ_t n_t): the rest pose is the input positions, and the φ
// block may use the compact store (interpolator.ts, weight_store.ts).
// The φ pass is the MVC Interpolator itself (same product on the φ rows); the ψ pass adds,
// in place on the Interpolator's output block, Σ_t ψ_t (s_t n'_t − n_t) with one vector per
// face recomputed from the current cage (wasm/src/green/green_interpolate.h). During a drag, the
// Interpolator updates the moved vertices' φ columns and the ψ pass adds the change of s n'
// of the faces touching a moved vertex only, so the cost follows the moved count here too.
//
// ψ uses the φ block's store: float32, or with float16 ψ / psiScale as the 16-bit codes of
// mvc/float16_weights.h (relative error ≤ 2^-11, psiScale a power of two ≥ the cage's
// diagonal, so |ψ / psiScale| < 1 inside). The ψ pass streams T rows per frame, more than
// the C of φ: halving its bytes is most of the speed of the compact store here.
//
// Memory: the Interpolator's bytes (weight_store.ts) plus 4·N·T (or 2·N·T) bytes of ψ (T cage
// faces) and O(C + T) of scratch, all allocated by the constructor; frames allocate nothing. Returned positions
// are the Interpolator's heap views (see interpolator.ts: overwritten by the next call,
// detached when the wasm memory grows).
import type { CoreModule } from './wasm_module';
import { blockAllocator, withHeap } from './wasm_heap';
import { Interpolator } from './interpolator';
import { DragFrame } from './drag_frame';
import { GreenFaceTerms } from './green_face_terms';
import type { FloatWeightStore } from './weight_store';
import type { StoreCopy } from './store_copy';

export class GreenFloatInterpolator {
  private readonly phi: Interpolator;
  private readonly psi: number;
  /** Whether ψ is stored as 16-bit codes of ψ / psiScale (with a float16 φ store). */
  private readonly psi16: boolean;
  private readonly psiScale: number;
  /** The per-face vectors of each frame (green_face_terms.ts). */
  private readonly faceTerms: GreenFaceTerms;
  /** The cage the out block holds and the one a drag began from (the φ Interpolator keeps the same for its pass). */
  private readonly frame: DragFrame;
  private disposed = false;
  private readonly blocks: number[];
  readonly cageVertexCount: number;
  readonly cageTriangleCount: number;

  readonly pointCount: number;

  /**
   * @param rest           N×3 rest positions of the deformed points
   * @param restCage       C×3, the cage the coordinates are computed for
   * @param cageTriangles  T×3, as given to the Green kernel
   * @param store          the φ block's store (ψ follows it)
   * @param filledByBlocks as for Interpolator (InterpolatorOptions)
   * @throws CoreError (out of memory) when the heap cannot hold the blocks
   */
  constructor(
    private readonly core: CoreModule,
    rest: Float64Array | Float32Array,
    restCage: Float64Array,
    cageTriangles: Int32Array,
    store: FloatWeightStore,
    filledByBlocks = false,
  ) {
    const pointCount = (this.pointCount = rest.length / 3);
    const c = (this.cageVertexCount = restCage.length / 3);
    const t = (this.cageTriangleCount = cageTriangles.length / 3);
    this.phi = new Interpolator(core, rest, restCage, { store, filledByBlocks });
    const alloc = blockAllocator(core, 'the Green coordinates', () => this.phi.dispose());
    this.psi16 = this.phi.store === 'float16';
    // A power of two ≥ the cage's bounding-box diagonal (exact to divide and multiply by).
    const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < restCage.length; i++) lo[i % 3] = Math.min(lo[i % 3], restCage[i]), hi[i % 3] = Math.max(hi[i % 3], restCage[i]);
    const diagonal = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
    this.psiScale = 2 ** Math.ceil(Math.log2(diagonal > 0 && Number.isFinite(diagonal) ? diagonal : 1));
    this.psi = alloc((this.psi16 ? 2 : 4) * pointCount * t);
    this.faceTerms = new GreenFaceTerms(core, restCage, cageTriangles, alloc);
    this.blocks = [this.psi, ...this.faceTerms.blocks];
    // Zero until the blocks arrive, unless every point's block comes before any frame (the φ
    // interpolator then refuses frames until it has them all).
    if (!filledByBlocks) new Uint8Array(core.HEAPU8.buffer, this.psi, (this.psi16 ? 2 : 4) * pointCount * t).fill(0);
    this.frame = new DragFrame(c);
  }

  get store(): FloatWeightStore {
    return this.psi16 ? 'float16' : 'float32';
  }

  /** Bytes held in the wasm heap: the φ block, (4 or 2)·N·T for ψ, and the small blocks. */
  get heapBytes(): number {
    return this.phi.heapBytes + (this.psi16 ? 2 : 4) * this.pointCount * this.cageTriangleCount + GreenFaceTerms.heapBytes(this.cageVertexCount, this.cageTriangleCount);
  }

  /**
   * Copies the coordinates of points [firstPoint, firstPoint + blockPointCount) into place, as
   * a worker computed them for that range: (C + T) rows, block[row * blockPointCount + p].
   */
  setCoordinateColumns(firstPoint: number, block: Float32Array, blockPointCount: number): void {
    this.checkAlive();
    const c = this.cageVertexCount, t = this.cageTriangleCount, n = this.pointCount;
    if (block.length !== blockPointCount * (c + t)) {
      throw new RangeError(`a block for ${blockPointCount} points, ${c} cage vertices and ${t} faces needs ${blockPointCount * (c + t)} values, got ${block.length}`);
    }
    this.phi.setCoordinateColumns(firstPoint, block.subarray(0, c * blockPointCount), blockPointCount);
    this.frame.invalidate();
    if (!this.psi16) {
      const heap = new Float32Array(this.core.HEAPU8.buffer, this.psi, n * t);
      for (let f = 0; f < t; f++) {
        heap.set(block.subarray((c + f) * blockPointCount, (c + f + 1) * blockPointCount), f * n + firstPoint);
      }
      return;
    }
    // ψ / psiScale → 16-bit codes one row at a time through a scratch block (bind time, not per frame).
    withHeap(this.core, (heap) => {
      const scratch = heap.alloc(4 * blockPointCount, 'to convert Green coordinates');
      const inverse = 1 / this.psiScale;
      for (let f = 0; f < t; f++) {
        const row = new Float32Array(this.core.HEAPU8.buffer, scratch, blockPointCount);
        const from = (c + f) * blockPointCount;
        for (let p = 0; p < blockPointCount; p++) row[p] = block[from + p] * inverse;
        this.core._cd_floats_to_weights16(scratch, blockPointCount, this.psi + 2 * (f * n + firstPoint));
      }
    });
  }

  /** Deformed positions for `cage` (C×3), reading every coordinate. N×3 float32 heap view. */
  full(cage: Float64Array): Float32Array {
    this.checkAlive();
    const out = this.phi.full(cage);
    // Displacement form: the φ pass gave rest + Σ φ_c (v'_c − v_c), so the ψ pass adds s n' − n.
    const vectors = this.faceTerms.full(cage), faces = this.faceTerms.views().faces;
    // A face none of whose corners moved has s n' − n = 0 exactly (the same arithmetic on the
    // same numbers): its ψ row is skipped, so a pose that moves part of the cage reads only the
    // rows of the faces it changed.
    let count = 0;
    for (let f = 0; f < this.cageTriangleCount; f++) {
      const x = vectors[3 * f], y = vectors[3 * f + 1], z = vectors[3 * f + 2];
      if (x === 0 && y === 0 && z === 0) continue;
      faces[count] = f;
      vectors[3 * count] = x, vectors[3 * count + 1] = y, vectors[3 * count + 2] = z;
      count++;
    }
    this.addFaceColumns(count, out);
    this.frame.shown(cage);
    return out;
  }

  /**
   * Starts a drag from `cage`: the positions for it (recomputed unless the out block already
   * holds exactly them) become the base.
   */
  beginMoved(cage: Float64Array): void {
    this.checkAlive();
    if (!this.frame.shows(cage)) this.full(cage);
    // The φ Interpolator's frame went with this one (each of its frames here is followed by the
    // ψ pass on the same block), so it takes the block as it is for the base.
    this.phi.beginMoved(cage);
    this.faceTerms.began(cage);
    this.frame.began(cage);
  }

  /**
   * Positions after moving only the cage vertices `indices` to their places in `cage` (the
   * others are where they were at beginMoved). N×3 float32 heap view.
   */
  moved(indices: Int32Array, cage: Float64Array): Float32Array {
    this.checkAlive();
    if (!this.frame.dragging) this.beginMoved(cage);
    // The cage of this frame: the snapshot with the moved vertices where `cage` has them.
    const frame = this.frame, movedCount = frame.collect(indices, cage);
    const out = this.phi.moved(indices, cage);
    this.addFaceColumns(this.faceTerms.moved(frame, movedCount), out);
    return out;
  }

  /** What a copy elsewhere (the GPU) needs (store_copy.ts): the φ block, then ψ (times psiScale in float16). */
  storeForCopy(): StoreCopy {
    this.checkAlive();
    const phi = this.phi.storeForCopy(), n = this.pointCount, c = this.cageVertexCount, t = this.cageTriangleCount;
    if (phi.rows.kind === 'fixed16') throw new Error('the Green φ block is in a float store');
    const buffer = this.core.HEAPU8.buffer;
    const psi = this.psi16 ? new Uint16Array(buffer, this.psi, n * t) : new Float32Array(buffer, this.psi, n * t);
    return {
      rest: phi.rest,
      rowCount: c + t,
      rows: { kind: phi.rows.kind, blocks: [...phi.rows.blocks, { values: psi, rows: t, factor: this.psi16 ? this.psiScale : 1 }] },
      rowVectors: (cage, into) => {
        phi.rowVectors(cage, into);
        const faces = this.faceTerms.full(cage);
        for (let i = 0; i < 3 * t; i++) into[3 * c + i] = faces[i];
      },
    };
  }

  /** target[p] = Σ_k φ_{indices[k]}(p) (the influence view), reading only those columns. */
  sumColumns(indices: ArrayLike<number>, target: Float32Array): void {
    this.phi.sumColumns(indices, target);
  }

  /** out += Σ_k ψ_{faces[k]} vectors[k] over the first `count` heap faces and vectors. */
  private addFaceColumns(count: number, out: Float32Array): void {
    const { faces, vectors } = this.faceTerms;
    if (this.psi16) this.core._cd_green_add_face_columns16(this.psi, this.psiScale, this.pointCount, faces, count, vectors, out.byteOffset);
    else this.core._cd_green_add_face_columns(this.psi, this.pointCount, faces, count, vectors, out.byteOffset);
  }

  /** A copy of all coordinates, (C + T) rows of N: φ rows then ψ rows (tests, export). */
  copyCoordinates(): Float32Array {
    this.checkAlive();
    const n = this.pointCount, c = this.cageVertexCount, t = this.cageTriangleCount;
    const out = new Float32Array(n * (c + t));
    const one = new Int32Array(1);
    for (let v = 0; v < c; v++) {
      one[0] = v;
      this.phi.sumColumns(one, out.subarray(v * n, (v + 1) * n));
    }
    if (!this.psi16) {
      out.set(new Float32Array(this.core.HEAPU8.buffer, this.psi, n * t), c * n);
      return out;
    }
    withHeap(this.core, (heap) => {
      const scratch = heap.alloc(4 * n, 'to read Green coordinates');
      for (let f = 0; f < t; f++) {
        this.core._cd_weights16_to_floats(this.psi + 2 * f * n, n, scratch);
        const row = out.subarray((c + f) * n, (c + f + 1) * n);
        row.set(new Float32Array(this.core.HEAPU8.buffer, scratch, n));
        for (let p = 0; p < n; p++) row[p] *= this.psiScale;
      }
    });
    return out;
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.phi.dispose();
    for (const p of this.blocks) this.core._free(p);
  }

  private checkAlive(): void {
    if (this.disposed) throw new Error('GreenInterpolator used after dispose()');
  }
}
