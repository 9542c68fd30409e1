// Runs one user action at a time (open a file, a link, a session; generate a cage): a new
// action supersedes the one in flight, whose workers are stopped; Cancel stops it too. A failed
// or cancelled action changes nothing the user had; failures are reported in the banner.
import { CancelledError, type CoreWorkerPool } from '../core/worker_pool';
import type { MessageBanner } from './message_banner';
import type { StatusLine } from './status_line';
import { describeFootprint, type MemoryMeter } from './memory_meter';

/** The running action, as its body sees it. */
export interface Task {
  /** Throws a CancelledError when the action was superseded or cancelled. */
  check(): void;
  /** Called if the action is cancelled or superseded (e.g. to stop waiting for a file). */
  onCancel(stop: () => void): void;
}

export interface RunOptions {
  /** Leave the banner's error up on success (a fallback after a failure). */
  keepMessage?: boolean;
}

export class TaskRunner {
  private epoch = 0;
  private running = 0;
  private started = 0;
  private stopCurrent: (() => void) | null = null;
  /** Called whenever an action starts or ends. */
  onBusyChange: (busy: boolean) => void = () => {};

  constructor(
    private readonly pool: CoreWorkerPool,
    private readonly status: StatusLine,
    private readonly banner: MessageBanner,
    /** Samples the footprint during each action; its peak ends the step list. */
    private readonly memory: MemoryMeter | null = null,
  ) {}

  get busy(): boolean {
    return this.running > 0;
  }

  /** How many actions were started so far (a caller can tell whether another one began after its own). */
  get startedCount(): number {
    return this.started;
  }

  /** Stops the action in flight (its workers are replaced); false when there is none. */
  cancel(): boolean {
    if (!this.busy) return false;
    ++this.epoch;
    this.pool.cancelAll('cancelled by the user');
    this.stopWaiting();
    this.status.done('cancelled');
    return true;
  }

  /** Runs `body` as the current action; resolves true when it completed. */
  async run(what: string, options: RunOptions, body: (task: Task) => Promise<void>): Promise<boolean> {
    const epoch = ++this.epoch;
    this.started++;
    if (this.running > 0) this.pool.cancelAll('superseded by: ' + what);
    this.stopWaiting();
    const task: Task = {
      check: () => {
        if (epoch !== this.epoch) throw new CancelledError('superseded');
      },
      onCancel: (stop) => {
        if (epoch === this.epoch) this.stopCurrent = stop;
        else stop();
      },
    };
    this.running++;
    this.onBusyChange(true);
    this.status.reset();
    this.status.progress(what + '…');
    const start = performance.now();
    this.memory?.start();
    try {
      await body(task);
      if (epoch === this.epoch) {
        if (!options.keepMessage) this.banner.clearError();
        this.status.done('ready', performance.now() - start);
        if (this.memory) this.status.done(describeFootprint(this.memory.stop()));
      }
      return true;
    } catch (error) {
      if (!(error instanceof CancelledError) && epoch === this.epoch) {
        const message = error instanceof Error ? error.message : String(error);
        this.banner.error(message);
        this.status.done('failed: ' + message);
        console.warn(what + ' failed:', error);
      }
      return false;
    } finally {
      if (this.running === 1) this.memory?.stop();
      this.running--;
      this.onBusyChange(this.busy);
    }
  }

  private stopWaiting(): void {
    const stop = this.stopCurrent;
    this.stopCurrent = null;
    stop?.();
  }
}
