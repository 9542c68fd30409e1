// Wires pointer and keyboard input to the cage: joint and group handles, vertex and group drags,
// box selection, undo/redo, help. Gestures (see help_overlay.ts for the list):
//   J + press           joint := nearest cage vertex to the pick (again on it: cleared)
//   S + press [+ drag]  selection := group around the pick; a drag turns/scales it about the joint
//   press on a marker   drag that vertex (or the selection, if it is in it) in the view plane
//   Shift + drag/click  add a rectangle to the selection / toggle one vertex
// Anything else goes to the orbit controls. Our listener runs in the capture phase on the
// viewport, so a press we take never reaches OrbitControls; controls stay disabled until release.
import * as THREE from 'three';
import type { PoseSnapshot } from '../cage_pose';
import type { Deformer } from '../deformer';
import type { MeshView } from '../mesh_view';
import type { CageView } from '../cage_view';
import type { Viewer } from '../viewer';
import type { PoseEditor } from '../pose_editor';
import { growGroup, vertexAdjacency, type Vec3, type VertexAdjacency } from './joint_group_selection';
import { dragRotationScale, rotateScaleAboutJoint, type RotationScale } from './drag_rotation';
import { intersectRayPlane, translateVertices, viewPlaneOffset } from './vertex_drag';
import { toggled, united, verticesInRect } from './box_selection';
import { ModeKeys, isTextEntry, shortcutOf } from './keyboard_modes';
import { Picker, type Pick } from './picking';
import { CursorControl, type CursorState } from './cursor';
import { HandleToolbar, HelpOverlay } from './help_overlay';

/** The parts of a shown scene the interaction reads and edits. */
export interface EditableScene {
  readonly deformer: Deformer;
  readonly meshView: MeshView;
  readonly cageView: CageView;
  readonly cage: { readonly triangles: Int32Array };
}

/** What the interaction needs from the page: the view, the pose editor, the status line. */
export interface InteractionHost {
  readonly viewer: Viewer;
  /** Records drags; its undo/redo are what Ctrl+Z and the toolbar call. */
  readonly editor: PoseEditor;
  /** The scene shown now (compared by identity: a new object is a new scene). */
  scene(): EditableScene | null;
  note(text: string): void;
  /** The joint or the selection changed (the array is the interaction's own: read, do not keep). */
  selectionChanged?(selection: readonly number[]): void;
}

type Scene = EditableScene;

interface SceneState {
  scene: Scene;
  picker: Picker;
  adjacency: VertexAdjacency;
  joint: number | null;
  selection: number[];
}

/** A drag that moves cage vertices: from `source` (displayed positions at the press) to `out`. */
interface MoveGesture {
  kind: 'group' | 'translate';
  pointerId: number;
  x: number;
  y: number;
  moved: boolean;
  /** Unit view direction at the press (the drag plane's normal). */
  n: Vec3;
  /** Group: the click point C_S. Translate: the pressed vertex. */
  start: Vec3;
  /** Group: the joint C_J. */
  joint: Vec3;
  indices: Int32Array;
  source: Float64Array;
  out: Float64Array;
  before: PoseSnapshot;
}

interface BoxGesture {
  kind: 'box';
  pointerId: number;
  x: number;
  y: number;
  moved: boolean;
}

/** A press that did its work (e.g. set the joint); swallow the rest of it. */
interface HeldGesture {
  kind: 'held';
  pointerId: number;
}

type Gesture = MoveGesture | BoxGesture | HeldGesture;

/** Pointer travel (CSS px) before a press becomes a drag, so a click never nudges the cage. */
const DRAG_THRESHOLD_PX = 3;

const IDLE_OPTIONS: IdleRequestOptions = { timeout: 500 };

export class CageInteraction {
  readonly keys = new ModeKeys();
  private current: SceneState | null = null;
  private gesture: Gesture | null = null;
  private lastPickValue: Pick | null = null;
  private readonly canvas: HTMLCanvasElement;
  private readonly cursor: CursorControl;
  private readonly help: HelpOverlay;
  private readonly toolbar: HandleToolbar;
  private readonly box: HTMLElement;
  private idleQueued = false;
  // Scratch for the pointer path (see onPointerMove): reused by every event.
  private readonly rayOrigin: [number, number, number] = [0, 0, 0];
  private readonly rayDirection: [number, number, number] = [0, 0, 0];
  private readonly pointer: [number, number, number] = [0, 0, 0];
  private readonly offset: [number, number, number] = [0, 0, 0];
  private readonly turn: RotationScale = { angle: 0, scale: 1 };
  private readonly cursorState: CursorState = { mode: 'none', dragging: false, boxSelecting: false, overVertex: false };
  private noteQueued = false;
  private overVertex = false;

  private readonly viewer: Viewer;

  constructor(private readonly host: InteractionHost) {
    const viewer = (this.viewer = host.viewer);
    this.canvas = viewer.renderer.domElement;
    this.cursor = new CursorControl(this.canvas);
    this.help = new HelpOverlay(document.body);
    this.toolbar = new HandleToolbar(document.body, {
      toggleMode: (mode) => {
        this.keys.toggleLatch(mode);
        this.modeChanged();
      },
      undo: () => this.host.editor.undo(),
      redo: () => this.host.editor.redo(),
      help: () => this.help.toggle(),
    });
    this.box = document.createElement('div');
    this.box.id = 'selection-box';
    this.box.hidden = true;
    document.body.appendChild(this.box);

    const container = viewer.container;
    container.addEventListener('pointerdown', this.onPointerDown, { capture: true });
    container.addEventListener('pointermove', this.onPointerMove, { capture: true });
    container.addEventListener('pointerup', this.onPointerUp, { capture: true });
    container.addEventListener('pointercancel', this.onPointerCancel, { capture: true });
    this.canvas.addEventListener('lostpointercapture', this.onLostCapture);
    // Capture phase: lil-gui stops key events inside its controllers (after a click on a panel
    // button, Ctrl+Z would otherwise never arrive); text fields are still left alone below.
    window.addEventListener('keydown', this.onKeyDown, { capture: true });
    window.addEventListener('keyup', this.onKeyUp, { capture: true });
    window.addEventListener('blur', this.onBlur);
  }

  // ---- state read by the app and the automation hook -------------------------------------

  get joint(): number | null {
    return this.state()?.joint ?? null;
  }

  get selection(): number[] {
    return [...(this.state()?.selection ?? [])];
  }

  /** The last press's pick (point and cage vertex), or null. */
  get lastPick(): Pick | null {
    return this.lastPickValue;
  }

  get dragging(): boolean {
    return this.gesture?.kind === 'group' || this.gesture?.kind === 'translate' ? this.gesture.moved : false;
  }

  /** A new mesh or cage is shown: handles and picking belong to the old one. */
  sceneChanged(): void {
    this.state();
  }

  /** The pose changed outside a gesture (undo, reset, a link): refit picking when idle. */
  poseChanged(): void {
    this.queueIdleUpdate();
  }

  // ---- scene tracking --------------------------------------------------------------------

  /** The state of the scene shown now. On the pointer path: allocates nothing unless the scene changed. */
  private state(): SceneState | null {
    const scene = this.host.scene();
    if (this.current?.scene === scene) return this.current;
    return this.enterScene(scene);
  }

  /**
   * Starts tracking a new scene (or none). Kept out of state(): the picker's closures capture
   * `scene`, and V8 allocates a function's closure context on every call, taken branch or not.
   */
  private enterScene(scene: Scene | null): SceneState | null {
    this.abandonGesture();
    this.current?.picker.dispose();
    this.current = null;
    this.lastPickValue = null;
    if (!scene) return null;
    const positions = scene.deformer.pose.display;
    const picker = new Picker({
      camera: this.viewer.camera,
      canvas: this.canvas,
      meshGeometry: scene.meshView.geometry,
      cageGeometry: scene.cageView.faces.geometry,
      cagePositions: () => scene.deformer.pose.display,
      cageVisible: () => scene.cageView.object.visible,
    });
    this.current = {
      scene,
      picker,
      adjacency: vertexAdjacency(scene.cage.triangles, positions.length / 3),
      joint: null,
      selection: [],
    };
    this.queueIdleUpdate();
    return this.current;
  }

  /** Builds or refits the picking trees when the page is idle, so the next click is instant. */
  // A stretch slider calls this per input event: the callback and its options are made once.
  private queueIdleUpdate(): void {
    if (this.idleQueued) return;
    this.idleQueued = true;
    if (typeof requestIdleCallback === 'function') requestIdleCallback(this.idleUpdate, IDLE_OPTIONS);
    else setTimeout(this.idleUpdate, 50);
  }

  private readonly idleUpdate = () => {
    this.idleQueued = false;
    if (this.gesture) return; // positions change every frame while dragging; refit after
    this.current?.scene.deformer.flush();
    this.current?.picker.update();
  };

  private highlight(state: SceneState): void {
    state.scene.cageView.highlight(state.joint, state.selection);
    this.host.selectionChanged?.(state.selection);
    this.viewer.requestFrame();
  }

  private viewDirection(): Vec3 {
    const d = this.viewer.camera.getWorldDirection(new THREE.Vector3());
    return [d.x, d.y, d.z];
  }

  // ---- pointer ---------------------------------------------------------------------------

  private readonly onPointerDown = (e: PointerEvent) => {
    if (this.gesture) {
      // Another finger during our gesture: keep it from starting an orbit underneath.
      if (e.pointerId !== this.gesture.pointerId) e.stopPropagation();
      return;
    }
    if (e.target !== this.canvas || e.button !== 0 || !e.isPrimary) return;
    const state = this.state();
    if (!state) return;
    this.current?.scene.deformer.flush(); // pick against what is drawn
    const mode = this.keys.mode;
    let gesture: Gesture | null;
    if (mode === 'joint') gesture = this.pressJoint(e, state);
    else if (mode === 'group') gesture = this.pressGroup(e, state);
    else if (e.shiftKey) gesture = { kind: 'box', pointerId: e.pointerId, x: e.clientX, y: e.clientY, moved: false };
    else gesture = this.pressVertex(e, state);
    if (!gesture) return;
    e.stopPropagation();
    this.gesture = gesture;
    this.host.editor.gestureActive = true;
    this.viewer.controls.enabled = false;
    try {
      this.canvas.setPointerCapture(e.pointerId);
    } catch {
      // Synthetic events (automation) have no capturable pointer; the container still sees them.
    }
    this.showCursor();
  };

  private pressJoint(e: PointerEvent, state: SceneState): Gesture {
    const pick = state.picker.pick(e.clientX, e.clientY);
    this.lastPickValue = pick;
    if (!pick) {
      this.host.note('Joint: nothing under the pointer. Click on the mesh or next to a cage vertex.');
    } else if (pick.vertex === state.joint) {
      state.joint = null;
      this.host.note('Joint cleared.');
    } else {
      state.joint = pick.vertex;
      state.selection = state.selection.filter((v) => v !== pick.vertex);
      this.host.note(`Joint: cage vertex ${pick.vertex}. Hold S and click to select a group.`);
    }
    this.highlight(state);
    return { kind: 'held', pointerId: e.pointerId };
  }

  private pressGroup(e: PointerEvent, state: SceneState): Gesture {
    const held: HeldGesture = { kind: 'held', pointerId: e.pointerId };
    if (state.joint === null) {
      this.host.note('Set a joint first: hold J and click a cage vertex (it turns blue), then hold S and click.');
      return held;
    }
    const display = state.scene.deformer.pose.display;
    const joint: Vec3 = [display[3 * state.joint], display[3 * state.joint + 1], display[3 * state.joint + 2]];
    const n = this.viewDirection();
    const pick = state.picker.pick(e.clientX, e.clientY);
    this.lastPickValue = pick;
    let start: Vec3 | null = pick ? pick.point : null;
    if (!start) {
      // Nothing hit: the pointer on the plane through the joint parallel to the view.
      const ray = state.picker.ray(e.clientX, e.clientY);
      start = intersectRayPlane(ray.origin.toArray() as unknown as Vec3, ray.direction.toArray() as unknown as Vec3, joint, n);
      if (!start) return held;
    }
    const group = growGroup(display, state.adjacency, state.joint, start);
    state.selection = group.vertices;
    this.highlight(state);
    if (group.vertices.length === 0) {
      this.host.note('No cage vertex is closer to the click than the joint is. Click farther from the joint.');
      return held;
    }
    this.host.note(`Group: ${group.vertices.length} cage vertices (joint ${state.joint}). Drag with S held to turn and scale it.`);
    return this.moveGesture('group', e, state, group.vertices, start, joint, n);
  }

  private pressVertex(e: PointerEvent, state: SceneState): Gesture | null {
    const v = state.picker.markerAt(e.clientX, e.clientY);
    if (v < 0) return null;
    const display = state.scene.deformer.pose.display;
    const indices = state.selection.includes(v) ? state.selection : [v];
    const grab: Vec3 = [display[3 * v], display[3 * v + 1], display[3 * v + 2]];
    this.lastPickValue = { point: grab, vertex: v, on: 'marker' };
    return this.moveGesture('translate', e, state, indices, grab, grab, this.viewDirection());
  }

  private moveGesture(kind: 'group' | 'translate', e: PointerEvent, state: SceneState, indices: number[], start: Vec3, joint: Vec3, n: Vec3): MoveGesture {
    const deformer = state.scene.deformer;
    return {
      kind,
      pointerId: e.pointerId,
      x: e.clientX,
      y: e.clientY,
      moved: false,
      n,
      start,
      joint,
      indices: Int32Array.from(indices),
      source: deformer.pose.display.slice(),
      out: new Float64Array(3 * indices.length),
      before: deformer.pose.snapshot(),
    };
  }

  private readonly onPointerMove = (e: PointerEvent) => {
    const g = this.gesture;
    if (!g) {
      this.hover(e);
      return;
    }
    if (e.pointerId !== g.pointerId || g.kind === 'held') return;
    if (!g.moved && Math.hypot(e.clientX - g.x, e.clientY - g.y) < DRAG_THRESHOLD_PX) return;
    const state = this.state();
    if (!state) return;
    if (g.kind === 'box') {
      g.moved = true;
      this.showBox(g, e.clientX, e.clientY);
      this.showCursor();
      return;
    }
    // From here on, per pointer event: only the scratch arrays below are written.
    const ray = state.picker.ray(e.clientX, e.clientY);
    const origin = this.rayOrigin, direction = this.rayDirection;
    origin[0] = ray.origin.x, origin[1] = ray.origin.y, origin[2] = ray.origin.z;
    direction[0] = ray.direction.x, direction[1] = ray.direction.y, direction[2] = ray.direction.z;
    if (g.kind === 'group') {
      const pointer = intersectRayPlane(origin, direction, g.start, g.n, this.pointer);
      if (!pointer) return;
      const t = dragRotationScale(g.joint, g.start, pointer, g.n, this.turn);
      rotateScaleAboutJoint(g.source, g.indices, g.joint, g.n, t, g.out);
    } else {
      translateVertices(g.source, g.indices, viewPlaneOffset(g.start, g.n, origin, direction, this.offset), g.out);
    }
    const deformer = state.scene.deformer;
    if (!g.moved) {
      g.moved = true;
      deformer.beginDrag(g.indices);
      this.showCursor();
    }
    deformer.pose.setDisplayedMany(g.indices, g.out);
    deformer.dragged();
    this.viewer.requestFrame();
    this.noteSoon();
  };

  /** The status note of a drag, written once per frame rather than per pointer event. */
  private noteSoon(): void {
    if (this.noteQueued) return;
    this.noteQueued = true;
    requestAnimationFrame(this.writeNote);
  }

  private readonly writeNote = () => {
    this.noteQueued = false;
    const g = this.gesture;
    if (!g || (g.kind !== 'group' && g.kind !== 'translate') || !g.moved) return;
    const count = g.indices.length;
    this.host.note(
      g.kind === 'group'
        ? `Turning ${count} vertices about the joint: ${THREE.MathUtils.radToDeg(this.turn.angle).toFixed(1)}°, scale ${this.turn.scale.toFixed(3)}`
        : `Moving ${count} cage vert${count === 1 ? 'ex' : 'ices'}`,
    );
  };

  private readonly onPointerUp = (e: PointerEvent) => {
    if (this.gesture && e.pointerId === this.gesture.pointerId) this.finish(true, e);
  };

  private readonly onPointerCancel = (e: PointerEvent) => {
    if (this.gesture && e.pointerId === this.gesture.pointerId) this.finish(false, e);
  };

  /**
   * The canvas lost the gesture's pointer capture. After a pointerup (buttons 0) the gesture has
   * already ended. With the pointer still pressed, the browser or another element took the
   * pointer (a touch being cancelled can lose capture before its pointercancel arrives): the
   * rest of the contact no longer reaches us, so the gesture is cancelled, not committed.
   * Committing here would record the first part of a drag as an undo step of its own, and a
   * second press of the same contact would make a second one.
   */
  private readonly onLostCapture = (e: PointerEvent) => {
    if (this.gesture && e.pointerId === this.gesture.pointerId) this.finish(e.buttons === 0, e);
  };

  /** Ends the gesture: commits it (recording an undo step) or puts everything back. */
  private finish(commit: boolean, e?: PointerEvent): void {
    const g = this.gesture;
    if (!g) return;
    this.gesture = null;
    this.host.editor.gestureActive = false;
    this.viewer.controls.enabled = true;
    try {
      if (this.canvas.hasPointerCapture(g.pointerId)) this.canvas.releasePointerCapture(g.pointerId);
    } catch {
      // Nothing captured.
    }
    const state = this.current;
    if (state && (g.kind === 'group' || g.kind === 'translate') && g.moved) {
      const deformer = state.scene.deformer;
      if (!commit) deformer.pose.restore(g.before);
      deformer.endDrag();
      this.viewer.requestFrame();
      if (!commit) this.host.note('Drag cancelled.');
      else if (this.host.editor.recordPose(g.kind === 'group' ? 'group drag' : 'vertex drag', g.before))
        this.host.note(`Moved ${g.indices.length} cage vert${g.indices.length === 1 ? 'ex' : 'ices'} (Ctrl+Z to undo).`);
      this.queueIdleUpdate();
    } else if (state && g.kind === 'box' && commit && e) {
      this.selectBox(state, g, e);
    }
    this.box.hidden = true;
    this.showCursor();
  }

  /** Drops a gesture of a scene that is gone (no deformer calls: that deformer is disposed). */
  private abandonGesture(): void {
    if (!this.gesture) return;
    this.gesture = null;
    this.host.editor.gestureActive = false;
    this.viewer.controls.enabled = true;
    this.box.hidden = true;
  }

  private selectBox(state: SceneState, g: BoxGesture, e: PointerEvent): void {
    if (!g.moved) {
      const v = state.picker.markerAt(e.clientX, e.clientY);
      if (v < 0) return;
      state.selection = toggled(state.selection, v);
    } else {
      if (!state.scene.cageView.object.visible) return;
      const inside = verticesInRect(state.picker.projectCage(), { x0: g.x, y0: g.y, x1: e.clientX, y1: e.clientY });
      state.selection = united(state.selection, inside);
    }
    this.host.note(`Selection: ${state.selection.length} cage vertices.`);
    this.highlight(state);
  }

  private showBox(g: BoxGesture, x: number, y: number): void {
    // The rectangle's style strings are the only allocation of a box-selection move.
    const style = this.box.style;
    style.left = Math.min(g.x, x) + 'px';
    style.top = Math.min(g.y, y) + 'px';
    style.width = Math.abs(x - g.x) + 'px';
    style.height = Math.abs(y - g.y) + 'px';
    this.box.hidden = false;
  }

  private hover(e: PointerEvent): void {
    const state = this.current;
    if (e.buttons !== 0 || e.target !== this.canvas || !state || state.scene !== this.host.scene()) return;
    // Markers only (no occlusion test), so hovering never triggers a refit.
    this.overVertex = state.picker.nearestMarker(e.clientX, e.clientY) >= 0;
    this.showCursor();
  }

  private showCursor(): void {
    const s = this.cursorState;
    s.mode = this.keys.mode;
    s.dragging = this.dragging;
    s.boxSelecting = this.gesture?.kind === 'box';
    s.overVertex = this.overVertex;
    this.cursor.show(s);
  }

  // ---- keyboard --------------------------------------------------------------------------

  private readonly onKeyDown = (e: KeyboardEvent) => {
    if (isTextEntry(e.target) || inDialog(e.target)) return;
    const shortcut = shortcutOf(e);
    if (shortcut) {
      if (shortcut !== 'escape') e.preventDefault();
      if (e.repeat && shortcut !== 'undo' && shortcut !== 'redo') return;
      if (shortcut === 'undo') this.host.editor.undo();
      else if (shortcut === 'redo') this.host.editor.redo();
      else if (shortcut === 'help') this.help.toggle();
      else this.escape();
      return;
    }
    if (this.keys.keyDown(e)) this.modeChanged();
  };

  private readonly onKeyUp = (e: KeyboardEvent) => {
    if (this.keys.keyUp(e)) this.modeChanged();
  };

  private readonly onBlur = () => {
    this.keys.releaseAll();
    this.modeChanged();
  };

  private escape(): void {
    if (this.gesture) {
      this.finish(false);
      return;
    }
    if (this.help.shown) {
      this.help.hide();
      return;
    }
    const state = this.state();
    if (!state || (state.joint === null && state.selection.length === 0)) return;
    state.joint = null;
    state.selection = [];
    this.highlight(state);
    this.host.note('Joint and selection cleared.');
  }

  private modeChanged(): void {
    this.toolbar.showMode(this.keys.mode);
    this.showCursor();
  }

  dispose(): void {
    const container = this.viewer.container;
    container.removeEventListener('pointerdown', this.onPointerDown, { capture: true });
    container.removeEventListener('pointermove', this.onPointerMove, { capture: true });
    container.removeEventListener('pointerup', this.onPointerUp, { capture: true });
    container.removeEventListener('pointercancel', this.onPointerCancel, { capture: true });
    this.canvas.removeEventListener('lostpointercapture', this.onLostCapture);
    window.removeEventListener('keydown', this.onKeyDown, { capture: true });
    window.removeEventListener('keyup', this.onKeyUp, { capture: true });
    window.removeEventListener('blur', this.onBlur);
    this.current?.picker.dispose();
    this.help.dispose();
    this.toolbar.dispose();
    this.box.remove();
  }
}

/** Keys pressed in a modal dialog (e.g. the file-role question) belong to it. */
function inDialog(target: EventTarget | null): boolean {
  const element = target as Element | null;
  return typeof element?.closest === 'function' && element.closest('dialog') !== null;
}
