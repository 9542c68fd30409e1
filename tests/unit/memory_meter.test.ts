// The memory meter: the peak is the sample with the largest total (its parts add up to it),
// restarted by each action; the page's wasm heap, every live worker's reported heap and the
// JS heap are summed; the status text names each part.
import { describe, expect, it } from 'vitest';
import { MemoryMeter, describeFootprint, measureFootprint, type MemoryFootprint } from '../../web/app/memory_meter';
import type { CoreModule } from '../../web/core/wasm_module';
import type { CoreWorkerPool } from '../../web/core/worker_pool';

const MIB = 2 ** 20;
const footprint = (page: number, workers: number[], js: number | null): MemoryFootprint => ({
  pageWasmBytes: page * MIB,
  workerWasmBytes: workers.map((w) => w * MIB),
  jsHeapBytes: js === null ? null : js * MIB,
  totalBytes: (page + workers.reduce((a, b) => a + b, 0) + (js ?? 0)) * MIB,
});

describe('MemoryMeter', () => {
  it('keeps the sample with the largest total since start(), not the largest of each part', () => {
    const samples = [footprint(10, [5], 100), footprint(400, [5, 5], 20), footprint(300, [5], 150), footprint(50, [], 10)];
    let i = 0;
    const meter = new MemoryMeter(() => samples[Math.min(i++, samples.length - 1)]);
    meter.start(); // sample 0
    meter.sample(); // 1: total 430
    meter.sample(); // 2: total 455, the peak
    expect(meter.stop()).toEqual(samples[2]); // samples 3
    expect(meter.peak!.totalBytes).toBe(455 * MIB);
    // A new action forgets the old peak.
    meter.start();
    expect(meter.stop()).toEqual(samples[3]);
  });

  it('current() does not count towards the peak', () => {
    let value = footprint(1, [], 1);
    const meter = new MemoryMeter(() => value);
    meter.start();
    meter.stop();
    value = footprint(999, [], 1);
    expect(meter.current()).toEqual(value);
    expect(meter.peak!.totalBytes).toBe(2 * MIB);
  });

  it('sums the page heap, the live workers and the JS heap', () => {
    const core = { HEAPU8: new Uint8Array(3 * MIB) } as unknown as CoreModule;
    const pool = { workerHeapBytes: () => [2 * MIB, 5 * MIB] } as unknown as CoreWorkerPool;
    const f = measureFootprint(core, pool);
    expect(f.pageWasmBytes).toBe(3 * MIB);
    expect(f.workerWasmBytes).toEqual([2 * MIB, 5 * MIB]);
    expect(f.totalBytes).toBe(10 * MIB + (f.jsHeapBytes ?? 0));
  });

  it('names every part in the status text, and says when the JS heap is not measured', () => {
    expect(describeFootprint(footprint(441, [180, 124], 160))).toBe('peak memory 905 MiB (page wasm 441 MiB, worker wasm 180 + 124 MiB, page JS 160 MiB)');
    expect(describeFootprint(footprint(441, [], null))).toBe('peak memory 441 MiB (page wasm 441 MiB, page JS heap not measured by this browser)');
    const coarse = { ...footprint(441, [], 160), jsHeapCoarse: true };
    expect(describeFootprint(coarse)).toBe('peak memory 601 MiB (page wasm 441 MiB, page JS 160 MiB (coarse: the page is not cross-origin isolated))');
  });
});
