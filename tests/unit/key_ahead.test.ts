// Key meshes computed ahead of playback: the order (web/core/animation/key_ahead.ts) against a
// sort-based reference, and the idle-time steps (web/app/animation/key_mesh_ahead.ts) over real
// KeyMeshes of Spot bound in fixed16: one full frame per step, nearest the playhead first, none
// while playing, while the thread is needed or in a short idle period, the slot limit kept, a
// key edit between steps followed, and afterwards a walk over the track that runs no full frame
// and gives the same meshes, bit for bit, as key meshes computed inside the blends.
import fc from 'fast-check';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { idleLongEnough, LONG_IDLE_MS, nextKeyAhead } from '../../web/core/animation/key_ahead';
import { KeyMeshes, type KeyBlend } from '../../web/core/animation/key_meshes';
import { KeyTrack } from '../../web/core/animation/key_track';
import { basisAt } from '../../web/core/animation/cage_curve';
import { IDLE_TIMEOUT_MS, KeyMeshAhead, RETRY_MS, whenIdle, type AheadAnimation, type IdleStep } from '../../web/app/animation/key_mesh_ahead';
import { loadCoreForTests } from './support/load_core';
import { boundSpot, spotCage as cage } from './support/bound_spot';

/** The reference order: indices sorted by distance to t, then index; the first `limit` not held. */
function referenceNext(times: number[], t: number, limit: number, held: Set<number>): number {
  const order = times.map((_, k) => k).sort((a, b) => Math.abs(times[a] - t) - Math.abs(times[b] - t) || a - b);
  return order.slice(0, limit).find((k) => !held.has(k)) ?? -1;
}

describe('nextKeyAhead', () => {
  it('is the nearest key not held among the limit nearest (a sort as reference), and repeated it visits them in that order', () => {
    fc.assert(fc.property(
      fc.uniqueArray(fc.integer({ min: 0, max: 600 }), { minLength: 0, maxLength: 64 }),
      fc.integer({ min: -50, max: 650 }), fc.integer({ min: 1, max: 70 }), fc.array(fc.boolean(), { maxLength: 64 }),
      (ticks, tick, limit, heldFlags) => {
        const times = ticks.sort((a, b) => a - b).map((x) => x / 100), t = tick / 100;
        const held = new Set(heldFlags.flatMap((h, k) => (h && k < times.length ? [k] : [])));
        expect(nextKeyAhead(times, times.length, t, limit, (k) => held.has(k))).toBe(referenceNext(times, t, limit, held));
        const visited: number[] = [], none = new Set<number>();
        for (let k; (k = nextKeyAhead(times, times.length, t, limit, (j) => none.has(j))) >= 0;) { visited.push(k); none.add(k); }
        const order = times.map((_, k) => k).sort((a, b) => Math.abs(times[a] - t) - Math.abs(times[b] - t) || a - b);
        expect(visited).toEqual(order.slice(0, limit));
      },
    ), { seed: 21, numRuns: 300 });
  });

  it('an idle period starts a frame only with its last cost left, or a long idle period', () => {
    expect(idleLongEnough(10, 0)).toBe(true);
    expect(idleLongEnough(9.9, 10)).toBe(false);
    expect(idleLongEnough(10, 10)).toBe(true);
    expect(idleLongEnough(LONG_IDLE_MS - 1, 120)).toBe(false);
    expect(idleLongEnough(LONG_IDLE_MS, 120)).toBe(true);
  });
});

/** `count` keys 0.5 s apart, each a different bend of the rest cage. */
function track(count: number): KeyTrack {
  const tr = new KeyTrack(cage.positions);
  for (let k = 0; k < count; k++) tr.add(0.5 * k, cage.positions.map((x, i) => x + 0.02 * k * Math.sin(0.9 * k + 0.4 * i)), [1, 1, 1], 10);
  return tr;
}

/** An animation over `tr` with the playhead at `time`. */
function animation(tr: KeyTrack, time: number): AheadAnimation & { time: number; playing: boolean } {
  return { get keyTimes() { return tr.times; }, get keys() { return tr.keys; }, get revision() { return tr.revision; }, time, playing: false, keyDisplays: () => tr.displayed };
}

/** The step queue a test runs by hand (the page's is requestIdleCallback). */
function queue() {
  const steps: IdleStep[] = [];
  return { steps, schedule: (step: IdleStep) => void steps.push(step), runOne: (remaining = 50) => steps.shift()!({ timeRemaining: () => remaining, didTimeout: false }) };
}

async function scene(maxKeys = 64) {
  const core = await loadCoreForTests();
  const d = await boundSpot('mvc', 'fixed16');
  return { d, meshes: new KeyMeshes(core, d.pointCount, (c) => d.full(c), maxKeys) };
}

describe('KeyMeshAhead', () => {
  afterEach(() => void vi.useRealTimers());

  it('computes one key per idle step, nearest the playhead first, and playback then runs no full frame: the same bits as blends that compute', async () => {
    const { d, meshes } = await scene();
    const tr = track(5), anim = animation(tr, 1.3), q = queue();
    const ahead = new KeyMeshAhead(anim, { keyMeshes: () => meshes, threadNeeded: () => false }, q.schedule);
    ahead.poke();
    ahead.poke(); // one step at a time
    expect(q.steps.length).toBe(1);
    const order: number[] = [];
    while (q.steps.length) {
      const before = meshes.framesAhead;
      q.runOne();
      expect(meshes.framesAhead).toBe(before + 1);
      order.push([0, 1, 2, 3, 4].find((k) => meshes.holds(tr.revision, k) && !order.includes(k))!);
    }
    expect(order).toEqual([3, 2, 4, 1, 0]); // keys at 1.5, 1.0, 2.0, 0.5, 0 s from t = 1.3 s
    for (let k = 0; k < 5; k++) expect(meshes.heldMesh(tr.revision, k)).toEqual(d.full(tr.displayed[k]));
    // Playback over the whole track: no full frame; the same meshes as KeyMeshes computing in its blends.
    const { meshes: onDemand } = await scene();
    const blend: KeyBlend = { revision: tr.revision, keys: tr.displayed, index: new Int32Array(4), value: new Float64Array(4), count: 0 };
    for (let t = 0; t <= 2; t += 0.05) {
      blend.count = basisAt(tr.times, tr.length, 'spline', t, blend.index, blend.value);
      const shown = meshes.blend(blend)!.slice();
      expect(onDemand.blend(blend)!).toEqual(shown);
    }
    expect(meshes.framesInBlends).toBe(0);
    expect(onDemand.framesInBlends).toBe(5);
    meshes.dispose(); onDemand.dispose(); d.dispose();
  });

  it('computes nothing while playing or while the thread is needed; follows a key edit between steps', async () => {
    vi.useFakeTimers({ toFake: ['setTimeout'] });
    const { d, meshes } = await scene();
    const tr = track(4), anim = animation(tr, 0), q = queue();
    let needed = false;
    const ahead = new KeyMeshAhead(anim, { keyMeshes: () => meshes, threadNeeded: () => needed }, q.schedule);
    anim.playing = true;
    ahead.poke();
    expect(q.steps.length).toBe(0);
    anim.playing = false;
    ahead.poke();
    needed = true;
    q.runOne();
    q.steps.length = 0;
    expect(meshes.framesAhead).toBe(0);
    vi.advanceTimersByTime(RETRY_MS); // looks again: still needed, so still nothing
    expect(q.steps.length).toBe(1);
    q.runOne();
    needed = false;
    vi.advanceTimersByTime(RETRY_MS);
    q.runOne(); // key 0 (t = 0)
    expect(meshes.framesAhead).toBe(1);
    expect(meshes.holds(tr.revision, 0)).toBe(true);
    // A key edit: the next steps compute the new revision's meshes, the edited key's from its new cage.
    tr.set(1, tr.keys[1].pose.map((x) => 1.1 * x), [1, 1, 1]);
    while (q.steps.length) q.runOne();
    for (let k = 0; k < 4; k++) expect(meshes.heldMesh(tr.revision, k)).toEqual(d.full(tr.displayed[k]));
    expect(meshes.heldCount(tr.revision)).toBe(4);
    meshes.dispose(); d.dispose();
  });

  it('a short idle period after a measured frame waits; with more keys than slots it computes the nearest that fit and stops', async () => {
    vi.useFakeTimers({ toFake: ['setTimeout'] });
    const { d, meshes } = await scene(4); // four slots
    const tr = track(8), anim = animation(tr, 2.2), q = queue();
    const ahead = new KeyMeshAhead(anim, { keyMeshes: () => meshes, threadNeeded: () => false }, q.schedule);
    ahead.poke();
    q.runOne();
    expect(meshes.framesAhead).toBe(1);
    q.runOne(0); // no time left at all: nothing starts
    expect(meshes.framesAhead).toBe(1);
    expect(q.steps.length).toBe(0);
    vi.advanceTimersByTime(RETRY_MS);
    while (q.steps.length) q.runOne();
    expect(meshes.framesAhead).toBe(4);
    expect([0, 1, 2, 3, 4, 5, 6, 7].filter((k) => meshes.holds(tr.revision, k))).toEqual([3, 4, 5, 6]); // 1.5, 2, 2.5, 3 s
    ahead.poke();
    expect(q.steps.length).toBe(0);
    meshes.dispose(); d.dispose();
  });

  it('a step that waited IDLE_TIMEOUT_MS for idle time computes anyway, and whenIdle asks the browser for that timeout', async () => {
    const { d, meshes } = await scene();
    const tr = track(3), anim = animation(tr, 0), q = queue();
    const ahead = new KeyMeshAhead(anim, { keyMeshes: () => meshes, threadNeeded: () => false }, q.schedule);
    ahead.poke();
    q.runOne(); // measures the frame's cost
    expect(meshes.framesAhead).toBe(1);
    // A page that never idles: no time left, but the wait timed out.
    q.steps.shift()!({ timeRemaining: () => 0, didTimeout: true });
    expect(meshes.framesAhead).toBe(2);
    const asked: unknown[] = [];
    vi.stubGlobal('requestIdleCallback', (_step: IdleStep, options: unknown) => void asked.push(options));
    whenIdle(() => undefined);
    vi.unstubAllGlobals();
    expect(asked).toEqual([{ timeout: IDLE_TIMEOUT_MS }]);
    meshes.dispose(); d.dispose();
  });
});
