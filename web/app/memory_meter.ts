// What the page holds while it works, and the most it held during an action, for the status
// line. The footprint is the sum of
//   - the page's wasm heap (the weights and positions of the interpolator: the largest part),
//   - each worker's wasm heap, as the worker reported it with its last reply (worker_protocol.ts),
//   - the page's JavaScript heap, where the browser measures it (Chrome's performance.memory;
//     elsewhere it is left out and the figure says so).
// Wasm heaps never shrink while their worker lives, so sampling them at any moment gives their
// peak; the JS heap goes up and down, so it is sampled every SAMPLE_INTERVAL_MS during an
// action. Workers' JavaScript heaps (parsing) are not visible from the page and are not counted.
import type { CoreModule } from '../core/wasm_module';
import type { CoreWorkerPool } from '../core/worker_pool';

export interface MemoryFootprint {
  pageWasmBytes: number;
  /** One entry per live worker. */
  workerWasmBytes: number[];
  /** null where the browser does not say. */
  jsHeapBytes: number | null;
  /** The JS heap figure is rounded (Chrome makes it precise only in a cross-origin-isolated page; docs/deploy.md). */
  jsHeapCoarse?: boolean;
  totalBytes: number;
}

const SAMPLE_INTERVAL_MS = 100;

/** Chrome's non-standard performance.memory (precise in a cross-origin-isolated page). */
function jsHeapBytes(): number | null {
  const memory = (performance as unknown as { memory?: { usedJSHeapSize?: number } }).memory;
  return typeof memory?.usedJSHeapSize === 'number' ? memory.usedJSHeapSize : null;
}

export function measureFootprint(core: CoreModule, pool: CoreWorkerPool): MemoryFootprint {
  const pageWasmBytes = core.HEAPU8.byteLength;
  const workerWasmBytes = pool.workerHeapBytes();
  const js = jsHeapBytes();
  const jsHeapCoarse = js !== null && globalThis.crossOriginIsolated !== true;
  return { pageWasmBytes, workerWasmBytes, jsHeapBytes: js, jsHeapCoarse, totalBytes: pageWasmBytes + workerWasmBytes.reduce((a, b) => a + b, 0) + (js ?? 0) };
}

export class MemoryMeter {
  private peakFootprint: MemoryFootprint | null = null;
  private timer: ReturnType<typeof setInterval> | null = null;

  constructor(private readonly measure: () => MemoryFootprint) {}

  /** Forgets the previous peak and samples until stop(). */
  start(): void {
    this.peakFootprint = null;
    this.sample();
    if (this.timer === null) this.timer = setInterval(() => this.sample(), SAMPLE_INTERVAL_MS);
  }

  /** The footprint now (not counted towards the peak). */
  current(): MemoryFootprint {
    return this.measure();
  }

  /** Takes a sample now; returns the footprint. */
  sample(): MemoryFootprint {
    const now = this.measure();
    if (!this.peakFootprint || now.totalBytes > this.peakFootprint.totalBytes) this.peakFootprint = now;
    return now;
  }

  /** Stops sampling (after a last sample); returns the peak since start(). */
  stop(): MemoryFootprint {
    this.sample();
    if (this.timer !== null) clearInterval(this.timer);
    this.timer = null;
    return this.peakFootprint!;
  }

  /** The largest footprint sampled since start() (the sample where the total was largest). */
  get peak(): MemoryFootprint | null {
    return this.peakFootprint;
  }
}

const MIB = 2 ** 20;

/** "peak memory 905 MiB (page wasm 441 MiB, worker wasm 180 + 124 MiB, page JS 160 MiB)" */
export function describeFootprint(footprint: MemoryFootprint, what = 'peak memory'): string {
  const mib = (bytes: number) => (bytes / MIB).toFixed(0);
  const workers = footprint.workerWasmBytes.filter((b) => b > 0);
  const parts = [`page wasm ${mib(footprint.pageWasmBytes)} MiB`];
  if (workers.length) parts.push(`worker wasm ${workers.map(mib).join(' + ')} MiB`);
  const coarse = footprint.jsHeapCoarse ? ' (coarse: the page is not cross-origin isolated)' : '';
  parts.push(footprint.jsHeapBytes === null ? 'page JS heap not measured by this browser' : `page JS ${mib(footprint.jsHeapBytes)} MiB${coarse}`);
  return `${what} ${mib(footprint.totalBytes)} MiB (${parts.join(', ')})`;
}
