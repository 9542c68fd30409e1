// The page's animation: the Animator (keys, playhead, playback), the timeline strip drawn from
// it, the timeline's keyboard shortcuts, restoring recorded keys and the GLB exports. The app
// owns the scene and the panel; this reaches them only through AnimationHooks.
import { AnimationError, type AnimationSettings } from '../../core/animation/key_track';
import { Animator, type AnimationState } from './animator';
import { TimelineView, type TimelineState } from './timeline_view';
import { timelineShortcutOf } from './timeline_keys';
import { isTextEntry } from '../interaction/keyboard_modes';
import type { PoseEditor } from '../pose_editor';
import type { Scene } from '../scene_builder';
import { exportAnimationGlb, exportMessage, exportPoseGlb, type AnimationExportReport, type GlbKind } from '../exporting';
import { derivedName, downloadBytes } from '../download';

export interface AnimationHooks {
  scene(): Scene | null;
  requestFrame(): void;
  showStretch(stretch: readonly number[]): void;
  showSettings(settings: AnimationSettings): void;
  note(text: string): void;
  warning(text: string): void;
  error(text: string): void;
  saveSoon(): void;
}

export class AnimationController {
  readonly animator: Animator;
  readonly timeline: TimelineView;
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
    window.addEventListener('keydown', (e) => {
      if (e.defaultPrevented || isTextEntry(e.target) || (e.target as Element | null)?.closest?.('dialog')) return;
      const shortcut = timelineShortcutOf(e);
      if (!shortcut || !hooks.scene()) return;
      e.preventDefault();
      if (shortcut === 'togglePlay') animator.togglePlay();
      else if (shortcut === 'addKey') animator.addKey();
      else if (animator.selectedKey >= 0) animator.removeKey(animator.selectedKey);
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
    if (!a.playing) this.hooks.saveSoon();
  }

  /** The GLB of the animation (exporting.ts) or of the pose shown. */
  async exportGlb(kind: GlbKind, report?: AnimationExportReport): Promise<Uint8Array> {
    const scene = this.hooks.scene();
    if (!scene) throw new Error('Nothing to export yet.');
    const bytes = kind === 'pose' ? await exportPoseGlb(scene) : await exportAnimationGlb(scene, this.animator, report);
    this.hooks.requestFrame();
    return bytes;
  }

  async downloadGlb(kind: GlbKind): Promise<void> {
    try {
      const report: AnimationExportReport = {};
      const bytes = await this.exportGlb(kind, report);
      const name = derivedName(this.hooks.scene()!.mesh.mesh.name, kind === 'animation' ? 'animation' : 'pose', '.glb');
      const message = exportMessage(name, bytes.length, report);
      // A large baked file is announced before the browser is handed it.
      if (message.warn) this.hooks.warning(message.text); else this.hooks.note(message.text);
      downloadBytes(name, bytes, 'model/gltf-binary');
    } catch (error) {
      this.hooks.error('Could not export: ' + (error instanceof Error ? error.message : String(error)));
    }
  }
}
