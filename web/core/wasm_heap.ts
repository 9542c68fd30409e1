// Copy-in / call / copy-out helpers over the wasm heap. Every allocation made here is freed
// in the same call, so JavaScript owns every result and nothing leaks across calls.
// Heap views are re-read after each call because memory growth replaces the buffer.
import type { CoreModule } from './wasm_module';
import { CoreError, STATUS, statusMessage } from './status';

type Typed = Float64Array | Float32Array | Int32Array | Uint8Array;

export class HeapScope {
  private readonly pointers: number[] = [];
  constructor(private readonly core: CoreModule) {}

  /** Allocates `bytes` (at least 16) and remembers it for release(); `what` (e.g. 'to convert weights') goes in the out-of-memory message. */
  alloc(bytes: number, what = ''): number {
    // malloc's result is a signed i32 on the JS side; `>>> 0` keeps heaps above 2 GiB addressable.
    const pointer = this.core._malloc(Math.max(bytes, 16)) >>> 0;
    if (pointer === 0) throw new CoreError(STATUS.outOfMemory, `allocating ${bytes} bytes${what ? ' ' + what : ''}`);
    this.pointers.push(pointer);
    return pointer;
  }

  /** Copies a typed array into a fresh heap block and returns its address. */
  copyIn(data: Typed): number {
    const pointer = this.alloc(data.byteLength);
    this.core.HEAPU8.set(new Uint8Array(data.buffer, data.byteOffset, data.byteLength), pointer);
    return pointer;
  }

  release(): void {
    for (const pointer of this.pointers) this.core._free(pointer);
    this.pointers.length = 0;
  }
}

/** Runs `body` with a scope whose allocations are freed afterwards, even on error. */
export function withHeap<T>(core: CoreModule, body: (heap: HeapScope) => T): T {
  const heap = new HeapScope(core);
  try {
    return body(heap);
  } finally {
    heap.release();
  }
}

export function readF64(core: CoreModule, pointer: number, count: number): Float64Array {
  return new Float64Array(core.HEAPU8.buffer, pointer >>> 0, count).slice();
}
export function readF32(core: CoreModule, pointer: number, count: number): Float32Array {
  return new Float32Array(core.HEAPU8.buffer, pointer >>> 0, count).slice();
}
/**
 * `count` values of `Type` at `pointer`, copied into the start of `into` when it holds them (a
 * view of it: its pages are already in use, so none is touched for the first time), else into
 * a new array. A bind chunk's block is 10–30 MB: fresh memory costs its page faults on every
 * chunk.
 */
export function readInto<T extends Float32Array | Uint16Array | Int16Array>(
  core: CoreModule,
  Type: { new (buffer: ArrayBufferLike, byteOffset?: number, length?: number): T; BYTES_PER_ELEMENT: number },
  pointer: number,
  count: number,
  into?: ArrayBuffer,
): T {
  const source = new Type(core.HEAPU8.buffer, pointer >>> 0, count);
  if (!into || into.byteLength < count * Type.BYTES_PER_ELEMENT) return source.slice() as T;
  const target = new Type(into, 0, count);
  target.set(source);
  return target;
}
export function readI32(core: CoreModule, pointer: number, count: number): Int32Array {
  return new Int32Array(core.HEAPU8.buffer, pointer >>> 0, count).slice();
}

/** Throws a CoreError with a readable message unless `status` is 0. */
export function check(status: number, context: string): void {
  if (status !== 0) throw new CoreError(status, context);
}
export { statusMessage };

/**
 * Zeroes the `bytes` at `pointer`, a block malloc'd while the heap was `heapBytesBefore` long.
 * Memory past that length came from memory.grow, which WebAssembly gives zeroed, and malloc
 * writes no header inside a block, so only the part that was heap before is written: a large
 * first block (the weights) is then not touched page by page on the caller's thread (for 1M × 200
 * float16 weights that took 0.2–0.4 s of the main thread in one piece).
 */
export function zeroNewBlock(core: CoreModule, pointer: number, bytes: number, heapBytesBefore: number): void {
  const end = pointer + bytes;
  if (pointer < heapBytesBefore) core.HEAPU8.fill(0, pointer, Math.min(end, heapBytesBefore));
}

/**
 * An allocator for the blocks a long-lived object keeps (an interpolator's): each call mallocs
 * `bytes` (at least 16); when one fails, every block it gave is freed, `onFailure` runs and a
 * CoreError (out of memory) names `what` the blocks are for.
 */
export function blockAllocator(core: CoreModule, what: string, onFailure: () => void = () => {}): (bytes: number) => number {
  const blocks: number[] = [];
  return (bytes) => {
    // >>> 0: heap addresses above 2 GB come back from wasm as negative int32.
    const pointer = core._malloc(Math.max(bytes, 16)) >>> 0;
    if (pointer === 0) {
      for (const p of blocks) core._free(p);
      onFailure();
      throw new CoreError(STATUS.outOfMemory, 'allocating ' + bytes + ' bytes for ' + what);
    }
    blocks.push(pointer);
    return pointer;
  };
}

/**
 * Views of heap blocks that a long-lived object reads every frame: made by `make` on first use
 * and made again only when memory growth replaced the heap's buffer, so a frame allocates nothing.
 */
export function heapViews<V>(core: CoreModule, make: (buffer: ArrayBufferLike) => V): () => V {
  let buffer: ArrayBufferLike | undefined;
  let views: V;
  return () => {
    if (core.HEAPU8.buffer !== buffer) {
      buffer = core.HEAPU8.buffer;
      views = make(buffer);
    }
    return views;
  };
}
