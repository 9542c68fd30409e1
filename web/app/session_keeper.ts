// The tab's saved work: which session it opens at start (its own after a reload, else the most
// recently saved one), which session its edits go to (tab_session.ts), the saving itself
// (persistence.ts) and what the page says when the browser refuses to store it: a banner of its
// own, that stays while saving fails, with Export and Copy link, gone once a save succeeds.
import type { MessageBanner } from './message_banner';
import type { SavedSession } from './session_format';
import { SessionSaver } from './persistence';
import { deleteSession, listSessions, meshNameOf, readSession, type SessionSummary } from './session_store';
import { TabSession, type SessionEvent } from './tab_session';

/** A session read from the store, with its id; `own` when it is the one this tab had before a reload. */
export interface StoredSession {
  id: string;
  own: boolean;
  session: SavedSession;
}

export interface KeeperHooks {
  /** The storage banner (its own element, so other messages do not replace it). */
  banner: MessageBanner;
  /** The view's canvas, for thumbnails. */
  canvas(): HTMLCanvasElement | null;
  exportWork(): void;
  copyLink(): void;
  note(text: string): void;
  warning(text: string): void;
}

const THUMBNAIL_WIDTH = 120;
const THUMBNAIL_HEIGHT = 80;
const MIB = 2 ** 20;
/** Sessions kept: when a new one is first saved, the oldest beyond this that no tab has open are deleted. */
export const KEPT_SESSIONS = 20;

export class SessionKeeper {
  readonly saver = new SessionSaver();
  readonly tab = new TabSession();
  /** A restored session being made this tab's (saves wait for it to know their id). */
  private adopting: Promise<string> | null = null;
  /** Mesh files already said to be too large to store (said once each). */
  private readonly toldTooLarge = new Set<string>();
  private thumbnailCanvas: HTMLCanvasElement | null = null;
  /** Between a refused write and the next one that succeeds. */
  private failing = false;
  /** The session whose first save pruned the list. */
  private prunedFor: string | null = null;
  /** Other tabs' saves and deletions (the Recent sessions list listens). */
  onOtherTab: ((event: SessionEvent) => void) | null = null;

  constructor(private readonly hooks: KeeperHooks) {
    this.tab.onEvent = (event) => this.onOtherTab?.(event);
    this.saver.hooks = {
      sessionId: () => this.sessionId(),
      thumbnail: () => this.thumbnail(),
      failed: (reason, tooLarge) => this.failed(reason, tooLarge),
      recovered: () => {
        this.failing = false;
        hooks.banner.hide();
        hooks.note('Your work is being saved in this browser again.');
      },
      saved: (id) => {
        this.tab.announce({ type: 'saved', id });
        if (id !== this.prunedFor) {
          this.prunedFor = id;
          void this.prune(id).catch((error) => console.warn('could not delete old sessions:', error));
        }
      },
    };
  }

  /** Deletes the oldest sessions beyond KEPT_SESSIONS, never this tab's (`mine`) nor one another tab has open. */
  private async prune(mine: string): Promise<void> {
    const [list, elsewhere] = await Promise.all([listSessions(), TabSession.openElsewhere(mine)]);
    const excess = list.length - KEPT_SESSIONS;
    if (excess <= 0) return;
    const removable = list.filter((s) => s.id !== mine && !elsewhere.has(s.id)); // most recent first
    for (const old of removable.slice(Math.max(0, removable.length - excess))) await this.remove(old.id);
  }

  /** The session a tab starting now reopens: its own (a reload), else the most recently saved; null if none can be read. */
  async startingSession(): Promise<StoredSession | null> {
    try {
      const previous = TabSession.previousId();
      const list = await listSessions();
      const own = previous !== null && list.some((s) => s.id === previous);
      const id = own ? previous : list[0]?.id;
      if (!id) return null;
      const session = await readSession(id);
      return session && { id, own, session };
    } catch (error) {
      console.warn('could not read the saved sessions:', error);
      return null;
    }
  }

  /** Whether this tab had a session before this page load that is still stored. */
  async hasOwnSession(): Promise<boolean> {
    const previous = TabSession.previousId();
    if (previous === null) return false;
    try {
      return (await listSessions()).some((s) => s.id === previous);
    } catch {
      return false;
    }
  }

  /**
   * Makes a restored session this tab's (after it is shown): its edits go to it, unless another
   * tab has it open, where they go to a copy and the page says so. True when it is this tab's own.
   */
  async adopt(stored: StoredSession): Promise<boolean> {
    const { session } = stored;
    const outcome = this.tab.open(stored.id, stored.own).then((result) => {
      // Before any save learns the id: the bytes it read are stored under it already.
      if (result === 'own' && session.mesh.kind === 'file') this.saver.alreadyStored(session.mesh.bytes, stored.id);
      return result;
    });
    const adopting = (this.adopting = outcome.then(() => this.tab.id!));
    const result = await outcome;
    if (this.adopting === adopting) this.adopting = null;
    if (result === 'copy') {
      this.hooks.warning(`The session of ${meshNameOf(session)} is also open in another tab. Your changes here are saved as a separate session, so neither tab overwrites the other (File → Recent sessions lists both).`);
    }
    return result === 'own';
  }

  /** A new document was opened (a sample, a file, a link): its edits go to a new session; the one before stays listed. */
  startNew(): void {
    void this.tab.startNew();
  }

  list(): Promise<SessionSummary[]> {
    return listSessions();
  }

  openElsewhere(): Promise<Set<string>> {
    return TabSession.openElsewhere(this.tab.id);
  }

  read(id: string): Promise<SavedSession | null> {
    return readSession(id);
  }

  async remove(id: string): Promise<void> {
    await deleteSession(id);
    this.tab.announce({ type: 'deleted', id });
  }

  /** The id a save made now goes to: known at once, unless a restored session is being adopted. */
  private sessionId(): string | Promise<string> {
    if (this.adopting) return this.adopting;
    if (this.tab.id === null) void this.tab.startNew();
    return this.tab.id!;
  }

  private thumbnail(): string | undefined {
    const source = this.hooks.canvas();
    if (!source || source.width === 0 || source.height === 0) return undefined;
    const canvas = (this.thumbnailCanvas ??= document.createElement('canvas'));
    canvas.width = THUMBNAIL_WIDTH;
    canvas.height = THUMBNAIL_HEIGHT;
    const context = canvas.getContext('2d');
    if (!context) return undefined;
    // The middle of the view at the thumbnail's aspect ratio.
    const scale = Math.min(source.width / THUMBNAIL_WIDTH, source.height / THUMBNAIL_HEIGHT);
    const w = THUMBNAIL_WIDTH * scale, h = THUMBNAIL_HEIGHT * scale;
    context.drawImage(source, (source.width - w) / 2, (source.height - h) / 2, w, h, 0, 0, THUMBNAIL_WIDTH, THUMBNAIL_HEIGHT);
    try {
      return canvas.toDataURL('image/jpeg', 0.7);
    } catch {
      return undefined;
    }
  }

  private failed(reason: string, tooLarge: { name: string; bytes: number } | null): void {
    const banner = this.hooks.banner;
    const large = tooLarge && !this.toldTooLarge.has(tooLarge.name) ? tooLarge : null;
    if (large) this.toldTooLarge.add(large.name);
    // Said when saving starts to fail (and once for each mesh too large to store); retries stay quiet.
    const first = !this.failing;
    this.failing = true;
    if (!first && !large) return;
    const why = large
      ? `${large.name} (${(large.bytes / MIB).toFixed(1)} MiB) is too large for this browser's storage`
      : `the browser refused to store it: ${reason}`;
    banner.warning(
      `Your work is not being saved in this browser (${why}). Export it or copy a link to keep it; saving resumes by itself when storage works again.`,
      [
        { label: 'Export', run: () => this.hooks.exportWork() },
        { label: 'Copy link', run: () => this.hooks.copyLink() },
      ],
    );
  }
}
