// How the shown scene is drawn beyond the mesh itself: the cage on or off, and the influence
// view, which colours the mesh by the summed weight (MVC) or φ (Green) of the selected cage
// vertices, and the UV checker. The choices outlive a scene: each new scene is drawn with them (sceneShown).
import type { Scene } from './scene_builder';
import type { Panel } from './panel';

export interface SceneDisplayHooks {
  scene(): Scene | null;
  panel(): Panel;
  selection(): readonly number[];
  requestFrame(): void;
}

export class SceneDisplay {
  private cageVisible = true;
  private influenceVisible = false;
  private checkerVisible = false;

  constructor(private readonly hooks: SceneDisplayHooks) {}

  setCageVisible(on: boolean): void {
    this.cageVisible = on;
    const scene = this.hooks.scene();
    if (scene) scene.cageView.visible = on;
    this.hooks.requestFrame();
  }

  setInfluenceVisible(on: boolean): void {
    this.influenceVisible = on;
    this.showInfluence(this.hooks.selection());
  }

  /** The UV checker instead of the mesh's own materials (under the influence view when that is on). */
  setUvCheckerVisible(on: boolean): void {
    this.checkerVisible = on;
    this.hooks.scene()?.meshView.showChecker(on);
    this.hooks.requestFrame();
  }

  /** A scene was just shown: it gets the current choices. */
  sceneShown(scene: Scene): void {
    scene.cageView.visible = this.cageVisible;
    scene.meshView.showChecker(this.checkerVisible);
    this.showInfluence(this.hooks.selection());
  }

  /**
   * Reads one column per selected vertex into the mesh view's own buffers (no allocation per
   * selection change), or shows the mesh plain when the influence view is off.
   */
  showInfluence(selection: readonly number[]): void {
    const scene = this.hooks.scene();
    if (!scene) return;
    const panel = this.hooks.panel();
    if (!this.influenceVisible) {
      scene.meshView.hideInfluence();
      panel.showInfluenceLegend(null);
    } else {
      scene.interpolator.sumColumns(selection, scene.meshView.influenceValues());
      const range = scene.meshView.showInfluence();
      panel.showInfluenceLegend(range, scene.kind === 'green' ? 'φ' : 'weight', selection.length);
    }
    this.hooks.requestFrame();
  }
}
