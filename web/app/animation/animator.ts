// The animation of the shown cage: its keys (web/core/animation/key_track.ts), the settings,
// the playhead and playback. Between keys the displayed cage follows the curve of
// web/core/animation/cage_curve.ts and the mesh follows through the existing weights
// (Deformer → Interpolator.full), so nothing is rebound.
//
// A playback frame evaluates the curve into a buffer allocated when the scene was attached,
// writes it into the pose in place and hands the Deformer the curve's blend of the keys, which
// it shows as the same blend of the keys' meshes where the scene allows (key_meshes.ts), else
// by the interpolation kernel: no allocation per frame. Key edits (add, remove, retime, and a pose edit while the playhead sits
// on a key) are recorded in the pose editor's history, so Ctrl+Z undoes them like any edit.
import {
  ANIMATION_LIMITS, AnimationError, DEFAULT_ANIMATION_SETTINGS, KeyTrack, checkAnimationSettings,
  type AnimationSettings, type KeyData,
} from '../../core/animation/key_track';
import { CurveEvaluator, basisAt } from '../../core/animation/cage_curve';
import type { KeyBlend } from '../../core/animation/key_meshes';
import type { Stretch } from '../../core/animation/cage_stretch';
import type { Edit } from '../edit_history';
import type { PoseEditor } from '../pose_editor';
import type { PoseSnapshot } from '../cage_pose';
import type { Deformer } from '../deformer';

/** What links and sessions record of the animation. */
export interface AnimationState {
  settings: AnimationSettings;
  playhead: number;
  keys: KeyData[];
}

const NO_TIMES = new Float64Array(0);

export interface AnimatorEvents {
  /** Keys, settings, playhead or playing changed: redraw the timeline, save soon. */
  changed(): void;
  /** The pose shown changed: draw a frame. */
  requestFrame(): void;
  /** Playback stopped or a key was shown: the sliders show this stretch. */
  showStretch(stretch: readonly number[]): void;
  note(text: string): void;
  error(text: string): void;
}

export class Animator {
  settings: AnimationSettings = { ...DEFAULT_ANIMATION_SETTINGS };
  private track: KeyTrack | null = null;
  private deformer: Deformer | null = null;
  private playheadTime = 0;
  private playingSince: number | null = null;
  /** The key the timeline shows selected (Delete removes it), or −1. */
  selectedKey = -1;
  private readonly curve = new CurveEvaluator();
  private frameDisplay = new Float64Array(0);
  private readonly frameStretch: Stretch = [1, 1, 1];
  /** Per-axis stretch of every key, for the curve (rebuilt when the keys change). */
  private readonly keyStretch = [0, 1, 2].map(() => new Float64Array(ANIMATION_LIMITS.maxKeys));
  private stretchRevision = -1;
  /** The curve's blend of the keys at the frame shown (handed to the Deformer, reused). */
  private readonly blend: KeyBlend = { revision: -1, keys: [], index: new Int32Array(4), value: new Float64Array(4), count: 0 };

  constructor(
    private readonly editor: PoseEditor,
    private readonly events: AnimatorEvents,
  ) {}

  /** A new scene is shown (or none): its animation starts empty at 0 s. */
  attach(deformer: Deformer | null): void {
    this.pauseQuietly();
    this.deformer = deformer;
    this.track = deformer ? new KeyTrack(deformer.pose.rest) : null;
    this.frameDisplay = new Float64Array(deformer ? deformer.pose.rest.length : 0);
    this.playheadTime = 0;
    this.selectedKey = -1;
    this.events.changed();
  }

  get keys(): readonly { time: number }[] {
    return this.track?.keys ?? [];
  }

  /** The keys' times, ascending (the first keys.length entries; a buffer, not a copy). */
  get keyTimes(): Float64Array {
    return this.track?.times ?? NO_TIMES;
  }

  /** Changes whenever the keys change. */
  get revision(): number {
    return this.track?.revision ?? -1;
  }

  get time(): number {
    return this.playheadTime;
  }

  get playing(): boolean {
    return this.playingSince !== null;
  }

  /** The index of the key under the playhead, or −1. */
  get keyAtPlayhead(): number {
    return this.track ? this.track.indexAt(this.playheadTime) : -1;
  }

  state(): AnimationState {
    return { settings: { ...this.settings }, playhead: this.playheadTime, keys: this.track?.snapshot() ?? [] };
  }

  /**
   * Restores recorded keys and settings (a link, a session, a project file) and shows the
   * playhead's pose. Validated as a whole first.
   * @throws AnimationError when they do not fit the shown cage
   */
  restore(state: AnimationState): void {
    if (!this.track) return;
    const settings = checkAnimationSettings(state.settings);
    this.track.restore(state.keys, settings.duration);
    this.settings = settings;
    this.selectedKey = -1;
    this.setTime(state.playhead);
  }

  /** Moves the playhead (clamped to the clip) and shows the curve's pose there. */
  setTime(t: number): void {
    if (!Number.isFinite(t)) return;
    this.playheadTime = Math.min(Math.max(t, 0), this.settings.duration);
    if (this.playing) this.playingSince = performance.now() - 1000 * this.playheadTime;
    this.showCurve(this.playheadTime, true);
    this.events.changed();
  }

  /** A time on the frame grid (what scrubbing and dragging a key snap to). */
  snap(t: number): number {
    const f = this.settings.fps;
    return Math.min(Math.max(Math.round(t * f) / f, 0), this.settings.duration);
  }

  play(): void {
    if (this.playing || !this.track) return;
    if (this.track.length === 0) this.events.note('No keys yet: press K (or Add key) to store the pose at the playhead.');
    if (!this.settings.loop && this.playheadTime >= this.settings.duration) this.playheadTime = 0;
    this.playingSince = performance.now() - 1000 * this.playheadTime;
    this.events.changed();
    this.events.requestFrame();
  }

  pause(): void {
    if (!this.playing) return;
    this.pauseQuietly();
    this.events.showStretch(this.deformer?.pose.stretch ?? [1, 1, 1]);
    this.events.changed();
  }

  togglePlay(): void {
    if (this.playing) this.pause(); else this.play();
  }

  /** Called before each drawn frame: advances playback. */
  tick(now: number): void {
    if (this.playingSince === null) return;
    if (this.editor.gestureActive) { this.pause(); return; } // the user grabbed the cage
    const { duration, loop, fps } = this.settings;
    const elapsed = (now - this.playingSince) / 1000;
    let t = loop ? elapsed % duration : Math.min(elapsed, duration);
    t = Math.min(Math.floor(t * fps + 1e-9) / fps, duration);
    if (!loop && elapsed >= duration) t = duration;
    this.playheadTime = t;
    this.showCurve(t, false);
    this.events.changed();
    if (!loop && elapsed >= duration) this.pause();
    else this.events.requestFrame();
  }

  /** Stores the pose shown as a key at `time` (default: the playhead); replaces a key there. */
  addKey(time = this.playheadTime): number {
    const track = this.track, deformer = this.deformer;
    if (!track || !deformer) return -1;
    const before = track.snapshot();
    let index: number;
    try {
      index = track.add(time, deformer.pose.pose, deformer.pose.stretch, this.settings.duration);
    } catch (error) {
      this.reportKeyError(error);
      return -1;
    }
    this.recordKeys(before.length === track.length ? 'key updated' : 'add key', before);
    this.selectedKey = index;
    this.events.note(`Key ${index + 1} at ${track.keys[index].time.toFixed(2)} s (${track.length} key${track.length > 1 ? 's' : ''}).`);
    this.events.changed();
    return index;
  }

  removeKey(index: number): boolean {
    const track = this.track;
    if (!track || !(index >= 0 && index < track.length)) return false;
    const before = track.snapshot();
    track.remove(index);
    this.recordKeys('remove key', before);
    this.selectedKey = -1;
    this.events.changed();
    return true;
  }

  /** Moves key `index` to `time`; refused (with a message) onto another key. @returns its new index */
  retimeKey(index: number, time: number): number {
    const track = this.track;
    if (!track || !(index >= 0 && index < track.length)) return -1;
    const before = track.snapshot();
    if (track.keys[index].time === time) return index;
    try {
      index = track.retime(index, time, this.settings.duration);
    } catch (error) {
      this.reportKeyError(error);
      return index;
    }
    this.recordKeys('move key', before);
    this.selectedKey = index;
    this.events.changed();
    return index;
  }

  /** Settings from the panel; a duration shorter than the last key is refused. */
  changeSettings(change: Partial<AnimationSettings>): boolean {
    try {
      const next = checkAnimationSettings({ ...this.settings, ...change });
      const last = this.track?.keys.at(-1)?.time ?? 0;
      if (next.duration < last) throw new AnimationError(`the duration cannot be shorter than the last key (${last.toFixed(2)} s); move or remove it first`);
      this.settings = next;
    } catch (error) {
      this.reportKeyError(error);
      return false;
    }
    if (this.playheadTime > this.settings.duration) this.playheadTime = this.settings.duration;
    if (!this.playing) this.showCurve(this.playheadTime, true);
    this.events.changed();
    return true;
  }

  /** PoseEditor's hook: an edit while the playhead sits on a key updates that key. */
  poseEdited(_before: PoseSnapshot, after: PoseSnapshot): Edit | null {
    const track = this.track;
    const k = this.keyAtPlayhead;
    if (!track || k < 0 || this.playing) return null;
    const before = track.snapshot();
    track.set(k, after.pose, after.stretch);
    const done = track.snapshot();
    this.events.changed();
    return { label: `key ${k + 1} updated`, undo: () => this.showKeys(before), redo: () => this.showKeys(done) };
  }

  /** The curve's displayed cage at time t, into `out` (for export; the pose shown is untouched). */
  cageAt(t: number, out: Float64Array): void {
    if (this.track) this.curve.evaluate(this.track.times, this.track.displayed, this.settings.interpolation, t, out);
  }

  /**
   * cageAt over a copy of the keys as they are now: a bake that yields to the page between
   * samples keeps blending these even if the keys are edited meanwhile.
   */
  frozenCurve(): (t: number, out: Float64Array) => void {
    const track = this.track;
    if (!track) return () => {};
    const times = track.times.slice(0, track.length);
    const displayed = track.displayed.map((cage) => cage.slice());
    const interpolation = this.settings.interpolation;
    const curve = new CurveEvaluator();
    return (t, out) => void curve.evaluate(times, displayed, interpolation, t, out);
  }

  /** The displayed cages of the keys, in time order (for export). */
  keyDisplays(): readonly Float64Array[] {
    return this.track?.displayed ?? [];
  }

  private recordKeys(label: string, before: KeyData[]): void {
    const after = this.track!.snapshot();
    this.editor.record({ label, undo: () => this.showKeys(before), redo: () => this.showKeys(after) });
  }

  /** Puts recorded keys back (undo / redo); the pose shown stays as it is. */
  private showKeys(keys: KeyData[]): void {
    this.track?.restore(keys, Infinity);
    this.selectedKey = -1;
    this.events.changed();
  }

  /** Writes the curve's pose at t into the shown pose (in place) and asks for a frame. */
  private showCurve(t: number, final: boolean): void {
    const track = this.track, deformer = this.deformer;
    if (!track || !deformer || track.length === 0) return;
    const pose = deformer.pose, blend = this.blend;
    const k = track.indexAt(t);
    if (k >= 0 && track.keys[k].time === t) {
      // On a key: its own pose and stretch, bit for bit.
      const key = track.keys[k];
      pose.pose.set(key.pose);
      for (let a = 0; a < 3; a++) pose.stretch[a] = key.stretch[a];
      pose.updateDisplay();
      blend.index[0] = k;
      blend.value[0] = 1;
      blend.count = 1;
    } else {
      this.updateKeyStretch(track);
      const n = track.length, interpolation = this.settings.interpolation;
      this.curve.evaluate(track.times, track.displayed, interpolation, t, this.frameDisplay);
      for (let a = 0; a < 3; a++) this.frameStretch[a] = this.curve.scalar(track.times, this.keyStretch[a], n, interpolation, t);
      pose.showDisplayed(this.frameDisplay, this.frameStretch);
      blend.count = basisAt(track.times, n, interpolation, t, blend.index, blend.value);
    }
    blend.revision = track.revision;
    blend.keys = track.displayed;
    deformer.showKeyBlend(blend);
    if (final) this.events.showStretch(pose.stretch);
    this.events.requestFrame();
  }

  private updateKeyStretch(track: KeyTrack): void {
    if (this.stretchRevision === track.revision) return;
    this.stretchRevision = track.revision;
    track.keys.forEach((key, i) => { for (let a = 0; a < 3; a++) this.keyStretch[a][i] = key.stretch[a]; });
  }

  private pauseQuietly(): void {
    this.playingSince = null;
  }

  private reportKeyError(error: unknown): void {
    if (!(error instanceof AnimationError)) throw error;
    this.events.error('Cannot change the keys: ' + error.reason + '.');
  }
}
