// What the page opens first (web/app/startup.ts): the link, else the saved session, else the
// sample — and nothing over an action the user started meanwhile.
import { describe, expect, it } from 'vitest';
import { openFirst, type Openers } from '../../web/app/startup';
import type { StoredSession } from '../../web/app/session_keeper';

/** Openers whose link attempt ends unopened, optionally after the user started another action. */
function fakeApp(options: { userActsDuringLink: boolean }) {
  const calls: string[] = [];
  const errors: string[] = [];
  let actions = 0;
  const app: Openers = {
    banner: { error: (text: string) => errors.push(text), get lastErrorText() { return errors.at(-1) ?? null; } } as unknown as Openers['banner'],
    openShareLink: async () => {
      actions++;
      calls.push('link');
      if (options.userActsDuringLink) {
        actions++; // the user picked a sample: a second action started, superseding the link's
        calls.push('user');
      }
      return false;
    },
    restoreSession: async () => { actions++; calls.push('session'); return true; },
    loadSample: async () => { actions++; calls.push('sample'); return true; },
    shownMeshName: () => 'man.obj',
    actionCount: () => actions,
  };
  return { app, calls, errors };
}

const saved = {} as StoredSession;

describe('openFirst', () => {
  it('opens nothing over an action the user started while the link was waiting, and reports no failure', async () => {
    const { app, calls, errors } = fakeApp({ userActsDuringLink: true });
    await openFirst(app, 'v1.link', saved, 'spot');
    expect(calls).toEqual(['link', 'user']);
    expect(errors).toEqual([]);
  });

  it('falls back to the saved session when the link fails or is cancelled, saying what was opened instead', async () => {
    const { app, calls, errors } = fakeApp({ userActsDuringLink: false });
    await openFirst(app, 'v1.link', saved, 'spot');
    expect(calls).toEqual(['link', 'session']);
    expect(errors).toEqual(['The link could not be opened. Opened instead: your last session (man.obj).']);
  });

  it('falls back to the sample without a saved session', async () => {
    const { app, calls, errors } = fakeApp({ userActsDuringLink: false });
    await openFirst(app, 'v1.link', null, 'spot');
    expect(calls).toEqual(['link', 'sample']);
    expect(errors[0]).toMatch(/^The link could not be opened\. Opened instead: the sample Spot the cow/);
  });
});
