// The timeline strip along the bottom of the viewport: play/pause and Add key buttons, a time
// ruler in seconds, the key markers and the playhead. Drag on the ruler to scrub; click a
// marker to jump to its key (and select it), drag a marker to retime its key. It only shows
// what it is given and reports gestures; the Animator decides.

export interface TimelineActions {
  togglePlay(): void;
  addKey(): void;
  /** The playhead was dragged to (unsnapped) time t. */
  scrub(t: number): void;
  /** A marker was clicked. */
  selectKey(index: number): void;
  /** A marker was dragged to (unsnapped) time t and released there. */
  retimeKey(index: number, t: number): void;
  /** The time a drag shows while it moves (the frame grid). */
  snap(t: number): number;
}

export interface TimelineState {
  /** Changes whenever the keys change (the markers are redrawn only then). */
  revision: number;
  duration: number;
  time: number;
  playing: boolean;
  keys: readonly { time: number }[];
  selected: number;
  onKey: boolean;
}

/** Pointer travel (pixels) before a press on a marker becomes a drag. */
const DRAG_THRESHOLD = 4;

export class TimelineView {
  readonly element = document.createElement('div');
  private readonly playButton = document.createElement('button');
  private readonly addButton = document.createElement('button');
  private readonly track = document.createElement('div');
  private readonly ruler = document.createElement('div');
  private readonly markers = document.createElement('div');
  private readonly playhead = document.createElement('div');
  private readonly readout = document.createElement('span');
  /** The readout's text: its `data` is set to a kept string (no new node per frame). */
  private readonly timeValue = document.createTextNode('0.00 s');
  private readonly onKeyNote = document.createElement('span');
  private pixelLeft: string[] = [];
  private timeText: (string | undefined)[] = [];
  private drawnPixel = -1;
  private drawnHundredths = -1;
  private drawnOnKey: boolean | null = null;
  private drawnRevision = -1;
  private drawnSelected = -2;
  private drawnDuration = -1;
  private drawnTime = -1;
  private drawnPlaying: boolean | null = null;
  private state: TimelineState = { revision: 0, duration: 1, time: 0, playing: false, keys: [], selected: -1, onKey: false };
  private drag: { pointer: number; index: number; startX: number; moved: boolean } | null = null;

  constructor(parent: HTMLElement, private readonly actions: TimelineActions) {
    this.element.id = 'timeline';
    this.playButton.type = 'button';
    this.playButton.className = 'timeline-play';
    this.playButton.title = 'Play / pause (Space)';
    this.playButton.onclick = () => actions.togglePlay();
    this.addButton.type = 'button';
    this.addButton.className = 'timeline-add';
    this.addButton.textContent = '+ Key';
    this.addButton.title = 'Store the pose as a key at the playhead (K)';
    this.addButton.onclick = () => actions.addKey();
    this.track.className = 'timeline-track';
    this.ruler.className = 'timeline-ruler';
    this.markers.className = 'timeline-markers';
    this.playhead.className = 'timeline-playhead';
    this.readout.className = 'timeline-time';
    this.onKeyNote.className = 'timeline-on-key';
    this.onKeyNote.textContent = ' (key)';
    this.onKeyNote.hidden = true;
    this.readout.append(this.timeValue, this.onKeyNote);
    this.track.append(this.ruler, this.markers, this.playhead);
    this.element.append(this.playButton, this.addButton, this.track, this.readout);
    parent.appendChild(this.element);
    // Buttons must not keep focus: Space would then press them instead of toggling playback.
    for (const b of [this.playButton, this.addButton]) b.addEventListener('pointerup', () => b.blur());

    this.track.addEventListener('pointerdown', (e) => this.pointerDown(e));
    this.track.addEventListener('pointermove', (e) => this.pointerMove(e));
    this.track.addEventListener('pointerup', (e) => this.pointerUp(e));
    this.track.addEventListener('pointercancel', () => (this.drag = null));
    new ResizeObserver(() => { this.drawnDuration = -1; this.render(this.state); }).observe(this.track);
  }

  /** Shows `state`; only what changed is touched (during playback: the playhead and the time). */
  render(state: TimelineState): void {
    this.state = state;
    const rulerChanged = state.duration !== this.drawnDuration;
    if (rulerChanged) this.drawRuler(state.duration);
    if (rulerChanged || state.revision !== this.drawnRevision || state.selected !== this.drawnSelected) this.drawMarkers(state);
    this.drawnRevision = state.revision;
    this.drawnSelected = state.selected;
    this.drawnDuration = state.duration;
    if (state.time !== this.drawnTime || rulerChanged) {
      this.drawnTime = state.time;
      if (!this.drag) this.placePlayhead(state.time);
      this.showTime(state.time);
    }
    if (state.onKey !== this.drawnOnKey) {
      this.drawnOnKey = state.onKey;
      this.onKeyNote.hidden = !state.onKey;
    }
    if (state.playing !== this.drawnPlaying) {
      this.drawnPlaying = state.playing;
      this.playButton.textContent = state.playing ? '❚❚' : '▶';
      this.playButton.setAttribute('aria-label', state.playing ? 'Pause' : 'Play');
    }
  }

  /** Client x of time t (for tests and tools). */
  clientX(t: number): number {
    const rect = this.track.getBoundingClientRect();
    return rect.left + (t / this.state.duration) * rect.width;
  }

  /**
   * The playhead at t, snapped to whole pixels of the track. During playback this runs every
   * frame: the 'Npx' strings are made once per track width (pixelLeft) and reused, so a frame
   * assigns a kept string and allocates nothing in script.
   */
  private placePlayhead(t: number): void {
    const width = this.pixelLeft.length - 1;
    if (width < 1) { this.playhead.style.left = this.percent(t); this.drawnPixel = -1; return; }
    const px = Math.round(Math.min(Math.max(t / this.state.duration, 0), 1) * width);
    if (px === this.drawnPixel) return;
    this.drawnPixel = px;
    this.playhead.style.left = this.pixelLeft[px];
  }

  /** The time readout, to the hundredth: each string is made once per ruler (timeText) and reused. */
  private showTime(t: number): void {
    const hundredths = Math.round(t * 100);
    if (hundredths === this.drawnHundredths) return;
    this.drawnHundredths = hundredths;
    let text = hundredths >= 0 && hundredths < this.timeText.length ? this.timeText[hundredths] : undefined;
    if (text === undefined) {
      text = (hundredths / 100).toFixed(2) + ' s';
      if (hundredths >= 0 && hundredths < this.timeText.length) this.timeText[hundredths] = text;
    }
    this.timeValue.data = text;
  }

  private percent(t: number): string {
    return (100 * Math.min(Math.max(t / this.state.duration, 0), 1)) + '%';
  }

  private timeAt(clientX: number): number {
    const rect = this.track.getBoundingClientRect();
    return Math.min(Math.max((clientX - rect.left) / rect.width, 0), 1) * this.state.duration;
  }

  private drawRuler(duration: number): void {
    this.ruler.replaceChildren();
    const width = this.track.clientWidth || 600;
    this.pixelLeft = this.track.clientWidth > 0 ? Array.from({ length: this.track.clientWidth + 1 }, (_, px) => px + 'px') : [];
    this.drawnPixel = -1;
    this.timeText = new Array<string | undefined>(Math.round(duration * 100) + 1);
    this.drawnHundredths = -1;
    // A tick every 0.1, 0.25, 0.5, 1, 2, 5… s, at least 40 px apart.
    const step = [0.1, 0.25, 0.5, 1, 2, 5, 10, 30, 60, 120].find((s) => (s / duration) * width >= 40) ?? 300;
    for (let t = 0; t <= duration + 1e-9; t += step) {
      const tick = document.createElement('span');
      tick.className = 'timeline-tick';
      tick.style.left = (100 * t) / duration + '%';
      tick.textContent = (Math.round(t * 100) / 100).toString();
      this.ruler.appendChild(tick);
    }
  }

  private drawMarkers(state: TimelineState): void {
    this.markers.replaceChildren();
    state.keys.forEach((key, i) => {
      const marker = document.createElement('div');
      marker.className = 'timeline-key' + (i === state.selected ? ' selected' : '');
      marker.dataset.index = String(i);
      marker.title = `Key ${i + 1} at ${key.time.toFixed(2)} s (drag to move it, Delete removes it)`;
      marker.style.left = this.percent(key.time);
      this.markers.appendChild(marker);
    });
  }

  private pointerDown(e: PointerEvent): void {
    if (e.button !== 0) return;
    e.preventDefault();
    this.track.setPointerCapture(e.pointerId);
    const marker = (e.target as HTMLElement).closest?.('.timeline-key') as HTMLElement | null;
    if (marker) {
      const index = this.nearestKey(e.clientX);
      this.drag = { pointer: e.pointerId, index, startX: e.clientX, moved: false };
      this.actions.selectKey(index);
    } else {
      this.drag = null;
      this.scrubbing = e.pointerId;
      this.actions.scrub(this.timeAt(e.clientX));
    }
  }

  private scrubbing: number | null = null;

  /** The key whose marker centre is nearest to clientX: of overlapping markers, the one pointed at. */
  private nearestKey(clientX: number): number {
    const rect = this.track.getBoundingClientRect();
    let best = -1, bestDistance = Infinity;
    this.state.keys.forEach((key, i) => {
      const d = Math.abs(rect.left + (key.time / this.state.duration) * rect.width - clientX);
      if (d < bestDistance) { bestDistance = d; best = i; }
    });
    return best;
  }

  private pointerMove(e: PointerEvent): void {
    if (this.scrubbing === e.pointerId) { this.actions.scrub(this.timeAt(e.clientX)); return; }
    const drag = this.drag;
    if (!drag || drag.pointer !== e.pointerId) return;
    if (!drag.moved && Math.abs(e.clientX - drag.startX) < DRAG_THRESHOLD) return;
    drag.moved = true;
    const t = this.actions.snap(this.timeAt(e.clientX));
    const marker = this.markers.children[drag.index] as HTMLElement | undefined;
    if (marker) marker.style.left = this.percent(t);
    this.playhead.style.left = this.percent(t);
    this.drawnPixel = -1;
  }

  private pointerUp(e: PointerEvent): void {
    if (this.scrubbing === e.pointerId) { this.scrubbing = null; return; }
    const drag = this.drag;
    this.drag = null;
    if (!drag || drag.pointer !== e.pointerId || !drag.moved) return;
    this.drawnRevision = -1; // redraw the markers from the keys, whether the move was taken or not
    this.actions.retimeKey(drag.index, this.timeAt(e.clientX));
  }
}
