// The modal G / R / S transform of the selection (Blender's convention), as events arrive:
//   G, R (key down), S (tapped: released with no press while held) start it, with the pointer
//   over the view; it follows the pointer from there.
//   X / Y / Z lock to the world axis (again: the view-aligned axis, a third time: free);
//   Shift+X / Y / Z exclude that axis. Digits, '.', '-' and Backspace type an exact amount
//   (units, degrees, factor), shown in the status line as typed.
//   Enter or a left click applies (one undo step); Esc or a right click cancels (bit for bit).
//   The wheel grows or shrinks the soft-selection radius.
// The math is modal_transform.ts; the spread to soft neighbours and mirror partners edit_spread.ts.
import type * as THREE from 'three';
import type { Deformer } from '../deformer';
import type { PoseEditor } from '../pose_editor';
import type { Viewer } from '../viewer';
import { AffineEdit } from './affine_edit';
import { ModalTransform, type ModalKind } from './modal_transform';
import { pivotPoint, radiusAfterWheel, type PoseTools, type ToolScene } from './pose_tools';
import type { Vec3 } from './joint_group_selection';

/** What a modal transform edits: the shown scene's deformer and selection. */
export interface ModalTarget {
  readonly deformer: Deformer;
  readonly toolScene: ToolScene;
  readonly selection: readonly number[];
  readonly joint: number | null;
  readonly active: number | null;
  ray(clientX: number, clientY: number): THREE.Ray;
}

export interface ModalHost {
  readonly viewer: Viewer;
  readonly editor: PoseEditor;
  readonly tools: PoseTools;
  note(text: string): void;
  /** The soft radius to draw about the pivot (0: none), or null to hide it. */
  showRadius(pivot: ArrayLike<number> | null, radius: number): void;
}

const LABELS: Record<ModalKind, string> = { move: 'move', rotate: 'turn', scale: 'scale' };
const DONE: Record<ModalKind, string> = { move: 'Moved', rotate: 'Turned', scale: 'Scaled' };
const AXIS_KEYS: Record<string, 0 | 1 | 2> = { x: 0, y: 1, z: 2 };

export class ModalGesture {
  private transform: ModalTransform | null = null;
  private edit: AffineEdit | null = null;
  private target: ModalTarget | null = null;
  private noteQueued = false;

  constructor(private readonly host: ModalHost) {}

  get active(): boolean {
    return this.transform !== null;
  }

  /**
   * Starts a modal transform of the target's selection with the pointer at (x, y).
   * @returns false (with a note) when there is nothing to transform
   */
  begin(kind: ModalKind, target: ModalTarget, x: number, y: number): boolean {
    if (this.transform) return false;
    if (target.selection.length === 0) {
      this.host.note(`Select cage vertices first (Shift + drag a rectangle, or hold S and click), then press ${kind === 'move' ? 'G' : kind === 'rotate' ? 'R' : 'S'}.`);
      return false;
    }
    const tools = this.host.tools;
    const display = target.deformer.pose.display;
    const pivot = pivotPoint(tools.settings.pivot, display, target.selection, target.joint, target.active);
    const camera = this.host.viewer.camera;
    camera.updateMatrixWorld();
    const e = camera.matrixWorld.elements;
    const axes: Vec3[] = [[e[0], e[1], e[2]], [e[4], e[5], e[6]], [-e[8], -e[9], -e[10]]];
    const ray = target.ray(x, y);
    this.target = target;
    this.transform = new ModalTransform(kind, pivot, axes, [ray.origin.x, ray.origin.y, ray.origin.z], [ray.direction.x, ray.direction.y, ray.direction.z]);
    this.edit = new AffineEdit(target.deformer, tools.spread(target.toolScene, display, target.selection), pivot);
    this.host.editor.gestureActive = true;
    this.show();
    return true;
  }

  /** A key while active: true when it was the modal's (the caller then stops it). */
  keyDown(e: KeyboardEvent): boolean {
    const t = this.transform;
    if (!t) return false;
    if (e.ctrlKey || e.metaKey || e.altKey) return true; // no undo or other shortcut mid-transform
    const axis = AXIS_KEYS[e.key.toLowerCase()];
    if (axis !== undefined) {
      if (!e.repeat) t.axisKey(axis, e.shiftKey);
    } else if (e.key === 'Enter') {
      this.finish(true);
      return true;
    } else if (e.key === 'Escape') {
      this.finish(false);
      return true;
    } else if (!t.typeKey(e.key)) {
      return true; // every other key is swallowed while transforming
    }
    this.show();
    return true;
  }

  pointerMove(x: number, y: number): void {
    const t = this.transform, target = this.target;
    if (!t || !target) return;
    const r = target.ray(x, y);
    t.pointer(r.origin, r.direction);
    this.show();
  }

  /** A press while active: left applies, any other button cancels. */
  pointerDown(button: number): void {
    this.finish(button === 0);
  }

  /** Wheel while active: the soft radius grows (wheel up) or shrinks. */
  wheel(deltaY: number): void {
    const target = this.target, edit = this.edit;
    if (!this.transform || !target || !edit) return;
    const tools = this.host.tools;
    const floor = tools.meanEdge(target.toolScene) / 8;
    tools.settings.softRadius = radiusAfterWheel(tools.settings.softRadius, deltaY < 0 ? 1 : -1, floor);
    edit.respread(tools.spread(target.toolScene, edit.source, target.selection));
    this.show();
  }

  /** Applies (one undo step) or cancels (the pose exactly as before). */
  finish(commit: boolean): void {
    const t = this.transform, edit = this.edit;
    if (!t || !edit) return;
    this.transform = this.edit = this.target = null;
    this.host.editor.gestureActive = false;
    this.host.showRadius(null, 0);
    const count = edit.spread.indices.length;
    if (!commit) {
      edit.cancel();
      this.host.note(`${capital(LABELS[t.kind])} cancelled.`);
    } else if (edit.commit(this.host.editor, LABELS[t.kind])) {
      this.host.note(`${DONE[t.kind]} ${count} cage vert${count === 1 ? 'ex' : 'ices'} (Ctrl+Z to undo).`);
    } else {
      this.host.note(`${capital(LABELS[t.kind])}: nothing moved.`);
    }
    this.host.viewer.requestFrame();
  }

  private show(): void {
    const t = this.transform, edit = this.edit;
    if (!t || !edit) return;
    edit.apply(t.affine);
    this.host.showRadius(edit.pivot, this.host.tools.settings.softRadius);
    this.host.viewer.requestFrame();
    if (this.noteQueued) return;
    this.noteQueued = true;
    requestAnimationFrame(this.writeNote);
  }

  private readonly writeNote = () => {
    this.noteQueued = false;
    const t = this.transform, edit = this.edit;
    if (!t || !edit) return;
    const c = t.constraint;
    const along = c ? `${c.exclude ? 'not ' : ''}${c.frame === 'view' ? 'view ' : ''}${'XYZ'[c.axis]}` : 'free';
    const unit = t.kind === 'rotate' ? '°' : t.kind === 'scale' ? '×' : '';
    const amount = t.typed !== '' ? `[${t.typed}]` : t.amount.toFixed(t.kind === 'rotate' ? 1 : 4);
    const tools = this.host.tools.settings;
    const extra = [
      edit.spread.softCount > 0 ? `soft ${edit.spread.softCount} (radius ${tools.softRadius.toPrecision(3)}, ${tools.falloff})` : '',
      tools.mirror !== 'off' ? `mirror ${tools.mirror.toUpperCase()} +${edit.spread.mirrored}` : '',
    ].filter((s) => s).join(', ');
    this.host.note(
      `${capital(LABELS[t.kind])} ${edit.spread.selectedCount} vertices, ${along}: ${amount}${unit}${extra ? ' · ' + extra : ''}` +
        ' — X/Y/Z lock, Shift excludes, type a number, Enter/click apply, Esc/right-click cancel, wheel: soft radius',
    );
  };
}

function capital(s: string): string {
  return s[0].toUpperCase() + s.slice(1);
}
