// The application: what is loaded (mesh, cage, pose), how it gets there (parse, generate, bind
// in workers), and what is shown. A new mesh or cage replaces the current one only once it is
// fully ready; until then, and on any failure, the user keeps what they had.
import * as THREE from 'three';
import type { CoreModule } from '../core/wasm_module';
import type { ParsedMesh } from '../core/mesh_types';
import type { CageParameters, CageQualityReport } from '../core/worker_protocol';
import { CancelledError, CoreWorkerPool } from '../core/worker_pool';
import { Interpolator } from '../core/interpolator';
import { analyzeTopology } from '../core/topology';
import { cageProblem, orientOutward } from '../core/cage_checks';
import { Viewer } from './viewer';
import { MeshView } from './mesh_view';
import { CageView } from './cage_view';
import { CagePose, type PoseSnapshot } from './cage_pose';
import { Deformer } from './deformer';
import { StatusLine, formatMilliseconds } from './status_line';
import { MessageBanner } from './message_banner';
import { Panel } from './panel';
import { CageInteraction } from './interaction/cage_interaction';
import { sampleById, type Sample } from './samples';
import { FileInput } from './file_input';
import { sha256Hex } from '../core/sha256';
import { fetchLimited } from '../core/fetch_limited';
import { MAX_MESH_FILE_BYTES } from '../core/mesh_types';
import { applyDisplacement, decodeShareLink, type ShareMeshRef } from '../core/share_link';
import { writeCageObj, writeObj } from '../core/obj_writer';
import { copyToClipboard, shareFragment } from './sharing';
import { derivedName, downloadText } from './download';
import { SessionSaver, type SavedSession } from './persistence';

/** Weights above this many bytes are refused before binding (4 bytes per mesh × cage vertex). */
export const WEIGHT_BUDGET_BYTES = 1024 * 1024 * 1024;

export type CageSource = 'sample' | 'file' | 'generated';

export interface MeshDocument {
  mesh: ParsedMesh;
  /** Where it came from: a built-in sample, or a file whose bytes are kept for saving. */
  origin: { kind: 'sample'; id: string } | { kind: 'url'; url: string } | { kind: 'file'; bytes: ArrayBuffer };
}

export interface CageDocument {
  name: string;
  positions: Float64Array;
  triangles: Int32Array;
  source: CageSource;
  params?: CageParameters;
  /** SHA-256 of the file a user's cage came from, so a share link can ask for it. */
  sha256?: string;
  quality?: CageQualityReport;
  timings?: Record<string, number>;
}

interface Scene {
  mesh: MeshDocument;
  cage: CageDocument;
  meshView: MeshView;
  cageView: CageView;
  interpolator: Interpolator;
  deformer: Deformer;
}

export class App {
  readonly viewer: Viewer;
  readonly status: StatusLine;
  readonly banner: MessageBanner;
  readonly panel: Panel;
  readonly fileInput: FileInput;
  readonly saver = new SessionSaver();
  /** Handles, drags, selection and undo/redo of cage edits (web/app/interaction). */
  readonly interaction: CageInteraction;
  scene: Scene | null = null;
  private busyCount = 0;
  private readyWaiters: (() => void)[] = [];
  /** Incremented by every user action that supersedes work in flight. */
  private epoch = 0;
  private cageVisible = true;

  constructor(
    readonly core: CoreModule,
    readonly pool: CoreWorkerPool,
    container: HTMLElement,
    statusElement: HTMLElement,
    messageElement: HTMLElement,
    dropHint: HTMLElement,
    private readonly cancelButton: HTMLButtonElement,
  ) {
    cancelButton.onclick = () => this.cancel();
    window.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && this.busy && !e.defaultPrevented && !(e.target as Element | null)?.closest?.('dialog')) this.cancel();
    });
    this.viewer = new Viewer(container);
    this.status = new StatusLine(statusElement);
    this.banner = new MessageBanner(messageElement);
    this.viewer.beforeRender = () => {
      const deformer = this.scene?.deformer;
      if (!deformer) return;
      deformer.flush();
      // Saved from the deformer's flag, since a flush elsewhere (end of a drag, the hook,
      // export) may have applied the change before this frame.
      if (deformer.takeUnsaved()) this.saveSoon();
    };
    window.addEventListener('pagehide', () => void this.saver.flush());
    this.viewer.controls.addEventListener('end', () => this.saveSoon());
    this.saver.onError = (message) => this.banner.warning(message);
    this.fileInput = new FileInput(
      {
        hasMesh: () => this.scene !== null,
        open: (name, bytes, role) => void this.loadFile(name, bytes, role),
        error: (message) => this.banner.error(message),
      },
      dropHint,
    );
    this.pool.onWorkerDied = (reason) =>
      this.banner.error('A computation worker failed (' + reason + '). A fresh one was started; your mesh, cage and pose are kept.');
    this.panel = new Panel({
      loadSample: (id) => void this.loadSample(id),
      openFile: (role) => this.fileInput.pick(role),
      exportObj: (kind) => this.download(kind),
      copyLink: () => void this.copyLink(),
      generateCage: () => void this.generateCage(),
      stretchChanged: (axis, value, final) => this.interaction.stretchChanged(axis, value, final),
      reset: () => this.interaction.reset(),
      cageVisibility: (on) => {
        this.cageVisible = on;
        if (this.scene) this.scene.cageView.visible = on;
        this.viewer.requestFrame();
      },
    });
    this.interaction = new CageInteraction(this);
  }

  get busy(): boolean {
    return this.busyCount > 0;
  }

  /** Resolves once nothing is in flight and a mesh with a bound cage is shown. */
  ready(): Promise<void> {
    if (!this.busy && this.scene) return Promise.resolve();
    return new Promise((resolve) => this.readyWaiters.push(resolve));
  }

  // ---- loading ---------------------------------------------------------------------------

  /** Loads a sample; `keepMessage` leaves the banner's error up (a fallback after a failure). */
  async loadSample(id: string, keepMessage = false): Promise<boolean> {
    const sample = sampleById(id);
    if (!sample) {
      this.banner.error('Unknown sample "' + id + '".');
      return false;
    }
    const loaded = await this.run('Loading sample ' + sample.label, keepMessage, async (epoch) => {
      const [meshBytes, cageBytes] = await Promise.all([fetchBytes(sample.mesh), fetchBytes(sample.cage)]);
      const mesh = await this.parse(fileName(sample.mesh), meshBytes, epoch);
      const cageMesh = await this.parse(fileName(sample.cage), cageBytes, epoch);
      this.checkEpoch(epoch);
      const cage = this.prepareCage(cageMesh, 'sample');
      await this.install({ mesh, origin: { kind: 'sample', id: sample.id } }, cage, epoch);
    });
    // The menu shows what is loaded, also after a failed or cancelled choice.
    const origin = this.scene?.mesh.origin;
    if (origin?.kind === 'sample') this.panel.showSample(origin.id);
    return loaded;
  }

  /** Loads a mesh (a cage is then generated for it) or a cage for the current mesh. */
  async loadFile(name: string, bytes: Uint8Array, role: 'mesh' | 'cage'): Promise<boolean> {
    return this.run('Opening ' + name, false, async (epoch) => {
      const parsed = await this.parse(name, bytes, epoch);
      if (role === 'cage') {
        if (!this.scene) throw new Error('Open a mesh before its cage.');
        const cage = this.prepareCage(parsed, 'file');
        cage.sha256 = await sha256Hex(bytes).catch(() => undefined);
        await this.install(this.scene.mesh, cage, epoch);
      } else {
        const mesh: MeshDocument = { mesh: parsed, origin: { kind: 'file', bytes: bytes.slice().buffer } };
        const cage = await this.generate(parsed, this.cageParameters(), epoch);
        await this.install(mesh, cage, epoch);
      }
    });
  }

  /**
   * Opens a share link: the mesh and cage it names (files are asked for and checked by their
   * SHA-256), then its cage displacement and camera.
   */
  async openShareLink(fragment: string): Promise<boolean> {
    return this.run('Opening the shared pose', false, async (epoch) => {
      const link = await decodeShareLink(fragment);
      const mesh = await this.openMeshReference(link.mesh, 'The link');
      this.checkEpoch(epoch);
      let cage: CageDocument;
      if (link.cage.kind === 'sample') {
        const sample = sampleById(link.cage.id);
        if (!sample) throw new Error(`The link names a sample cage "${link.cage.id}" that this version does not have.`);
        cage = this.prepareCage(await this.parse(fileName(sample.cage), await fetchBytes(sample.cage)), 'sample');
      } else if (link.cage.kind === 'generated') {
        const { sparseness, targetFaces } = link.cage;
        cage = await this.generate(mesh.mesh, targetFaces ? { targetFaces } : { sparseness: sparseness ?? 0.5 }, epoch);
      } else {
        const bytes = await this.askForFile(link.cage.name, link.cage.sha256, 'cage');
        cage = this.prepareCage(await this.parse(link.cage.name, bytes), 'file');
        cage.sha256 = link.cage.sha256;
      }
      this.checkEpoch(epoch);
      // Checked before anything is replaced, so a link that does not fit leaves the scene alone.
      const posed = applyDisplacement(cage.positions, link.displacement);
      await this.install(mesh, cage, epoch);
      this.applyPose({ pose: posed, stretch: link.stretch ?? [1, 1, 1] });
      this.setCamera(link.camera);
      if (link.camera.fov) {
        this.viewer.camera.fov = link.camera.fov;
        this.viewer.camera.updateProjectionMatrix();
      }
      this.viewer.requestFrame();
    });
  }

  /** The mesh a link or a saved session names: a sample, a URL, or a file the user is asked for. */
  private async openMeshReference(ref: ShareMeshRef, namedBy: string): Promise<MeshDocument> {
    if (ref.kind === 'sample') {
      const sample = sampleById(ref.id);
      if (!sample) throw new Error(`${namedBy} names a sample "${ref.id}" that this version does not have.`);
      return { mesh: await this.parse(fileName(sample.mesh), await fetchBytes(sample.mesh)), origin: { kind: 'sample', id: sample.id } };
    }
    if (ref.kind === 'url') {
      this.status.progress('Fetching ' + ref.url);
      const bytes = await fetchLimited(ref.url, MAX_MESH_FILE_BYTES);
      const name = decodeURIComponent(new URL(ref.url).pathname.split('/').pop() || 'mesh.obj');
      return { mesh: await this.parse(name, bytes), origin: { kind: 'url', url: ref.url } };
    }
    const bytes = await this.askForFile(ref.name, ref.sha256, 'mesh');
    return { mesh: await this.parse(ref.name, bytes), origin: { kind: 'file', bytes: bytes.slice().buffer } };
  }

  /** Waits for the user to drop (or pick) the file a link names, and checks its fingerprint. */
  private askForFile(name: string, sha256: string, role: 'mesh' | 'cage'): Promise<Uint8Array> {
    this.banner.warning(`This link uses your own ${role} file ${name}. Drop it on the page (or pick it) to continue.`);
    this.status.progress(`Waiting for ${name} (SHA-256 ${sha256.slice(0, 12)}…)`);
    return new Promise((resolve, reject) => {
      const intercept = async (droppedName: string, bytes: Uint8Array) => {
        const actual = await sha256Hex(bytes);
        if (this.fileInput.intercept !== intercept) return false; // superseded while hashing
        if (actual !== sha256) {
          this.banner.error(`${droppedName} is not the file this link was made with (its SHA-256 differs). Drop ${name}.`);
          return true; // keep waiting
        }
        this.fileInput.intercept = null;
        this.cancelWaiting = null;
        resolve(bytes);
        return true;
      };
      this.fileInput.intercept = intercept;
      this.cancelWaiting = () => {
        if (this.fileInput.intercept === intercept) this.fileInput.intercept = null;
        reject(new CancelledError('stopped waiting for ' + name));
      };
    });
  }

  private cancelWaiting: (() => void) | null = null;

  /** The share link of what is shown (the page URL with the pose in its fragment). */
  async shareLink(): Promise<string> {
    const scene = this.scene;
    if (!scene) throw new Error('Nothing to share yet.');
    scene.deformer.flush();
    const fragment = await shareFragment(scene.mesh, scene.cage, scene.deformer.pose, this.viewer);
    const url = location.href.split('#')[0] + '#' + fragment;
    history.replaceState(null, '', url);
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

  /** OBJ text of the deformed mesh (original order, faces and texture coordinates) or the cage. */
  exportObj(kind: 'mesh' | 'cage'): string {
    const scene = this.scene;
    if (!scene) throw new Error('Nothing to export yet.');
    scene.deformer.flush();
    if (kind === 'mesh') return writeObj(scene.mesh.mesh, scene.meshView.current, { normals: true });
    return writeCageObj(scene.deformer.pose.display, scene.cage.triangles, `cage of ${scene.mesh.mesh.name} (${scene.cage.name})`);
  }

  private download(kind: 'mesh' | 'cage') {
    try {
      const scene = this.scene;
      const text = this.exportObj(kind);
      const base = kind === 'mesh' ? scene!.mesh.mesh.name : scene!.mesh.mesh.name.replace(/\.[^.]*$/, '') + '-cage.obj';
      downloadText(derivedName(base, 'deformed'), text);
    } catch (error) {
      this.banner.error('Could not export: ' + (error instanceof Error ? error.message : String(error)));
    }
  }

  /** Reopens a saved session: its mesh, its cage as saved, its pose and camera. */
  async restoreSession(saved: SavedSession): Promise<boolean> {
    return this.run('Restoring your last session', false, async (epoch) => {
      // A saved file's bytes are kept, so it is parsed again rather than asked for.
      const mesh: MeshDocument =
        saved.mesh.kind === 'file'
          ? { mesh: await this.parse(saved.mesh.name, new Uint8Array(saved.mesh.bytes)), origin: { kind: 'file', bytes: saved.mesh.bytes } }
          : await this.openMeshReference(saved.mesh, 'The saved session');
      this.checkEpoch(epoch);
      const cage: CageDocument = {
        name: saved.cage.name,
        positions: saved.cage.positions,
        triangles: saved.cage.triangles,
        source: saved.cage.source,
        params: saved.cage.params,
        sha256: saved.cage.sha256,
      };
      await this.install(mesh, cage, epoch);
      if (saved.pose.pose.length === cage.positions.length) this.applyPose(saved.pose);
      if (saved.camera) this.setCamera(saved.camera);
      this.viewer.requestFrame();
    });
  }

  setCamera(camera: { position: number[]; target: number[]; up?: number[] }): void {
    this.viewer.camera.position.fromArray(camera.position);
    if (camera.up) this.viewer.camera.up.fromArray(camera.up);
    this.viewer.controls.target.fromArray(camera.target);
    this.viewer.controls.update();
    this.viewer.requestFrame();
  }

  /** The state worth keeping across a reload, or null when nothing is loaded. */
  sessionState(): SavedSession | null {
    const scene = this.scene;
    if (!scene) return null;
    const origin = scene.mesh.origin;
    const camera = this.viewer.camera;
    return {
      version: 1,
      mesh: origin.kind === 'file' ? { kind: 'file', name: scene.mesh.mesh.name, bytes: origin.bytes } : origin,
      cage: {
        name: scene.cage.name,
        source: scene.cage.source,
        positions: scene.cage.positions,
        triangles: scene.cage.triangles,
        params: scene.cage.params,
        sha256: scene.cage.sha256,
      },
      pose: scene.deformer.pose.snapshot(),
      camera: {
        position: camera.position.toArray() as [number, number, number],
        target: this.viewer.controls.target.toArray() as [number, number, number],
        up: camera.up.toArray() as [number, number, number],
      },
      savedAt: Date.now(),
    };
  }

  saveSoon(): void {
    this.saver.schedule(() => this.sessionState());
  }

  async generateCage(params: CageParameters = this.cageParameters()): Promise<boolean> {
    const current = this.scene;
    if (!current) {
      this.banner.error('Open a mesh first.');
      return false;
    }
    return this.run('Generating a cage', false, async (epoch) => {
      const cage = await this.generate(current.mesh.mesh, params, epoch);
      await this.install(current.mesh, cage, epoch);
    });
  }

  private cageParameters(): CageParameters {
    const { sparseness, targetFaces } = this.panel.values;
    return targetFaces > 0 ? { targetFaces } : { sparseness };
  }

  private async parse(name: string, bytes: Uint8Array, epoch?: number): Promise<ParsedMesh> {
    if (epoch !== undefined) this.checkEpoch(epoch);
    const start = performance.now();
    const copy = bytes.slice().buffer;
    const mesh = await this.pool.request('parse', { name, bytes: copy });
    if (epoch !== undefined) this.checkEpoch(epoch);
    this.status.done(
      `${name}: ${mesh.positions.length / 3} vertices, ${mesh.triangles.length / 3} triangles`,
      performance.now() - start,
    );
    return mesh;
  }

  private async generate(mesh: ParsedMesh, params: CageParameters, epoch: number): Promise<CageDocument> {
    const start = performance.now();
    const result = await this.pool.request(
      'generateCage',
      { positions: mesh.positions.slice(), triangles: mesh.triangles.slice(), params },
      { onProgress: (p) => this.status.progress('Generating cage' + (p.step ? ' (' + p.step + ')' : ''), p.fraction) },
    );
    this.checkEpoch(epoch);
    this.status.done(`cage generated: ${result.triangles.length / 3} faces`, performance.now() - start);
    return {
      name: 'generated cage',
      positions: result.positions,
      triangles: result.triangles,
      source: 'generated',
      params,
      timings: result.timings,
    };
  }

  /** Checks a loaded cage: closed and manifold, or refused; inward-oriented ones are flipped. */
  private prepareCage(parsed: ParsedMesh, source: CageSource): CageDocument {
    const topology = analyzeTopology(this.core, parsed.positions, parsed.triangles);
    const problem = cageProblem(parsed.name, topology);
    if (problem) throw new Error(problem);
    return { name: parsed.name, positions: parsed.positions.slice(), triangles: orientOutward(parsed.triangles, topology), source };
  }

  /** Binds the mesh to the cage and, once everything is ready, replaces what is shown. */
  private async install(meshDoc: MeshDocument, cage: CageDocument, epoch: number): Promise<void> {
    const mesh = meshDoc.mesh;
    const pointCount = mesh.positions.length / 3;
    const cageCount = cage.positions.length / 3;
    const bytes = 4 * pointCount * cageCount;
    if (bytes > WEIGHT_BUDGET_BYTES) {
      throw new Error(
        `Binding ${pointCount.toLocaleString('en')} vertices to ${cageCount} cage vertices needs ` +
          `${(bytes / 2 ** 20).toFixed(0)} MiB of weights, over the ${WEIGHT_BUDGET_BYTES / 2 ** 20} MiB budget. ` +
          `Use a coarser cage (fewer target faces).`,
      );
    }
    const start = performance.now();
    const quality = this.pool.request('evaluateCage', {
      meshPositions: mesh.positions.slice(),
      meshTriangles: mesh.triangles.slice(),
      cagePositions: cage.positions.slice(),
      cageTriangles: cage.triangles.slice(),
    });
    const binding = this.pool.bind(mesh.positions, cage.positions, cage.triangles, (fraction, eta) =>
      this.status.progress(`Binding ${pointCount.toLocaleString('en')} vertices to ${cageCount} cage vertices`, fraction, eta),
    );
    // Both awaited together, so neither rejection goes unhandled.
    const [blocks, report] = await Promise.all([binding, quality]);
    this.checkEpoch(epoch);
    cage.quality = report;
    const interpolator = new Interpolator(this.core, pointCount, cageCount);
    let meshView: MeshView, cageView: CageView, pose: CagePose;
    try {
      for (const block of blocks) interpolator.setWeightColumns(block.firstPoint, block.weights, block.pointCount);
      pose = new CagePose(cage.positions);
      meshView = new MeshView(interpolator.full(pose.display), Uint32Array.from(mesh.triangles));
      cageView = new CageView(cage.positions, cage.triangles);
    } catch (error) {
      interpolator.dispose(); // the weights are the largest block of the heap
      throw error;
    }
    this.status.done(`bound ${pointCount}×${cageCount} (${(bytes / 2 ** 20).toFixed(1)} MiB)`, performance.now() - start);
    cageView.visible = this.cageVisible;
    const deformer = new Deformer(interpolator, pose, meshView, cageView);

    const previous = this.scene;
    const sameMesh = previous?.mesh === meshDoc;
    if (previous) this.dispose(previous);
    this.scene = { mesh: meshDoc, cage, meshView, cageView, interpolator, deformer };
    this.interaction.sceneChanged();
    this.viewer.scene.add(meshView.object, cageView.object);
    if (!sameMesh) this.frameAll();
    this.panel.showStretch(pose.stretch);
    this.panel.showReport(describeCage(cage, pointCount));
    this.viewer.requestFrame();
    this.saveSoon();
    const outside = Math.round((1 - cage.quality.insideFraction) * pointCount);
    if (outside > 0)
      this.banner.warning(`${outside} mesh vertices lie outside the cage ${cage.name}; they still follow it, less smoothly.`);
  }

  private dispose(scene: Scene) {
    this.viewer.scene.remove(scene.meshView.object, scene.cageView.object);
    scene.meshView.dispose();
    scene.cageView.dispose();
    scene.interpolator.dispose();
  }

  frameAll(): void {
    if (!this.scene) return;
    const box = new THREE.Box3().setFromBufferAttribute(
      this.scene.meshView.geometry.getAttribute('position') as THREE.BufferAttribute,
    );
    const sphere = box.getBoundingSphere(new THREE.Sphere());
    this.viewer.frame(sphere.center, sphere.radius);
  }

  // ---- editing ---------------------------------------------------------------------------

  setStretch(axis: 0 | 1 | 2, value: number): void {
    const scene = this.scene;
    if (!scene || !(value > 0)) return;
    scene.deformer.pose.stretch[axis] = value;
    scene.deformer.invalidate();
    this.viewer.requestFrame();
  }

  resetPose(): void {
    const scene = this.scene;
    if (scene) this.applyPose({ pose: scene.deformer.pose.rest, stretch: [1, 1, 1] });
  }

  /** Shows a whole pose (undo, redo, reset, links, saved sessions): cage, mesh and sliders. */
  applyPose(snapshot: PoseSnapshot): void {
    const deformer = this.scene?.deformer;
    if (!deformer) return;
    deformer.pose.restore(snapshot);
    deformer.invalidate();
    this.panel.showStretch(deformer.pose.stretch);
    this.viewer.requestFrame();
  }

  // ---- running work ----------------------------------------------------------------------

  /**
   * Stops whatever is in flight (loading, generating a cage, binding, waiting for a file a link
   * names). Workers are stopped and replaced; what was shown stays as it was.
   */
  cancel(): boolean {
    if (!this.busy) return false;
    ++this.epoch;
    this.pool.cancelAll('cancelled by the user');
    this.cancelWaiting?.();
    this.cancelWaiting = null;
    this.status.done('cancelled');
    return true;
  }

  private showBusy() {
    this.cancelButton.hidden = !this.busy;
  }

  /**
   * Runs one user action: supersedes any action in flight (its workers are stopped), shows
   * progress, reports failure without touching the current state.
   */
  private async run(what: string, keepMessage: boolean, body: (epoch: number) => Promise<void>): Promise<boolean> {
    const epoch = ++this.epoch;
    if (this.busyCount > 0) this.pool.cancelAll('superseded by: ' + what);
    this.cancelWaiting?.();
    this.cancelWaiting = null;
    this.busyCount++;
    this.showBusy();
    this.status.reset();
    this.status.progress(what + '…');
    const start = performance.now();
    try {
      await body(epoch);
      if (epoch === this.epoch) {
        if (!keepMessage) this.banner.clearError();
        this.status.done('ready', performance.now() - start);
      }
      return true;
    } catch (error) {
      if (!(error instanceof CancelledError) && epoch === this.epoch) {
        const message = error instanceof Error ? error.message : String(error);
        this.banner.error(message);
        this.status.done('failed: ' + message);
        console.warn(what + ' failed:', error);
      }
      return false;
    } finally {
      this.busyCount--;
      this.showBusy();
      if (!this.busy && this.scene) {
        for (const resolve of this.readyWaiters.splice(0)) resolve();
      }
    }
  }

  private checkEpoch(epoch: number) {
    if (epoch !== this.epoch) throw new CancelledError('superseded');
  }
}

function describeCage(cage: CageDocument, meshVertices: number): string {
  const q = cage.quality;
  const lines = [
    `${cage.name} (${cage.source})`,
    `${cage.positions.length / 3} vertices, ${cage.triangles.length / 3} triangles`,
  ];
  if (q) {
    lines.push(
      `closed ${yes(q.closed)} · manifold ${yes(q.manifold)} · outward ${yes(q.outward)}`,
      `inside: ${(q.insideFraction * 100).toFixed(2)}% of ${meshVertices} mesh vertices`,
      `cage–mesh intersecting pairs: ${q.intersections}`,
    );
  }
  if (cage.timings) {
    lines.push(
      Object.entries(cage.timings)
        .map(([step, s]) => `${step} ${formatMilliseconds(s * 1000)}`)
        .join(', '),
    );
  }
  return lines.join('\n');
}

function yes(b: boolean): string {
  return b ? 'yes' : 'NO';
}

async function fetchBytes(url: string): Promise<Uint8Array> {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`Could not load ${url}: HTTP ${response.status}`);
  return new Uint8Array(await response.arrayBuffer());
}

function fileName(path: string): string {
  return path.slice(path.lastIndexOf('/') + 1);
}

export type { Sample };
