// The transform gizmo on the selection: three.js TransformControls (move / turn / scale handles,
// world or view axes) on a stand-in object placed at the pivot. A drag of a handle is an
// affine edit (affine_edit.ts): with W₀, W₁ the stand-in's world matrix at the press and now,
//   v' = W₁ W₀⁻¹ v,   i.e. M = linear part of W₁ W₀⁻¹ and t = 0 (turn, scale);
//   M = I and t = position₁ − position₀ (move, so a drag along one arrow changes one coordinate);
// spread to soft neighbours and mirror partners like every edit, and one undo step. Ctrl held
// snaps (the panel's steps). The handles are drawn larger on coarse (touch) pointers.
import * as THREE from 'three';
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import type { PoseEditor } from '../pose_editor';
import type { Viewer } from '../viewer';
import { AffineEdit } from './affine_edit';
import { identityAffine } from './modal_transform';
import { pivotPoint, type PoseTools } from './pose_tools';
import type { ModalTarget } from './modal_gesture';
import type { HandleState } from './scene_handles';

export interface GizmoHost {
  readonly viewer: Viewer;
  readonly editor: PoseEditor;
  readonly tools: PoseTools;
  /** The shown scene's handles (no allocation: refresh runs on every stretch slider event). */
  state(): HandleState | null;
  /** What an edit of the shown scene's selection needs, or null. */
  target(): ModalTarget | null;
  note(text: string): void;
  showRadius(pivot: ArrayLike<number> | null, radius: number): void;
  /** A gizmo edit ended (committed or not): picking refits, the selection's pivot moved. */
  edited(): void;
}

const LABELS = { translate: 'gizmo move', rotate: 'gizmo turn', scale: 'gizmo scale' } as const;

export class TransformGizmo {
  readonly controls: TransformControls;
  private readonly handle = new THREE.Object3D();
  private edit: AffineEdit | null = null;
  private cancelled = false;
  private connected = false;
  private snapping = false;
  private readonly start = new THREE.Matrix4();
  private readonly relative = new THREE.Matrix4();
  private readonly startPosition = new THREE.Vector3();
  private readonly affine = identityAffine();
  private readonly ndc = new THREE.Vector2();
  private readonly pivot: [number, number, number] = [0, 0, 0];

  constructor(private readonly host: GizmoHost) {
    const viewer = host.viewer;
    this.controls = new TransformControls(viewer.camera, viewer.renderer.domElement);
    this.controls.disconnect();
    this.controls.detach();
    const coarse = typeof matchMedia === 'function' && matchMedia('(pointer: coarse)').matches;
    this.controls.setSize(coarse ? 1.8 : 1.1);
    viewer.scene.add(this.handle);
    // The helper joins the scene only while the gizmo is shown: its updateMatrixWorld runs every
    // frame whether it is visible or not.
    this.controls.addEventListener('change', () => viewer.requestFrame());
    this.controls.addEventListener('dragging-changed', (e) => (viewer.controls.enabled = !e.value));
    this.controls.addEventListener('mouseDown', () => this.begin());
    this.controls.addEventListener('objectChange', () => this.changed());
    this.controls.addEventListener('mouseUp', () => this.end());
  }

  get dragging(): boolean {
    return this.edit !== null;
  }

  /** Shows the gizmo at the selection's pivot (or hides it: gizmo off, no selection, mid-drag keeps it). */
  refresh(): void {
    if (this.edit) return;
    const settings = this.host.tools.settings;
    const state = settings.gizmo === 'off' ? null : this.host.state();
    if (settings.gizmo === 'off' || !state || state.selection.length === 0) {
      if (!this.connected) return;
      this.controls.disconnect();
      this.connected = false;
      this.controls.detach();
      this.controls.getHelper().removeFromParent();
      this.host.viewer.requestFrame();
      return;
    }
    const p = pivotPoint(settings.pivot, state.scene.deformer.pose.display, state.selection, state.joint, state.active, this.pivot);
    this.handle.position.set(p[0], p[1], p[2]);
    this.handle.scale.set(1, 1, 1);
    if (settings.gizmoSpace === 'view') this.handle.quaternion.copy(this.host.viewer.camera.quaternion);
    else this.handle.quaternion.identity();
    this.handle.updateMatrixWorld();
    this.controls.setMode(settings.gizmo);
    this.controls.setSpace(settings.gizmoSpace === 'view' ? 'local' : 'world');
    this.controls.attach(this.handle);
    if (!this.controls.getHelper().parent) this.host.viewer.scene.add(this.controls.getHelper());
    if (!this.connected) this.controls.connect(this.host.viewer.renderer.domElement);
    this.connected = true;
    this.host.viewer.requestFrame();
  }

  /** Whether a press at (x, y) lands on a gizmo handle (then the gizmo takes it). */
  hits(clientX: number, clientY: number): boolean {
    if (!this.connected || !this.controls.object) return false;
    const rect = this.host.viewer.renderer.domElement.getBoundingClientRect();
    this.ndc.set(((clientX - rect.left) / rect.width) * 2 - 1, 1 - ((clientY - rect.top) / rect.height) * 2);
    this.controls.pointerHover(this.ndc as unknown as Parameters<TransformControls['pointerHover']>[0]);
    return this.controls.axis !== null;
  }

  /** Ctrl held or released: snapping on or off. */
  snap(on: boolean): void {
    if (on === this.snapping) return; // per pointer event: nothing to do unless Ctrl changed
    this.snapping = on;
    const s = this.host.tools.settings;
    this.controls.setTranslationSnap(on ? s.snapMove : null);
    this.controls.setRotationSnap(on ? THREE.MathUtils.degToRad(s.snapDegrees) : null);
    this.controls.setScaleSnap(on ? 0.1 : null);
  }

  /** Esc during a gizmo drag: the pose goes back; the rest of the drag is ignored. */
  cancel(): boolean {
    if (!this.edit) return false;
    this.edit.cancel();
    this.cancelled = true;
    this.host.editor.gestureActive = false;
    this.host.showRadius(null, 0);
    this.host.note('Gizmo drag cancelled.');
    this.host.viewer.requestFrame();
    return true;
  }

  private begin(): void {
    const target = this.host.target();
    if (!target || target.selection.length === 0) return;
    this.handle.updateMatrixWorld();
    this.start.copy(this.handle.matrixWorld).invert();
    this.startPosition.copy(this.handle.position);
    const tools = this.host.tools;
    const pivot = [this.handle.position.x, this.handle.position.y, this.handle.position.z];
    this.edit = new AffineEdit(target.deformer, tools.spread(target.toolScene, target.deformer.pose.display, target.selection), pivot);
    this.cancelled = false;
    this.host.editor.gestureActive = true;
  }

  private changed(): void {
    const edit = this.edit;
    if (!edit || this.cancelled) return;
    const m = this.affine.m, t = this.affine.t;
    if (this.controls.mode === 'translate') {
      m.fill(0);
      m[0] = m[4] = m[8] = 1;
      t[0] = this.handle.position.x - this.startPosition.x;
      t[1] = this.handle.position.y - this.startPosition.y;
      t[2] = this.handle.position.z - this.startPosition.z;
    } else {
      this.handle.updateMatrixWorld();
      const e = this.relative.multiplyMatrices(this.handle.matrixWorld, this.start).elements; // column-major
      m[0] = e[0], m[1] = e[4], m[2] = e[8];
      m[3] = e[1], m[4] = e[5], m[5] = e[9];
      m[6] = e[2], m[7] = e[6], m[8] = e[10];
      t.fill(0);
    }
    edit.apply(this.affine);
    this.host.showRadius(edit.pivot, this.host.tools.settings.softRadius);
    this.host.viewer.requestFrame();
  }

  private end(): void {
    const edit = this.edit;
    this.edit = null;
    if (!edit) return;
    this.host.showRadius(null, 0);
    if (!this.cancelled) {
      this.host.editor.gestureActive = false;
      const label = LABELS[this.controls.mode];
      if (edit.commit(this.host.editor, label)) this.host.note(`${label}: ${edit.spread.indices.length} cage vertices (Ctrl+Z to undo).`);
    }
    this.cancelled = false;
    this.host.edited();
    this.refresh();
  }

  dispose(): void {
    this.controls.disconnect();
    this.controls.getHelper().removeFromParent();
    this.handle.removeFromParent();
    this.controls.dispose();
  }
}
