// window.cageApp: the automation hook for tests and tools (documented in docs/automation-hook.md).
// Read-only views of the state plus a few actions; keep it stable, later features extend it.
import * as THREE from 'three';
import type { App } from './app';
import type { MemoryFootprint } from './memory_meter';
import type { PoseToolSettings } from './interaction/pose_tools';

export interface CageAppHook {
  ready(): Promise<void>;
  state(): {
    mesh: { name: string; vertexCount: number; triangleCount: number } | null;
    cage: { name: string; vertexCount: number; triangleCount: number; source: string } | null;
    busy: boolean;
    error: string | null;
    /** Actions started so far (a drop's action has ended when this grew and busy is false). */
    actions: number;
  };
  meshPositions(): Float32Array;
  /** Unit vertex normals of the displayed mesh (as shaded; read back from the GPU on GPU frames), file order. */
  meshNormals(): Float32Array;
  cagePositions(): Float32Array;
  project(kind: 'mesh' | 'cage', index: number): { x: number; y: number };
  /** The page URL with the current pose in its fragment (also put in the address bar). */
  shareLink(): Promise<string>;
  /** Opens file bytes as the mesh or as a cage for the current mesh; resolves true on success. */
  loadFile(name: string, bytes: Uint8Array | ArrayBuffer | number[], role: 'mesh' | 'cage'): Promise<boolean>;
  /** OBJ text of the deformed mesh or of the current cage, as the export buttons save it. */
  exportObj(kind: 'mesh' | 'cage'): string;
  /** The joint cage vertex (J+click), or null. */
  joint(): number | null;
  /** Selected cage vertices (S+click group, box selection), ascending. */
  selection(): number[];
  /**
   * Undo / redo the last cage edit (drag, stretch, reset, edit cage) like Ctrl+Z / Ctrl+Shift+Z; false when
   * there is none or one still runs. Edit cage binds a cage: it has happened once ready() resolves.
   */
  undo(): boolean;
  redo(): boolean;
  /** Reset pose, as an undoable edit (like the Reset pose button). */
  reset(): void;
  /** The displayed cage in full (float64) precision, for bit-for-bit comparisons. */
  cagePositionsExact(): Float64Array;
  /** The posing tools' settings (a copy): mirror, soft radius and falloff, pivot, gizmo. */
  poseTools(): PoseToolSettings;
  /** Mirror partner of each cage vertex (−1: unpaired; itself: on the plane), or null with mirror off. */
  mirrorPartners(): Int32Array | null;
  /** Where a world point is drawn, in client pixels (like project, for any point). */
  projectPoint(p: [number, number, number]): { x: number; y: number };
  /** The gizmo handle under the pointer ('X', 'Y', 'XY', 'E'... as three.js names them), or null. */
  gizmoAxis(): string | null;
  /** Camera position and unit view direction, world coordinates. */
  view(): { eye: [number, number, number]; direction: [number, number, number] };
  /** The coordinates the shown mesh is bound with ('mvc' or 'green'), or null. */
  coordinates(): 'mvc' | 'green' | null;
  /** Where full frames are computed ('GPU' or 'CPU, …', as the playback readout says), or null when nothing is shown. */
  framePath(): string | null;
  /** The weight store the shown mesh is bound in ('float32', 'float16' or 'fixed16'), or null. */
  weightStore(): string | null;
  /**
   * A copy of the shown mesh's coordinates, row-major by cage element: MVC weights (C rows of
   * N) or Green φ then ψ (C + T rows of N); null when nothing is shown.
   */
  coordinateValues(): { kind: 'mvc' | 'green'; rows: number; values: Float32Array } | null;
  /** The cage's triangles (as bound, after triangulation), T×3. */
  cageTriangles(): Int32Array;
  /** The mesh's vertex colours (N×3 linear RGB) while Show influence is on, else null. */
  meshColors(): Float32Array | null;
  /** The animation's keys in time order. */
  keys(): { time: number; index: number }[];
  /** Stores the pose shown as a key at `time` (default: the playhead), like K; its index, or −1 when refused. */
  addKey(time?: number): number;
  /** Removes key `index` (undoable); false when there is no such key. */
  removeKey(index: number): boolean;
  /** Moves the playhead to t seconds (clamped to the clip) and shows the pose there. */
  setTime(t: number): void;
  play(): void;
  pause(): void;
  /** The playhead, in seconds. */
  time(): number;
  /**
   * The key meshes playback blends (key_meshes.ts): how many of the current keys are held, and the
   * full frames run so far inside playback frames and ahead in idle time; null without (Green, GPU frames).
   */
  keyMeshes(): { held: number; framesInBlends: number; framesAhead: number } | null;
  /**
   * The page's memory footprint now (page wasm heap, each worker's wasm heap, page JS heap when
   * the browser measures it) and the largest sampled during the last action (memory_meter.ts).
   */
  memory(): { current: MemoryFootprint; peak: MemoryFootprint | null };
  /** The bytes Export animation (GLB) / Export pose (GLB) save. */
  exportGlb(kind: 'animation' | 'pose' | 'compressed'): Promise<Uint8Array>;
  /** Writes the tab's session now; resolves once the write succeeded or failed (persistence.ts). */
  saved(): Promise<{ failing: boolean; sessionId: string | null }>;
  /** Edit cage mode on or off, like Tab; leaving binds the edited cage (resolves false when cancelled or failed). */
  editCage(on: boolean): Promise<boolean>;
  /** Whether edit cage mode is on. */
  cageEditing(): boolean;
  /** A topology edit of edit cage mode on the selection, like its key; false when refused. */
  topologyEdit(kind: 'subdivide' | 'splitEdge' | 'collapseEdge' | 'dissolveVertex'): boolean;
  /** Selects these cage vertices (of the cage being edited, in edit cage mode). */
  select(vertices: number[]): void;
  /**
   * Edit cage mode's last live check drawn: mesh vertices outside, crossing cage triangles, when it
   * was drawn (performance.now()), and the tightness figures once measured; null outside the mode.
   */
  liveCheck(): {
    outside: number; crossing: number[]; shownAt: number; checkMs: number; computeMs: number; testedVertices: number;
    /** Whether the check drawn is of the cage as it is now. */
    current: boolean;
    tightness: { meanDistance: number; hausdorff: number; volumeRatio: number } | null;
  } | null;
}

/**
 * The hook exists from the first script run; ready() waits for the app to start.
 * The synchronous calls need a started app (await ready() first).
 */
export function createAutomationHook(started: Promise<App>): CageAppHook {
  let app!: App;
  void started.then((a) => (app = a));
  return {
    ready: async () => (await started).ready(),
    state: () => {
      const scene = app.scene;
      return {
        mesh: scene && {
          name: scene.mesh.mesh.name,
          vertexCount: scene.mesh.mesh.positions.length / 3,
          triangleCount: scene.mesh.mesh.triangles.length / 3,
        },
        cage: scene && {
          name: scene.cage.name,
          vertexCount: scene.cage.positions.length / 3,
          triangleCount: scene.cage.triangles.length / 3,
          source: scene.cage.source,
        },
        busy: app.busy,
        error: app.banner.lastErrorText,
        actions: app.tasks.startedCount,
      };
    },
    meshPositions: () => {
      app.scene?.deformer.flush();
      return app.scene ? app.scene.meshView.current.slice() : new Float32Array();
    },
    meshNormals: () => {
      app.scene?.deformer.flush();
      return app.scene ? app.scene.meshView.currentNormals.slice() : new Float32Array();
    },
    cagePositions: () => {
      const deformer = (app.cageEdit.view ?? app.scene)?.deformer;
      deformer?.flush();
      return deformer ? Float32Array.from(deformer.pose.display) : new Float32Array();
    },
    shareLink: async () => (await started).recording.shareLink(),
    loadFile: async (name, bytes, role) => (await started).opening.loadFile(name, bytes instanceof Uint8Array ? bytes : new Uint8Array(bytes), role),
    exportObj: (kind) => app.recording.exportObj(kind),
    joint: () => app.interaction.joint,
    selection: () => app.interaction.selection,
    undo: () => app.editor.undo(),
    redo: () => app.editor.redo(),
    reset: () => app.editor.reset(),
    keys: () => app.animator.keys.map((k, index) => ({ time: k.time, index })),
    addKey: (time) => app.animator.addKey(time),
    removeKey: (index) => app.animator.removeKey(index),
    setTime: (t) => app.animator.setTime(t),
    play: () => app.animator.play(),
    pause: () => app.animator.pause(),
    time: () => app.animator.time,
    keyMeshes: () => {
      const meshes = app.scene?.deformer.keyMeshes;
      return meshes ? { held: meshes.heldCount(app.animator.revision), framesInBlends: meshes.framesInBlends, framesAhead: meshes.framesAhead } : null;
    },
    exportGlb: async (kind) => (await started).recording.exportGlb(kind),
    saved: async () => {
      const a = await started;
      a.recording.saveSoon();
      await a.saver.flush();
      return { failing: a.saver.savingFails, sessionId: a.sessions.tab.id };
    },
    memory: () => ({ current: app.memory.current(), peak: app.memory.peak }),
    view: () => {
      const camera = app.viewer.camera;
      camera.updateMatrixWorld();
      const eye = new THREE.Vector3().setFromMatrixPosition(camera.matrixWorld);
      const direction = camera.getWorldDirection(new THREE.Vector3());
      return { eye: [eye.x, eye.y, eye.z], direction: [direction.x, direction.y, direction.z] };
    },
    coordinates: () => app.scene?.kind ?? null,
    weightStore: () => app.scene?.interpolator.store ?? null,
    framePath: () => app.scene?.deformer.framePath ?? null,
    coordinateValues: () => {
      const scene = app.scene;
      if (!scene) return null;
      const values = scene.interpolator.copyCoordinates();
      return { kind: scene.kind, rows: values.length / scene.interpolator.pointCount, values };
    },
    cageTriangles: () => ((app.cageEdit.view ?? app.scene)?.cage.triangles.slice() ?? new Int32Array()),
    ...toolHooks(() => app, started),
    meshColors: () => app.scene?.meshView.colors?.slice() ?? null,
    project: (kind, index) => {
      const scene = app.cageEdit.view ?? app.scene;
      if (!scene) throw new Error('nothing is loaded');
      scene.deformer.flush();
      const source = kind === 'mesh' ? scene.meshView.current : scene.deformer.pose.display;
      if (!Number.isInteger(index) || index < 0 || 3 * index >= source.length) throw new Error(`no ${kind} vertex ${index}`);
      return app.viewer.project(new THREE.Vector3(source[3 * index], source[3 * index + 1], source[3 * index + 2]));
    },
  };
}

type ToolHooks = Pick<CageAppHook, 'cagePositionsExact' | 'projectPoint' | 'gizmoAxis' | 'poseTools' | 'mirrorPartners' | 'editCage' | 'cageEditing' | 'topologyEdit' | 'select' | 'liveCheck'>;

/** The members for the posing tools and edit cage mode (`current()`: the started app). */
function toolHooks(current: () => App, started: Promise<App>): ToolHooks {
  return {
    cagePositionsExact: () => {
      const scene = current().cageEdit.view ?? current().scene; // in edit cage mode, the edited rest cage
      scene?.deformer.flush();
      return scene ? scene.deformer.pose.display.slice() : new Float64Array();
    },
    projectPoint: (p) => current().viewer.project(new THREE.Vector3(p[0], p[1], p[2])),
    gizmoAxis: () => current().interaction.gizmoAxis,
    poseTools: () => ({ ...current().interaction.tools.settings }),
    mirrorPartners: () => current().interaction.mirrorPartners(),
    editCage: async (on) => {
      const a = await started;
      return on ? a.cageEdit.enter() : a.cageEdit.leave();
    },
    cageEditing: () => current().cageEdit.active,
    topologyEdit: (kind) => current().cageEdit.topologyEdit(kind),
    select: (vertices) => current().interaction.select(vertices),
    liveCheck: () => {
      const live = current().cageEdit.liveCheck;
      if (!live) return null;
      const c = live.contacts;
      return {
        outside: c?.contacts.outside.length ?? 0, crossing: c ? Array.from(c.contacts.crossing) : [], shownAt: c?.shownAt ?? -1,
        checkMs: c?.checkMs ?? -1, computeMs: c?.contacts.computeMs ?? -1, testedVertices: c?.contacts.testedVertices ?? 0, tightness: live.tightness, current: live.current,
      };
    },
  };
}
