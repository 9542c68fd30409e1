// Pointer and keyboard input of the posing tools (the keys are rows of keys/keymap.ts; this file
// carries them out): the modal G / R / S transform (modal_gesture.ts), the gizmo
// (transform_gizmo.ts), the soft radius drawn while an edit uses it. Its capture listeners on
// the viewport are added before the handle gestures' (pointer_gestures.ts), so while a modal
// transform runs a press applies or cancels it and reaches nothing else; a press on a gizmo
// handle is left to the gizmo (claims()).
//   S tapped (pressed and released with no press in between) starts a modal scale; S held with
//   a click or drag stays the seed's group gesture.
import type { PoseEditor } from '../pose_editor';
import type { Viewer } from '../viewer';
import type { ModeKeys } from './keyboard_modes';
import type { HandleState, SceneHandles } from './scene_handles';
import { ModalGesture, type ModalTarget } from './modal_gesture';
import type { ModalKind } from './modal_transform';
import { PoseTools } from './pose_tools';
import { SoftRadiusView } from './soft_radius_view';
import { TransformGizmo } from './transform_gizmo';

export interface PoseToolHost {
  readonly viewer: Viewer;
  readonly editor: PoseEditor;
  readonly handles: SceneHandles;
  readonly modes: ModeKeys;
  note(text: string): void;
  /** Whether a handle gesture (drag, box selection) is in progress. */
  gestureActive(): boolean;
  /** The tools' settings changed from the view (the wheel set the soft radius). */
  settingsShown?(): void;
}

export class PoseToolInput {
  readonly tools = new PoseTools();
  readonly modal: ModalGesture;
  readonly gizmo: TransformGizmo;
  private readonly radiusView: SoftRadiusView;
  /** The pointer's last position over the view (a modal G/R/S starts there). */
  private pointerX = NaN;
  private pointerY = NaN;
  /** S went down and no press came yet: its release is a tap. */
  private sTap = false;
  /** A right-button press ended a modal transform: its context menu is not shown. */
  private swallowMenu = false;

  constructor(private readonly host: PoseToolHost) {
    const viewer = host.viewer;
    this.radiusView = new SoftRadiusView(viewer.camera);
    viewer.scene.add(this.radiusView.object);
    const showRadius = (pivot: ArrayLike<number> | null, radius: number) => {
      this.radiusView.show(pivot, radius);
      viewer.requestFrame();
    };
    const note = (text: string) => host.note(text);
    this.modal = new ModalGesture({ viewer, editor: host.editor, tools: this.tools, note, showRadius });
    this.gizmo = new TransformGizmo({
      viewer, editor: host.editor, tools: this.tools, note, showRadius,
      state: () => host.handles.state(),
      target: () => {
        const state = host.handles.state();
        return state ? this.target(state) : null;
      },
      edited: () => host.handles.queueIdleUpdate(),
    });
    const container = viewer.container;
    container.addEventListener('pointerdown', this.onPointerDown, { capture: true });
    container.addEventListener('pointermove', this.onPointerMove, { capture: true });
    container.addEventListener('pointerleave', this.onPointerLeave);
    container.addEventListener('wheel', this.onWheel, { capture: true, passive: false });
    container.addEventListener('contextmenu', this.onContextMenu, { capture: true });
  }

  /** A modal G/R/S or a gizmo drag is in progress. */
  get transforming(): boolean {
    return this.modal.active || this.gizmo.dragging;
  }

  /** Whether a press is the posing tools' (a gizmo handle under it): the handle gestures leave it alone. */
  claims(e: PointerEvent): boolean {
    return this.modal.active || (this.host.modes.mode === 'none' && !e.shiftKey && this.gizmo.hits(e.clientX, e.clientY));
  }

  /** Starts a modal G / R / S at the pointer's last position over the view; false when it cannot. */
  begin(kind: ModalKind): boolean {
    const state = this.host.handles.state();
    if (!state || this.host.gestureActive() || this.transforming || !this.pointerOverView()) return false;
    state.scene.deformer.flush();
    return this.modal.begin(kind, this.target(state), this.pointerX, this.pointerY);
  }

  /** Whether G / R could start now (the keymap's condition). */
  get canBegin(): boolean {
    const state = this.host.handles.tracked;
    return !!state && state.selection.length > 0 && !this.host.gestureActive() && !this.transforming && this.pointerOverView();
  }

  /** The S key went down (the hold row): a tap, unless a press comes before it goes up. */
  groupKeyDown(): void {
    this.sTap = !this.modal.active;
  }

  /** The S key went up: after a tap, a modal scale of the selection. */
  groupKeyUp(): void {
    const tap = this.sTap;
    this.sTap = false;
    if (tap && this.host.modes.mode === 'none' && this.host.handles.tracked?.selection.length) this.begin('scale');
  }

  /** The selection, the pose or the settings changed: the gizmo moves to the new pivot. */
  refresh(): void {
    this.gizmo.refresh();
  }

  /** Cancels a gizmo drag (Esc); false when there is none. */
  cancelGizmo(): boolean {
    return this.gizmo.cancel();
  }

  private target(state: HandleState): ModalTarget {
    return {
      deformer: state.scene.deformer,
      toolScene: state.toolScene,
      selection: state.selection,
      joint: state.joint,
      active: state.active,
      ray: (x, y) => state.picker.ray(x, y),
    };
  }

  private pointerOverView(): boolean {
    if (!Number.isFinite(this.pointerX)) return false;
    const r = this.host.viewer.renderer.domElement.getBoundingClientRect();
    return this.pointerX >= r.left && this.pointerX < r.right && this.pointerY >= r.top && this.pointerY < r.bottom;
  }

  private readonly onPointerDown = (e: PointerEvent) => {
    this.sTap = false;
    if (!this.modal.active) return;
    // Left applies, any other button cancels; nothing else sees the press.
    e.stopImmediatePropagation();
    e.preventDefault();
    this.swallowMenu = e.button !== 0;
    this.modal.pointerDown(e.button);
    this.host.handles.queueIdleUpdate();
    this.gizmo.refresh();
  };

  private readonly onPointerMove = (e: PointerEvent) => {
    if (!e.isPrimary) return;
    this.pointerX = e.clientX;
    this.pointerY = e.clientY;
    this.gizmo.snap(e.ctrlKey);
    if (!this.modal.active) return;
    e.stopImmediatePropagation();
    this.modal.pointerMove(e.clientX, e.clientY);
  };

  private readonly onPointerLeave = () => {
    if (!this.modal.active) this.pointerX = this.pointerY = NaN;
  };

  private readonly onWheel = (e: WheelEvent) => {
    if (!this.modal.active) return;
    e.preventDefault();
    e.stopImmediatePropagation();
    this.modal.wheel(e.deltaY);
    this.host.settingsShown?.();
  };

  private readonly onContextMenu = (e: Event) => {
    if (!this.modal.active && !this.swallowMenu) return;
    this.swallowMenu = false;
    e.preventDefault();
    e.stopPropagation();
  };

  dispose(): void {
    const container = this.host.viewer.container;
    container.removeEventListener('pointerdown', this.onPointerDown, { capture: true });
    container.removeEventListener('pointermove', this.onPointerMove, { capture: true });
    container.removeEventListener('pointerleave', this.onPointerLeave);
    container.removeEventListener('wheel', this.onWheel, { capture: true });
    container.removeEventListener('contextmenu', this.onContextMenu, { capture: true });
    this.gizmo.dispose();
    this.radiusView.dispose();
  }
}
