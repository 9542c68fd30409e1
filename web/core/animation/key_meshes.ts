// The deformed mesh of each key, kept in the wasm heap, so that a frame between keys is a blend
// of at most four meshes instead of a pass over the weights.
//
// Why the blend is the frame. With mean value coordinates in any store (float32, float16,
// fixed16: each a fixed matrix W once decoded), the mesh is affine in the cage,
//     mesh(P) = R + W · (P − P_rest),
// and the curve between keys (cage_curve.ts) is P(t) = Σ_j b_j(t) P_j with Σ_j b_j(t) = 1, so
//     mesh(P(t)) = R + W · (Σ_j b_j P_j − P_rest) = Σ_j b_j(t) · mesh(P_j).
// That is the same identity that lets a glTF file play the animation as morph targets. It does
// not hold for Green coordinates (their ψ terms follow the cage faces' normals, which are not
// linear in the cage), so the page gives Green scenes none of this.
//
// Cost. mesh(P_j) is one full frame, computed the first time a blend needs key j and kept until
// the keys change (the track's revision); a blend then reads count × 12·N bytes and writes 12·N
// (common/blend_positions.h, on every thread of the core), where a full frame reads the whole
// store (1M vertices × 202 cage vertices in fixed16: 404 MB). A frame on a key returns that
// key's mesh as computed, bit for bit. The blend differs from a full frame at P(t) by float32
// rounding (9e-8 of the diagonal on spot) and, in fixed16, by that store's rounding of each frame's
// coefficients (fixed16_weights.h; 3.7e-6 of the diagonal on spot, keys 4 % of it apart;
// tests/unit/key_meshes.test.ts).
//
// Memory: nothing until the first blend; then an out block and up to `capacity` meshes of 12·N
// bytes each, allocated as needed (at least the four a spline segment blends; more while they fit
// in KEY_MESH_BYTES), plus 48 bytes. A block that cannot be allocated ends the growth, and a blend
// that cannot hold its keys returns null (the caller then runs the full frame).
// Blends allocate nothing once their slots exist.
//
// Ahead of use. computeAhead fills a free or stale slot with one key's mesh (the page calls it in
// idle time, web/app/animation/key_mesh_ahead.ts), never evicting a mesh of the current revision,
// so a later blend finds the key held and runs no full frame; `framesInBlends` and `framesAhead`
// count where each full frame ran. heldMesh hands a held mesh to the glTF export (the same full
// frame of the same cage: the same bits).
import type { CoreModule } from '../wasm_module';
import { heapViews } from '../wasm_heap';

/** What the page asks for: out = Σ_i value[i] · mesh(keys[index[i]]), count entries (cage_curve.ts basisAt). */
export interface KeyBlend {
  /** Changes whenever any key changes (KeyTrack.revision): every kept mesh is then recomputed. */
  revision: number;
  /** The keys' displayed cages, in time order. */
  keys: readonly Float64Array[];
  index: Int32Array;
  value: Float64Array;
  count: number;
}

/** A full frame of the deformation (Deformation.full): N×3 float32, a view of the heap. */
export type FullFrame = (cage: Float64Array) => Float32Array;

/** The most meshes kept: the four a spline segment needs and more while they fit in this many bytes. */
export const KEY_MESH_BYTES = 192 * 2 ** 20;
const MIN_SLOTS = 4;

interface Slot {
  block: number;
  key: number;
  revision: number;
  /** The blend that last read it (for least-recently-used eviction). */
  used: number;
  /** A view of the block (rebuilt when the heap's buffer changes). */
  view: Float32Array | null;
}

export class KeyMeshes {
  private readonly slots: Slot[] = [];
  /** The most meshes kept at once. */
  readonly capacity: number;
  /** Full frames run inside blend() (a frame needed a key not held) and by computeAhead(). */
  framesInBlends = 0;
  framesAhead = 0;
  /** The blend's source addresses (4 uint32) and weights (4 float64), and its out block: 0 until the first blend. */
  private scratch = 0;
  private out = 0;
  private blends = 0;
  private heapFull = false; // set once a slot could not be allocated: no further one is tried
  private disposed = false;
  /** The slots the blend in progress reads (the first chosenCount entries; fixed length, so a blend allocates nothing). */
  private readonly chosen: (Slot | null)[] = [null, null, null, null];
  private chosenCount = 0;
  private readonly views: () => { out: Float32Array; sources: Uint32Array; weights: Float64Array; heap: ArrayBufferLike };

  /**
   * Allocates nothing yet: the first blend allocates the out block and the slots it needs.
   * @param frame       the deformation's full frame (it must be affine in the cage: MVC, see above)
   * @param maxKeys     how many keys an animation can have (ANIMATION_LIMITS.maxKeys)
   */
  constructor(
    private readonly core: CoreModule,
    private readonly pointCount: number,
    private readonly frame: FullFrame,
    maxKeys: number,
  ) {
    this.capacity = Math.max(MIN_SLOTS, Math.min(maxKeys, Math.floor(KEY_MESH_BYTES / (12 * pointCount))));
    this.views = heapViews(core, (heap) => ({
      heap,
      out: new Float32Array(heap, this.out, 3 * pointCount),
      sources: new Uint32Array(heap, this.scratch, 4),
      weights: new Float64Array(heap, this.scratch + 16, 4),
    }));
  }

  /** Heap bytes held now. */
  get heapBytes(): number {
    return this.out ? 12 * this.pointCount * (this.slots.length + 1) + 48 : 0;
  }

  /**
   * The blended mesh (N×3 float32, a heap view overwritten by the next blend and detached when the
   * heap grows), or null when the heap cannot hold the meshes of `blend`'s keys.
   */
  blend(blend: KeyBlend): Float32Array | null {
    if (this.disposed) throw new Error('KeyMeshes used after dispose()');
    const count = blend.count;
    if (count < 1 || count > MIN_SLOTS || !this.allocated()) return null;
    this.blends++;
    this.chosenCount = 0;
    for (let i = 0; i < count; i++) {
      const slot = this.slotFor(blend, blend.index[i]);
      if (!slot) return null;
      this.chosen[this.chosenCount++] = slot;
    }
    const views = this.views();
    if (count === 1) {
      const slot = this.chosen[0]!;
      if (slot.view?.buffer !== views.heap) slot.view = new Float32Array(views.heap, slot.block, 3 * this.pointCount);
      return slot.view;
    }
    for (let i = 0; i < count; i++) {
      views.sources[i] = this.chosen[i]!.block;
      views.weights[i] = blend.value[i];
    }
    this.core._cd_blend_positions(this.scratch, this.scratch + 16, count, 3 * this.pointCount, this.out);
    return views.out;
  }

  /** Whether mesh(keys[key]) of this revision is held. */
  holds(revision: number, key: number): boolean {
    return this.held(revision, key) !== null;
  }

  /** How many meshes of this revision are held. */
  heldCount(revision: number): number {
    let count = 0;
    for (let i = 0; i < this.slots.length; i++) if (this.slots[i].revision === revision) count++;
    return count;
  }

  /** The held mesh(keys[key]) of this revision (a heap view, detached when the heap grows), or null. */
  heldMesh(revision: number, key: number): Float32Array | null {
    if (this.disposed) return null;
    const slot = this.held(revision, key);
    if (!slot) return null;
    const heap = this.core.HEAPU8.buffer;
    if (slot.view?.buffer !== heap) slot.view = new Float32Array(heap, slot.block, 3 * this.pointCount);
    return slot.view;
  }

  /**
   * Computes mesh(keys[key]) for `revision` now (one full frame) into a new slot or one of an
   * earlier revision; never evicts a mesh of this revision. @returns false when it is held
   * already or no slot is free (the capacity or the heap is spent)
   */
  computeAhead(revision: number, keys: readonly Float64Array[], key: number): boolean {
    if (this.disposed || this.holds(revision, key) || !this.allocated()) return false;
    let target: Slot | null = null;
    for (let i = 0; i < this.slots.length && !target; i++) if (this.slots[i].revision !== revision) target = this.slots[i];
    target ??= this.newSlot();
    if (!target) return false;
    this.framesAhead++;
    this.fill(target, keys, key, revision);
    return true;
  }

  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    for (const slot of this.slots) this.core._free(slot.block);
    if (this.scratch) this.core._free(this.scratch);
    if (this.out) this.core._free(this.out);
    this.slots.length = 0;
  }

  /**
   * The slot holding mesh(keys[key]) for this revision; else one computed into (in this order) a
   * slot of an earlier revision, a new slot, or the least recently used slot this blend does not read.
   */
  private slotFor(blend: KeyBlend, key: number): Slot | null {
    let stale: Slot | null = null, oldest: Slot | null = null;
    // Indexed loops: an iterator allocates in code V8 has not optimized yet (a few calls a frame).
    for (let i = 0; i < this.slots.length; i++) {
      const slot = this.slots[i];
      if (slot.revision === blend.revision && slot.key === key) {
        slot.used = this.blends;
        return slot;
      }
      if (this.isChosen(slot)) continue;
      if (slot.revision !== blend.revision) stale ??= slot;
      else if (!oldest || slot.used < oldest.used) oldest = slot;
    }
    const target = stale ?? this.newSlot() ?? oldest;
    if (!target) return null;
    this.framesInBlends++;
    this.fill(target, blend.keys, key, blend.revision);
    return target;
  }

  /** One full frame of keys[key] into `target`'s block. */
  private fill(target: Slot, keys: readonly Float64Array[], key: number, revision: number): void {
    const mesh = this.frame(keys[key]);
    this.core.HEAPU8.copyWithin(target.block, mesh.byteOffset, mesh.byteOffset + mesh.byteLength);
    target.key = key;
    target.revision = revision;
    target.used = this.blends;
  }

  private held(revision: number, key: number): Slot | null {
    for (let i = 0; i < this.slots.length; i++) {
      const slot = this.slots[i];
      if (slot.revision === revision && slot.key === key) return slot;
    }
    return null;
  }

  private isChosen(slot: Slot): boolean {
    for (let i = 0; i < this.chosenCount; i++) if (this.chosen[i] === slot) return true;
    return false;
  }

  /** A new slot while the capacity and the heap allow, else null. */
  private newSlot(): Slot | null {
    if (this.slots.length >= this.capacity || this.heapFull) return null;
    const block = this.alloc(12 * this.pointCount);
    if (!block) {
      this.heapFull = true;
      return null;
    }
    const slot: Slot = { block, key: -1, revision: -1, used: 0, view: null };
    this.slots.push(slot);
    return slot;
  }

  /** Whether the out and scratch blocks exist (allocated on the first call). */
  private allocated(): boolean {
    if (this.out) return true;
    if (this.heapFull) return false;
    this.scratch = this.alloc(48);
    this.out = this.scratch ? this.alloc(12 * this.pointCount) : 0;
    if (this.out) return true;
    if (this.scratch) this.core._free(this.scratch);
    this.scratch = 0;
    this.heapFull = true;
    return false;
  }

  /** malloc, 0 when it fails. */
  private alloc(bytes: number): number {
    return this.core._malloc(bytes) >>> 0;
  }
}
