// Which handle mode is on: one held by a key (the keymap's hold rows: J joint, S group; the
// most recent key wins) or, with none held, one latched by the touch toolbar's J / S buttons.
// Pure, so it is tested without a browser.
import type { HeldMode } from '../keys/keymap';

export type Mode = 'none' | HeldMode;

export class ModeKeys {
  /** Modes whose keys are held now, most recent last. */
  private readonly held: HeldMode[] = [];
  /** A mode switched on without a keyboard (touch toolbar); held keys take precedence. */
  latched: Mode = 'none';

  press(mode: HeldMode): void {
    if (!this.held.includes(mode)) this.held.push(mode);
  }

  release(mode: HeldMode): void {
    const i = this.held.indexOf(mode);
    if (i >= 0) this.held.splice(i, 1);
  }

  /** Forget held keys (the window lost focus, so their key-up will never come). */
  releaseAll(): void {
    this.held.length = 0;
  }

  /** Toggles a latched mode (touch toolbar): on if it was off, off if it was on. */
  toggleLatch(mode: HeldMode): void {
    this.latched = this.latched === mode ? 'none' : mode;
  }

  get mode(): Mode {
    return this.held.length > 0 ? this.held[this.held.length - 1] : this.latched;
  }
}
