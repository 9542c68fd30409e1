// The page's address as an instruction that is carried out once per tab: `?sample=<id>` or a
// link in the fragment opens that, and from then on the tab's edits are its session (a reload
// restores them, not the address). A `?sample=` is removed from the address once opened; a link
// stays in the address (to copy it again) and is remembered in sessionStorage as consumed by
// this tab. A new tab has its own sessionStorage, so the same address there opens again, and
// so does a link the user opens in this tab again (typed, pasted, clicked): only a reload (or a
// step back or forward in history) counts as coming back to what was consumed.
const CONSUMED_KEY = 'cagedeform-consumed-link';

export interface Address {
  sample: string | null;
  fragment: string;
}

function consumedLink(): string | null {
  try {
    return sessionStorage.getItem(CONSUMED_KEY);
  } catch {
    return null;
  }
}

/** Whether this page load came back to an address (reload, back / forward) rather than going to one. */
function returnedToAddress(): boolean {
  const entry = performance.getEntriesByType?.('navigation')[0] as PerformanceNavigationTiming | undefined;
  return entry?.type === 'reload' || entry?.type === 'back_forward';
}

/**
 * What the address asks this tab to open; a link this tab already opened asks for nothing on a
 * reload, when the tab has its session to restore instead (`restorable`; else the link opens again).
 */
export function pendingAddress(restorable: boolean): Address {
  const sample = new URLSearchParams(location.search).get('sample');
  const fragment = location.hash.slice(1);
  return { sample, fragment: restorable && fragment && fragment === consumedLink() && returnedToAddress() ? '' : fragment };
}

/** The address has been opened (or replaced by this tab's own link): a reload restores the session. */
export function consumeAddress(): void {
  const url = new URL(location.href);
  if (url.searchParams.has('sample')) {
    url.searchParams.delete('sample');
    history.replaceState(history.state, '', url.href);
  }
  try {
    if (url.hash.length > 1) sessionStorage.setItem(CONSUMED_KEY, url.hash.slice(1));
    else sessionStorage.removeItem(CONSUMED_KEY);
  } catch {
    // No sessionStorage: a reload opens the address again.
  }
}
