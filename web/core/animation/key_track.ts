// Keyframes of a cage animation: the one owner of what a key is, what the animation settings
// are, their defaults and their validation (the page, links, saved sessions, project files and
// the CLI all go through here).
//
// A key is a time and the cage pose at that time: every cage vertex (`pose`, before stretch) and
// the per-axis stretch. The displayed cage (stretch applied, see cage_stretch.ts) is what the
// curve interpolates (cage_curve.ts); the track keeps it beside each key.
import { applyStretch, cageBarycentre, isValidStretch, STRETCH_LIMITS, type Stretch } from './cage_stretch';
import { INTERPOLATIONS, type Interpolation } from './cage_curve';

export interface AnimationSettings {
  /** Clip length in seconds: the timeline spans [0, duration]. */
  duration: number;
  /** Frames per second of playback and of the timeline's frame grid. */
  fps: number;
  /** Playback starts over at the end. */
  loop: boolean;
  interpolation: Interpolation;
}

export const DEFAULT_ANIMATION_SETTINGS: Readonly<AnimationSettings> = Object.freeze({
  duration: 4,
  fps: 30,
  loop: true,
  interpolation: 'spline',
});

/** Limits of the settings and keys (links, files and the page share them). */
export const ANIMATION_LIMITS = Object.freeze({
  minDuration: 0.1,
  maxDuration: 600,
  minFps: 1,
  maxFps: 240,
  /** Each key becomes a morph target of the whole mesh in an exported file. */
  maxKeys: 64,
  /** Keys closer than this (seconds) are refused: the curve needs t_{k+1} > t_k. */
  minKeyGap: 1e-3,
});

/** A key as plain data (what is saved, linked and stored in files). */
export interface KeyData {
  time: number;
  /** 3C cage positions before stretch. */
  pose: Float64Array;
  stretch: Stretch;
}

/** A key of the track: its data plus the displayed cage the curve blends. */
export interface CageKey extends Readonly<KeyData> {
  readonly display: Float64Array;
}

/** Invalid settings or keys, with the reason in plain words. */
export class AnimationError extends Error {
  constructor(readonly reason: string) {
    super(reason);
    this.name = 'AnimationError';
  }
}

const fail = (reason: string): never => { throw new AnimationError(reason); };

/** Throws AnimationError unless `s` is valid settings; returns them typed. */
export function checkAnimationSettings(s: unknown): AnimationSettings {
  const o = s as Partial<AnimationSettings> | null;
  if (typeof o !== 'object' || o === null) return fail('the animation settings are missing');
  const L = ANIMATION_LIMITS;
  if (!(typeof o.duration === 'number' && o.duration >= L.minDuration && o.duration <= L.maxDuration))
    fail(`the animation duration ${String(o.duration)} is not a number of seconds from ${L.minDuration} to ${L.maxDuration}`);
  if (!(typeof o.fps === 'number' && o.fps >= L.minFps && o.fps <= L.maxFps))
    fail(`the frame rate ${String(o.fps)} is not a number from ${L.minFps} to ${L.maxFps}`);
  if (typeof o.loop !== 'boolean') fail('the loop setting must be true or false');
  if (!INTERPOLATIONS.includes(o.interpolation as Interpolation))
    fail(`unknown interpolation '${String(o.interpolation).slice(0, 40)}' (spline or linear)`);
  return { duration: o.duration!, fps: o.fps!, loop: o.loop!, interpolation: o.interpolation! };
}

/**
 * Throws AnimationError unless `keys` are valid for a cage of `vertexCount` vertices within
 * `duration`: at most maxKeys, times in [0, duration] increasing by at least minKeyGap, 3C finite
 * numbers per pose, stretch factors within STRETCH_LIMITS.
 */
export function checkKeys(keys: readonly KeyData[], vertexCount: number, duration: number): void {
  const L = ANIMATION_LIMITS;
  if (keys.length > L.maxKeys) fail(`there are ${keys.length} keys, more than the ${L.maxKeys} an animation can have`);
  let previous = -Infinity;
  keys.forEach((key, i) => {
    const which = `key ${i + 1}`;
    if (!(typeof key.time === 'number' && key.time >= 0 && key.time <= duration))
      fail(`${which} is at ${String(key.time)} s, outside the clip (0 to ${duration} s)`);
    if (!(key.time - previous >= L.minKeyGap))
      fail(`${which} is at ${key.time} s, not after the previous key by at least ${L.minKeyGap} s`);
    previous = key.time;
    if (!(key.pose instanceof Float64Array) || key.pose.length !== 3 * vertexCount)
      fail(`${which} does not hold ${vertexCount} cage vertices`);
    for (let j = 0; j < key.pose.length; j++) {
      if (!Number.isFinite(key.pose[j]) || Math.abs(key.pose[j]) > 1e30) fail(`${which}: cage vertex ${Math.floor(j / 3) + 1} is not finite`);
    }
    if (!isValidStretch(key.stretch)) fail(`${which}: stretch factors must be 3 numbers from ${STRETCH_LIMITS[0]} to ${STRETCH_LIMITS[1]}`);
  });
}

/** Whether a time is on a key of `times` (within half the minimum key gap). */
export function keyIndexAt(times: ArrayLike<number>, count: number, t: number): number {
  for (let k = 0; k < count; k++) if (Math.abs(times[k] - t) < ANIMATION_LIMITS.minKeyGap / 2) return k;
  return -1;
}

/**
 * The keys of one cage, sorted by time, each with its displayed cage. Mutations validate and
 * keep the order; `times` is a buffer the curve reads without allocating.
 */
export class KeyTrack {
  private items: CageKey[] = [];
  private readonly barycentre: [number, number, number];
  /** Key times, ascending; entries beyond `length` are unused. */
  readonly times = new Float64Array(ANIMATION_LIMITS.maxKeys);
  /** The displayed cages in time order (the curve's input). */
  private displays: Float64Array[] = [];
  /** Incremented by every change (for views that redraw on change). */
  revision = 0;

  /** @param rest  the rest cage (3C numbers): the stretch is about its barycentre */
  constructor(readonly rest: Float64Array) {
    this.barycentre = cageBarycentre(rest);
  }

  get vertexCount(): number {
    return this.rest.length / 3;
  }

  get length(): number {
    return this.items.length;
  }

  get keys(): readonly CageKey[] {
    return this.items;
  }

  /** The displayed cages in time order. */
  get displayed(): readonly Float64Array[] {
    return this.displays;
  }

  /** The index of the key at time t, or −1. */
  indexAt(t: number): number {
    return keyIndexAt(this.times, this.items.length, t);
  }

  /**
   * Stores a key at `time`, replacing the key already there; copies pose and stretch.
   * @returns its index
   * @throws AnimationError when the track is full or the key is invalid
   */
  add(time: number, pose: Float64Array, stretch: Readonly<Stretch>, duration: number): number {
    const existing = this.indexAt(time);
    if (existing >= 0) return this.set(existing, pose, stretch);
    const key = this.makeKey(time, pose, stretch);
    const next = [...this.items, key].sort((a, b) => a.time - b.time);
    this.replaceAll(next, duration);
    return this.items.indexOf(key);
  }

  /** Replaces key `index`'s pose and stretch (its time stays). @returns index */
  set(index: number, pose: Float64Array, stretch: Readonly<Stretch>): number {
    this.checkIndex(index);
    const key = this.makeKey(this.items[index].time, pose, stretch);
    checkKeys([key], this.vertexCount, Infinity);
    this.items[index] = key;
    this.displays[index] = key.display;
    this.revision++;
    return index;
  }

  /**
   * Moves key `index` to `time` (clamped to [0, duration]).
   * @returns its new index
   * @throws AnimationError when another key is within minKeyGap of that time
   */
  retime(index: number, time: number, duration: number): number {
    this.checkIndex(index);
    const key = this.items[index];
    const moved: CageKey = { ...key, time: Math.min(Math.max(time, 0), duration) };
    const next = this.items.map((k, i) => (i === index ? moved : k)).sort((a, b) => a.time - b.time);
    this.replaceAll(next, duration);
    return this.items.indexOf(moved);
  }

  remove(index: number): void {
    this.checkIndex(index);
    this.items.splice(index, 1);
    this.sync();
  }

  /** The keys as plain data (copies). */
  snapshot(): KeyData[] {
    return this.items.map((k) => ({ time: k.time, pose: k.pose.slice(), stretch: [...k.stretch] as Stretch }));
  }

  /** Replaces every key (validated as a whole first: on error nothing changes). */
  restore(keys: readonly KeyData[], duration: number): void {
    this.replaceAll(keys.map((k) => this.makeKey(k.time, k.pose, k.stretch)), duration);
  }

  private makeKey(time: number, pose: Float64Array, stretch: Readonly<Stretch>): CageKey {
    const display = new Float64Array(pose.length);
    applyStretch(pose, this.barycentre, stretch, display);
    return { time, pose: pose.slice(), stretch: [...stretch] as Stretch, display };
  }

  private replaceAll(next: CageKey[], duration: number): void {
    checkKeys(next, this.vertexCount, duration);
    this.items = next;
    this.sync();
  }

  private sync(): void {
    this.displays = this.items.map((k) => k.display);
    this.times.fill(0);
    this.items.forEach((k, i) => (this.times[i] = k.time));
    this.revision++;
  }

  private checkIndex(index: number): void {
    if (!(Number.isInteger(index) && index >= 0 && index < this.items.length))
      fail(`there is no key ${index + 1} (the track has ${this.items.length})`);
  }
}
