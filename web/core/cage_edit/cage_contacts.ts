// The live checks of edit cage mode through the wasm core (wasm/src/cage/cage_contacts.h):
// which mesh vertices lie outside a cage and which cage triangles touch or cross the mesh.
// The mesh is prepared once per worker (its tree kept in the wasm heap), then each check of
// the edited cage is incremental there. The worker keeps one prepared mesh, named by the id the
// page gives it; a request without the mesh for a worker that lacks it is refused with
// MESH_NEEDED, and the page sends it again with the mesh.
import type { CoreModule } from '../wasm_module';
import { check, readI32, withHeap } from '../wasm_heap';

export interface CageContactReport {
  /** Mesh vertices outside the cage, ascending. */
  outside: Int32Array;
  /** Cage triangles that touch or cross the mesh, ascending. */
  crossing: Int32Array;
  /** Mesh vertices whose winding number was computed (fewer when only part of the cage moved). */
  testedVertices: number;
  /** Milliseconds the check took where it ran (the worker), without the messages or waiting for them. */
  computeMs: number;
}

export const MESH_NEEDED = 'the live cage check needs the mesh first';

export class CageContactChecker {
  private handle: number;
  private readonly meshVertices: number;

  constructor(private readonly core: CoreModule, meshPositions: Float64Array, meshTriangles: Int32Array) {
    this.meshVertices = meshPositions.length / 3;
    this.handle = withHeap(core, (heap) => {
      const out = heap.alloc(4);
      check(core._cd_contacts_prepare(heap.copyIn(meshPositions), meshPositions.length / 3, heap.copyIn(meshTriangles), meshTriangles.length / 3, out), 'preparing the live cage check');
      return readI32(core, out, 1)[0];
    });
  }

  check(cagePositions: Float64Array, cageTriangles: Int32Array): CageContactReport {
    const core = this.core;
    const triangles = cageTriangles.length / 3;
    const start = performance.now();
    return withHeap(core, (heap) => {
      const outside = heap.alloc(this.meshVertices), crossing = heap.alloc(triangles), counts = heap.alloc(12);
      check(
        core._cd_contacts_check(this.handle, heap.copyIn(cagePositions), cagePositions.length / 3, heap.copyIn(cageTriangles), triangles, outside, crossing, counts),
        'checking the edited cage',
      );
      const tested = readI32(core, counts, 3)[2];
      // The heap view is read after the call: the call may have grown the heap.
      const found = { outside: indicesOf(core.HEAPU8, outside, this.meshVertices), crossing: indicesOf(core.HEAPU8, crossing, triangles) };
      return { ...found, testedVertices: tested, computeMs: performance.now() - start };
    });
  }

  dispose(): void {
    if (this.handle) this.core._cd_contacts_free(this.handle);
    this.handle = 0;
  }
}

function indicesOf(heap: Uint8Array, pointer: number, count: number): Int32Array {
  const flags = heap.subarray(pointer, pointer + count);
  let n = 0;
  for (let i = 0; i < count; i++) n += flags[i];
  const out = new Int32Array(n);
  for (let i = 0, k = 0; i < count; i++) if (flags[i]) out[k++] = i;
  return out;
}

/** The worker's one prepared mesh. */
let prepared: { meshId: number; checker: CageContactChecker } | null = null;

/** A worker's answer to a 'cageContacts' request (core_handlers.ts). */
export function checkCageContacts(
  core: CoreModule,
  request: { meshId: number; meshPositions?: Float64Array; meshTriangles?: Int32Array; cagePositions: Float64Array; cageTriangles: Int32Array },
): CageContactReport {
  if (prepared?.meshId !== request.meshId) {
    if (!request.meshPositions || !request.meshTriangles) throw new Error(MESH_NEEDED);
    prepared?.checker.dispose();
    prepared = null;
    prepared = { meshId: request.meshId, checker: new CageContactChecker(core, request.meshPositions, request.meshTriangles) };
  }
  return prepared.checker.check(request.cagePositions, request.cageTriangles);
}
