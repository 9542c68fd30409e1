// The saved sessions in IndexedDB: one record per session (session_format.ts), each under its
// own id, so that tabs keep their work apart (tab_session.ts says which id a tab writes).
// Database 'cagedeform', version 2, three object stores keyed by session id:
//   sessions    the record (SavedSession; a file mesh's bytes are stored apart, emptied here)
//   mesh-bytes  a user's mesh file (up to 256 MiB), written only when it changes: its bytes
//               (an ArrayBuffer), or { bytes, companions } when files came with it (an OBJ's
//               .mtl and images, a Map from lower-case name to Uint8Array)
//   summaries   what File → Recent sessions lists: mesh name, a thumbnail, the time saved
// Version 1 had one store 'session' with keys 'current' (the record) and 'mesh-bytes'; opening
// the database upgrades it: that session becomes one of the sessions (its record as it was;
// upgradeSession reads records of every version) and the old store is removed.
import { upgradeSession, type SavedSession } from './session_format';
import { sampleById } from './samples';

const DATABASE = 'cagedeform';
const VERSION = 2;
const SESSIONS = 'sessions';
const BYTES = 'mesh-bytes';
const SUMMARIES = 'summaries';
const STORES = [SESSIONS, BYTES, SUMMARIES];
const LEGACY_STORE = 'session';

export interface SessionSummary {
  id: string;
  meshName: string;
  /** A small image of the view (data: URL), when one could be taken. */
  thumbnail?: string;
  savedAt: number;
}

/** A fresh session id (time-ordered, unique across tabs). */
export function newSessionId(): string {
  return Date.now().toString(36) + '-' + crypto.getRandomValues(new Uint32Array(2)).join('-');
}

/** The mesh name a record shows in the list (records of any version). */
export function meshNameOf(record: { mesh?: unknown }): string {
  const mesh = record.mesh as { kind?: string; id?: string; name?: string; url?: string } | undefined;
  if (mesh?.kind === 'sample') return fileName(sampleById(mesh.id ?? '')?.mesh ?? String(mesh.id));
  if (mesh?.kind === 'file') return String(mesh.name);
  if (mesh?.kind === 'url') return fileName(String(mesh.url));
  return 'unknown mesh';
}

function fileName(path: string): string {
  return path.slice(path.lastIndexOf('/') + 1);
}

function openDatabase(): Promise<IDBDatabase> {
  return new Promise((resolve, reject) => {
    const request = indexedDB.open(DATABASE, VERSION);
    request.onupgradeneeded = () => {
      const db = request.result;
      for (const name of STORES) if (!db.objectStoreNames.contains(name)) db.createObjectStore(name);
      if (db.objectStoreNames.contains(LEGACY_STORE)) migrateLegacy(db, request.transaction!);
    };
    request.onsuccess = () => {
      const db = request.result;
      // A newer version opened elsewhere: let it upgrade (this page's next open fails with a message).
      db.onversionchange = () => db.close();
      resolve(db);
    };
    request.onerror = () => reject(request.error ?? new Error('IndexedDB is not available'));
    request.onblocked = () => reject(new Error('IndexedDB is blocked by another tab'));
  });
}

/** Moves version 1's single session into the stores by id, then drops the old store (inside the upgrade). */
function migrateLegacy(db: IDBDatabase, transaction: IDBTransaction): void {
  const legacy = transaction.objectStore(LEGACY_STORE);
  const record = legacy.get('current');
  const bytes = legacy.get('mesh-bytes');
  // Requests complete in order: when the second has, so has the first.
  bytes.onsuccess = () => {
    const saved = record.result as { savedAt?: unknown; mesh?: unknown } | undefined;
    if (saved && typeof saved === 'object') {
      const id = newSessionId();
      transaction.objectStore(SESSIONS).put(saved, id);
      if (bytes.result instanceof ArrayBuffer) transaction.objectStore(BYTES).put(bytes.result, id);
      const savedAt = typeof saved.savedAt === 'number' ? saved.savedAt : Date.now();
      transaction.objectStore(SUMMARIES).put({ id, meshName: meshNameOf(saved), savedAt } satisfies SessionSummary, id);
    }
    db.deleteObjectStore(LEGACY_STORE);
  };
}

/** Runs `body` in one transaction over all stores; resolves with what its returned getter reads once the transaction completed. */
async function transact<T>(mode: IDBTransactionMode, body: (stores: Record<string, IDBObjectStore>) => (() => T) | void): Promise<T> {
  const db = await openDatabase();
  try {
    return await new Promise<T>((resolve, reject) => {
      const transaction = db.transaction(STORES, mode);
      const stores = Object.fromEntries(STORES.map((name) => [name, transaction.objectStore(name)]));
      const result = body(stores);
      transaction.oncomplete = () => resolve(result ? result() : (undefined as T));
      transaction.onerror = () => reject(transaction.error ?? new Error('IndexedDB transaction failed'));
      transaction.onabort = () => reject(transaction.error ?? new Error('IndexedDB transaction aborted'));
    });
  } finally {
    db.close();
  }
}

/** Every saved session, the most recently saved first. */
export async function listSessions(): Promise<SessionSummary[]> {
  const all = await transact<SessionSummary[]>('readonly', (s) => {
    const request = s[SUMMARIES].getAll();
    return () => request.result as SessionSummary[];
  });
  return all.filter((s) => typeof s?.id === 'string' && typeof s.savedAt === 'number').sort((a, b) => b.savedAt - a.savedAt);
}

/** The session stored under `id` as the current format, or null when there is none or it cannot be used. */
export async function readSession(id: string): Promise<SavedSession | null> {
  const [stored, bytes] = await transact<[unknown, unknown]>('readonly', (s) => {
    const record = s[SESSIONS].get(id);
    const file = s[BYTES].get(id);
    return () => [record.result, file.result];
  });
  const saved = upgradeSession(stored);
  if (!saved) return null;
  if (saved.mesh.kind === 'file') {
    const file = storedFile(bytes);
    if (!file) return null;
    saved.mesh = { ...saved.mesh, ...file };
  }
  return saved;
}

/** The mesh-bytes value as bytes and companions, or null when it is neither form. */
function storedFile(value: unknown): { bytes: ArrayBuffer; companions?: Map<string, Uint8Array> } | null {
  if (value instanceof ArrayBuffer) return { bytes: value };
  const { bytes, companions } = (value ?? {}) as { bytes?: unknown; companions?: unknown };
  if (!(bytes instanceof ArrayBuffer) || !(companions instanceof Map)) return null;
  for (const [name, file] of companions) if (typeof name !== 'string' || !(file instanceof Uint8Array)) return null;
  return { bytes, companions: companions as Map<string, Uint8Array> };
}

/**
 * Writes a session: its record (a file's bytes emptied), the file's bytes when `bytes` is
 * given (else those stored stay), and its summary; all or nothing.
 */
export async function writeSession(id: string, session: SavedSession, bytes: ArrayBuffer | null, thumbnail?: string): Promise<void> {
  const mesh = session.mesh;
  const record = mesh.kind === 'file' ? { ...session, mesh: { kind: mesh.kind, name: mesh.name, bytes: new ArrayBuffer(0) } } : session;
  const stored = bytes && mesh.kind === 'file' && mesh.companions?.size ? { bytes, companions: mesh.companions } : bytes;
  const summary: SessionSummary = { id, meshName: meshNameOf(session), savedAt: session.savedAt, ...(thumbnail ? { thumbnail } : {}) };
  await transact('readwrite', (s) => {
    if (stored) s[BYTES].put(stored, id);
    else if (session.mesh.kind !== 'file') s[BYTES].delete(id);
    s[SESSIONS].put(record, id);
    s[SUMMARIES].put(summary, id);
  });
}

export async function deleteSession(id: string): Promise<void> {
  await transact('readwrite', (s) => {
    for (const name of STORES) s[name].delete(id);
  });
}
