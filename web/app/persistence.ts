// Keeps the user's work across reloads in IndexedDB: the record of session_format.ts (the mesh
// as a sample id or the file's bytes, the cage with its positions, the pose, the camera). Saved as they
// change (debounced); read once at start-up.
import { upgradeSession, type SavedSession } from './session_format';

export type { SavedSession };

const DATABASE = 'cagedeform';
const STORE = 'session';
const KEY = 'current';
/** A user's mesh file (up to 256 MiB) is stored apart, and written only when it changes. */
const MESH_BYTES_KEY = 'mesh-bytes';

function openDatabase(): Promise<IDBDatabase> {
  return new Promise((resolve, reject) => {
    const request = indexedDB.open(DATABASE, 1);
    request.onupgradeneeded = () => request.result.createObjectStore(STORE);
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => reject(request.error ?? new Error('IndexedDB is not available'));
    request.onblocked = () => reject(new Error('IndexedDB is blocked by another tab'));
  });
}

async function transact<T>(mode: IDBTransactionMode, body: (store: IDBObjectStore) => IDBRequest<T>): Promise<T> {
  const db = await openDatabase();
  try {
    return await new Promise<T>((resolve, reject) => {
      const transaction = db.transaction(STORE, mode);
      const request = body(transaction.objectStore(STORE));
      transaction.oncomplete = () => resolve(request.result);
      transaction.onerror = () => reject(transaction.error ?? new Error('IndexedDB transaction failed'));
      transaction.onabort = () => reject(transaction.error ?? new Error('IndexedDB transaction aborted'));
    });
  } finally {
    db.close();
  }
}

/** The saved session, or null when there is none or it cannot be read. */
export async function loadSession(): Promise<SavedSession | null> {
  try {
    const saved = upgradeSession(await transact<unknown>('readonly', (store) => store.get(KEY)));
    if (!saved) return null;
    if (saved.mesh.kind === 'file') {
      const bytes = await transact<ArrayBuffer | undefined>('readonly', (store) => store.get(MESH_BYTES_KEY));
      if (!(bytes instanceof ArrayBuffer)) return null;
      saved.mesh = { ...saved.mesh, bytes };
    }
    return saved;
  } catch (error) {
    console.warn('could not read the saved session:', error);
    return null;
  }
}

export async function clearSession(): Promise<void> {
  await transact('readwrite', (store) => store.delete(KEY));
}

/** Saves at most every `delayMs`, always the latest state; `flush()` writes now. */
export class SessionSaver {
  private timer: ReturnType<typeof setTimeout> | null = null;
  private latest: (() => SavedSession | null) | null = null;
  private writing: Promise<void> = Promise.resolve();
  /** The mesh bytes last written, so an unchanged file is not written again. */
  private storedBytes: ArrayBuffer | null = null;
  /** Called when saving fails (quota, private mode), with a readable reason. */
  onError: ((message: string) => void) | null = null;

  constructor(private readonly delayMs = 400) {}

  /** The mesh bytes the store already holds (a session was just restored from them): the next save does not write them again. */
  alreadyStored(bytes: ArrayBuffer): void {
    this.storedBytes = bytes;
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
    if (!session) return this.writing;
    const bytes = session.mesh.kind === 'file' ? session.mesh.bytes : null;
    const record = session.mesh.kind === 'file' ? { ...session, mesh: { ...session.mesh, bytes: new ArrayBuffer(0) } } : session;
    this.writing = this.writing.then(() =>
      transact('readwrite', (store) => {
        if (bytes && bytes !== this.storedBytes) store.put(bytes, MESH_BYTES_KEY);
        return store.put(record, KEY);
      }).then(
        () => {
          this.storedBytes = bytes;
        },
        (error) => this.onError?.('Your work could not be saved in this browser: ' + String(error?.message ?? error)),
      ),
    );
    return this.writing;
  }
}
