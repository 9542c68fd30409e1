// The keys' meshes computed while the page is idle, so that playback finds them held and no
// playback frame runs a full frame (KeyMeshes, web/core/animation/key_meshes.ts).
//
// After any change of the keys, the playhead or playback (the animation's `changed`, which every
// key edit, undo / redo, restored session or link goes through) poke() schedules one step in idle
// time (requestIdleCallback; setTimeout 0 where the browser has none). A step runs at most one
// full frame (one key: the nearest to the playhead not held, key_ahead.ts nextKeyAhead, within
// KeyMeshes' slots) and schedules the next. It runs none:
//  - while playing (pause pokes again),
//  - while the thread is needed (a drag or a gesture, an action running): it looks again after
//    RETRY_MS,
//  - in an idle period shorter than the last frame took (a frame is pending: an orbit, a scrub):
//    it looks again after RETRY_MS; a step that waited IDLE_TIMEOUT_MS for idle time runs anyway.
// Each step reads the keys' revision afresh, so a change of the keys between steps is followed at
// once (the meshes of the earlier revision are overwritten first). Green scenes and GPU frames
// have no key meshes (Deformer.keyMeshes is null): nothing is computed for them.
import type { KeyMeshes } from '../../core/animation/key_meshes';
import { idleLongEnough, nextKeyAhead } from '../../core/animation/key_ahead';

/** What is asked of the animation: its keys, the playhead and whether it plays. */
export interface AheadAnimation {
  readonly keyTimes: ArrayLike<number>;
  readonly keys: readonly unknown[];
  readonly revision: number;
  readonly time: number;
  readonly playing: boolean;
  keyDisplays(): readonly Float64Array[];
}

export interface AheadHost {
  /** The shown scene's key meshes where its frames blend them, else null. */
  keyMeshes(): KeyMeshes | null;
  /** Whether the main thread is needed now (a drag, a gesture, an action running). */
  threadNeeded(): boolean;
}

/** What a step is given: an idle deadline, or nothing (setTimeout). */
export type IdleStep = (deadline?: { timeRemaining(): number; didTimeout: boolean }) => void;

/** How long a step that found the thread needed waits before looking again. */
export const RETRY_MS = 200;

/**
 * A step waits at most this long for an idle period: a page that never idles (frames drawn back
 * to back, each longer than a display frame, as software WebGL draws a large mesh) would
 * otherwise never get its key meshes; the step then runs anyway (didTimeout), one frame long.
 */
export const IDLE_TIMEOUT_MS = 1000;
const IDLE_OPTIONS = { timeout: IDLE_TIMEOUT_MS };

/** requestIdleCallback (at most IDLE_TIMEOUT_MS later) where the browser has it, else setTimeout 0. */
export function whenIdle(step: IdleStep): void {
  if (typeof requestIdleCallback === 'function') requestIdleCallback(step, IDLE_OPTIONS);
  else setTimeout(step, 0);
}

export class KeyMeshAhead {
  private scheduled = false;
  private retrying = false;
  /** Milliseconds the last full frame took (0 until one ran). */
  private costMs = 0;
  /** The meshes and revision the `held` test reads (set by next()). */
  private meshes: KeyMeshes | null = null;
  private revision = -1;
  private readonly held = (key: number) => this.meshes!.holds(this.revision, key);
  private readonly step: IdleStep = (deadline) => this.run(deadline);
  private readonly retry = () => {
    this.retrying = false;
    this.poke();
  };

  constructor(
    private readonly animation: AheadAnimation,
    private readonly host: AheadHost,
    private readonly schedule: (step: IdleStep) => void = whenIdle,
  ) {}

  /** The keys, the playhead or playback changed: computes the missing key meshes in idle time. */
  poke(): void {
    if (this.scheduled || this.retrying || this.animation.playing || this.next() < 0) return;
    this.scheduled = true;
    this.schedule(this.step);
  }

  /** The key to compute next for the current revision, or −1 (nothing to do). */
  private next(): number {
    const meshes = this.host.keyMeshes();
    this.meshes = meshes;
    if (!meshes) return -1;
    const a = this.animation;
    this.revision = a.revision;
    return nextKeyAhead(a.keyTimes, a.keys.length, a.time, meshes.capacity, this.held);
  }

  private run(deadline?: { timeRemaining(): number; didTimeout: boolean }): void {
    this.scheduled = false;
    if (this.animation.playing) return; // pausing pokes
    const short = deadline !== undefined && !deadline.didTimeout && !idleLongEnough(deadline.timeRemaining(), this.costMs);
    if (short || this.host.threadNeeded()) {
      this.retrying = true;
      setTimeout(this.retry, RETRY_MS);
      return;
    }
    const key = this.next();
    if (key < 0) return;
    const start = performance.now();
    if (!this.meshes!.computeAhead(this.revision, this.animation.keyDisplays(), key)) return; // no slot left
    this.costMs = performance.now() - start;
    this.poke();
  }
}
