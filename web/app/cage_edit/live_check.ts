// The live checks of edit cage mode, computed in a worker so a drag never waits for them:
//  - contacts (cage_edit/cage_contacts.ts), in one worker that keeps the mesh: a check goes out
//    whenever the edited cage changed and none is in flight, so the answer for the cage where
//    the pointer stopped arrives at most two checks after it stopped;
//  - the tightness figures of the cage report (evaluateCage), in another worker, once the cage
//    has been still for TIGHTNESS_DELAY_MS (it costs about as much as a bind's check).
// Results for a cage that has changed since are dropped, except contacts, which are drawn at
// once (they are at most one check behind) and then refreshed.
import { CancelledError, type CoreWorkerPool } from '../../core/worker_pool';
import { MESH_NEEDED, type CageContactReport } from '../../core/cage_edit/cage_contacts';
import type { CageQualityReport } from '../../core/worker_protocol';
import type { ParsedMesh } from '../../core/mesh_types';

/** The cage has to stay still this long before its tightness is measured. */
export const TIGHTNESS_DELAY_MS = 300;

export interface LiveCheckResult {
  /** Which change of the cage it is for (LiveCheck.version). */
  version: number;
  contacts: CageContactReport;
  /** When it was drawn (performance.now()). */
  shownAt: number;
  /** Milliseconds from the request to the answer (the worker's check and the two messages). */
  checkMs: number;
}

export interface LiveCheckHooks {
  /** The edited cage now (read when a check goes out). */
  cage(): { positions: Float64Array; triangles: Int32Array } | null;
  contacts(result: LiveCheckResult): void;
  tightness(report: CageQualityReport): void;
  failed(message: string): void;
}

let nextMeshId = 1;
const meshIds = new WeakMap<ParsedMesh, number>();

export class LiveCheck {
  /** Counts changes of the edited cage. */
  version = 0;
  private contactsInFlight = false;
  private checkedVersion = -1;
  private tightnessTimer: ReturnType<typeof setTimeout> | null = null;
  private tightnessVersion = -1;
  private readonly meshId: number;
  private stopped = false;

  constructor(
    private readonly pool: CoreWorkerPool,
    private readonly mesh: ParsedMesh,
    private readonly hooks: LiveCheckHooks,
  ) {
    let id = meshIds.get(mesh);
    if (id === undefined) meshIds.set(mesh, (id = nextMeshId++));
    this.meshId = id;
  }

  /** The edited cage changed (a drag step, an edit, an undo). */
  changed(): void {
    this.version++;
    this.sendContacts();
    if (this.tightnessTimer !== null) clearTimeout(this.tightnessTimer);
    this.tightnessTimer = setTimeout(() => this.sendTightness(), TIGHTNESS_DELAY_MS);
  }

  stop(): void {
    this.stopped = true;
    if (this.tightnessTimer !== null) clearTimeout(this.tightnessTimer);
  }

  private get contactSlot(): number {
    return 0;
  }

  private sendContacts(withMesh = false): void {
    if (this.stopped || this.contactsInFlight || this.checkedVersion === this.version) return;
    const cage = this.hooks.cage();
    if (!cage) return;
    const version = this.version;
    const sentAt = performance.now();
    this.contactsInFlight = true;
    const payload = {
      meshId: this.meshId,
      cagePositions: cage.positions.slice(),
      cageTriangles: cage.triangles.slice(),
      ...(withMesh ? { meshPositions: this.mesh.positions.slice(), meshTriangles: this.mesh.triangles.slice() } : {}),
    };
    this.pool.request('cageContacts', payload, { slot: this.contactSlot }).then(
      (contacts) => {
        this.contactsInFlight = false;
        if (this.stopped) return;
        this.checkedVersion = version;
        const now = performance.now();
        this.hooks.contacts({ version, contacts, shownAt: now, checkMs: now - sentAt });
        this.sendContacts(); // the cage moved meanwhile
      },
      (error: unknown) => {
        this.contactsInFlight = false;
        const message = error instanceof Error ? error.message : String(error);
        if (message.includes(MESH_NEEDED) && !withMesh) return this.sendContacts(true);
        // A cancel (of an action) or a replaced worker: the next change checks again.
        if (!this.stopped && !(error instanceof CancelledError)) this.hooks.failed(message);
      },
    );
  }

  private sendTightness(): void {
    this.tightnessTimer = null;
    const cage = this.hooks.cage();
    if (this.stopped || !cage || this.tightnessVersion === this.version) return;
    const version = (this.tightnessVersion = this.version);
    const slot = this.pool.size > 1 ? 1 : 0;
    this.pool
      .request(
        'evaluateCage',
        { meshPositions: this.mesh.positions.slice(), meshTriangles: this.mesh.triangles.slice(), cagePositions: cage.positions.slice(), cageTriangles: cage.triangles.slice() },
        { slot },
      )
      .then(
        (report) => {
          if (!this.stopped && version === this.version) this.hooks.tightness(report);
        },
        (error: unknown) => {
          if (!this.stopped && !(error instanceof CancelledError)) this.hooks.failed(error instanceof Error ? error.message : String(error));
        },
      );
  }
}
