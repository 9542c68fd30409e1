// The one error a share link raises, with the reason in plain words, and its two spellings.

/** A link that cannot be made or read, with the reason (`reason`) in plain words. */
export class ShareLinkError extends Error {
  constructor(readonly reason: string) {
    super('share link: ' + reason);
    this.name = 'ShareLinkError';
  }
}

export const fail = (reason: string): never => { throw new ShareLinkError(reason); };
export const damaged = (why: string): never => fail(`the link is damaged or was edited (${why})`);
