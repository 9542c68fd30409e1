// The page's animation: the Animator (keys, playhead, playback), the timeline strip drawn from
// it, restoring recorded keys and the GLB exports (its keys, K / Space / Delete, are rows of
// keys/keymap.ts). The app owns the scene and the panel; this reaches them only through
// AnimationHooks.
import { AnimationError, type AnimationSettings } from '../../core/animation/key_track';
import { Animator, type AnimationState } from './animator';
import { TimelineView, type TimelineState } from './timeline_view';
import type { PoseEditor } from '../pose_editor';
import type { Scene } from '../scene_builder';
import { exportAnimationGlb, exportMessage, exportPoseGlb, type AnimationExportReport, type GlbKind } from '../exporting';
import { derivedName, downloadBytes } from '../download';
import type { BakePacing } from '../../core/gltf/bake';
import { CancelledError } from '../../core/worker_pool';
import { KeyMeshAhead } from './key_mesh_ahead';

export interface AnimationHooks {
  scene(): Scene | null;
  requestFrame(): void;
  showStretch(stretch: readonly number[]): void;
  showSettings(settings: AnimationSettings): void;
  note(text: string): void;
  warning(text: string): void;
  error(text: string): void;
  saveSoon(): void;
  /** Whether another action (open, generate, bind) is running. */
  busy(): boolean;
  /**
   * Runs `body` as the page's current action (status line, Cancel, Esc); resolves true when it
   * completed, false when it was cancelled or failed (the failure is then shown).
   */
  runTask(what: string, body: (task: ExportTask) => Promise<void>): Promise<boolean>;
}

/** The running export, as it sees the page's action. */
export interface ExportTask {
  /** Throws when the user cancelled. */
  check(): void;
  progress(text: string): void;
}

export class AnimationController {
  readonly animator: Animator;
  readonly timeline: TimelineView;
  /** The keys' meshes computed in idle time (key_mesh_ahead.ts). */
  readonly ahead: KeyMeshAhead;
  /** One state object, refilled on every change (a playback frame allocates none). */
  private readonly timelineState: TimelineState = { revision: 0, duration: 1, time: 0, playing: false, keys: [], selected: -1, onKey: false };

  constructor(editor: PoseEditor, private readonly hooks: AnimationHooks) {
    const animator = (this.animator = new Animator(editor, {
      changed: () => this.changed(),
      requestFrame: () => hooks.requestFrame(),
      showStretch: (stretch) => hooks.showStretch(stretch),
      note: (text) => hooks.note(text),
      error: (text) => hooks.error(text),
    }));
    this.ahead = new KeyMeshAhead(animator, {
      keyMeshes: () => hooks.scene()?.deformer.keyMeshes ?? null,
      threadNeeded: () => editor.gestureActive || hooks.busy() || (hooks.scene()?.deformer.dragging ?? false),
    });
    this.timeline = new TimelineView(document.body, {
      togglePlay: () => animator.togglePlay(),
      addKey: () => void animator.addKey(),
      scrub: (t) => animator.setTime(animator.snap(t)),
      selectKey: (index) => {
        animator.selectedKey = index;
        const key = animator.keys[index];
        if (key) animator.setTime(key.time);
      },
      retimeKey: (index, t) => {
        const moved = animator.retimeKey(index, animator.snap(t));
        const key = animator.keys[moved];
        if (key) animator.setTime(key.time);
      },
      snap: (t) => animator.snap(t),
    });
  }

  /** Restores recorded keys; keys that do not fit are dropped with a warning, the rest stays. */
  restore(state: AnimationState, from: string): void {
    try {
      this.animator.restore(state);
      this.hooks.showSettings(this.animator.settings);
    } catch (error) {
      if (!(error instanceof AnimationError)) throw error;
      this.hooks.warning(`${from} has keys that cannot be used (${error.reason}); the pose is shown without them.`);
    }
  }

  /** The panel changed a setting; a refused change puts the panel back to what holds. */
  changeSettings(change: Partial<AnimationSettings>): void {
    if (!this.animator.changeSettings(change)) this.hooks.showSettings(this.animator.settings);
  }

  private changed(): void {
    const a = this.animator, state = this.timelineState;
    state.revision = a.revision;
    state.duration = a.settings.duration;
    state.time = a.time;
    state.playing = a.playing;
    state.keys = a.keys;
    state.selected = a.selectedKey;
    state.onKey = a.keyAtPlayhead >= 0;
    this.timeline.render(state);
    this.ahead.poke();
    if (!a.playing) this.hooks.saveSoon();
  }

  /** The GLB of the animation (exporting.ts) or of the pose shown. */
  async exportGlb(kind: GlbKind, report?: AnimationExportReport, pacing?: BakePacing): Promise<Uint8Array> {
    const scene = this.hooks.scene();
    if (!scene) throw new Error('Nothing to export yet.');
    try {
      return kind === 'pose' ? await exportPoseGlb(scene) : await exportAnimationGlb(scene, this.animator, report, pacing, kind === 'compressed');
    } finally {
      this.hooks.requestFrame();
    }
  }

  /**
   * Exports and hands the file to the browser, as the page's action: a Green bake shows its
   * progress and can be cancelled (Cancel or Esc), which downloads nothing and changes nothing.
   */
  async downloadGlb(kind: GlbKind): Promise<void> {
    const scene = this.hooks.scene();
    if (this.hooks.busy()) {
      this.hooks.error('Could not export yet: wait for the current action to finish, or press Cancel.');
      return;
    }
    if (!scene) return;
    const report: AnimationExportReport = {};
    let bytes: Uint8Array | null = null;
    const done = await this.hooks.runTask(kind === 'pose' ? 'Exporting the pose' : 'Exporting the animation', async (task) => {
      const pacing: BakePacing = {
        check: () => task.check(),
        progress: (p) => task.progress(`Baking the animation for Green coordinates: ${p.samples} samples so far, ${p.evaluated} meshes evaluated`),
      };
      try {
        bytes = await this.exportGlb(kind, report, pacing);
      } catch (error) {
        if (error instanceof CancelledError) throw error;
        throw new Error('Could not export: ' + (error instanceof Error ? error.message : String(error)));
      }
      task.check();
    });
    if (!done || !bytes) return;
    const name = derivedName(scene.mesh.mesh.name, { animation: 'animation', compressed: 'animation-compressed', pose: 'pose' }[kind], '.glb');
    const message = exportMessage(name, (bytes as Uint8Array).length, report);
    // A large baked file is announced before the browser is handed it.
    if (message.warn) this.hooks.warning(message.text); else this.hooks.note(message.text);
    downloadBytes(name, bytes, 'model/gltf-binary');
  }
}
