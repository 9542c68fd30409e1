// Per-frame vertex normals in wasm (wasm/src/common/vertex_normals.h, SIMD): the positions a
// Deformation returns already lie in the heap, so a frame passes their address, and the
// triangles, the sums and the normals stay in blocks allocated once. Same definition as
// vertex_normals.ts (area-weighted, unit length, zero for unused vertices), in float32.
//
// Memory: 12·T for the triangles, 28·N for the sums and the normals, 12·N more only if a frame's
// positions come from outside the heap (copied in). Frames allocate nothing (no malloc, so the
// heap never grows under a frame and views taken before one stay valid).
//
// On the threaded core (wasm_module.ts) the pass is vertex_normals.h's split scatter, across its
// threads and equal bit for bit: SPLIT_UNITS_PER_THREAD face ranges per thread, planned once
// here (4·N for each vertex's first face, 4·T reserved for the faces the ranges defer).
import type { CoreModule } from './wasm_module';
import { blockAllocator } from './wasm_heap';
import { coreThreadCount } from './wasm_module';

/** Face ranges of the split pass per thread: more than one, so a thread slowed by the machine's other work holds back less. */
const SPLIT_UNITS_PER_THREAD = 4;

export interface NormalsResult {
  /** N×3 unit normals, a heap view: overwritten by the next frame; copy it out. */
  normals: Float32Array;
  /** min x, y, z, max x, y, z of the positions (a heap view as well). */
  bounds: Float32Array;
}

export class HeapNormals {
  readonly vertexCount: number;
  private readonly triangleCount: number;
  private readonly triangles: number;
  private readonly scratch: number;
  /** The split pass's plan (vertex_normals.h planSplitNormals): 0 units on one thread. */
  private readonly units: number = 0;
  private readonly firstFace: number = 0;
  private readonly deferred: number = 0;
  private readonly deferredCount: number = 0;
  private readonly normals: number;
  private readonly bounds: number;
  private copied = 0;
  private readonly alloc: (bytes: number) => number;
  private readonly blocks: number[] = [];
  private views?: { buffer: ArrayBufferLike; result: NormalsResult };
  private disposed = false;

  /** @throws CoreError (out of memory) when the heap cannot hold the blocks */
  constructor(
    private readonly core: CoreModule,
    vertexCount: number,
    triangles: Uint32Array | Int32Array,
  ) {
    this.vertexCount = vertexCount;
    this.triangleCount = triangles.length / 3;
    for (let i = 0; i < triangles.length; i++) {
      if (!(triangles[i] < vertexCount)) throw new RangeError(`triangle corner ${i} names vertex ${triangles[i]} of ${vertexCount}`);
    }
    const allocate = blockAllocator(core, 'the vertex normals', () => (this.blocks.length = 0));
    this.alloc = (bytes) => {
      const p = allocate(bytes);
      this.blocks.push(p);
      return p;
    };
    const threads = coreThreadCount(core);
    this.triangles = this.alloc(4 * triangles.length);
    this.scratch = this.alloc(16 * vertexCount);
    this.normals = this.alloc(12 * vertexCount);
    this.bounds = this.alloc(24);
    if (threads > 1) {
      this.units = SPLIT_UNITS_PER_THREAD * threads;
      this.firstFace = this.alloc(4 * vertexCount);
      this.deferred = this.alloc(4 * this.triangleCount);
    }
    new Uint32Array(core.HEAPU8.buffer, this.triangles, triangles.length).set(triangles);
    if (this.units) {
      this.deferredCount = core._cd_plan_split_normals(this.triangles, this.triangleCount, vertexCount, this.units, this.firstFace, this.deferred);
    }
  }

  /** Normals and bounds of `positions` (N×3; a heap view is read in place, anything else is copied in first). */
  compute(positions: Float32Array): NormalsResult {
    if (this.disposed) throw new Error('HeapNormals used after dispose()');
    const n = this.vertexCount;
    if (positions.length !== 3 * n) throw new RangeError(`expected ${n} positions, got ${positions.length / 3}`);
    let at = positions.byteOffset;
    if (positions.buffer !== this.core.HEAPU8.buffer) {
      this.copied ||= this.alloc(12 * n); // once; a later call allocates nothing
      new Float32Array(this.core.HEAPU8.buffer, this.copied, 3 * n).set(positions);
      at = this.copied;
    }
    if (this.units) {
      const { triangles, triangleCount, units, firstFace, deferred, deferredCount } = this;
      this.core._cd_vertex_normals_split(at, n, triangles, triangleCount, units, firstFace, deferred, deferredCount, this.scratch, this.normals, this.bounds);
    } else {
      this.core._cd_vertex_normals(at, n, this.triangles, this.triangleCount, this.scratch, this.normals, this.bounds);
    }
    return this.result();
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    for (const p of this.blocks) this.core._free(p);
    this.blocks.length = 0;
  }

  private result(): NormalsResult {
    const buffer = this.core.HEAPU8.buffer;
    if (this.views?.buffer !== buffer) {
      this.views = {
        buffer,
        result: { normals: new Float32Array(buffer, this.normals, 3 * this.vertexCount), bounds: new Float32Array(buffer, this.bounds, 6) },
      };
    }
    return this.views.result;
  }
}
