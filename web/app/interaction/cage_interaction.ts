// Wires pointer input to the cage's handles, and offers the keyboard's handle actions (the rows
// of keys/keymap.ts): joint and group handles, vertex and group drags, box selection, undo/redo,
// help. Each job has its file: the shown scene's handles and picking (scene_handles.ts), the
// pointer-gesture state machine (pointer_gestures.ts), the page elements (handle_widgets.ts),
// the held J / S modes (keyboard_modes.ts).
import type { Viewer } from '../viewer';
import type { PoseEditor } from '../pose_editor';
import type { HeldMode } from '../keys/keymap';
import type { HeldModes } from '../keys/keyboard';
import type { Pick } from './picking';
import { ModeKeys } from './keyboard_modes';
import { HandleWidgets } from './handle_widgets';
import { PointerGestures } from './pointer_gestures';
import { SceneHandles, type EditableScene } from './scene_handles';
import { PoseToolInput } from './pose_tool_input';
import type { PoseToolSettings, PoseTools } from './pose_tools';
import type { ModalKind } from './modal_transform';
import type { KeyInput } from '../keys/chord';

export type { EditableScene } from './scene_handles';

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
  /** The posing tools' settings changed from the view (the wheel set the soft radius): show them. */
  toolSettingsShown?(): void;
}

export class CageInteraction {
  readonly modes = new ModeKeys();
  readonly widgets: HandleWidgets;
  private readonly handles: SceneHandles;
  private readonly gestures: PointerGestures;
  /** Posing tools: modal G/R/S, gizmo, mirror, soft selection (their listeners come first). */
  private readonly posing: PoseToolInput;
  /** Where the keyboard's hold rows (J, S) go. */
  readonly holds: HeldModes;

  constructor(private readonly host: InteractionHost) {
    const viewer = host.viewer;
    this.handles = new SceneHandles({
      viewer,
      scene: () => host.scene(),
      sceneLeft: () => this.gestures.abandon(),
      gestureActive: () => this.gestures.active || this.posing.transforming,
      selectionChanged: (selection) => {
        host.selectionChanged?.(selection);
        this.posing.refresh();
      },
      sceneEntered: (state) => {
        this.posing.refresh();
        if (this.tools.settings.mirror !== 'off') host.note(this.tools.mirrorSummary(state.toolScene));
      },
    });
    this.widgets = new HandleWidgets(viewer.renderer.domElement, {
      toggleMode: (mode) => {
        this.modes.toggleLatch(mode);
        this.modeChanged();
      },
      undo: () => host.editor.undo(),
      redo: () => host.editor.redo(),
    });
    // Before the handle gestures: the posing tools' capture listeners must see a press first.
    this.posing = new PoseToolInput({
      viewer, editor: host.editor, handles: this.handles, modes: this.modes,
      note: (text) => host.note(text),
      gestureActive: () => this.gestures.active,
      settingsShown: () => host.toolSettingsShown?.(),
    });
    this.gestures = new PointerGestures({
      viewer, editor: host.editor, handles: this.handles, widgets: this.widgets, modes: this.modes, tools: this.posing.tools,
      claims: (e) => this.posing.claims(e),
      note: (text) => host.note(text),
    });
    const modes = this.modes;
    this.holds = {
      press: (mode: HeldMode) => {
        modes.press(mode);
        if (mode === 'group') this.posing.groupKeyDown();
        this.modeChanged();
      },
      release: (mode: HeldMode) => {
        modes.release(mode);
        this.modeChanged();
        if (mode === 'group') this.posing.groupKeyUp();
      },
      releaseAll: () => {
        modes.releaseAll();
        this.modeChanged();
      },
    };
  }

  // ---- state read by the app, the keyboard and the automation hook -----------------------

  get joint(): number | null {
    return this.handles.state()?.joint ?? null;
  }

  get selection(): number[] {
    return [...(this.handles.state()?.selection ?? [])];
  }

  /** The last press's pick (point and cage vertex), or null. */
  get lastPick(): Pick | null {
    return this.handles.lastPick;
  }

  get dragging(): boolean {
    return this.gestures.dragging;
  }

  /** Whether a pointer gesture or a gizmo drag is in progress (Esc cancels it). */
  get gestureActive(): boolean {
    return this.gestures.active || this.posing.gizmo.dragging;
  }

  // ---- posing tools ----------------------------------------------------------------------

  /** Mirror, soft selection, pivot and gizmo settings (the panel edits them in place). */
  get tools(): PoseTools {
    return this.posing.tools;
  }

  /** Whether a modal G / R / S is running (the keymap's modalTransform condition). */
  get modalTransform(): boolean {
    return this.posing.modal.active;
  }

  /** Whether G / R can start: vertices are selected, the pointer is over the view, nothing else runs. */
  get canTransform(): boolean {
    return this.posing.canBegin;
  }

  /** G / R (and a tapped S): a modal transform of the selection from the pointer. */
  beginTransform(kind: ModalKind): boolean {
    return this.posing.begin(kind);
  }

  /** A key of a running modal transform: an axis (X / Y / Z, Shift: exclude) or a typed character. */
  transformKey(e: KeyInput): void {
    this.posing.modal.keyDown(e as KeyboardEvent);
  }

  /** Enter (apply) or Esc (cancel) during a modal transform. */
  endTransform(apply: boolean): void {
    this.posing.modal.finish(apply);
    this.handles.queueIdleUpdate();
    this.posing.refresh();
  }

  /** The settings changed in the panel: the gizmo follows; the mirror pairing is reported. */
  /** Replaces the posing tools' settings (a restored session's) and shows them. */
  setToolSettings(settings: PoseToolSettings): void {
    Object.assign(this.tools.settings, settings);
    this.host.toolSettingsShown?.();
    this.posing.refresh();
  }

  toolsChanged(): void {
    const state = this.handles.state();
    this.posing.refresh();
    if (!state) return;
    const s = this.tools.settings;
    this.host.note(this.tools.mirrorSummary(state.toolScene) + (s.softRadius > 0 ? ` Soft radius ${s.softRadius}, ${s.falloff}.` : ''));
  }

  /** The mirror partner of each cage vertex (a copy), or null with mirror off. */
  mirrorPartners(): Int32Array | null {
    const state = this.handles.state();
    return state ? (this.tools.mirrorPairs(state.toolScene)?.partner.slice() ?? null) : null;
  }

  /** The gizmo handle under the pointer (three.js's name for it), or null. */
  get gizmoAxis(): string | null {
    return this.posing.gizmo.controls.axis;
  }

  /** Whether a joint is set or cage vertices are selected (Esc clears them). */
  get hasHandles(): boolean {
    return this.handles.any;
  }

  /** Selects these cage vertices (edit cage mode's topology edits on a selection; the automation hook). */
  select(vertices: readonly number[]): void {
    this.handles.select(vertices);
  }

  /** A new mesh or cage is shown: handles and picking belong to the old one. */
  sceneChanged(): void {
    this.handles.state();
  }

  /** The pose changed outside a gesture (undo, reset, a link): refit picking when idle. */
  poseChanged(): void {
    this.handles.queueIdleUpdate();
    this.posing.refresh();
  }

  // ---- actions of the keymap -------------------------------------------------------------

  /** Esc during a gesture: the cage goes back to where it was at the press. */
  cancelGesture(): void {
    if (!this.posing.cancelGizmo()) this.gestures.cancel();
  }

  /** Esc with handles set: clears the joint and the selection. */
  clearHandles(): void {
    if (this.handles.clear()) this.host.note('Joint and selection cleared.');
  }

  private modeChanged(): void {
    this.widgets.showMode(this.modes.mode);
    this.gestures.showCursor();
  }

  dispose(): void {
    this.posing.dispose();
    this.gestures.dispose();
    this.handles.dispose();
    this.widgets.dispose();
  }
}
