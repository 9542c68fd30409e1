// The per-face part of a Green frame, which both Green interpolators (float and fixed16 stores)
// add to their φ pass: in displacement form
//   x' = x + Σ_c φ_c (v'_c − v_c) + Σ_t ψ_t (s_t n'_t − r_t),
// each face t brings the vector s_t n'_t − r_t (wasm/src/green/green_interpolate.h), where r_t is
// the face's s n at a reference cage: the rest cage in a full frame (r = n), the cage at
// beginMoved in a drag, so a drag's frame adds only the change since then, for the faces around
// the moved vertices (CageFaces) and no others. The heap blocks (72·C + 40·T bytes: rest,
// current and reference cage, triangles, face list, face vectors) are allocated once; frames
// allocate nothing.
import type { CoreModule } from './wasm_module';
import { heapViews } from './wasm_heap';
import { CageFaces } from './cage_faces';
import type { DragFrame } from './drag_frame';

export class GreenFaceTerms {
  readonly cageTriangleCount: number;
  /** Heap address of the face list the last frame filled (drag frames; a full frame is every face in order). */
  readonly faces: number;
  /** Heap address of the face vectors (T×3 float64), in the face list's order in a drag frame. */
  readonly vectors: number;
  private readonly restCage: number;
  private readonly triangles: number;
  private readonly cage: number;
  private readonly reference: number;
  private readonly orientation: number;
  private readonly cageFaces: CageFaces;
  readonly views: () => { cage: Float64Array; reference: Float64Array; faces: Int32Array; vectors: Float64Array };

  /** @param alloc the owner's block allocator (wasm_heap.ts blockAllocator): its blocks are freed with the owner's */
  constructor(
    private readonly core: CoreModule,
    restCage: Float64Array,
    cageTriangles: Int32Array,
    alloc: (bytes: number) => number,
  ) {
    const c = restCage.length / 3, t = (this.cageTriangleCount = cageTriangles.length / 3);
    this.restCage = alloc(24 * c);
    this.triangles = alloc(12 * t);
    this.cage = alloc(24 * c);
    this.reference = alloc(24 * c);
    this.faces = alloc(4 * t);
    this.vectors = alloc(24 * t);
    new Float64Array(core.HEAPU8.buffer, this.restCage, 3 * c).set(restCage);
    new Int32Array(core.HEAPU8.buffer, this.triangles, 3 * t).set(cageTriangles);
    this.orientation = core._cd_green_orientation(this.restCage, this.triangles, t);
    this.cageFaces = new CageFaces(c, cageTriangles);
    this.views = heapViews(core, (buffer) => ({
      cage: new Float64Array(buffer, this.cage, 3 * c),
      reference: new Float64Array(buffer, this.reference, 3 * c),
      faces: new Int32Array(buffer, this.faces, t),
      vectors: new Float64Array(buffer, this.vectors, 3 * t),
    }));
  }

  /** The heap blocks, for the owner to free. */
  get blocks(): number[] {
    return [this.restCage, this.triangles, this.cage, this.reference, this.faces, this.vectors];
  }

  static heapBytes(cageVertexCount: number, cageTriangleCount: number): number {
    return 72 * cageVertexCount + 40 * cageTriangleCount;
  }

  /** A full frame: every face's s n' − n for `cage`, into views().vectors in face order. */
  full(cage: Float64Array): Float64Array {
    const views = this.views();
    views.cage.set(cage);
    this.core._cd_green_face_vectors(this.restCage, this.cage, this.restCage, this.triangles, this.orientation, 0, this.cageTriangleCount, this.vectors);
    return views.vectors;
  }

  /** A drag begins from `cage`: later drag frames add the change of s n' since it. */
  began(cage: Float64Array): void {
    this.views().reference.set(cage);
  }

  /**
   * A drag frame after `frame.collect`: the faces around its moved vertices go to views().faces
   * and their change of s n' since began() (for frame.outCage) to views().vectors, in that order.
   * @returns how many faces
   */
  moved(frame: DragFrame, movedCount: number): number {
    const views = this.views();
    const count = this.cageFaces.around(frame.moved, movedCount, views.faces);
    views.cage.set(frame.outCage);
    this.core._cd_green_face_vectors(this.restCage, this.cage, this.reference, this.triangles, this.orientation, this.faces, count, this.vectors);
    return count;
  }
}
