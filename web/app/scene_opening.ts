// Opening what the user asks for: a sample, a file, a share link, the saved session, a generated
// cage, and binding again with other coordinates or weight store. Each is one action of the
// TaskRunner; a new mesh or cage replaces the shown one only once it is fully bound (install);
// until then, and on any failure or cancel, the user keeps what they had. The coordinates and
// the weight store the next bind uses are kept here.
import type { CoreModule } from '../core/wasm_module';
import type { CoreWorkerPool } from '../core/worker_pool';
import { decodeShareLink, applyDisplacement, applyKeys } from '../core/share_link';
import { cageSettingsProblem, type CageSettings } from '../core/cage';
import { COORDINATE_LABELS, DEFAULT_COORDINATE_KIND, isCoordinateKind, type CoordinateKind } from '../core/coordinate_kind';
import { AUTO_WEIGHT_STORE, type WeightStoreChoice } from '../core/weight_store';
import type { StatusLine } from './status_line';
import type { MessageBanner } from './message_banner';
import type { Panel } from './panel';
import type { CompanionFiles, FileRole } from './file_input';
import type { PoseToolSettings } from './interaction/pose_tools';
import type { PoseEditor } from './pose_editor';
import type { Task, TaskRunner } from './task_runner';
import type { DocumentLoader } from './document_loader';
import { bindScene, type Scene } from './scene_builder';
import type { CageCheckCache } from './cage_check_cache';
import type { CageDocument, CameraState, MeshDocument } from './documents';
import { cageOfSession } from './session_format';
import type { SessionSaver } from './persistence';
import type { SessionKeeper, StoredSession } from './session_keeper';
import { sampleById } from './samples';
import type { AnimationController } from './animation/animation_controller';
import type { Openers } from './startup';
import type { PoseSnapshot } from './cage_pose';
import type { AnimationState } from './animation/animator';
import { editedCageOf } from './cage_edit/edited_cage';

/** The parts of the page an opening uses. */
export interface OpeningHost {
  readonly core: CoreModule;
  readonly pool: CoreWorkerPool;
  readonly status: StatusLine;
  readonly banner: MessageBanner;
  readonly tasks: TaskRunner;
  readonly loader: DocumentLoader;
  readonly panel: Panel;
  readonly editor: PoseEditor;
  readonly animation: AnimationController;
  readonly saver: SessionSaver;
  /** Which stored session this tab writes (a new one for each opening, the read one for a restore). */
  readonly sessions: SessionKeeper;
  /** The last cage check's report, so binding the same mesh and cage again reuses it. */
  readonly checks: CageCheckCache;
  scene(): Scene | null;
  /** Replaces what is shown by a bound scene. */
  show(scene: Scene): void;
  setCamera(camera: CameraState): void;
  /** The Sample menu names what is shown. */
  showMeshInMenu(): void;
  /** Puts a restored session's posing-tool settings in place (and in the panel). */
  showPoseTools(settings: PoseToolSettings): void;
}

export class SceneOpening implements Openers {
  /** The coordinates the next bind uses (the shown scene's, once one is shown). */
  coordinates: CoordinateKind = DEFAULT_COORDINATE_KIND;
  /** The weight store the next bind asks for (the panel's Precision; AUTO_WEIGHT_STORE picks by size, weight_store.ts). */
  weightStore: WeightStoreChoice = AUTO_WEIGHT_STORE;
  readonly banner: MessageBanner;

  constructor(private readonly host: OpeningHost) {
    this.banner = host.banner;
  }

  /** Loads a sample; `keepMessage` leaves the banner's error up (a fallback after a failure). */
  async loadSample(id: string, keepMessage = false): Promise<boolean> {
    const sample = sampleById(id);
    if (!sample) {
      this.banner.error('Unknown sample "' + id + '".');
      return false;
    }
    const loaded = await this.host.tasks.run('Loading sample ' + sample.label, { keepMessage }, async (task) => {
      const { mesh, cage } = await this.host.loader.sample(sample, task);
      await this.install(mesh, cage, task);
      this.host.sessions.startNew();
    });
    // The menu shows what is loaded, also after a failed or cancelled choice.
    this.host.showMeshInMenu();
    return loaded;
  }

  /** Loads a mesh (a cage is then generated for it) or a cage for the current mesh. */
  async loadFile(name: string, bytes: Uint8Array, role: FileRole, companions: CompanionFiles = new Map()): Promise<boolean> {
    const { loader } = this.host;
    return this.host.tasks.run('Opening ' + name, {}, async (task) => {
      if (role === 'cage') {
        const scene = this.host.scene();
        if (!scene) throw new Error('Open a mesh before its cage.');
        await this.install(scene.mesh, await loader.cageFile(name, bytes, task), task);
      } else {
        const mesh = await loader.meshFile(name, bytes, task, { companions });
        // A GLB exported by this app is also its project: its cage and keys come back.
        const project = mesh.mesh.project;
        const cage = project ? await loader.projectCage(mesh, task) : await loader.generate(mesh.mesh, this.checkedPanelSettings(), task);
        await this.install(mesh, cage, task, project && isCoordinateKind(project.coordinates) ? project.coordinates : this.coordinates);
        this.host.sessions.startNew();
        if (project) {
          this.host.animation.restore({ settings: project.settings, playhead: 0, keys: project.keys }, name);
          this.host.status.done(`${name}: project restored (${project.keys.length} key${project.keys.length === 1 ? '' : 's'}).`);
        }
      }
    });
  }

  /** Opens a share link: the mesh and cage it names (files are asked for and checked), then its pose and camera. */
  async openShareLink(fragment: string): Promise<boolean> {
    const { loader } = this.host;
    return this.host.tasks.run('Opening the shared pose', {}, async (task) => {
      const link = await decodeShareLink(fragment);
      const mesh = await loader.meshReference(link.mesh, 'The link', task);
      task.check();
      const named = await loader.cageReference(link.cage, mesh, task);
      task.check();
      const cage = link.cageEdit ? await editedCageOf(named, link.cageEdit) : named;
      // Checked before anything is replaced, so a link that does not fit leaves the scene alone.
      const posed = applyDisplacement(cage.positions, link.displacement);
      const animation = link.animation && { ...link.animation, keys: applyKeys(cage.positions, link.animation) };
      await this.install(mesh, cage, task, link.coordinates ?? DEFAULT_COORDINATE_KIND);
      this.host.sessions.startNew();
      this.host.editor.show({ pose: posed, stretch: link.stretch ?? [1, 1, 1] });
      if (animation) this.host.animation.restore(animation, 'The link');
      this.host.setCamera(link.camera);
    });
  }

  /** The name of the mesh shown, if any. */
  shownMeshName(): string | undefined {
    return this.host.scene()?.mesh.mesh.name;
  }

  /** Actions started so far (startup tells from it whether the user took over). */
  actionCount(): number {
    return this.host.tasks.startedCount;
  }

  /** Opens a session of File → Recent sessions. */
  async openStoredSession(id: string): Promise<boolean> {
    const session = await this.host.sessions.read(id).catch(() => null);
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
    const { loader, panel } = this.host;
    return this.host.tasks.run('Restoring your last session', { keepMessage }, async (task) => {
      // A saved file's bytes are kept, so it is parsed again rather than asked for. The document
      // keeps the very bytes read from the store (no copy: 72 MB for a 1M-vertex OBJ), and the
      // saver knows they are stored, so its next save does not write them again.
      const mesh: MeshDocument =
        saved.mesh.kind === 'file'
          ? await loader.meshFile(saved.mesh.name, new Uint8Array(saved.mesh.bytes), task, { handedOver: true, companions: saved.mesh.companions })
          : await loader.meshReference(saved.mesh, 'The saved session', task);
      task.check();
      const cage = cageOfSession(saved);
      const weightStore = this.weightStore;
      this.weightStore = saved.precision ?? AUTO_WEIGHT_STORE;
      panel.showWeightStore(this.weightStore);
      try {
        await this.install(mesh, cage, task, saved.coordinates);
      } catch (error) {
        this.weightStore = weightStore; // what was shown stays, with its weight store
        panel.showWeightStore(weightStore);
        throw error;
      }
      if (saved.pose.pose.length === cage.positions.length) this.host.editor.show(saved.pose);
      if (saved.animation) this.host.animation.restore(saved.animation, 'The saved session');
      if (saved.camera) this.host.setCamera(saved.camera);
      if (saved.poseTools) this.host.showPoseTools(saved.poseTools);
      await this.host.sessions.adopt(stored);
    });
  }

  async generateCage(settings?: CageSettings): Promise<boolean> {
    const current = this.host.scene();
    if (!current) {
      this.banner.error('Open a mesh first.');
      return false;
    }
    return this.host.tasks.run('Generating a cage', {}, async (task) => {
      const cage = await this.host.loader.generate(current.mesh.mesh, settings ?? this.checkedPanelSettings(), task);
      await this.install(current.mesh, cage, task);
    });
  }

  /** Binds the shown mesh and cage again, keeping the pose (e.g. after the binding options changed). */
  async rebind(label = 'Binding again'): Promise<boolean> {
    const current = this.host.scene();
    if (!current) return false;
    const pose = current.deformer.pose.snapshot();
    const animation = this.host.animation.animator.state();
    return this.host.tasks.run(label, {}, async (task) => {
      await this.install(current.mesh, current.cage, task);
      this.host.editor.show(pose);
      this.host.animation.restore(animation, 'The animation');
    });
  }

  /**
   * Switches the coordinates: the mesh is bound again in the workers (progress, Cancel) and
   * the pose kept. On failure or cancel the previous coordinates stay, and the panel says so.
   */
  async setCoordinates(kind: CoordinateKind): Promise<boolean> {
    if (kind === this.host.scene()?.kind) return true;
    const previous = this.coordinates;
    this.coordinates = kind;
    if (!this.host.scene()) return true;
    const done = await this.rebind(`Binding with ${COORDINATE_LABELS[kind]} coordinates`);
    if (!done) this.coordinates = this.host.scene()?.kind ?? previous;
    this.host.panel.showCoordinates(this.coordinates);
    return done;
  }

  /**
   * Sets the weight store (the panel's Precision) and binds again, keeping the pose, as a
   * switch of coordinates does; on failure or cancel the previous choice stays.
   */
  async setWeightStore(weightStore: WeightStoreChoice): Promise<boolean> {
    if (weightStore === this.weightStore) return true;
    const previous = this.weightStore;
    this.weightStore = weightStore;
    if (!this.host.scene()) return true;
    const done = await this.rebind(weightStore === AUTO_WEIGHT_STORE ? 'Binding with the automatic precision' : `Binding with ${weightStore} weights`);
    if (!done) this.weightStore = previous;
    this.host.panel.showWeightStore(this.weightStore);
    return done;
  }

  private checkedPanelSettings(): CageSettings {
    const settings = this.host.panel.cageSettings();
    const problem = cageSettingsProblem(settings);
    if (problem) throw new Error('Cannot generate a cage: ' + problem + '.');
    return settings;
  }

  /**
   * Binds the cage edited in edit cage mode (progress, Cancel) and shows it with the pose and
   * keys carried to it; `beforeShow` runs just before it replaces the shown scene. The undo and
   * redo of that step bind through here too (`action` names them).
   */
  async bindEdited(cage: CageDocument, pose: PoseSnapshot, animation: AnimationState, beforeShow: () => void, action = 'Binding the edited cage'): Promise<boolean> {
    const current = this.host.scene();
    if (!current) return false;
    return this.host.tasks.run(action, {}, async (task) => {
      await this.install(current.mesh, cage, task, current.kind, beforeShow);
      this.host.editor.show(pose);
      this.host.animation.restore(animation, 'The animation');
      this.host.status.note(`Bound the ${cage.edit ? 'edited ' : ''}cage (${cage.positions.length / 3} vertices, ${cage.triangles.length / 3} triangles); the pose and keys followed it.`);
    });
  }

  /** Binds the mesh to the cage (the one path every bind takes) and, once ready, shows it. */
  private async install(mesh: MeshDocument, cage: CageDocument, task: Task, kind = this.coordinates, beforeShow?: () => void): Promise<void> {
    const { core, pool, status, checks } = this.host;
    const scene = await bindScene({ core, pool, status, checks }, mesh, cage, task, kind, this.weightStore);
    this.coordinates = scene.kind;
    beforeShow?.();
    this.host.show(scene);
  }
}
