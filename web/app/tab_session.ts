// Which saved session this tab writes, so tabs never overwrite each other's work:
//   - the tab's session id lives in sessionStorage, which a reload keeps and a new tab does not;
//   - while a tab has a session open it holds the Web Lock 'cagedeform-session:<id>'; another
//     tab that would open the same session finds the lock held and works on a copy under a new
//     id, and says so (the lock goes when the tab closes or navigates away, with no polling);
//   - every write is announced on the BroadcastChannel 'cagedeform-sessions', so an open
//     File → Recent sessions list in another tab shows it.
// Where Web Locks are missing (a page served over plain http from another machine), tabs cannot
// tell that they share a session; each new tab then works on a copy, so none overwrites another.
import { newSessionId } from './session_store';

const TAB_KEY = 'cagedeform-session-id';
const LOCK_PREFIX = 'cagedeform-session:';
const CHANNEL = 'cagedeform-sessions';
/** How long a reload waits for its own session's lock, which the page it replaces may still hold. */
const OWN_LOCK_WAIT_MS = 4000;

export type SessionEvent = { type: 'saved' | 'deleted'; id: string };

interface LockManagerLike {
  request(name: string, options: { ifAvailable?: boolean; signal?: AbortSignal }, callback: (lock: unknown) => Promise<void>): Promise<void>;
  query(): Promise<{ held?: { name?: string }[] }>;
}

function locks(): LockManagerLike | null {
  return (navigator as unknown as { locks?: LockManagerLike }).locks ?? null;
}

/** Holds the lock `name` until the returned release is called; null when another tab holds it (after `waitMs`). */
async function holdLock(name: string, waitMs: number): Promise<(() => void) | null> {
  const manager = locks();
  if (!manager) return () => {};
  let release!: () => void;
  const held = new Promise<void>((resolve) => (release = resolve));
  return new Promise((resolve) => {
    const callback = async (lock: unknown) => {
      if (!lock) return resolve(null);
      resolve(release);
      await held;
    };
    const options = waitMs > 0 ? { signal: AbortSignal.timeout(waitMs) } : { ifAvailable: true };
    manager.request(name, options, callback).catch(() => resolve(null)); // aborted: still held elsewhere
  });
}

export class TabSession {
  private releaseLock: (() => void) | null = null;
  private readonly channel = typeof BroadcastChannel === 'undefined' ? null : new BroadcastChannel(CHANNEL);
  /** Called with other tabs' saves and deletions. */
  onEvent: ((event: SessionEvent) => void) | null = null;

  /** This tab's session id, once it has one (the one saves go to). */
  private current: string | null = null;

  constructor() {
    if (this.channel) this.channel.onmessage = (event: MessageEvent<SessionEvent>) => this.onEvent?.(event.data);
  }

  get id(): string | null {
    return this.current;
  }

  /** The id this tab had before a reload, if any. */
  static previousId(): string | null {
    try {
      return sessionStorage.getItem(TAB_KEY);
    } catch {
      return null;
    }
  }

  /**
   * Makes `id` this tab's session when no other tab has it open ('own'); otherwise this tab goes
   * on under a new id, a copy ('copy': another tab has it open; 'unknown': without Web Locks no
   * tab can tell, so only a reload continues a session). `own` waits a moment for the lock (a
   * reload: the page being replaced may still hold it).
   */
  async open(id: string, own = false): Promise<'own' | 'copy' | 'unknown'> {
    if (id === this.current && this.releaseLock) return 'own';
    const unknown = !locks() && !own;
    const release = unknown ? null : await holdLock(LOCK_PREFIX + id, own ? OWN_LOCK_WAIT_MS : 0);
    if (release) {
      this.become(id, release);
      return 'own';
    }
    await this.startNew();
    return unknown ? 'unknown' : 'copy';
  }

  /** Goes on under a new session id, from now on (a fresh id's lock is free); the one before stays saved as it was. */
  startNew(): Promise<void> {
    const id = newSessionId();
    this.become(id, null);
    return holdLock(LOCK_PREFIX + id, 0).then((release) => {
      if (this.current === id) this.releaseLock = release;
      else release?.();
    });
  }

  /** The session ids other tabs have open now (empty where Web Locks are missing). */
  static async openElsewhere(mine: string | null): Promise<Set<string>> {
    const manager = locks();
    if (!manager) return new Set();
    const { held = [] } = await manager.query();
    const ids = held.map((lock) => lock.name ?? '').filter((name) => name.startsWith(LOCK_PREFIX)).map((name) => name.slice(LOCK_PREFIX.length));
    return new Set(ids.filter((id) => id !== mine));
  }

  announce(event: SessionEvent): void {
    this.channel?.postMessage(event);
  }

  private become(id: string, release: (() => void) | null): void {
    this.releaseLock?.();
    this.releaseLock = release;
    this.current = id;
    try {
      sessionStorage.setItem(TAB_KEY, id);
    } catch {
      // No sessionStorage (a sandboxed page): a reload starts from the most recent session.
    }
  }
}
