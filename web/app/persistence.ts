// Keeps the user's work across reloads: the tab's session (tab_session.ts says which) is written
// to the store (session_store.ts) as it changes, debounced. A write the browser refuses (quota,
// private mode, storage blocked) is reported once per failure spell and retried every
// RETRY_MS with the latest state, so saving resumes by itself when storage comes back.
import type { SavedSession } from './session_format';
import { writeSession } from './session_store';

export type { SavedSession };

const RETRY_MS = 2000;

export interface SaverHooks {
  /** The session id writes go to (changes when the tab starts or opens another session). */
  sessionId(): string | Promise<string>;
  /** A small image of the view for the Recent sessions list, if one can be taken. */
  thumbnail(): string | undefined;
  /** A write failed; `tooLarge` names the mesh file when its size is the likely reason. */
  failed(reason: string, tooLarge: { name: string; bytes: number } | null): void;
  /** A write succeeded after failures. */
  recovered(): void;
  /** A write succeeded (other tabs are told). */
  saved(id: string): void;
}

/** Saves at most every `delayMs`, always the latest state; `flush()` writes now. */
export class SessionSaver {
  private timer: ReturnType<typeof setTimeout> | null = null;
  private latest: (() => SavedSession | null) | null = null;
  private writing: Promise<void> = Promise.resolve();
  /** The mesh bytes the store holds for the session `storedFor`, so an unchanged file is not written again. */
  private storedBytes: ArrayBuffer | null = null;
  private storedFor: string | null = null;
  private failing = false;
  hooks: SaverHooks | null = null;

  constructor(private readonly delayMs = 400) {}

  /** True from a refused write until the next write that succeeds. */
  get savingFails(): boolean {
    return this.failing;
  }

  /** The store already holds these mesh bytes for session `id` (it was just restored from them). */
  alreadyStored(bytes: ArrayBuffer, id: string): void {
    this.storedBytes = bytes;
    this.storedFor = id;
  }

  schedule(state: () => SavedSession | null): void {
    this.latest = state;
    if (this.timer === null) this.timer = setTimeout(() => void this.flush(), this.delayMs);
  }

  async flush(): Promise<void> {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
    const make = this.latest;
    this.latest = null;
    const session = make?.();
    const hooks = this.hooks;
    if (!session || !hooks) return this.writing;
    const target = hooks.sessionId(); // asked now: the session this state belongs to
    const bytes = session.mesh.kind === 'file' ? session.mesh.bytes : null;
    const thumbnail = hooks.thumbnail();
    this.writing = this.writing.then(async () => {
      const id = await target;
      const fresh = bytes && !(bytes === this.storedBytes && id === this.storedFor) ? bytes : null;
      return writeSession(id, session, fresh, thumbnail).then(
        () => {
          if (bytes) [this.storedBytes, this.storedFor] = [bytes, id];
          if (this.failing) hooks.recovered();
          this.failing = false;
          hooks.saved(id);
        },
        (error) => {
          this.failing = true;
          const quota = (error as { name?: string } | null)?.name === 'QuotaExceededError';
          const tooLarge = quota && fresh && session.mesh.kind === 'file' ? { name: session.mesh.name, bytes: fresh.byteLength } : null;
          hooks.failed(String((error as Error | null)?.message ?? error), tooLarge);
          // Tried again with whatever is latest then (a newer edit replaces this state).
          if (!this.latest) this.latest = make;
          if (this.timer === null) this.timer = setTimeout(() => void this.flush(), RETRY_MS);
        },
      );
    });
    return this.writing;
  }
}
