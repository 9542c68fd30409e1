// The status line at the bottom: what is happening now, with a progress bar and ETA, and how
// long each finished step took; during playback, a last line with the frame time (frame_meter.ts).
export class StatusLine {
  private readonly steps: string[] = [];
  /** The last note, shown under the steps until the next reset or note (so an action's end keeps it). */
  private lastNote = '';
  /** The frame-time line (made on first use), kept below whatever else is shown while it has text. */
  private readout: HTMLElement | null = null;

  constructor(private readonly element: HTMLElement) {}

  /** Shows (or with '' removes) the frame-time line. */
  frameTime(text: string): void {
    if (!this.readout) {
      if (!text) return;
      this.readout = document.createElement('span');
      this.readout.className = 'frame-time';
      this.readout.dataset.testid = 'frame-time';
    }
    this.readout.textContent = text;
    this.keepReadout();
  }

  private keepReadout(): void {
    if (!this.readout) return;
    if (!this.readout.textContent) this.readout.remove();
    else if (this.readout.parentNode !== this.element) this.element.appendChild(this.readout);
  }

  /** Shows a step in progress; `fraction` in 0..1 draws a bar, `etaSeconds` a remaining time. */
  progress(what: string, fraction?: number, etaSeconds?: number | null): void {
    const done = this.steps.length ? this.steps.join(' · ') + '\n' : '';
    this.element.textContent = done + what;
    if (fraction !== undefined) {
      const bar = document.createElement('span');
      bar.className = 'progress';
      const fill = document.createElement('span');
      fill.style.width = (Math.max(0, Math.min(1, fraction)) * 100).toFixed(1) + '%';
      bar.appendChild(fill);
      this.element.appendChild(bar);
      let tail = (fraction * 100).toFixed(0) + '%';
      if (etaSeconds != null && Number.isFinite(etaSeconds)) tail += ', ' + formatSeconds(etaSeconds) + ' left';
      this.element.appendChild(document.createTextNode(tail));
    }
    this.keepReadout();
    this.element.dataset.state = 'busy';
  }

  /** Starts a new list of finished steps (e.g. for a new file). */
  reset(): void {
    this.steps.length = 0;
    this.lastNote = '';
  }

  /** Records a finished step with its duration and shows the list. */
  done(what: string, milliseconds?: number): void {
    this.steps.push(milliseconds === undefined ? what : what + ' in ' + formatMilliseconds(milliseconds));
    this.element.textContent = this.steps.join(' · ') + (this.lastNote ? '\n' + this.lastNote : '');
    this.keepReadout();
    this.element.dataset.state = 'idle';
  }

  /** Shows a plain note (e.g. hints) under the step list, in place of the last one. */
  note(text: string): void {
    this.lastNote = text;
    this.element.textContent = (this.steps.length ? this.steps.join(' · ') + '\n' : '') + text;
    this.keepReadout();
    this.element.dataset.state = 'idle';
  }

  get text(): string {
    return this.element.textContent ?? '';
  }
}

export function formatMilliseconds(ms: number): string {
  return ms < 1000 ? ms.toFixed(0) + ' ms' : (ms / 1000).toFixed(2) + ' s';
}

function formatSeconds(s: number): string {
  return s < 60 ? Math.ceil(s) + ' s' : Math.floor(s / 60) + ' min ' + Math.ceil(s % 60) + ' s';
}
