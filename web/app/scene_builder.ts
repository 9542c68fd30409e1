// Binding in the page: a mesh and a cage become a Scene (the coordinates bound by the core's
// bindDeformation, web/core/bind.ts, the cage checked beside it, views built). Nothing is shown
// until the scene is complete, so a failure or a cancel leaves the current scene as it was.
// Every bind of the page goes through bindScene.
import { coreThreadCount, type CoreModule } from '../core/wasm_module';
import type { CoreWorkerPool } from '../core/worker_pool';
import { AUTO_WEIGHT_STORE, type WeightStore, type WeightStoreChoice } from '../core/weight_store';
import type { Deformation } from '../core/deformation';
import { bindDeformation } from '../core/bind';
import { HeapNormals } from '../core/heap_normals';
import { CoreError } from '../core/status';
import { KeyMeshes } from '../core/animation/key_meshes';
import { ANIMATION_LIMITS } from '../core/animation/key_track';
import { COORDINATE_LABELS, DEFAULT_COORDINATE_KIND, chooseCoordinateStore, coordinateBytes, type CoordinateKind } from '../core/coordinate_kind';
import { CagePose } from './cage_pose';
import { Deformer, type AffineFrames } from './deformer';
import { StretchPreview } from '../core/stretch_preview';
import { MeshView } from './mesh_view';
import { CageView } from './cage_view';
import type { CageDocument, MeshDocument } from './documents';
import type { StatusLine } from './status_line';
import type { Task } from './task_runner';
import type { CageCheckCache } from './cage_check_cache';
import { checkCage, checkIsMeshSideOnly } from './cage_check';

/** Coordinates above this many bytes are refused before binding: the weights (MVC) or φ and ψ
 *  (Green), all in the store chosen for the mesh (weight_store.ts, coordinateBytes). */
export const WEIGHT_BUDGET_BYTES = 1024 * 1024 * 1024;

/**
 * The store and bytes of the coordinates binding `pointCount` vertices would hold, in the
 * store asked for (AUTO_WEIGHT_STORE: the one weight_store.ts picks for the size).
 * @throws Error (a message for the user) when they exceed WEIGHT_BUDGET_BYTES
 */
export function coordinateFootprint(
  kind: CoordinateKind,
  pointCount: number,
  cageVertexCount: number,
  cageTriangleCount: number,
  weightStore: WeightStoreChoice = AUTO_WEIGHT_STORE,
): { store: WeightStore; bytes: number } {
  const store = chooseCoordinateStore(kind, pointCount, cageVertexCount, cageTriangleCount, weightStore);
  const bytes = coordinateBytes(kind, pointCount, cageVertexCount, cageTriangleCount, store);
  if (bytes > WEIGHT_BUDGET_BYTES) {
    const what = kind === 'green' ? `Green coordinates (${store})` : `${store} weights`;
    throw new Error(
      `Binding ${pointCount.toLocaleString('en')} vertices to ${cageVertexCount} cage vertices needs ` +
        `${(bytes / 2 ** 20).toFixed(0)} MiB of ${what}, over the ${WEIGHT_BUDGET_BYTES / 2 ** 20} MiB budget. ` +
        `Use a coarser cage (fewer target faces)${kind === 'green' ? ' or mean value coordinates' : ''}${weightStore === 'float32' ? ', or a compact Precision' : ''}.`,
    );
  }
  return { store, bytes };
}

/** Weights above this wait for the cage check to finish before they are allocated, unless the check is its mesh side alone (bindScene). */
export const CHECK_FIRST_ABOVE_BYTES = 256 * 2 ** 20;

/** The bind's progress bar is redrawn at most this often. */
const PROGRESS_REDRAW_MS = 100;

/** A bound mesh and cage with everything needed to draw and deform them. */
export interface Scene {
  readonly mesh: MeshDocument;
  readonly cage: CageDocument;
  readonly meshView: MeshView;
  readonly cageView: CageView;
  /** Which coordinates bound the mesh; `interpolator` is the matching Deformation. */
  readonly kind: CoordinateKind;
  readonly interpolator: Deformation;
  readonly deformer: Deformer;
}

export interface BindContext {
  core: CoreModule;
  pool: CoreWorkerPool;
  status: StatusLine;
  checks: CageCheckCache;
}

/** Binds `mesh` to `cage` (and measures the cage's quality on the way); the cage gets its report. */
export async function bindScene(
  context: BindContext,
  meshDoc: MeshDocument,
  cage: CageDocument,
  task: Task,
  kind: CoordinateKind = DEFAULT_COORDINATE_KIND,
  weightStore: WeightStoreChoice = AUTO_WEIGHT_STORE,
): Promise<Scene> {
  const { core, pool, status, checks } = context;
  const mesh = meshDoc.mesh;
  const pointCount = mesh.positions.length / 3;
  const cageCount = cage.positions.length / 3;
  const { store, bytes } = coordinateFootprint(kind, pointCount, cageCount, cage.triangles.length / 3, weightStore);
  // The cage check runs beside the binding, its two halves in two workers (bindChunks gives a
  // worker no chunks until its half is done); binding the same mesh and cage again reuses its report.
  let known = checks.find(mesh, cage);
  let checkedAt = 0;
  // Only the cage side builds the mesh's tree; a check that is the mesh side alone (the
  // generator measured the other) holds ~0.14 GB at a million vertices and runs beside.
  const checkFirst = bytes > CHECK_FIRST_ABOVE_BYTES && !checkIsMeshSideOnly(mesh, cage);
  const quality = known ? null : checkCage(pool, mesh, cage, checkFirst).then((report) => ((checkedAt = performance.now()), report));
  quality?.catch(() => undefined); // awaited below; a bind failure must not leave it unhandled
  // Checking the cage against a large mesh takes about as much worker memory as the weights
  // take here (0.5 GB each for a million vertices): then it runs first, and its workers are
  // replaced before the weights are allocated (checkCage's release), so the two never sit in
  // memory together.
  if (quality && checkFirst) {
    const checkStart = performance.now();
    status.progress(`Checking the cage against ${pointCount.toLocaleString('en')} vertices…`);
    known = await quality;
    task.check();
    status.done('cage checked', performance.now() - checkStart);
    checks.remember(mesh, cage, known);
  }
  const start = performance.now();
  const label = `Binding ${pointCount.toLocaleString('en')} vertices to ${cageCount} cage vertices (${COORDINATE_LABELS[kind]} coordinates)`;
  let shownAt = -Infinity;
  const interpolator = await bindDeformation(core, pool, mesh.positions, cage, {
    kind,
    weightStore: store,
    signal: { throwIfAborted: () => task.check() },
    onProgress: (fraction) => {
      // Redrawn at most every PROGRESS_REDRAW_MS: each redraw is DOM work on this thread, whose
      // core the workers share (a bind has 16–31 chunks).
      const now = performance.now();
      if (fraction < 1 && now - shownAt < PROGRESS_REDRAW_MS) return;
      shownAt = now;
      const elapsed = (now - start) / 1000;
      status.progress(label, fraction, fraction > 0.02 ? (elapsed * (1 - fraction)) / fraction : null);
    },
  });
  let meshView: MeshView | undefined, cageView: CageView | undefined, normals: HeapNormals | null = null;
  try {
    // The views are built in a task of their own, not after the last block in the same one
    // (for 1M vertices that is a few hundred ms: the first full frame, normals, bounds).
    await new Promise((resolve) => setTimeout(resolve, 0));
    task.check();
    const pose = new CagePose(cage.positions);
    // The parser's indices are valid (non-negative), so the index buffer is a view of them, not a copy (24 MB at 1M vertices).
    const meshTriangles = new Uint32Array(mesh.triangles.buffer, mesh.triangles.byteOffset, mesh.triangles.length);
    // Its blocks first: allocating may grow the heap, which detaches the view full() returns.
    normals = frameNormals(core, pointCount, meshTriangles);
    meshView = new MeshView(interpolator.full(pose.display), meshTriangles, meshDoc.look, normals);
    cageView = new CageView(cage.positions, cage.triangles);
    status.done(`bound ${pointCount}×${cageCount}, ${COORDINATE_LABELS[kind]} (${(bytes / 2 ** 20).toFixed(1)} MiB, ${store})`, performance.now() - start);
    if (known) cage.quality = known;
    else {
      status.progress('Checking the cage against the mesh…');
      const report = await quality!;
      task.check();
      status.done('cage checked', checkedAt - start); // it may have finished before the binding
      checks.remember(mesh, cage, report);
      cage.quality = report;
    }
    return { mesh: meshDoc, cage, meshView, cageView, kind, interpolator, deformer: new Deformer(interpolator, pose, meshView, cageView, coreThreadCount(core), affineFrames(core, kind, interpolator, meshView)) };
  } catch (error) {
    interpolator.dispose(); // the coordinates are the largest block of the heap
    if (meshView) meshView.dispose(); // with its normals
    else normals?.dispose();
    cageView?.dispose();
    throw error;
  }
}

/** The frames' normals in wasm, or null (then in JavaScript) when the heap cannot hold their blocks. */
function frameNormals(core: CoreModule, vertexCount: number, triangles: Uint32Array): HeapNormals | null {
  try {
    return new HeapNormals(core, vertexCount, triangles);
  } catch (error) {
    if (error instanceof CoreError) return null;
    throw error;
  }
}

/** Frames that skip the weights where the mesh is affine in the cage (MVC; not Green: key_meshes.ts). */
function affineFrames(core: CoreModule, kind: CoordinateKind, deformation: Deformation, meshView: MeshView): AffineFrames | null {
  if (kind !== 'mvc') return null;
  const keyMeshes = new KeyMeshes(core, deformation.pointCount, (cage) => deformation.full(cage), ANIMATION_LIMITS.maxKeys);
  return { keyMeshes, stretch: new StretchPreview(), shown: () => meshView.current };
}

export function disposeScene(scene: Scene): void {
  scene.deformer.dispose();
  scene.meshView.dispose();
  scene.cageView.dispose();
  scene.interpolator.dispose();
}
