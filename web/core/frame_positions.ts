// The positions blocks of an interpolator whose frames write N×3 float32 positions in the heap
// (Interpolator, GreenFixed16Interpolator): the rest positions, the base a drag adds to, and
// the out block every frame returns a view of, with the DragFrame that says which cage the out
// block and the base are for. 36·N bytes, allocated once; frames allocate nothing.
import type { CoreModule } from './wasm_module';
import { heapViews } from './wasm_heap';
import { DragFrame } from './drag_frame';

export class FramePositions {
  readonly rest: number;
  readonly base: number;
  readonly out: number;
  readonly frame: DragFrame;
  private readonly outView: () => Float32Array;

  /** @param alloc the owner's block allocator (wasm_heap.ts blockAllocator): its blocks are freed with the owner's */
  constructor(
    private readonly core: CoreModule,
    rest: Float64Array | Float32Array,
    cageVertexCount: number,
    alloc: (bytes: number) => number,
  ) {
    const n = rest.length / 3;
    this.rest = alloc(12 * n);
    this.base = alloc(12 * n);
    this.out = alloc(12 * n);
    new Float32Array(core.HEAPU8.buffer, this.rest, 3 * n).set(rest);
    this.frame = new DragFrame(cageVertexCount);
    this.outView = heapViews(core, (buffer) => new Float32Array(buffer, this.out, 3 * n));
  }

  static heapBytes(pointCount: number): number {
    return 36 * pointCount;
  }

  get blocks(): number[] {
    return [this.rest, this.base, this.out];
  }

  /** The out block (a heap view: overwritten by the next frame, detached when memory grows). */
  get current(): Float32Array {
    return this.outView();
  }

  /** A full frame for `cage` was written to the out block; returns it. */
  shown(cage: Float64Array): Float32Array {
    this.frame.shown(cage);
    return this.outView();
  }

  /**
   * A drag begins from `cage`: unless the out block holds its positions, `owner.full(cage)`
   * computes them; they become the base.
   */
  begin(cage: Float64Array, owner: { full(cage: Float64Array): unknown }): void {
    if (!this.frame.shows(cage)) owner.full(cage);
    this.core.HEAPU8.copyWithin(this.base, this.out, this.out + this.outView().byteLength);
    this.frame.began(cage);
  }
}
