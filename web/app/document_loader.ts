// Where documents come from: samples, files (dropped, picked, or asked for by a link), URLs and
// generated cages. Everything heavy (parsing, generating) runs in the workers; nothing here
// touches what is shown.
import type { ParsedMesh } from '../core/mesh_types';
import { MAX_MESH_FILE_BYTES } from '../core/mesh_types';
import type { CageSettings } from '../core/cage';
import { CancelledError, type CoreWorkerPool } from '../core/worker_pool';
import { sha256Hex } from '../core/sha256';
import type { ShareCageRef, ShareMeshRef } from '../core/share_link';
import { fetchLimited } from './fetch_limited';
import type { CageDocument, CageSource, MeshDocument } from './documents';
import type { CompanionFiles, FileInput, FileRole } from './file_input';
import type { MessageBanner } from './message_banner';
import type { StatusLine } from './status_line';
import type { Task } from './task_runner';
import { sampleById, type Sample } from './samples';
import { lookFor, type MeshLook } from './mesh_look';
import { generatorProof } from './cage_check';

export class DocumentLoader {
  constructor(
    private readonly pool: CoreWorkerPool,
    private readonly status: StatusLine,
    private readonly banner: MessageBanner,
    private readonly fileInput: FileInput,
  ) {}

  /** A built-in sample's mesh and cage. */
  async sample(sample: Sample, task: Task): Promise<{ mesh: MeshDocument; cage: CageDocument }> {
    const [meshBytes, cageBytes] = await Promise.all([fetchBytes(sample.mesh), fetchBytes(sample.cage)]);
    const mesh = await this.parse(fileName(sample.mesh), meshBytes, task);
    const cageMesh = await this.parse(fileName(sample.cage), cageBytes, task);
    const look = await this.look(fileName(sample.mesh), meshBytes, mesh);
    return { mesh: { mesh, origin: { kind: 'sample', id: sample.id }, look }, cage: await this.prepareCage(cageMesh, 'sample', task) };
  }

  /**
   * A user's mesh file. The document keeps a copy of `bytes` (the caller may reuse its array),
   * or, with `handedOver`, `bytes` themselves: the caller gives them up, and they must be a
   * whole ArrayBuffer (a saved session's, read from the store).
   */
  async meshFile(name: string, bytes: Uint8Array, task: Task, options: { handedOver?: boolean; companions?: CompanionFiles } = {}): Promise<MeshDocument> {
    const mesh = await this.parse(name, bytes, task);
    const whole = bytes.byteOffset === 0 && bytes.byteLength === bytes.buffer.byteLength && bytes.buffer instanceof ArrayBuffer;
    const kept = options.handedOver && whole ? bytes : bytes.slice();
    this.rememberFile(kept); // what the document keeps: no more memory while it is shown
    const companions = options.companions ?? new Map<string, Uint8Array>();
    return { mesh, origin: { kind: 'file', bytes: kept.buffer as ArrayBuffer }, look: await this.look(name, kept, mesh, companions), companions: companions.size ? companions : undefined };
  }

  /** A user's cage file: checked (closed, manifold) and oriented outward. */
  async cageFile(name: string, bytes: Uint8Array, task: Task, sha256?: string): Promise<CageDocument> {
    const parsed = await this.parse(name, bytes, task);
    // A GLB exported by this app is a project file: its cage is the one stored in it, not its mesh.
    const project = parsed.project;
    const cage = await this.prepareCage(project ? { name: 'cage of ' + name, positions: project.cage.positions, triangles: project.cage.triangles } : parsed, 'file', task);
    if (project) this.status.done(`${name} is a project file of this app: the cage stored in it (${project.cage.positions.length / 3} vertices) is used, not its mesh.`);
    cage.sha256 = sha256 ?? (await sha256Hex(bytes).catch(() => undefined));
    this.rememberCage(cage);
    return cage;
  }

  /** The cage stored in a project file (a GLB exported by this app), checked like a user's cage. */
  async projectCage(mesh: MeshDocument, task: Task): Promise<CageDocument> {
    const project = mesh.mesh.project;
    if (!project) throw new Error(`${mesh.mesh.name} holds no cage`);
    task.check();
    const name = 'cage of ' + mesh.mesh.name;
    const cage = await this.prepareCage({ name, positions: project.cage.positions, triangles: project.cage.triangles }, 'file', task);
    // A link names this cage by the project file's fingerprint (see cageReference).
    if (mesh.origin.kind === 'file') cage.sha256 = await sha256Hex(mesh.origin.bytes).catch(() => undefined);
    return cage;
  }

  /** The mesh a link or a saved session names: a sample, a URL, or a file the user is asked for. */
  async meshReference(ref: ShareMeshRef, namedBy: string, task: Task): Promise<MeshDocument> {
    if (ref.kind === 'sample') {
      const sample = sampleById(ref.id);
      if (!sample) throw new Error(`${namedBy} names a sample "${ref.id}" that this version does not have.`);
      const bytes = await fetchBytes(sample.mesh);
      const mesh = await this.parse(fileName(sample.mesh), bytes, task);
      return { mesh, origin: { kind: 'sample', id: sample.id }, look: await this.look(fileName(sample.mesh), bytes, mesh) };
    }
    if (ref.kind === 'url') {
      this.status.progress('Fetching ' + ref.url);
      const bytes = await fetchLimited(ref.url, MAX_MESH_FILE_BYTES);
      const name = decodeURIComponent(new URL(ref.url).pathname.split('/').pop() || 'mesh.obj');
      const mesh = await this.parse(name, bytes, task);
      const urlBytes = mesh.gltf ? (bytes.slice().buffer as ArrayBuffer) : undefined;
      return { mesh, origin: { kind: 'url', url: ref.url }, look: await this.look(name, bytes, mesh), urlBytes };
    }
    return this.meshFile(ref.name, await this.askForFile(ref.name, ref.sha256, 'mesh', task), task);
  }

  /** The cage a link names for `mesh`: a sample's, a generated one, or a file the user is asked for. */
  async cageReference(ref: ShareCageRef, mesh: MeshDocument, task: Task): Promise<CageDocument> {
    if (ref.kind === 'sample') {
      const sample = sampleById(ref.id);
      if (!sample) throw new Error(`The link names a sample cage "${ref.id}" that this version does not have.`);
      return this.prepareCage(await this.parse(fileName(sample.cage), await fetchBytes(sample.cage), task), 'sample', task);
    }
    if (ref.kind === 'generated') return this.generate(mesh.mesh, ref.settings, task);
    // The cage of a project file is inside the mesh file already given.
    if (mesh.mesh.project && mesh.origin.kind === 'file' && (await sha256Hex(mesh.origin.bytes)) === ref.sha256) return this.projectCage(mesh, task);
    const known = this.knownCage;
    if (known && known.sha256 === ref.sha256) return { ...known, positions: known.positions.slice(), triangles: known.triangles.slice() };
    return this.cageFile(ref.name, await this.askForFile(ref.name, ref.sha256, 'cage', task), task, ref.sha256);
  }

  /** A cage generated in a worker (deterministic: the same settings give the same cage). */
  async generate(mesh: ParsedMesh, settings: CageSettings, task: Task): Promise<CageDocument> {
    const start = performance.now();
    const result = await this.pool.request(
      'generateCage',
      // The generator measures the check's cage side with its own tree of the mesh (cage_check.ts).
      { positions: mesh.positions.slice(), triangles: mesh.triangles.slice(), settings, rateCageSide: true },
      { onProgress: (p) => this.status.progress('Generating cage' + (p.step ? ' (' + p.step + ')' : ''), p.fraction) },
    );
    task.check();
    this.status.done(`cage generated: ${result.triangles.length / 3} faces`, performance.now() - start);
    const generatedFor = generatorProof(mesh, result.positions, result.triangles, result.cageSide);
    return { name: 'generated cage', positions: result.positions, triangles: result.triangles, source: 'generated', settings, timings: result.timings, generatedFor };
  }

  /** The mesh's look (mesh_look.ts); what it cannot show is named in one warning. */
  private async look(name: string, bytes: Uint8Array, mesh: ParsedMesh, companions?: CompanionFiles): Promise<MeshLook | undefined> {
    const look = await lookFor(name, bytes, mesh, companions);
    if (look?.notes.length) this.banner.warning(`${name} opened, but not all of it can be shown: ${look.notes.join('; ')}.`);
    return look ?? undefined;
  }

  private async parse(name: string, bytes: Uint8Array, task: Task): Promise<ParsedMesh> {
    task.check();
    const start = performance.now();
    const mesh = await this.pool.request('parse', { name, bytes: bytes.slice().buffer });
    task.check();
    this.status.done(`${name}: ${mesh.positions.length / 3} vertices, ${mesh.triangles.length / 3} triangles`, performance.now() - start);
    return mesh;
  }

  /** Checks a loaded cage in a worker (closed, manifold, with volume, or refused); inward ones are flipped. */
  private async prepareCage(parsed: Pick<ParsedMesh, 'name' | 'positions' | 'triangles'>, source: CageSource, task: Task): Promise<CageDocument> {
    const { triangles, unusedVertices } = await this.pool.request('prepareCage', {
      name: parsed.name,
      positions: parsed.positions.slice(),
      triangles: parsed.triangles.slice(),
    });
    task.check();
    return { name: parsed.name, positions: parsed.positions, triangles, source, unusedVertices };
  }

  /**
   * Files the user already gave this page (the saved session's mesh file, files opened here): a
   * link that names one by its SHA-256 opens with it instead of asking for it again (e.g. after a
   * reload of a page whose address holds a link made from a dropped file).
   */
  private knownFileBytes: Uint8Array | null = null;
  /** A cage file the user gave, as checked then (a saved session keeps the cage, not its bytes). */
  private knownCage: CageDocument | null = null;

  /** Remembers one file (the latest; files can be large) as one the user gave. */
  rememberFile(bytes: Uint8Array): void {
    this.knownFileBytes = bytes;
  }

  /** Remembers a cage document that came from a file (it names the file by its SHA-256). */
  rememberCage(cage: CageDocument): void {
    if (cage.source === 'file' && cage.sha256) this.knownCage = cage;
  }

  private async knownFile(sha256: string): Promise<Uint8Array | null> {
    const bytes = this.knownFileBytes;
    return bytes && (await sha256Hex(bytes).catch(() => '')) === sha256 ? bytes : null;
  }

  /** The file a link names: one the page already has, else the user is asked to drop (or pick) it. */
  private async askForFile(name: string, sha256: string, role: FileRole, task: Task): Promise<Uint8Array> {
    const known = await this.knownFile(sha256);
    task.check();
    if (known) return known;
    return this.waitForFile(name, sha256, role, task);
  }

  /** Waits for the user to drop (or pick) the file a link names, and checks its fingerprint. */
  private waitForFile(name: string, sha256: string, role: FileRole, task: Task): Promise<Uint8Array> {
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
        resolve(bytes);
        return true;
      };
      this.fileInput.intercept = intercept;
      task.onCancel(() => {
        if (this.fileInput.intercept === intercept) this.fileInput.intercept = null;
        reject(new CancelledError('stopped waiting for ' + name));
      });
    });
  }
}

async function fetchBytes(url: string): Promise<Uint8Array> {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`Could not load ${url}: HTTP ${response.status}`);
  return new Uint8Array(await response.arrayBuffer());
}

function fileName(path: string): string {
  return path.slice(path.lastIndexOf('/') + 1);
}
