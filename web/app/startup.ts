// What the page opens first: the link, else the saved session, else the sample. What could
// not be opened stays in the banner (until dismissed or the next successful action), saying
// what was opened instead.
import type { StoredSession } from './session_keeper';
import type { MessageBanner } from './message_banner';
import { sampleById } from './samples';

/** The openers startup tries, each resolving true when it showed something (SceneOpening has them). */
export interface Openers {
  readonly banner: MessageBanner;
  openShareLink(fragment: string): Promise<boolean>;
  restoreSession(saved: StoredSession, keepMessage: boolean): Promise<boolean>;
  loadSample(id: string, keepMessage: boolean): Promise<boolean>;
  /** The name of the mesh shown, if any. */
  shownMeshName(): string | undefined;
  /** Actions started so far (TaskRunner.startedCount). */
  actionCount(): number;
}

export async function openFirst(app: Openers, fragment: string, saved: StoredSession | null, sampleId: string): Promise<void> {
  const failed: string[] = [];
  const reason = (fallback: string) => failed.push(app.banner.lastErrorText ?? fallback);
  const openedInstead = (what: string) => {
    if (failed.length) app.banner.error(`${failed.join(' ')} Opened instead: ${what}.`);
  };
  // Each opener starts one action. When it ends unopened because the user started another
  // (picked a sample while the link waited for its file, dropped a file), the user's choice
  // stands: nothing else is opened over it and nothing is reported as failed.
  let superseded = false;
  const tryOpen = async (open: () => Promise<boolean>) => {
    const before = app.actionCount();
    const opened = await open();
    superseded = !opened && app.actionCount() > before + 1;
    return opened;
  };
  if (fragment) {
    if ((await tryOpen(() => app.openShareLink(fragment))) || superseded) return;
    reason('The link could not be opened.');
  }
  if (saved) {
    if (await tryOpen(() => app.restoreSession(saved, failed.length > 0))) return openedInstead(`your last session (${app.shownMeshName()})`);
    if (superseded) return;
    reason('Your last session could not be reopened.');
  }
  if (await tryOpen(() => app.loadSample(sampleId, failed.length > 0))) openedInstead(`the sample ${sampleById(sampleId)?.label ?? sampleId}`);
}
