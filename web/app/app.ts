// The application: puts the parts together and carries out the user's actions. What is loaded
// comes from DocumentLoader, is bound by bindScene, edited through PoseEditor and
// CageInteraction, and recorded by sharing.ts / session_format.ts. A new mesh or cage replaces
// the current one only once it is fully ready; until then, and on any failure, the user keeps
// what they had (TaskRunner).
import type { CoreModule } from '../core/wasm_module';
import type { CoreWorkerPool } from '../core/worker_pool';
import { decodeShareLink, applyDisplacement, applyKeys } from '../core/share_link';
import { cageSettingsProblem, type CageSettings } from '../core/cage';
import { COORDINATE_LABELS, DEFAULT_COORDINATE_KIND, isCoordinateKind, type CoordinateKind } from '../core/coordinate_kind';
import type { WeightStoreChoice } from '../core/weight_store';
import { Viewer } from './viewer';
import { StatusLine } from './status_line';
import { MessageBanner } from './message_banner';
import { Panel } from './panel';
import { FileInput, type FileRole } from './file_input';
import { CageInteraction } from './interaction/cage_interaction';
import { PoseEditor } from './pose_editor';
import { TaskRunner, type Task } from './task_runner';
import { MemoryMeter, measureFootprint } from './memory_meter';
import { DocumentLoader } from './document_loader';
import { bindScene, disposeScene, type Scene } from './scene_builder';
import { CageCheckCache } from './cage_check_cache';
import { meshKey, type CageDocument, type CameraState, type MeshDocument, type ShownState } from './documents';
import { copyToClipboard, shareFragment } from './sharing';
import { cageOfSession, sessionOf, type SavedSession } from './session_format';
import { SessionKeeper, type StoredSession } from './session_keeper';
import { RecentSessions } from './recent_sessions';
import { consumeAddress } from './address';
import { downloadObj, exportObj, type AnimationExportReport, type ExportKind, type GlbKind } from './exporting';
import { cageWarnings, describeCage } from './cage_report';
import { sampleById } from './samples';
import { UpAxisMemory, axisVector, guessUpAxis, nearestAxis, type UpAxis } from './up_axis';
import { AnimationController } from './animation/animation_controller';
import type { Animator } from './animation/animator';
import type { TimelineView } from './animation/timeline_view';
import { SceneDisplay } from './scene_display';
import { applyCamera, cameraOf, frameGeometry, keepViewClear } from './view_state';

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
  /** Pose edits and their undo history. */
  readonly editor: PoseEditor;
  /** Handles, drags and selection of cage vertices (web/app/interaction). */
  readonly interaction: CageInteraction;
  /** Keys, playhead, playback, the timeline and the GLB exports of the shown cage. */
  readonly animation: AnimationController;
  /** The cage on or off, and the influence view. */
  private readonly display = new SceneDisplay({
    scene: () => this.scene,
    panel: () => this.panel,
    selection: () => this.interaction.selection,
    requestFrame: () => this.viewer.requestFrame(),
  });
  /** The last cage check's report, so binding the same mesh and cage again reuses it. */
  private readonly checks = new CageCheckCache();
  private readonly upAxes = new UpAxisMemory(typeof localStorage === 'undefined' ? null : localStorage);
  scene: Scene | null = null;
  private readyWaiters: (() => void)[] = [];
  /** The coordinates the next bind uses (the shown scene's, once one is shown). */
  coordinates: CoordinateKind = DEFAULT_COORDINATE_KIND;
  /** The weight store the next bind asks for (the panel's Precision; 'auto' picks by size, weight_store.ts). */
  precision: WeightStoreChoice = 'auto';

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
    window.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && this.busy && !e.defaultPrevented && !(e.target as Element | null)?.closest?.('dialog')) this.cancel();
    });
    this.viewer.beforeRender = () => {
      const deformer = this.scene?.deformer;
      if (!deformer) return;
      this.animator.tick(performance.now());
      deformer.flush();
      // Saved from the deformer's flag, since a flush elsewhere (end of a drag, the hook,
      // export) may have applied the change before this frame.
      // Not while playing: each frame changes the pose; pausing saves.
      if (deformer.takeUnsaved() && !this.animator.playing) this.saveSoon();
    };
    this.sessions = new SessionKeeper({
      banner: new MessageBanner(elements.storage),
      canvas: () => this.viewer.renderer.domElement,
      exportWork: () => (this.animator.keys.length > 0 ? void this.animation.downloadGlb('animation') : this.download('mesh')),
      copyLink: () => void this.copyLink(),
      note: (text) => this.status.note(text),
      warning: (text) => this.banner.warning(text),
    });
    this.recent = new RecentSessions({
      list: () => this.sessions.list(),
      openElsewhere: () => this.sessions.openElsewhere(),
      current: () => this.sessions.tab.id,
      open: (id) => void this.openStoredSession(id),
      remove: (id) => this.sessions.remove(id),
      error: (text) => this.banner.error(text),
    });
    this.sessions.onOtherTab = () => this.recent.refresh();
    window.addEventListener('pagehide', () => void this.saver.flush());
    this.viewer.controls.addEventListener('end', () => this.saveSoon());
    this.fileInput = new FileInput(
      {
        hasMesh: () => this.scene !== null,
        open: (name, bytes, role) => void this.loadFile(name, bytes, role),
        error: (message) => this.banner.error(message),
      },
      elements.dropHint,
    );
    this.loader = new DocumentLoader(pool, this.status, this.banner, this.fileInput);
    this.pool.onWorkerDied = (reason) =>
      this.banner.error('A computation worker failed (' + reason + '). A fresh one was started; your mesh, cage and pose are kept.');
    this.editor = new PoseEditor({
      shown: (stretch) => this.panel.showStretch(stretch),
      changed: () => {
        this.viewer.requestFrame();
        this.interaction.poseChanged();
      },
      note: (text) => this.status.note(text),
      poseEdited: (before, after) => this.animator.poseEdited(before, after),
    });
    this.animation = new AnimationController(this.editor, {
      scene: () => this.scene,
      requestFrame: () => this.viewer.requestFrame(),
      showStretch: (stretch) => this.panel.showStretch(stretch),
      showSettings: (settings) => this.panel.showAnimationSettings(settings),
      note: (text) => this.status.note(text),
      warning: (text) => this.banner.warning(text),
      error: (text) => this.banner.error(text),
      saveSoon: () => this.saveSoon(),
      busy: () => this.busy,
      runTask: (what, body) => this.tasks.run(what, {}, (task) => body({ check: () => task.check(), progress: (text) => this.status.progress(text) })),
    });
    this.panel = new Panel({
      loadSample: (id) => void this.loadSample(id),
      openFile: (role) => this.fileInput.pick(role),
      exportObj: (kind) => this.download(kind),
      exportGlb: (kind) => void this.animation.downloadGlb(kind),
      animationSettings: (change) => this.animation.changeSettings(change),
      addKey: () => void this.animator.addKey(),
      togglePlay: () => this.animator.togglePlay(),
      copyLink: () => void this.copyLink(),
      recentSessions: () => void this.recent.show(),
      generateCage: () => void this.generateCage(),
      stretchChanged: (axis, value, final) => this.editor.stretchChanged(axis, value, final),
      reset: () => this.editor.reset(),
      upAxisChanged: (axis) => this.upAxisChanged(axis),
      cageVisibility: (on) => this.display.setCageVisible(on),
      coordinatesChanged: (kind) => void this.setCoordinates(kind),
      precisionChanged: (choice) => void this.setPrecision(choice),
      influenceVisibility: (on) => this.display.setInfluenceVisible(on),
    });
    this.interaction = new CageInteraction({
      viewer: this.viewer,
      editor: this.editor,
      scene: () => this.scene,
      note: (text) => this.status.note(text),
      selectionChanged: (selection) => this.display.showInfluence(selection),
    });
    keepViewClear(this.viewer, this.panel.gui.domElement, this.timeline.element, elements.status);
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

  // ---- opening ---------------------------------------------------------------------------

  /** Loads a sample; `keepMessage` leaves the banner's error up (a fallback after a failure). */
  async loadSample(id: string, keepMessage = false): Promise<boolean> {
    const sample = sampleById(id);
    if (!sample) {
      this.banner.error('Unknown sample "' + id + '".');
      return false;
    }
    const loaded = await this.tasks.run('Loading sample ' + sample.label, { keepMessage }, async (task) => {
      const { mesh, cage } = await this.loader.sample(sample, task);
      await this.install(mesh, cage, task);
      this.sessions.startNew();
    });
    // The menu shows what is loaded, also after a failed or cancelled choice.
    this.showMeshInMenu();
    return loaded;
  }

  /** Loads a mesh (a cage is then generated for it) or a cage for the current mesh. */
  async loadFile(name: string, bytes: Uint8Array, role: FileRole): Promise<boolean> {
    return this.tasks.run('Opening ' + name, {}, async (task) => {
      if (role === 'cage') {
        const scene = this.scene;
        if (!scene) throw new Error('Open a mesh before its cage.');
        await this.install(scene.mesh, await this.loader.cageFile(name, bytes, task), task);
      } else {
        const mesh = await this.loader.meshFile(name, bytes, task);
        // A GLB exported by this app is also its project: its cage and keys come back.
        const project = mesh.mesh.project;
        const cage = project ? await this.loader.projectCage(mesh, task) : await this.loader.generate(mesh.mesh, this.checkedPanelSettings(), task);
        await this.install(mesh, cage, task, project && isCoordinateKind(project.coordinates) ? project.coordinates : this.coordinates);
        this.sessions.startNew();
        if (project) {
          this.animation.restore({ settings: project.settings, playhead: 0, keys: project.keys }, name);
          this.status.done(`${name}: project restored (${project.keys.length} key${project.keys.length === 1 ? '' : 's'}).`);
        }
      }
    });
  }

  /** Opens a share link: the mesh and cage it names (files are asked for and checked), then its pose and camera. */
  async openShareLink(fragment: string): Promise<boolean> {
    return this.tasks.run('Opening the shared pose', {}, async (task) => {
      const link = await decodeShareLink(fragment);
      const mesh = await this.loader.meshReference(link.mesh, 'The link', task);
      task.check();
      const cage = await this.loader.cageReference(link.cage, mesh, task);
      task.check();
      // Checked before anything is replaced, so a link that does not fit leaves the scene alone.
      const posed = applyDisplacement(cage.positions, link.displacement);
      const animation = link.animation && { ...link.animation, keys: applyKeys(cage.positions, link.animation) };
      await this.install(mesh, cage, task, link.coordinates ?? DEFAULT_COORDINATE_KIND);
      this.sessions.startNew();
      this.editor.show({ pose: posed, stretch: link.stretch ?? [1, 1, 1] });
      if (animation) this.animation.restore(animation, 'The link');
      this.setCamera(link.camera);
    });
  }

  /** The name of the mesh shown, if any. */
  shownMeshName(): string | undefined {
    return this.scene?.mesh.mesh.name;
  }

  /** Actions started so far (startup tells from it whether the user took over). */
  actionCount(): number {
    return this.tasks.startedCount;
  }

  /** Opens a session of File → Recent sessions. */
  async openStoredSession(id: string): Promise<boolean> {
    const session = await this.sessions.read(id).catch(() => null);
    if (!session) {
      this.banner.error('That session could not be read; it may have been deleted in another tab.');
      return false;
    }
    return this.restoreSession({ id, own: false, session });
  }

  /**
   * Reopens a saved session: its mesh, its cage as saved, its pose and camera; then it is this
   * tab's session (or a copy of it, when another tab has it open: SessionKeeper.adopt).
   */
  async restoreSession(stored: StoredSession, keepMessage = false): Promise<boolean> {
    const saved = stored.session;
    return this.tasks.run('Restoring your last session', { keepMessage }, async (task) => {
      // A saved file's bytes are kept, so it is parsed again rather than asked for. The document
      // keeps the very bytes read from the store (no copy: 72 MB for a 1M-vertex OBJ), and the
      // saver knows they are stored, so its next save does not write them again.
      const mesh: MeshDocument =
        saved.mesh.kind === 'file'
          ? await this.loader.meshFile(saved.mesh.name, new Uint8Array(saved.mesh.bytes), task, { handedOver: true })
          : await this.loader.meshReference(saved.mesh, 'The saved session', task);
      task.check();
      const cage = cageOfSession(saved);
      const precision = this.precision;
      this.precision = saved.precision ?? 'auto';
      this.panel.showPrecision(this.precision);
      try {
        await this.install(mesh, cage, task, saved.coordinates);
      } catch (error) {
        this.precision = precision; // what was shown stays, with its precision
        this.panel.showPrecision(precision);
        throw error;
      }
      if (saved.pose.pose.length === cage.positions.length) this.editor.show(saved.pose);
      if (saved.animation) this.animation.restore(saved.animation, 'The saved session');
      if (saved.camera) this.setCamera(saved.camera);
      await this.sessions.adopt(stored);
    });
  }

  async generateCage(settings?: CageSettings): Promise<boolean> {
    const current = this.scene;
    if (!current) {
      this.banner.error('Open a mesh first.');
      return false;
    }
    return this.tasks.run('Generating a cage', {}, async (task) => {
      const cage = await this.loader.generate(current.mesh.mesh, settings ?? this.checkedPanelSettings(), task);
      await this.install(current.mesh, cage, task);
    });
  }

  /** Binds the shown mesh and cage again, keeping the pose (e.g. after the binding options changed). */
  async rebind(label = 'Binding again'): Promise<boolean> {
    const current = this.scene;
    if (!current) return false;
    const pose = current.deformer.pose.snapshot();
    const animation = this.animator.state();
    return this.tasks.run(label, {}, async (task) => {
      await this.install(current.mesh, current.cage, task);
      this.editor.show(pose);
      this.animation.restore(animation, 'The animation');
    });
  }

  /**
   * Switches the coordinates: the mesh is bound again in the workers (progress, Cancel) and
   * the pose kept. On failure or cancel the previous coordinates stay, and the panel says so.
   */
  async setCoordinates(kind: CoordinateKind): Promise<boolean> {
    if (kind === this.scene?.kind) return true;
    const previous = this.coordinates;
    this.coordinates = kind;
    if (!this.scene) return true;
    const done = await this.rebind(`Binding with ${COORDINATE_LABELS[kind]} coordinates`);
    if (!done) this.coordinates = this.scene?.kind ?? previous;
    this.panel.showCoordinates(this.coordinates);
    return done;
  }

  /**
   * Sets the weight store (the panel's Precision) and binds again, keeping the pose, as a
   * switch of coordinates does; on failure or cancel the previous choice stays.
   */
  async setPrecision(choice: WeightStoreChoice): Promise<boolean> {
    if (choice === this.precision) return true;
    const previous = this.precision;
    this.precision = choice;
    if (!this.scene) return true;
    const done = await this.rebind(choice === 'auto' ? 'Binding with the automatic precision' : `Binding with ${choice} weights`);
    if (!done) this.precision = previous;
    this.panel.showPrecision(this.precision);
    return done;
  }

  private checkedPanelSettings(): CageSettings {
    const settings = this.panel.cageSettings();
    const problem = cageSettingsProblem(settings);
    if (problem) throw new Error('Cannot generate a cage: ' + problem + '.');
    return settings;
  }

  /** Binds the mesh to the cage (the one path every bind takes) and, once ready, shows it. */
  private async install(mesh: MeshDocument, cage: CageDocument, task: Task, kind = this.coordinates): Promise<void> {
    const scene = await bindScene({ core: this.core, pool: this.pool, status: this.status, checks: this.checks }, mesh, cage, task, kind, this.precision);
    this.show(scene);
  }

  /** Replaces what is shown by `scene`. */
  private show(scene: Scene): void {
    const previous = this.scene;
    if (previous) {
      void this.saver.flush(); // the edits of what is replaced go to its session
      this.viewer.scene.remove(previous.meshView.object, previous.cageView.object);
      disposeScene(previous);
    }
    this.scene = scene;
    this.coordinates = scene.kind;
    this.panel.showCoordinates(scene.kind);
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
    this.panel.showReport(describeCage(scene.cage, pointCount));
    this.showMeshInMenu();
    this.display.sceneShown(scene);
    this.viewer.requestFrame();
    this.saveSoon();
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
    this.saveSoon();
  }

  private showMeshInMenu(): void {
    const mesh = this.scene?.mesh;
    if (mesh) this.panel.showMesh({ name: mesh.mesh.name, sampleId: mesh.origin.kind === 'sample' ? mesh.origin.id : undefined });
  }

  frameAll(): void {
    if (this.scene) frameGeometry(this.viewer, this.scene.meshView.geometry);
  }

  // ---- recording -------------------------------------------------------------------------

  /** What is shown, as links and sessions record it; null when nothing is loaded. */
  shownState(): ShownState | null {
    const scene = this.scene;
    if (!scene) return null;
    scene.deformer.flush();
    const animation = this.animator.state();
    return {
      mesh: scene.mesh, cage: scene.cage, pose: scene.deformer.pose.snapshot(), camera: this.camera(), coordinates: scene.kind, precision: this.precision,
      animation: animation.keys.length > 0 ? animation : undefined,
    };
  }

  camera(): CameraState {
    return cameraOf(this.viewer);
  }

  setCamera(camera: CameraState): void {
    applyCamera(this.viewer, camera);
    if (camera.up) this.panel.showUpAxis(nearestAxis(camera.up));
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
      this.status.note(
        copied ? `Link copied (${url.length} characters).` : `The browser did not allow copying; the link is in the address bar (${url.length} characters).`,
      );
      this.banner.clearError();
    } catch (error) {
      this.banner.error('Could not make a link: ' + (error instanceof Error ? error.message : String(error)));
    }
  }

  /** The state worth keeping across a reload, or null when nothing is loaded. */
  sessionState(): SavedSession | null {
    const state = this.shownState();
    return state && sessionOf(state);
  }

  saveSoon(): void {
    this.saver.schedule(() => this.sessionState());
  }

  /** OBJ text of the deformed mesh (original order, faces and texture coordinates) or the cage. */
  exportObj(kind: ExportKind): string {
    if (!this.scene) throw new Error('Nothing to export yet.');
    return exportObj(this.scene, kind);
  }

  private download(kind: ExportKind): void {
    try {
      if (!this.scene) throw new Error('Nothing to export yet.');
      downloadObj(this.scene, kind);
    } catch (error) {
      this.banner.error('Could not export: ' + (error instanceof Error ? error.message : String(error)));
    }
  }

  /** The GLB of the animation or of the pose shown (AnimationController). */
  exportGlb(kind: GlbKind, report?: AnimationExportReport): Promise<Uint8Array> {
    return this.animation.exportGlb(kind, report);
  }
}
