// What is shown, as links, sessions and exports record it: the shown state, the share link,
// the saved session (written soon after each change, and on leaving the page), the OBJ and GLB
// exports.
import type { StatusLine } from './status_line';
import type { MessageBanner } from './message_banner';
import type { Scene } from './scene_builder';
import type { CageDocument, CameraState, ShownState } from './documents';
import type { PoseSnapshot } from './cage_pose';
import type { AnimationState } from './animation/animator';
import type { WeightStoreChoice } from '../core/weight_store';
import { copyToClipboard, shareFragment } from './sharing';
import { consumeAddress } from './address';
import { sessionOf, type SavedSession } from './session_format';
import type { SessionSaver } from './persistence';
import { downloadObj, exportObj, type AnimationExportReport, type EditedRestCage, type ExportKind, type GlbKind } from './exporting';
import type { PoseToolSettings } from './interaction/pose_tools';
import type { AnimationController } from './animation/animation_controller';

export interface RecordingHost {
  readonly status: StatusLine;
  readonly banner: MessageBanner;
  readonly saver: SessionSaver;
  readonly animation: AnimationController;
  scene(): Scene | null;
  /** The weight store the shown scene was bound with (the panel's Precision). */
  weightStore(): WeightStoreChoice;
  camera(): CameraState;
  /** The rest cage being edited in edit cage mode (Export cage writes it), or null. */
  editedCage(): EditedRestCage | null;
  /** The posing tools' settings (the interaction's own object: copied here). */
  poseTools(): PoseToolSettings;
  /** In edit cage mode with edits: what leaving the mode would bind (recorded instead of the bound cage). */
  pendingEdit(): { cage: CageDocument; pose: PoseSnapshot; animation: AnimationState } | null;
}

export class SceneRecording {
  constructor(private readonly host: RecordingHost) {}

  /** What is shown, as links and sessions record it; null when nothing is loaded. */
  shownState(): ShownState | null {
    const scene = this.host.scene();
    if (!scene) return null;
    scene.deformer.flush();
    const pending = this.host.pendingEdit();
    const animation = pending?.animation ?? this.host.animation.animator.state();
    return {
      mesh: scene.mesh, cage: pending?.cage ?? scene.cage, pose: pending?.pose ?? scene.deformer.pose.snapshot(), camera: this.host.camera(),
      coordinates: scene.kind, weightStore: this.host.weightStore(),
      animation: animation.keys.length > 0 ? animation : undefined,
      poseTools: { ...this.host.poseTools() },
    };
  }

  /** The share link of what is shown (the page URL with the pose in its fragment). */
  async shareLink(): Promise<string> {
    const state = this.shownState();
    if (!state) throw new Error('Nothing to share yet.');
    const url = location.href.split('#')[0] + '#' + (await shareFragment(state));
    history.replaceState(null, '', url);
    consumeAddress(); // this tab's own link: a reload restores the session, as before it
    return url;
  }

  async copyLink(): Promise<void> {
    try {
      const url = await this.shareLink();
      const copied = await copyToClipboard(url);
      this.host.status.note(
        copied ? `Link copied (${url.length} characters).` : `The browser did not allow copying; the link is in the address bar (${url.length} characters).`,
      );
      this.host.banner.clearError();
    } catch (error) {
      this.host.banner.error('Could not make a link: ' + (error instanceof Error ? error.message : String(error)));
    }
  }

  /** The state worth keeping across a reload, or null when nothing is loaded. */
  sessionState(): SavedSession | null {
    const state = this.shownState();
    return state && sessionOf(state);
  }

  /** Made once: saveSoon runs in frames (edit cage mode's drags), which allocate nothing. */
  private readonly sessionNow = (): SavedSession | null => this.sessionState();

  saveSoon(): void {
    this.host.saver.schedule(this.sessionNow);
  }

  /** OBJ text of the deformed mesh (original order, faces and texture coordinates) or the cage. */
  exportObj(kind: ExportKind): string {
    const scene = this.host.scene();
    if (!scene) throw new Error('Nothing to export yet.');
    return exportObj(scene, kind, this.host.editedCage());
  }

  /** The panel's Export (OBJ): hands the file to the browser, or says why not. */
  download(kind: ExportKind): void {
    try {
      const scene = this.host.scene();
      if (!scene) throw new Error('Nothing to export yet.');
      downloadObj(scene, kind, this.host.editedCage());
    } catch (error) {
      this.host.banner.error('Could not export: ' + (error instanceof Error ? error.message : String(error)));
    }
  }

  /** The GLB of the animation or of the pose shown (AnimationController). */
  exportGlb(kind: GlbKind, report?: AnimationExportReport): Promise<Uint8Array> {
    return this.host.animation.exportGlb(kind, report);
  }
}
