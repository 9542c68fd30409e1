// Which key mesh to compute ahead of playback, and whether an idle period is long enough to start
// one (web/app/animation/key_mesh_ahead.ts runs them, one full frame per task; KeyMeshes holds them).
//
// Order. The keys nearest the playhead first (|time − t|, the earlier index on a tie): playback
// and scrubbing start there, and the spline segment around t blends the keys on either side. Only
// the `limit` nearest keys are wanted (KeyMeshes' slots): computing a farther one would evict one
// of them, or find no slot. Key k's rank is the number of keys nearer than it, so the wanted keys
// are those of rank < limit, and the next one is the nearest wanted key not yet held. At most
// ANIMATION_LIMITS.maxKeys (64) keys: the count is quadratic in them and allocates nothing.
//
// Idle time. A full frame is one task of about its last measured cost; it starts only in an idle
// period with at least that long left (capped at LONG_IDLE_MS: browsers give at most 50 ms, so a
// frame longer than that starts in any long idle period, where no frame is pending).

/** Idle periods at least this long start any frame (requestIdleCallback's periods are ≤ 50 ms). */
export const LONG_IDLE_MS = 40;

/** Whether key `a` is nearer to t than key `b` (the earlier one on equal distance). */
function nearer(times: ArrayLike<number>, a: number, b: number, t: number): boolean {
  const da = Math.abs(times[a] - t), db = Math.abs(times[b] - t);
  return da < db || (da === db && a < b);
}

/**
 * The next key whose mesh to compute: the nearest to t, among the `limit` keys nearest to t, that
 * `held` says is not held yet; −1 when all of them are.
 * @param times  key times (the first `count` are used)
 */
export function nextKeyAhead(times: ArrayLike<number>, count: number, t: number, limit: number, held: (key: number) => boolean): number {
  let best = -1;
  for (let k = 0; k < count; k++) {
    if (held(k) || (best >= 0 && !nearer(times, k, best, t))) continue;
    let rank = 0;
    for (let j = 0; j < count && rank < limit; j++) if (j !== k && nearer(times, j, k, t)) rank++;
    if (rank < limit) best = k;
  }
  return best;
}

/** Whether an idle period with `remainingMs` left may start a full frame that last took `costMs`. */
export function idleLongEnough(remainingMs: number, costMs: number): boolean {
  return remainingMs >= Math.min(costMs, LONG_IDLE_MS);
}
