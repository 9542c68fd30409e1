// The application: puts the parts together and shows what is bound. What is loaded comes from
// DocumentLoader through SceneOpening (one action at a time, TaskRunner), is bound by bindScene,
// shown here, edited through PoseEditor, CageInteraction and the keymap (keys/), animated by
// AnimationController, and recorded by SceneRecording (links, sessions, exports). A new mesh or
// cage replaces the current one only once it is fully ready; until then, and on any failure, the
// user keeps what they had.
import type { CoreModule } from '../core/wasm_module';
import type { CoreWorkerPool } from '../core/worker_pool';
import { Viewer } from './viewer';
import { StatusLine } from './status_line';
import { FrameMeter } from './frame_meter';
import { chooseGpuFrames, framePathChoice } from './gpu_frames';
import { MessageBanner } from './message_banner';
import { Panel } from './panel';
import { FileInput } from './file_input';
import { CageInteraction } from './interaction/cage_interaction';
import { Keyboard } from './keys/keyboard';
import { KEYMAP } from './keys/keymap';
import { keyBindings } from './key_bindings';
import { addPoseToolsFolder } from './pose_tools_panel';
import { PoseEditor } from './pose_editor';
import { TaskRunner } from './task_runner';
import { MemoryMeter, measureFootprint } from './memory_meter';
import { DocumentLoader } from './document_loader';
import { disposeScene, type Scene } from './scene_builder';
import { CageCheckCache } from './cage_check_cache';
import { meshKey, type CameraState } from './documents';
import { SessionKeeper } from './session_keeper';
import { RecentSessions } from './recent_sessions';
import { cageWarnings, describeCage, describeDeformedMeshes } from './cage_report';
import { UpAxisMemory, axisVector, guessUpAxis, nearestAxis, type UpAxis } from './up_axis';
import { AnimationController } from './animation/animation_controller';
import type { Animator } from './animation/animator';
import type { TimelineView } from './animation/timeline_view';
import { SceneDisplay } from './scene_display';
import { SceneOpening } from './scene_opening';
import { SceneRecording } from './scene_recording';
import { applyCamera, cameraOf, frameGeometry, keepViewClear } from './view_state';
import { CageEditMode } from './cage_edit/cage_edit_mode';
import { CageEditIndicator, describeEditedCage } from './cage_edit/cage_edit_indicator';

export interface AppElements {
  viewport: HTMLElement;
  status: HTMLElement;
  message: HTMLElement;
  /** The banner that says the work is not being saved. */
  storage: HTMLElement;
  dropHint: HTMLElement;
  cancel: HTMLButtonElement;
}

export class App {
  readonly viewer: Viewer;
  readonly status: StatusLine;
  readonly banner: MessageBanner;
  readonly panel: Panel;
  readonly fileInput: FileInput;
  /** The tab's saved session: which one, the saving, what a refused write shows. */
  readonly sessions: SessionKeeper;
  readonly recent: RecentSessions;
  readonly tasks: TaskRunner;
  /** The page's memory footprint, sampled during each action (status line, automation hook). */
  readonly memory: MemoryMeter;
  readonly loader: DocumentLoader;
  /** Opening samples, files, links, sessions; generating cages; binding again. */
  readonly opening: SceneOpening;
  /** Links, sessions and exports of what is shown. */
  readonly recording: SceneRecording;
  /** Pose edits and their undo history. */
  readonly editor: PoseEditor;
  /** Handles, drags and selection of cage vertices (web/app/interaction). */
  readonly interaction: CageInteraction;
  /** The one keyboard listener, dispatching from the keymap (keys/keymap.ts). */
  readonly keyboard: Keyboard;
  /** Keys, playhead, playback, the timeline and the GLB exports of the shown cage. */
  readonly animation: AnimationController;
  /** Edit cage mode: the rest cage edited by hand, bound again on leaving. */
  readonly cageEdit: CageEditMode;
  /** The cage on or off, and the influence view. */
  private readonly display = new SceneDisplay({
    scene: () => this.scene,
    panel: () => this.panel,
    selection: () => this.interaction.selection,
    requestFrame: () => this.viewer.requestFrame(),
  });
  private readonly upAxes = new UpAxisMemory(typeof localStorage === 'undefined' ? null : localStorage);
  scene: Scene | null = null;
  private readyWaiters: (() => void)[] = [];

  constructor(
    readonly core: CoreModule,
    readonly pool: CoreWorkerPool,
    elements: AppElements,
  ) {
    this.viewer = new Viewer(elements.viewport);
    this.status = new StatusLine(elements.status);
    this.banner = new MessageBanner(elements.message);
    this.memory = new MemoryMeter(() => measureFootprint(core, pool));
    this.tasks = new TaskRunner(pool, this.status, this.banner, this.memory);
    this.tasks.onBusyChange = (busy) => {
      elements.cancel.hidden = !busy;
      if (!busy && this.scene) for (const resolve of this.readyWaiters.splice(0)) resolve();
    };
    elements.cancel.onclick = () => this.cancel();
    this.fileInput = new FileInput(
      {
        hasMesh: () => this.scene !== null,
        open: (name, bytes, role, companions) => void this.opening.loadFile(name, bytes, role, companions),
        error: (message) => this.banner.error(message),
      },
      elements.dropHint,
    );
    this.loader = new DocumentLoader(pool, this.status, this.banner, this.fileInput);
    this.pool.onWorkerDied = (reason) =>
      this.banner.error('A computation worker failed (' + reason + '). A fresh one was started; your mesh, cage and pose are kept.');
    this.editor = this.makeEditor();
    this.animation = this.makeAnimation();
    this.sessions = new SessionKeeper({
      banner: new MessageBanner(elements.storage),
      canvas: () => this.viewer.renderer.domElement,
      exportWork: () => (this.animator.keys.length > 0 ? void this.animation.downloadGlb('animation') : this.recording.download('mesh')),
      copyLink: () => void this.recording.copyLink(),
      note: (text) => this.status.note(text),
      warning: (text) => this.banner.warning(text),
    });
    this.recent = new RecentSessions({
      list: () => this.sessions.list(),
      openElsewhere: () => this.sessions.openElsewhere(),
      current: () => this.sessions.tab.id,
      open: (id) => void this.opening.openStoredSession(id),
      remove: (id) => this.sessions.remove(id),
      error: (text) => this.banner.error(text),
    });
    this.sessions.onOtherTab = () => this.recent.refresh();
    this.recording = new SceneRecording({
      status: this.status, banner: this.banner, saver: this.saver, animation: this.animation,
      scene: () => this.scene, weightStore: () => this.opening.weightStore, camera: () => this.camera(),
      editedCage: () => this.cageEdit.editedCage(),
      poseTools: () => this.interaction.tools.settings,
      pendingEdit: () => this.cageEdit.pendingBind(),
    });
    this.panel = this.makePanel();
    this.opening = new SceneOpening({
      core, pool, status: this.status, banner: this.banner, tasks: this.tasks, loader: this.loader, panel: this.panel, editor: this.editor,
      animation: this.animation, saver: this.saver, sessions: this.sessions, checks: new CageCheckCache(),
      scene: () => this.scene, show: (scene) => this.show(scene), setCamera: (camera) => this.setCamera(camera), showMeshInMenu: () => this.showMeshInMenu(),
      showPoseTools: (settings) => this.interaction.setToolSettings(settings),
    });
    this.interaction = new CageInteraction({
      viewer: this.viewer,
      editor: this.editor,
      scene: () => this.cageEdit.view ?? this.scene,
      note: (text) => this.status.note(text),
      selectionChanged: (selection) => {
        if (!this.cageEdit.active) this.display.showInfluence(selection);
      },
      toolSettingsShown: () => {
        poseTools.controllersRecursive().forEach((c) => c.updateDisplay());
        this.recording.saveSoon();
      },
    });
    this.cageEdit = this.makeCageEdit(new CageEditIndicator(elements.viewport, elements.status));
    this.keyboard = new Keyboard(
      KEYMAP,
      keyBindings({
        tasks: this.tasks, editor: this.editor, interaction: this.interaction, animator: this.animator, cageEdit: this.cageEdit,
        hasScene: () => this.scene !== null,
      }),
    );
    const poseTools = addPoseToolsFolder(this.panel.gui, this.interaction.tools.settings, () => {
      this.interaction.toolsChanged();
      this.recording.saveSoon();
    });
    this.saveWhenChanged();
    keepViewClear(this.viewer, this.panel.gui.domElement, this.timeline.element, elements.status);
  }

  private makeCageEdit(indicator: CageEditIndicator): CageEditMode {
    const mode: CageEditMode = new CageEditMode({
      viewer: this.viewer,
      pool: this.pool,
      editor: this.editor,
      scene: () => this.scene,
      busy: () => this.busy,
      animation: () => this.animator.state(),
      pauseAnimation: () => this.animator.pause(),
      selection: () => this.interaction.selection,
      bind: (cage, pose, animation, beforeShow, action) => this.opening.bindEdited(cage, pose, animation, beforeShow, action),
      run: (what, body) => this.tasks.run(what, {}, body),
      progress: (text, fraction) => this.status.progress(text, fraction),
      note: (text) => this.status.note(text),
      refused: (text) => this.banner.warning(text),
      changed: () => {
        this.panel.showEditing(mode.active);
        indicator.show(mode.active, describeEditedCage(mode));
        this.interaction.sceneChanged();
        this.recording.saveSoon();
      },
    });
    return mode;
  }

  /** The stretch sliders and Reset pose act on the pose, not on the rest cage being edited. */
  private poseOnly(action: () => void): void {
    if (!this.cageEdit.active) return action();
    this.status.note('Stretch and Reset pose apply to the pose: leave edit cage mode (Tab) first.');
    this.panel.showStretch([1, 1, 1]);
  }

  private makeEditor(): PoseEditor {
    return new PoseEditor({
      shown: (stretch) => this.panel.showStretch(stretch),
      changed: () => {
        this.viewer.requestFrame();
        this.interaction.poseChanged();
      },
      note: (text) => this.status.note(text),
      // In edit cage mode the rest cage is edited: no key follows it until it is bound.
      poseEdited: (before, after) => (this.cageEdit.active ? null : this.animator.poseEdited(before, after)),
    });
  }

  private makeAnimation(): AnimationController {
    return new AnimationController(this.editor, {
      scene: () => this.scene,
      requestFrame: () => this.viewer.requestFrame(),
      showStretch: (stretch) => this.panel.showStretch(stretch),
      showSettings: (settings) => this.panel.showAnimationSettings(settings),
      note: (text) => this.status.note(text),
      warning: (text) => this.banner.warning(text),
      error: (text) => this.banner.error(text),
      saveSoon: () => this.recording.saveSoon(),
      busy: () => this.busy,
      runTask: (what, body) => this.tasks.run(what, {}, (task) => body({ check: () => task.check(), progress: (text) => this.status.progress(text) })),
    });
  }

  private makePanel(): Panel {
    return new Panel({
      loadSample: (id) => void this.opening.loadSample(id),
      openFile: (role) => this.fileInput.pick(role),
      exportObj: (kind) => this.recording.download(kind),
      exportGlb: (kind) => void this.animation.downloadGlb(kind),
      animationSettings: (change) => this.animation.changeSettings(change),
      addKey: () => void this.animator.addKey(),
      togglePlay: () => this.animator.togglePlay(),
      copyLink: () => void this.recording.copyLink(),
      recentSessions: () => void this.recent.show(),
      generateCage: () => void this.opening.generateCage(),
      stretchChanged: (axis, value, final) => this.poseOnly(() => this.editor.stretchChanged(axis, value, final)),
      reset: () => this.poseOnly(() => this.editor.reset()),
      upAxisChanged: (axis) => this.upAxisChanged(axis),
      cageVisibility: (on) => this.display.setCageVisible(on),
      coordinatesChanged: (kind) => void this.opening.setCoordinates(kind),
      weightStoreChanged: (weightStore) => void this.opening.setWeightStore(weightStore),
      influenceVisibility: (on) => this.display.setInfluenceVisible(on),
      editCage: (on) => {
        if (!on) void this.cageEdit.leave();
        else if (!this.cageEdit.enter()) this.panel.showEditing(false);
      },
      topologyEdit: (kind) => this.cageEdit.topologyEdit(kind),
      regenerateRegion: () => void this.cageEdit.regenerateRegion(),
      regionDensityChanged: (density) => (this.cageEdit.regionDensity = density),
      uvCheckerVisibility: (on) => this.display.setUvCheckerVisible(on),
    });
  }

  /** Each frame applies the pose; a changed pose, camera or page exit saves the session. */
  private saveWhenChanged(): void {
    const frameMeter = new FrameMeter((text) => this.status.frameTime(text), () => this.scene?.deformer.framePath ?? '');
    this.viewer.beforeRender = () => {
      const editing = this.cageEdit.view;
      if (editing) {
        if (editing.deformer.flush()) {
          this.cageEdit.cageMoved();
          this.recording.saveSoon(); // the session records the edits before they are bound
        }
        return;
      }
      const deformer = this.scene?.deformer;
      if (!deformer) return frameMeter.stop();
      const start = performance.now();
      this.animator.tick(start);
      const drawn = deformer.flush();
      if (!this.animator.playing) frameMeter.stop();
      else if (drawn) frameMeter.frame(start, performance.now() - start);
      // Saved from the deformer's flag, since a flush elsewhere (end of a drag, the hook,
      // export) may have applied the change before this frame.
      // Not while playing: each frame changes the pose; pausing saves.
      if (deformer.takeUnsaved() && !this.animator.playing) this.recording.saveSoon();
    };
    window.addEventListener('pagehide', () => void this.saver.flush());
    this.viewer.controls.addEventListener('end', () => this.recording.saveSoon());
  }

  get saver() {
    return this.sessions.saver;
  }

  get animator(): Animator {
    return this.animation.animator;
  }

  get timeline(): TimelineView {
    return this.animation.timeline;
  }

  get busy(): boolean {
    return this.tasks.busy;
  }

  /** Resolves once nothing is in flight and a mesh with a bound cage is shown. */
  ready(): Promise<void> {
    if (!this.busy && this.scene) return Promise.resolve();
    return new Promise((resolve) => this.readyWaiters.push(resolve));
  }

  /** Stops whatever is in flight (loading, generating, binding, waiting for a file); what was shown stays. */
  cancel(): boolean {
    return this.tasks.cancel();
  }

  /** Replaces what is shown by `scene`. */
  private show(scene: Scene): void {
    const previous = this.scene;
    if (previous) {
      void this.saver.flush(); // the edits of what is replaced go to its session
      this.cageEdit.abandon(); // a mode still on edits the scene replaced (its edits were just recorded)
      this.viewer.scene.remove(previous.meshView.object, previous.cageView.object);
      disposeScene(previous);
      if (previous.mesh !== scene.mesh) previous.mesh.look?.dispose(); // its textures (three.js uploads them again if shown again)
    }
    this.scene = scene;
    this.panel.showCoordinates(scene.kind);
    // GPU frames evaluate the view's seam copies too (mesh_view.ts), so they draw any look.
    const gpu = chooseGpuFrames(this.viewer.renderer, scene.interpolator, framePathChoice(location.search), scene.meshView);
    scene.deformer.useGpu(gpu);
    this.editor.attach(scene.deformer);
    this.animator.attach(scene.deformer);
    this.interaction.sceneChanged();
    this.viewer.scene.add(scene.meshView.object, scene.cageView.object);
    if (previous?.mesh !== scene.mesh) {
      const axis = this.upAxes.recall(meshKey(scene.mesh)) ?? guessUpAxis(scene.mesh.mesh.positions, scene.mesh.mesh.name);
      this.viewer.setUp(axisVector(axis));
      this.panel.showUpAxis(axis);
      this.frameAll();
    }
    const pointCount = scene.mesh.mesh.positions.length / 3;
    this.panel.showStretch(scene.deformer.pose.stretch);
    this.panel.showReport([describeCage(scene.cage, pointCount), describeDeformedMeshes(scene.mesh.mesh.gltf)].filter(Boolean).join('\n'));
    this.showMeshInMenu();
    this.display.sceneShown(scene);
    this.viewer.requestFrame();
    this.recording.saveSoon();
    const warnings = cageWarnings(scene.cage, pointCount);
    if (warnings.length) this.banner.warning(warnings.join(' '));
  }

  /** The user chose an up axis: remembered for this mesh, and the view is framed anew. */
  private upAxisChanged(axis: UpAxis): void {
    const scene = this.scene;
    if (!scene) return;
    this.upAxes.remember(meshKey(scene.mesh), axis);
    this.viewer.setUp(axisVector(axis));
    this.frameAll();
    this.recording.saveSoon();
  }

  private showMeshInMenu(): void {
    const mesh = this.scene?.mesh;
    if (mesh) this.panel.showMesh({ name: mesh.mesh.name, sampleId: mesh.origin.kind === 'sample' ? mesh.origin.id : undefined });
  }

  frameAll(): void {
    if (this.scene) frameGeometry(this.viewer, this.scene.meshView.geometry);
  }

  camera(): CameraState {
    return cameraOf(this.viewer);
  }

  setCamera(camera: CameraState): void {
    applyCamera(this.viewer, camera);
    if (camera.up) this.panel.showUpAxis(nearestAxis(camera.up));
  }
}
