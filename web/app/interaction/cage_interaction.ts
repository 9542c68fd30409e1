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
}

export class CageInteraction {
  readonly modes = new ModeKeys();
  readonly widgets: HandleWidgets;
  private readonly handles: SceneHandles;
  private readonly gestures: PointerGestures;
  /** Where the keyboard's hold rows (J, S) go. */
  readonly holds: HeldModes;

  constructor(private readonly host: InteractionHost) {
    const viewer = host.viewer;
    this.handles = new SceneHandles({
      viewer,
      scene: () => host.scene(),
      sceneLeft: () => this.gestures.abandon(),
      gestureActive: () => this.gestures.active,
      selectionChanged: (selection) => host.selectionChanged?.(selection),
    });
    this.widgets = new HandleWidgets(viewer.renderer.domElement, {
      toggleMode: (mode) => {
        this.modes.toggleLatch(mode);
        this.modeChanged();
      },
      undo: () => host.editor.undo(),
      redo: () => host.editor.redo(),
    });
    this.gestures = new PointerGestures({ viewer, editor: host.editor, handles: this.handles, widgets: this.widgets, modes: this.modes, note: (text) => host.note(text) });
    const modes = this.modes;
    this.holds = {
      press: (mode: HeldMode) => {
        modes.press(mode);
        this.modeChanged();
      },
      release: (mode: HeldMode) => {
        modes.release(mode);
        this.modeChanged();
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

  /** Whether a pointer gesture is in progress (Esc cancels it). */
  get gestureActive(): boolean {
    return this.gestures.active;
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
  }

  // ---- actions of the keymap -------------------------------------------------------------

  /** Esc during a gesture: the cage goes back to where it was at the press. */
  cancelGesture(): void {
    this.gestures.cancel();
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
    this.gestures.dispose();
    this.handles.dispose();
    this.widgets.dispose();
  }
}
