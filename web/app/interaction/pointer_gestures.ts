// The pointer-gesture state machine of the cage handles (the gestures are rows of keys/keymap.ts):
//   J + press           joint := nearest cage vertex to the pick (again on it: cleared)
//   S + press [+ drag]  selection := group around the pick; a drag turns/scales it about the joint
//   press on a marker   drag that vertex (or the selection, if it is in it) in the view plane
//   Shift + drag/click  add a rectangle to the selection / toggle one vertex
// Anything else goes to the orbit controls. Our listeners run in the capture phase on the
// viewport, so a press we take never reaches OrbitControls; controls stay disabled until release.
// A gesture ends on release (commit: one undo step), or is cancelled (pointercancel, lost
// capture while pressed, Esc): the cage goes back to where it was at the press.
import * as THREE from 'three';
import type { PoseSnapshot } from '../cage_pose';
import type { PoseEditor } from '../pose_editor';
import type { Viewer } from '../viewer';
import { growGroup, type Vec3 } from './joint_group_selection';
import { dragRotationScale, rotateScaleAboutJoint, type RotationScale } from './drag_rotation';
import { intersectRayPlane, translateVertices, viewPlaneOffset } from './vertex_drag';
import { toggled, united, verticesInRect } from './box_selection';
import type { CursorState } from './cursor';
import type { HandleWidgets } from './handle_widgets';
import type { ModeKeys } from './keyboard_modes';
import type { HandleState, SceneHandles } from './scene_handles';
import type { EditSpread } from './edit_spread';
import type { PoseTools } from './pose_tools';

export interface GestureHost {
  readonly viewer: Viewer;
  /** Records drags as undo steps; `gestureActive` tells it a drag is under way. */
  readonly editor: PoseEditor;
  readonly handles: SceneHandles;
  readonly widgets: HandleWidgets;
  readonly modes: ModeKeys;
  /** Soft selection and mirror editing spread every drag (edit_spread.ts). */
  readonly tools: PoseTools;
  /** Whether a press belongs to the posing tools (a gizmo handle): then no gesture starts. */
  claims(e: PointerEvent): boolean;
  note(text: string): void;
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
  /** The dragged vertices with their soft neighbours and mirror partners; its `out` is written. */
  spread: EditSpread;
  source: Float64Array;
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

function plural(count: number): string {
  return `${count} cage vert${count === 1 ? 'ex' : 'ices'}`;
}

export class PointerGestures {
  private gesture: Gesture | null = null;
  private readonly canvas: HTMLCanvasElement;
  // Scratch for the pointer path (see onPointerMove): reused by every event.
  private readonly rayOrigin: [number, number, number] = [0, 0, 0];
  private readonly rayDirection: [number, number, number] = [0, 0, 0];
  private readonly pointer: [number, number, number] = [0, 0, 0];
  private readonly offset: [number, number, number] = [0, 0, 0];
  private readonly turn: RotationScale = { angle: 0, scale: 1 };
  private readonly cursorState: CursorState = { mode: 'none', dragging: false, boxSelecting: false, overVertex: false };
  private noteQueued = false;
  private overVertex = false;

  constructor(private readonly host: GestureHost) {
    this.canvas = host.viewer.renderer.domElement;
    const container = host.viewer.container;
    container.addEventListener('pointerdown', this.onPointerDown, { capture: true });
    container.addEventListener('pointermove', this.onPointerMove, { capture: true });
    container.addEventListener('pointerup', this.onPointerUp, { capture: true });
    container.addEventListener('pointercancel', this.onPointerCancel, { capture: true });
    this.canvas.addEventListener('lostpointercapture', this.onLostCapture);
  }

  /** Whether a gesture (drag, box selection, a press being held) is in progress. */
  get active(): boolean {
    return this.gesture !== null;
  }

  /** Whether a drag is moving cage vertices now. */
  get dragging(): boolean {
    return this.gesture?.kind === 'group' || this.gesture?.kind === 'translate' ? this.gesture.moved : false;
  }

  /** Cancels the gesture in progress (Esc): the cage goes back to where it was at the press. */
  cancel(): void {
    this.finish(false);
  }

  private readonly onPointerDown = (e: PointerEvent) => {
    if (this.gesture) {
      // Another finger during our gesture: keep it from starting an orbit underneath.
      if (e.pointerId !== this.gesture.pointerId) e.stopPropagation();
      return;
    }
    if (e.target !== this.canvas || e.button !== 0 || !e.isPrimary || this.host.claims(e)) return;
    const state = this.host.handles.state();
    if (!state) return;
    state.scene.deformer.flush(); // pick against what is drawn
    const mode = this.host.modes.mode;
    let gesture: Gesture | null;
    if (mode === 'joint') gesture = this.pressJoint(e, state);
    else if (mode === 'group') gesture = this.pressGroup(e, state);
    else if (e.shiftKey) gesture = { kind: 'box', pointerId: e.pointerId, x: e.clientX, y: e.clientY, moved: false };
    else gesture = this.pressVertex(e, state);
    if (!gesture) return;
    e.stopPropagation();
    this.gesture = gesture;
    this.host.editor.gestureActive = true;
    this.host.viewer.controls.enabled = false;
    try {
      this.canvas.setPointerCapture(e.pointerId);
    } catch {
      // Synthetic events (automation) have no capturable pointer; the container still sees them.
    }
    this.showCursor();
  };

  private pressJoint(e: PointerEvent, state: HandleState): Gesture {
    const pick = state.picker.pick(e.clientX, e.clientY);
    this.host.handles.lastPick = pick;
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
    this.host.handles.highlight(state);
    return { kind: 'held', pointerId: e.pointerId };
  }

  private pressGroup(e: PointerEvent, state: HandleState): Gesture {
    const held: HeldGesture = { kind: 'held', pointerId: e.pointerId };
    if (state.joint === null) {
      this.host.note('Set a joint first: hold J and click a cage vertex (it turns blue), then hold S and click.');
      return held;
    }
    const display = state.scene.deformer.pose.display;
    const joint: Vec3 = [display[3 * state.joint], display[3 * state.joint + 1], display[3 * state.joint + 2]];
    const n = this.host.handles.viewDirection();
    const pick = state.picker.pick(e.clientX, e.clientY);
    this.host.handles.lastPick = pick;
    let start: Vec3 | null = pick ? pick.point : null;
    if (!start) {
      // Nothing hit: the pointer on the plane through the joint parallel to the view.
      const ray = state.picker.ray(e.clientX, e.clientY);
      start = intersectRayPlane(ray.origin.toArray() as unknown as Vec3, ray.direction.toArray() as unknown as Vec3, joint, n);
      if (!start) return held;
    }
    const group = growGroup(display, state.adjacency, state.joint, start);
    state.selection = group.vertices;
    this.host.handles.highlight(state);
    if (group.vertices.length === 0) {
      this.host.note('No cage vertex is closer to the click than the joint is. Click farther from the joint.');
      return held;
    }
    this.host.note(`Group: ${group.vertices.length} cage vertices (joint ${state.joint}). Drag with S held to turn and scale it.`);
    return this.moveGesture('group', e, state, group.vertices, start, joint, n);
  }

  private pressVertex(e: PointerEvent, state: HandleState): Gesture | null {
    const v = state.picker.markerAt(e.clientX, e.clientY);
    if (v < 0) return null;
    const display = state.scene.deformer.pose.display;
    const indices = state.selection.includes(v) ? state.selection : [v];
    const grab: Vec3 = [display[3 * v], display[3 * v + 1], display[3 * v + 2]];
    this.host.handles.lastPick = { point: grab, vertex: v, on: 'marker' };
    state.active = v;
    return this.moveGesture('translate', e, state, indices, grab, grab, this.host.handles.viewDirection());
  }

  private moveGesture(kind: 'group' | 'translate', e: PointerEvent, state: HandleState, indices: number[], start: Vec3, joint: Vec3, n: Vec3): MoveGesture {
    const deformer = state.scene.deformer;
    const source = deformer.pose.display.slice();
    return {
      kind, pointerId: e.pointerId, x: e.clientX, y: e.clientY, moved: false, n, start, joint,
      spread: this.host.tools.spread(state.toolScene, source, indices),
      source,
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
    const state = this.host.handles.state();
    if (!state) return;
    if (g.kind === 'box') {
      g.moved = true;
      this.host.widgets.showBox(g.x, g.y, e.clientX, e.clientY);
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
      rotateScaleAboutJoint(g.source, g.spread.transformed, g.joint, g.n, t, g.spread.out);
    } else {
      translateVertices(g.source, g.spread.transformed, viewPlaneOffset(g.start, g.n, origin, direction, this.offset), g.spread.out);
    }
    g.spread.finish(g.source); // soft weights, mirror partners
    const deformer = state.scene.deformer;
    if (!g.moved) {
      g.moved = true;
      deformer.beginDrag(g.spread.indices);
      this.showCursor();
    }
    deformer.pose.setDisplayedMany(g.spread.indices, g.spread.out);
    deformer.dragged();
    this.host.viewer.requestFrame();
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
    this.host.note(
      g.kind === 'group'
        ? `Turning ${g.spread.selectedCount} vertices about the joint: ${THREE.MathUtils.radToDeg(this.turn.angle).toFixed(1)}°, scale ${this.turn.scale.toFixed(3)}`
        : `Moving ${plural(g.spread.selectedCount)}`,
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
    this.release(g.pointerId);
    const state = this.host.handles.tracked;
    if (state && (g.kind === 'group' || g.kind === 'translate') && g.moved) {
      const deformer = state.scene.deformer;
      if (!commit) deformer.pose.restore(g.before);
      deformer.endDrag();
      this.host.viewer.requestFrame();
      if (!commit) this.host.note('Drag cancelled.');
      else if (this.host.editor.recordPose(g.kind === 'group' ? 'group drag' : 'vertex drag', g.before))
        this.host.note(`Moved ${plural(g.spread.indices.length)} (Ctrl+Z to undo).`);
      this.host.handles.queueIdleUpdate();
    } else if (state && g.kind === 'box' && commit && e) {
      this.selectBox(state, g, e);
    }
    this.showCursor();
  }

  /** Ends the gesture's hold on the page: editor, orbit controls, pointer capture, rectangle. */
  private release(pointerId: number): void {
    this.gesture = null;
    this.host.editor.gestureActive = false;
    this.host.viewer.controls.enabled = true;
    this.host.widgets.hideBox();
    try {
      if (this.canvas.hasPointerCapture(pointerId)) this.canvas.releasePointerCapture(pointerId);
    } catch {
      // Nothing captured.
    }
  }

  /** Drops a gesture of a scene that is gone (no deformer calls: that deformer is disposed). */
  abandon(): void {
    if (this.gesture) this.release(this.gesture.pointerId);
  }

  private selectBox(state: HandleState, g: BoxGesture, e: PointerEvent): void {
    if (!g.moved) {
      const v = state.picker.markerAt(e.clientX, e.clientY);
      if (v < 0) return;
      state.selection = toggled(state.selection, v);
      if (state.selection.includes(v)) state.active = v;
    } else {
      if (!state.scene.cageView.object.visible) return;
      const inside = verticesInRect(state.picker.projectCage(), { x0: g.x, y0: g.y, x1: e.clientX, y1: e.clientY });
      state.selection = united(state.selection, inside);
    }
    this.host.note(`Selection: ${state.selection.length} cage vertices.`);
    this.host.handles.highlight(state);
  }

  private hover(e: PointerEvent): void {
    const state = this.host.handles.tracked;
    if (e.buttons !== 0 || e.target !== this.canvas || !state || state.scene !== this.host.handles.shownScene()) return;
    // Markers only (no occlusion test), so hovering never triggers a refit.
    this.overVertex = state.picker.nearestMarker(e.clientX, e.clientY) >= 0;
    this.showCursor();
  }

  /** Shows the cursor of the mode, the gesture and the hovered marker. */
  showCursor(): void {
    const s = this.cursorState;
    s.mode = this.host.modes.mode;
    s.dragging = this.dragging;
    s.boxSelecting = this.gesture?.kind === 'box';
    s.overVertex = this.overVertex;
    this.host.widgets.showCursor(s);
  }

  dispose(): void {
    const container = this.host.viewer.container;
    container.removeEventListener('pointerdown', this.onPointerDown, { capture: true });
    container.removeEventListener('pointermove', this.onPointerMove, { capture: true });
    container.removeEventListener('pointerup', this.onPointerUp, { capture: true });
    container.removeEventListener('pointercancel', this.onPointerCancel, { capture: true });
    this.canvas.removeEventListener('lostpointercapture', this.onLostCapture);
  }
}
