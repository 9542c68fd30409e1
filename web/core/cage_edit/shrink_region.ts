// The second half of Regenerate region (region_subdivide.ts is the first): the subdivided
// region's inner vertices shrink-wrapped toward the mesh in the wasm core
// (wasm/src/cage/shrink_region.h), in a worker, with edge flips around them that shrink it.
// Every vertex outside the mask keeps its position bit for bit, every face with no movable
// corner its corners; a region that touches the mesh, or a cage that leaves part of the mesh outside,
// is refused with the reason and nothing moves.
import type { CoreModule } from '../wasm_module';
import { check, readF64, readI32, withHeap } from '../wasm_heap';

/** The distance the region keeps from the mesh, relative to its mean edge (as the generator's shrink-wrap). */
export const REGION_CLEARANCE = 0.02;

export interface ShrinkRegionRequest {
  meshPositions: Float64Array;
  meshTriangles: Int32Array;
  cagePositions: Float64Array;
  cageTriangles: Int32Array;
  /** One per cage vertex: 1 where it may move. */
  movable: Uint8Array;
}

export type ShrinkRegionResult =
  /** The cage after: positions (changed only where movable), triangles (changed only around movable vertices, by flips). */
  | { ok: true; positions: Float64Array; triangles: Int32Array; moves: number; flips: number }
  | { ok: false; reason: string };

type ProgressHook = { onCageProgress?: (step: number, fraction: number) => boolean };

/** Shrink-wraps the movable vertices; `onProgress` (0..1) returning false cancels (a CoreError, status cancelled). */
export function shrinkRegion(core: CoreModule, request: ShrinkRegionRequest, onProgress?: (fraction: number) => boolean): ShrinkRegionResult {
  const { meshPositions, meshTriangles, cagePositions, cageTriangles, movable } = request;
  if (movable.length !== cagePositions.length / 3) throw new RangeError(`shrinkRegion: ${movable.length} mask entries for ${cagePositions.length / 3} cage vertices`);
  const hooks = core as unknown as ProgressHook;
  if (onProgress) hooks.onCageProgress = (_step, fraction) => onProgress(fraction);
  try {
    return withHeap(core, (heap) => {
      const out = heap.alloc(cagePositions.byteLength), outF = heap.alloc(cageTriangles.byteLength), counts = heap.alloc(16);
      check(
        core._cd_shrink_region(
          heap.copyIn(meshPositions), meshPositions.length / 3, heap.copyIn(meshTriangles), meshTriangles.length / 3,
          heap.copyIn(cagePositions), cagePositions.length / 3, heap.copyIn(cageTriangles), cageTriangles.length / 3,
          heap.copyIn(movable), REGION_CLEARANCE, out, outF, counts,
        ),
        'regenerating a cage region',
      );
      const [moves, touching, outside, flips] = readI32(core, counts, 4);
      if (outside > 0)
        return { ok: false, reason: `${outside === 1 ? 'a part' : outside + ' parts'} of the mesh ${outside === 1 ? 'is' : 'are'} outside the cage (drag the cage back around the mesh first)` };
      if (touching > 0)
        return { ok: false, reason: `${touching} of the region's faces touch or cross the mesh (drawn red: move them off the mesh first)` };
      return { ok: true, positions: readF64(core, out, cagePositions.length), triangles: readI32(core, outF, cageTriangles.length), moves, flips };
    });
  } finally {
    if (onProgress) delete hooks.onCageProgress;
  }
}
