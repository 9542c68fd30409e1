// The handles of the scene shown now: its picker (BVHs over the displayed mesh and cage), the
// cage's vertex adjacency, the joint and the selection. A new scene (compared by identity) gets
// fresh ones; the picking trees are built or refitted when the page is idle, so the next click
// is instant.
import * as THREE from 'three';
import type { Deformer } from '../deformer';
import type { MeshView } from '../mesh_view';
import type { CageView } from '../cage_view';
import type { Viewer } from '../viewer';
import { vertexAdjacency, type Vec3, type VertexAdjacency } from './joint_group_selection';
import { Picker, type Pick } from './picking';
import type { ToolScene } from './pose_tools';

/** The parts of a shown scene the interaction reads and edits. */
export interface EditableScene {
  readonly deformer: Deformer;
  readonly meshView: MeshView;
  readonly cageView: CageView;
  readonly cage: { readonly triangles: Int32Array };
  /** The mesh as read (its bounding box centres the mirror plane). */
  readonly mesh: { readonly mesh: { readonly positions: ArrayLike<number> } };
}

export interface HandleState {
  readonly scene: EditableScene;
  readonly picker: Picker;
  readonly adjacency: VertexAdjacency;
  joint: number | null;
  selection: number[];
  /** The last vertex pressed or toggled into the selection (the "active vertex" pivot). */
  active: number | null;
  /** What the posing tools read of the scene: rest cage, triangles, the mesh's box centre. */
  readonly toolScene: ToolScene;
}

export interface SceneHandlesHost {
  readonly viewer: Viewer;
  scene(): EditableScene | null;
  /** A new scene is shown: a gesture of the old one is dropped (its deformer is disposed). */
  sceneLeft(): void;
  /** Whether a gesture is moving the cage (the trees are refitted after it, not during it). */
  gestureActive(): boolean;
  /** The joint or the selection changed (the array is ours: read, do not keep). */
  selectionChanged?(selection: readonly number[]): void;
  /** A new scene is tracked. */
  sceneEntered?(state: HandleState): void;
}

const IDLE_OPTIONS: IdleRequestOptions = { timeout: 500 };

export class SceneHandles {
  private current: HandleState | null = null;
  private idleQueued = false;
  /** The last press's pick (point and cage vertex), or null. */
  lastPick: Pick | null = null;

  constructor(private readonly host: SceneHandlesHost) {}

  /** The state of the scene shown now. On the pointer path: allocates nothing unless the scene changed. */
  state(): HandleState | null {
    const scene = this.host.scene();
    if (this.current?.scene === scene) return this.current;
    return this.enterScene(scene);
  }

  /** The scene shown now, without starting to track it. */
  shownScene(): EditableScene | null {
    return this.host.scene();
  }

  /** The state last tracked, without checking that its scene is still shown (the end of a gesture). */
  get tracked(): HandleState | null {
    return this.current;
  }

  /**
   * Starts tracking a new scene (or none). Kept out of state(): the picker's closures capture
   * `scene`, and V8 allocates a function's closure context on every call, taken branch or not.
   */
  private enterScene(scene: EditableScene | null): HandleState | null {
    this.host.sceneLeft();
    this.current?.picker.dispose();
    this.current = null;
    this.lastPick = null;
    if (!scene) return null;
    const viewer = this.host.viewer;
    const picker = new Picker({
      camera: viewer.camera,
      canvas: viewer.renderer.domElement,
      meshGeometry: scene.meshView.geometry,
      cageGeometry: scene.cageView.faces.geometry,
      cagePositions: () => scene.deformer.pose.display,
      cageVisible: () => scene.cageView.object.visible,
    });
    const positions = scene.deformer.pose.display;
    const toolScene: ToolScene = { rest: scene.deformer.pose.rest, triangles: scene.cage.triangles, meshCentre: boxCentre(scene.mesh.mesh.positions) };
    this.current = {
      scene, picker, adjacency: vertexAdjacency(scene.cage.triangles, positions.length / 3), joint: null, selection: [], active: null, toolScene,
    };
    this.host.sceneEntered?.(this.current);
    this.queueIdleUpdate();
    return this.current;
  }

  /** Builds or refits the picking trees when the page is idle. */
  // A stretch slider calls this per input event: the callback and its options are made once.
  queueIdleUpdate(): void {
    if (this.idleQueued) return;
    this.idleQueued = true;
    if (typeof requestIdleCallback === 'function') requestIdleCallback(this.idleUpdate, IDLE_OPTIONS);
    else setTimeout(this.idleUpdate, 50);
  }

  private readonly idleUpdate = () => {
    this.idleQueued = false;
    if (this.host.gestureActive()) return; // positions change every frame while dragging; refit after
    this.current?.scene.deformer.flush();
    this.current?.scene.meshView.readBack(); // what GPU frames drew, before the refit
    this.current?.picker.update();
  };

  /** Shows the joint and the selection on the cage, and tells the page. */
  highlight(state: HandleState): void {
    state.scene.cageView.highlight(state.joint, state.selection);
    this.host.selectionChanged?.(state.selection);
    this.host.viewer.requestFrame();
  }

  /** Whether a joint is set or vertices are selected. */
  get any(): boolean {
    const state = this.state();
    return !!state && (state.joint !== null || state.selection.length > 0);
  }

  /** Selects these cage vertices (ascending, distinct, existing, not the joint), as a box selection would. */
  select(vertices: readonly number[]): void {
    const state = this.state();
    if (!state) return;
    const n = state.scene.deformer.pose.vertexCount;
    state.selection = [...new Set(vertices)].filter((v) => Number.isInteger(v) && v >= 0 && v < n && v !== state.joint).sort((a, b) => a - b);
    this.highlight(state);
  }

  /** Clears the joint and the selection; false when there was none. */
  clear(): boolean {
    const state = this.state();
    if (!state || (state.joint === null && state.selection.length === 0)) return false;
    state.joint = null;
    state.selection = [];
    this.highlight(state);
    return true;
  }

  /** The unit view direction (a drag's plane normal). */
  viewDirection(): Vec3 {
    const d = this.host.viewer.camera.getWorldDirection(new THREE.Vector3());
    return [d.x, d.y, d.z];
  }

  dispose(): void {
    this.current?.picker.dispose();
  }
}

/** The centre of the bounding box of #V×3 positions. */
function boxCentre(p: ArrayLike<number>): Vec3 {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < p.length; i++) {
    const k = i % 3;
    if (p[i] < lo[k]) lo[k] = p[i];
    if (p[i] > hi[k]) hi[k] = p[i];
  }
  return [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2];
}
