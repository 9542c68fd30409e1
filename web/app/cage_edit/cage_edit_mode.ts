// Edit cage mode: the user edits the REST cage of the bound scene (drags and the posing tools
// move its vertices, topology edits change its faces) while the mesh stays at rest. Leaving the
// mode binds the mesh to the edited cage in the workers (progress, Cancel); a cancelled or
// failed bind returns to the mode with the edits kept. The pose and every key are carried to
// the edited cage as displacements from the rest cage (vertex_parents.ts carryPose): a vertex
// only moved in the rest cage keeps its displacement, a new one gets its parents' blend.
//
// Undo covers every edit in the mode: moves go into the mode's own history (PoseEditor's nested
// one) as in posing, topology edits as edits that swap the whole edited cage (positions, faces,
// parents). The posing history is set aside meanwhile; leaving with a bind ends the mode's
// history and records one step "edit cage" over the posing steps (cage_edit_step.ts), whose undo
// binds the cage from before the mode again.
import { carryPose, composeKept, composeParents, identityParents, type VertexParents } from '../../core/cage_edit/vertex_parents';
import { collapseEdge, dissolveVertex, facesOfVertices, splitEdge, subdivideFaces, type TopologyEdit } from '../../core/cage_edit/cage_topology_edit';
import { sameValues } from '../../core/same_values';
import type { PoseSnapshot } from '../cage_pose';
import type { CageDocument } from '../documents';
import type { PoseEditor } from '../pose_editor';
import type { TopologyEditKind } from '../panel';
import type { Scene } from '../scene_builder';
import type { Viewer } from '../viewer';
import type { AnimationState } from '../animation/animator';
import { EditView } from './edit_view';
import { LiveCheck, type LiveCheckResult } from './live_check';
import { OutsidePoints } from './outside_points';
import type { CoreWorkerPool } from '../../core/worker_pool';
import type { CageQualityReport } from '../../core/worker_protocol';
import { editedCageDocument } from './edited_cage';
import { regenerateRegion, type RegionWork } from './region_regenerate';
import { DEFAULT_REGION_DENSITY, type RegionDensity } from '../../core/cage_edit/region_subdivide';
import { cageEditStep, type BoundCage } from './cage_edit_step';

/** The edited cage relative to the bound one: faces, which bound vertex each leading one is, and every vertex's parents. */
interface EditedTopology {
  positions: Float64Array;
  triangles: Int32Array;
  kept: Int32Array;
  parents: VertexParents;
}

export interface CageEditHost {
  readonly viewer: Viewer;
  readonly pool: CoreWorkerPool;
  readonly editor: PoseEditor;
  /** The bound scene (edited in the mode; replaced once the edited cage is bound). */
  scene(): Scene | null;
  busy(): boolean;
  /** The animation now (its keys are carried to the edited cage). */
  animation(): AnimationState;
  pauseAnimation(): void;
  /** Selected cage vertices of what is edited. */
  selection(): number[];
  /**
   * Binds the mesh to `cage` (progress, Cancel; `action` names it, default: binding the edited
   * cage), then shows `pose` and `animation`; calls `beforeShow` just before the new scene
   * replaces the old one. False when cancelled or failed.
   */
  bind(cage: CageDocument, pose: PoseSnapshot, animation: AnimationState, beforeShow: () => void, action?: string): Promise<boolean>;
  /** Runs an action with progress and Cancel (Regenerate region's shrink-wrap). */
  run: RegionWork['run'];
  progress: RegionWork['progress'];
  note(text: string): void;
  refused(text: string): void;
  /** The mode started or ended, or what is edited changed (view, panel, status line). */
  changed(): void;
}

interface Session {
  scene: Scene;
  /** The pose and animation when the mode started: carried to the edited cage on leaving. */
  pose: PoseSnapshot;
  animation: AnimationState;
  meshRest: Float32Array;
  topology: EditedTopology;
  view: EditView;
  live: LiveCheck;
  outside: OutsidePoints;
  /** LiveCheck.version when the faces last changed: older contact results name other triangles. */
  facesSince: number;
  contacts: LiveCheckResult | null;
  tightness: CageQualityReport | null;
}

export class CageEditMode {
  private session: Session | null = null;
  private leaving = false;
  /** How much denser Regenerate region makes the selected faces (the panel's Region density). */
  regionDensity: RegionDensity = DEFAULT_REGION_DENSITY;

  constructor(private readonly host: CageEditHost) {}

  get active(): boolean {
    return this.session !== null;
  }

  /** What the interaction edits while the mode is on, else null. */
  get view(): EditView | null {
    return this.session?.view ?? null;
  }

  /** The last live check drawn and the last tightness figures, or null. */
  get liveCheck(): { contacts: LiveCheckResult | null; tightness: CageQualityReport | null; current: boolean } | null {
    const s = this.session;
    return s && { contacts: s.contacts, tightness: s.tightness, current: s.contacts?.version === s.live.version };
  }

  /** The edited cage was drawn moved (the app's frame, during and after a drag, undo of a move). */
  cageMoved(): void {
    this.session?.live.changed();
  }

  /** The edited rest cage (positions as edited now), or null outside the mode. */
  editedCage(): { positions: Float64Array; triangles: Int32Array } | null {
    const s = this.session;
    return s && { positions: s.view.positions(), triangles: s.topology.triangles };
  }

  toggle(): Promise<boolean> {
    return this.active ? this.leave() : Promise.resolve(this.enter());
  }

  enter(): boolean {
    const scene = this.host.scene();
    if (this.session || !scene) return false;
    if (this.host.busy()) {
      this.host.refused('Wait for the current action to finish (or cancel it) before editing the cage.');
      return false;
    }
    this.host.pauseAnimation();
    scene.deformer.flush();
    const meshRest = Float32Array.from(scene.mesh.mesh.positions);
    const n = scene.cage.positions.length / 3;
    const topology: EditedTopology = {
      positions: scene.cage.positions.slice(), triangles: scene.cage.triangles,
      kept: Int32Array.from({ length: n }, (_, i) => i), parents: identityParents(n),
    };
    const live = this.makeLiveCheck(scene);
    const session: Session = {
      scene, pose: scene.deformer.pose.snapshot(), animation: this.host.animation(), meshRest, topology, view: this.makeView(scene, meshRest, topology),
      live, outside: new OutsidePoints(meshRest), facesSince: 0, contacts: null, tightness: null,
    };
    this.session = session;
    scene.meshView.update(meshRest);
    this.host.viewer.scene.remove(scene.cageView.object);
    this.host.viewer.scene.add(session.view.cageView.object, session.outside.object);
    live.changed();
    this.host.editor.beginNested(session.view.deformer);
    this.host.changed();
    this.host.note('Editing the rest cage: drags and the posing tools move it, the mesh stays. Tab binds the edited cage and returns to posing.');
    return true;
  }

  /** Leaves the mode: binds the edited cage (or, when nothing changed, shows the pose again). */
  async leave(): Promise<boolean> {
    const s = this.session;
    if (!s || this.leaving) return false;
    if (this.host.editor.gestureActive) return false;
    const carried = this.carried(s);
    if (!carried) {
      this.restore(s);
      this.host.note('Left edit cage mode; the cage is unchanged.');
      return true;
    }
    const { cage: edited, pose, animation } = carried;
    this.leaving = true;
    // The workers are the bind's: the live check waits (and starts again if the bind does not end the mode).
    s.live.stop();
    try {
      const bound = await this.host.bind(edited, pose, animation, () => this.finishBound(s, carried));
      if (!bound && this.session) {
        s.live = this.makeLiveCheck(s.scene);
        s.facesSince = 0;
        s.live.changed();
        this.host.changed();
        this.host.note('Still editing the cage; the edits are kept. Tab binds again.');
      }
      return bound;
    } finally {
      this.leaving = false;
    }
  }

  /**
   * Another scene replaces the one being edited (a file, a sample, a link or a session opened):
   * the mode ends without binding. The replaced scene's session recorded the edits (pendingBind)
   * just before, so where the new scene starts a session of its own, reopening the old one binds them.
   */
  abandon(): void {
    if (!this.session) return;
    this.finish();
    this.host.editor.endNested();
    this.host.note('Left edit cage mode: another mesh or cage was opened before the edited cage was bound.');
  }

  /**
   * What leaving the mode would bind now: the edited cage with the pose and keys carried to it;
   * null outside the mode or while the cage is unchanged. Sessions and links record this, so
   * edits not yet bound survive a reload (which binds them).
   */
  pendingBind(): { cage: CageDocument; pose: PoseSnapshot; animation: AnimationState } | null {
    return this.session && this.carried(this.session);
  }

  private carried(s: Session): { cage: CageDocument; pose: PoseSnapshot; animation: AnimationState } | null {
    const positions = s.view.positions().slice();
    const { triangles, kept, parents } = s.topology;
    const cage = s.scene.cage;
    if (triangles === cage.triangles && sameValues(positions, cage.positions)) return null;
    return {
      cage: editedCageDocument(cage, positions, triangles, kept),
      pose: { pose: carryPose(cage.positions, s.pose.pose, positions, parents), stretch: s.pose.stretch },
      animation: { ...s.animation, keys: s.animation.keys.map((k) => ({ ...k, pose: carryPose(cage.positions, k.pose, positions, parents) })) },
    };
  }

  /** A topology edit on the selection (the keys and the panel); refused with the reason outside the mode. */
  topologyEdit(kind: TopologyEditKind): boolean {
    if (!this.session) return this.refuse('Topology edits work in edit cage mode: press Tab (or tick Edit cage) first.');
    if (kind === 'subdivide') return this.subdivide();
    if (kind === 'splitEdge') return this.splitEdge();
    if (kind === 'collapseEdge') return this.collapseEdge();
    return this.dissolveVertex();
  }

  subdivide(): boolean {
    const s = this.session;
    if (!s) return false;
    const faces = facesOfVertices(s.topology.triangles, this.host.selection());
    return this.apply(subdivideFaces(this.current(s), faces));
  }

  splitEdge(): boolean {
    const pair = this.selectedPair('Split edge');
    return pair !== null && this.apply(splitEdge(this.current(this.session!), pair[0], pair[1]));
  }

  collapseEdge(): boolean {
    const pair = this.selectedPair('Collapse edge');
    return pair !== null && this.apply(collapseEdge(this.current(this.session!), pair[0], pair[1]));
  }

  dissolveVertex(): boolean {
    const s = this.session;
    if (!s) return false;
    const selection = this.host.selection();
    if (selection.length !== 1) return this.refuse(`Dissolve vertex: select exactly one cage vertex of valence 3 (${selection.length} selected).`);
    return this.apply(dissolveVertex(this.current(s), selection[0]));
  }

  /**
   * Regenerate region on the selected faces at regionDensity (W and the panel): one action with
   * progress and Cancel, applied as one undoable edit if the cage did not change meanwhile.
   */
  async regenerateRegion(): Promise<boolean> {
    const s = this.session;
    if (!s) return this.refuse('Regenerate region works in edit cage mode: press Tab (or tick Edit cage) first.');
    if (this.host.busy()) return this.refuse('Wait for the current action to finish (or cancel it) before regenerating a region.');
    if (this.host.editor.gestureActive) return false;
    const topology = s.topology;
    const cage = { positions: s.view.positions().slice(), triangles: topology.triangles };
    const faces = facesOfVertices(cage.triangles, this.host.selection());
    const work: RegionWork = { pool: this.host.pool, run: this.host.run, progress: this.host.progress };
    const edit = await regenerateRegion(work, s.scene.mesh.mesh, cage, faces, this.regionDensity);
    if (!edit) return false;
    if (!edit.ok) return this.refuse('Cannot regenerate the region: ' + edit.reason + '.');
    if (this.session !== s || s.topology !== topology || !sameValues(s.view.positions(), cage.positions))
      return this.refuse('The cage changed while the region was regenerated; nothing was applied (regenerate it again).');
    return this.apply(edit);
  }

  private selectedPair(what: string): [number, number] | null {
    if (!this.session) return null;
    const selection = this.host.selection();
    if (selection.length !== 2) {
      this.refuse(`${what}: select the two ends of one edge (${selection.length} cage vertices selected).`);
      return null;
    }
    return [selection[0], selection[1]];
  }

  private current(s: Session): { positions: Float64Array; triangles: Int32Array } {
    return { positions: s.view.positions(), triangles: s.topology.triangles };
  }

  private refuse(reason: string): false {
    this.host.refused(reason);
    return false;
  }

  /** Applies an accepted topology edit as an undoable edit, or says why it was refused. */
  private apply(edit: TopologyEdit): boolean {
    const s = this.session;
    if (!s) return false;
    if (!edit.ok) return this.refuse('Cannot edit the cage: ' + edit.reason + '.');
    if (this.host.editor.gestureActive) return false;
    const before: EditedTopology = { ...s.topology, positions: s.view.positions().slice() };
    const r = edit.result;
    const after: EditedTopology = {
      positions: r.cage.positions, triangles: r.cage.triangles,
      kept: composeKept(before.kept, r.keptVertices), parents: composeParents(before.parents, r.parents),
    };
    this.show(after);
    const label = r.summary;
    this.host.editor.record({ label, undo: () => this.show(before), redo: () => this.show(after) });
    this.host.note(label[0].toUpperCase() + label.slice(1) + ' (Ctrl+Z to undo).');
    return true;
  }

  /** Shows `topology` as the edited cage (a new view: the interaction starts on it afresh). */
  private show(topology: EditedTopology): void {
    const s = this.session;
    if (!s) return;
    const old = s.view;
    s.topology = { ...topology, positions: topology.positions.slice() };
    s.view = this.makeView(s.scene, s.meshRest, s.topology);
    this.host.viewer.scene.remove(old.cageView.object);
    old.dispose();
    this.host.viewer.scene.add(s.view.cageView.object);
    this.host.editor.retarget(s.view.deformer);
    s.live.changed();
    s.facesSince = s.live.version;
    s.contacts = null;
    s.tightness = null;
    this.host.changed();
    this.host.viewer.requestFrame();
  }

  private makeLiveCheck(scene: Scene): LiveCheck {
    return new LiveCheck(this.host.pool, scene.mesh.mesh, {
      cage: () => this.editedCage(),
      contacts: (result) => this.showContacts(result),
      tightness: (report) => {
        if (this.session) this.session.tightness = report;
        this.host.changed();
      },
      failed: (message) => this.host.refused('The live cage check failed: ' + message),
    });
  }

  private showContacts(result: LiveCheckResult): void {
    const s = this.session;
    if (!s || result.version < s.facesSince) return;
    s.contacts = result;
    s.view.cageView.showCrossing(result.contacts.crossing);
    s.outside.show(result.contacts.outside);
    result.shownAt = performance.now();
    this.host.changed();
    this.host.viewer.requestFrame();
  }

  private makeView(scene: Scene, meshRest: Float32Array, t: EditedTopology): EditView {
    return new EditView(scene.meshView, meshRest, t.positions, t.triangles);
  }

  /** Back to posing the bound cage, unchanged, with the posing history as it was. */
  private restore(s: Session): void {
    this.finish();
    this.host.viewer.scene.add(s.scene.cageView.object);
    this.host.editor.endNested();
    this.host.editor.retarget(s.scene.deformer);
    this.host.editor.show(s.pose);
  }

  /**
   * The edited cage is bound and about to be shown: the mode ends, the posing history is in use
   * again and gets the step "edit cage" (from the cage, pose and keys when the mode began to
   * `after`), and keeps it through the scene's attach.
   */
  private finishBound(s: Session, after: BoundCage): void {
    this.finish();
    const editor = this.host.editor;
    editor.endNested();
    const before: BoundCage = { cage: s.scene.cage, pose: s.pose, animation: s.animation };
    const binder = {
      bind: (state: BoundCage, action: string, beforeShow: () => void) => {
        if (!this.host.busy() && !this.session) return this.host.bind(state.cage, state.pose, state.animation, beforeShow, action);
        this.host.refused('Wait for the current action to finish (or cancel it), and leave edit cage mode, before undoing or redoing edit cage.');
        return Promise.resolve(false);
      },
      keepHistory: () => editor.keepHistoryOnAttach(),
    };
    editor.record(cageEditStep(binder, before, after));
    editor.keepHistoryOnAttach();
  }

  /** Ends the mode (the edited cage is about to be shown bound, or the bound one again). */
  private finish(): void {
    const s = this.session;
    if (!s) return;
    this.session = null;
    s.live.stop();
    this.host.viewer.scene.remove(s.view.cageView.object, s.outside.object);
    s.view.dispose();
    s.outside.dispose();
    this.host.changed();
    this.host.viewer.requestFrame();
  }
}
