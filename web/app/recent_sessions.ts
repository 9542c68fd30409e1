// File → Recent sessions: a dialog listing the saved sessions, most recent first, each with its
// thumbnail, mesh name and time saved, whether this tab or another has it open, and Open and
// Delete buttons. It is built when opened and rebuilt when another tab saves or deletes one.
import type { SessionSummary } from './session_store';

export interface RecentSessionsHooks {
  list(): Promise<SessionSummary[]>;
  /** Session ids other tabs have open. */
  openElsewhere(): Promise<Set<string>>;
  /** This tab's session id. */
  current(): string | null;
  open(id: string): void;
  remove(id: string): Promise<void>;
  error(text: string): void;
}

export class RecentSessions {
  private dialog: HTMLDialogElement | null = null;

  constructor(private readonly hooks: RecentSessionsHooks) {}

  get isOpen(): boolean {
    return this.dialog?.open ?? false;
  }

  async show(): Promise<void> {
    const dialog = (this.dialog ??= this.build());
    await this.render();
    if (!dialog.open) dialog.showModal();
  }

  /** Rebuilds the list if it is showing (another tab saved or deleted a session). */
  refresh(): void {
    if (this.isOpen) void this.render();
  }

  private build(): HTMLDialogElement {
    const dialog = document.createElement('dialog');
    dialog.className = 'role-dialog recent-sessions';
    dialog.setAttribute('aria-label', 'Recent sessions');
    document.body.appendChild(dialog);
    return dialog;
  }

  private async render(): Promise<void> {
    const dialog = this.dialog!;
    let sessions: SessionSummary[];
    let elsewhere: Set<string>;
    try {
      [sessions, elsewhere] = await Promise.all([this.hooks.list(), this.hooks.openElsewhere()]);
    } catch (error) {
      this.hooks.error('Could not read the saved sessions: ' + (error instanceof Error ? error.message : String(error)));
      sessions = [];
      elsewhere = new Set();
    }
    const title = document.createElement('h3');
    title.textContent = 'Recent sessions';
    title.style.margin = '0 0 4px';
    const list = document.createElement('ul');
    for (const summary of sessions) list.append(this.row(summary, elsewhere.has(summary.id)));
    if (sessions.length === 0) list.textContent = 'No saved sessions yet.';
    const close = document.createElement('button');
    close.type = 'button';
    close.textContent = 'Close';
    close.onclick = () => dialog.close();
    dialog.replaceChildren(title, list, close);
  }

  private row(summary: SessionSummary, elsewhere: boolean): HTMLLIElement {
    const item = document.createElement('li');
    item.dataset.sessionId = summary.id;
    const image = document.createElement('img');
    image.alt = '';
    if (summary.thumbnail) image.src = summary.thumbnail;
    const text = document.createElement('div');
    text.className = 'session-text';
    const name = document.createElement('div');
    name.className = 'session-name';
    name.textContent = summary.meshName;
    const time = document.createElement('div');
    time.textContent = new Date(summary.savedAt).toLocaleString();
    text.append(name, time);
    const mine = summary.id === this.hooks.current();
    if (mine || elsewhere) {
      const tag = document.createElement('div');
      tag.className = 'session-tag';
      tag.textContent = mine ? 'open in this tab' : 'open in another tab';
      text.append(tag);
    }
    const open = document.createElement('button');
    open.type = 'button';
    open.textContent = 'Open';
    open.disabled = mine;
    open.onclick = () => {
      this.dialog?.close();
      this.hooks.open(summary.id);
    };
    const remove = document.createElement('button');
    remove.type = 'button';
    remove.textContent = 'Delete';
    // This tab's own session would be written again by its next save.
    remove.disabled = mine;
    remove.onclick = async () => {
      try {
        await this.hooks.remove(summary.id);
      } catch (error) {
        this.hooks.error('Could not delete the session: ' + (error instanceof Error ? error.message : String(error)));
      }
      await this.render();
    };
    item.append(image, text, open, remove);
    return item;
  }
}
