// The filledByBlocks contract the interpolators share: with it the store is not zeroed first,
// so every point's block must be given before a frame reads the store; frames asked for
// earlier throw. Without it nothing is pending (unbound points stay at rest).
export class PendingPoints {
  private left: number;

  constructor(private readonly total: number, filledByBlocks: boolean) {
    this.left = filledByBlocks ? total : 0;
  }

  /** A block of `count` points was given. */
  given(count: number): void {
    if (this.left > 0) this.left = Math.max(0, this.left - count);
  }

  /** Throws unless every point's block was given; `owner` and `values` name them in the message. */
  check(owner: string, values: string): void {
    if (this.left > 0) throw new Error(`${owner} used before the ${values} of ${this.left} of its ${this.total} points were given (filledByBlocks)`);
  }
}
