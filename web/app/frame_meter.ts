// The frame-time readout of the status line during playback: the main thread's work per played
// frame (the curve, the interpolation, the normals: Animator.tick + Deformer.flush, before
// drawing) and the rate frames are drawn at, as medians over the last FRAME_WINDOW frames,
// shown every READOUT_MS and cleared when playback stops. Recording a frame allocates nothing;
// only the text, twice a second, is new.

/** Frames the medians are taken over. */
export const FRAME_WINDOW = 31;
/** How often the readout is rewritten while playing. */
export const READOUT_MS = 500;

export class FrameMeter {
  private readonly work = new Float64Array(FRAME_WINDOW);
  private readonly intervals = new Float64Array(FRAME_WINDOW);
  private readonly sorted = new Float64Array(FRAME_WINDOW);
  private count = 0;
  private next = 0;
  private lastStart = -1;
  private shownAt = -Infinity;
  private showing = false;

  /**
   * @param show  writes the readout ('' clears it)
   * @param path  which path computed the frames, e.g. 'CPU, 1 thread'
   */
  constructor(
    private readonly show: (text: string) => void,
    private readonly path: () => string,
  ) {}

  /** A played frame began at `start` (ms) and its work took `ms`. */
  frame(start: number, ms: number): void {
    this.work[this.next] = ms;
    this.intervals[this.next] = this.lastStart >= 0 ? start - this.lastStart : NaN;
    this.lastStart = start;
    this.next = (this.next + 1) % FRAME_WINDOW;
    if (this.count < FRAME_WINDOW) this.count++;
    if (start - this.shownAt < READOUT_MS) return;
    this.shownAt = start;
    this.showing = true;
    const interval = this.median(this.intervals);
    const rate = Number.isFinite(interval) && interval > 0 ? `, ${(1000 / interval).toFixed(1)} frames/s` : '';
    this.show(`Playback: ${this.median(this.work).toFixed(1)} ms per frame (${this.path()})${rate}`);
  }

  /** Playback stopped: the readout goes, the next playback starts afresh. */
  stop(): void {
    this.count = this.next = 0;
    this.lastStart = -1;
    this.shownAt = -Infinity;
    if (!this.showing) return;
    this.showing = false;
    this.show('');
  }

  /** Median of the recorded values (NaNs, a first frame's interval, left out); NaN when none. */
  private median(values: Float64Array): number {
    let m = 0;
    for (let i = 0; i < this.count; i++) if (!Number.isNaN(values[i])) this.sorted[m++] = values[i];
    if (m === 0) return NaN;
    const s = this.sorted.subarray(0, m).sort();
    return m % 2 ? s[(m - 1) >> 1] : (s[m / 2 - 1] + s[m / 2]) / 2;
  }
}
