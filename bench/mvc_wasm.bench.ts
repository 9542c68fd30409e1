// Mean value coordinates and per-frame interpolation in WebAssembly under Node (one module
// instance per thread). Prints one JSON object on one line (progress on stderr):
//   - per mesh/cage pair (tests/fixtures, plus ../shared/data pairs when present): median ns
//     per point–triangle pair of the optimized kernel on 1 thread and of the reference loop
//     (both wasm; compare with bench_mvc for the native reference), and the throughput of 2
//     worker_threads (points split in halves) relative to 1 worker;
//   - the Green coordinates kernel on the same points in the same run: ns per pair and its
//     ratio to MVC (green_over_mvc), interleaved, in CPU time;
//   - interpolation (displacement form) of 100k points × 300 cage vertices and 1M × 200, in
//     the float32, float16 and fixed16 weight stores (random normalized weights): full frame and
//     a 10%-moved frame (every 7th vertex: scattered), median ms; for 1M × 200 also a drag of an
//     edge-connected 10% of a 200-vertex sphere cage's vertices (a polar cap, as an S-group
//     moves), and for fixed16 with the rows paired as the page pairs them (row_pairing.ts).
//     And the Green full frame (φ pass, per-face s n' − n from the cage, ψ pass over 596
//     faces) against the MVC full frame for 100k × 300, same run, in CPU time.
//
//   bash wasm/build.sh && npx tsx bench/mvc_wasm.bench.ts [--seconds 0.25] [--reps 5] [--part mvc|interpolation|green-frame]
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { Worker, isMainThread, parentPort, workerData } from 'node:worker_threads';
import { paddedRowStride } from '../web/core/cage_kernel';
import { Interpolator } from '../web/core/interpolator';
import { pairedRowOrder } from '../web/core/row_pairing';
import { ALL_WEIGHT_STORES, WEIGHT_STORES, fixed16Bytes, weightBytes, type WeightStore } from '../web/core/weight_store';
import { loadCoreModule, type CoreModule } from '../web/core/wasm_module';
import { readMeshFile as readObj } from '../tests/support/read_mesh';
import { median } from './support/median';

/** The cage size of the connected-drag figures (sphereCage). */
const SPHERE_VERTICES = 200;
const wasmPath = fileURLToPath(new URL('../web/core/generated/cagedeform_core.wasm', import.meta.url));

interface Problem {
  points: Float64Array;
  cage: Float64Array;
  triangles: Int32Array;
}

/** Heap copies of one problem, and a call of the kernel on them. */
function prepare(core: CoreModule, problem: Problem, reference = false, green = false): { run(): void; free(): void } {
  const n = problem.points.length / 3;
  const c = problem.cage.length / 3;
  const t = problem.triangles.length / 3;
  const copy = (a: Float64Array | Int32Array) => {
    const p = core._malloc(a.byteLength) >>> 0;
    core.HEAPU8.set(new Uint8Array(a.buffer, a.byteOffset, a.byteLength), p);
    return p;
  };
  const points = copy(problem.points);
  const cage = copy(problem.cage);
  const triangles = copy(problem.triangles);
  // The fast kernels write rows as the page's workers do (padded, cage_kernel.ts); the reference packed.
  const stride = reference ? n : paddedRowStride(n);
  const out = core._malloc(stride * (green ? c + t : c) * (reference ? 8 : 4)) >>> 0;
  const kernel = green ? core._cd_green_coordinates : reference ? core._cd_mvc_weights_reference : core._cd_mvc_weights;
  return {
    run() {
      const status = kernel(points, n, cage, c, triangles, t, out, stride);
      if (status !== 0) throw new Error('mvc status ' + status);
    },
    free() {
      for (const p of [points, cage, triangles, out]) core._free(p);
    },
  };
}

if (!isMainThread) {
  // Worker: own module instance; runs its share `calls` times when told to, reports seconds.
  const { problem, calls } = workerData as { problem: Problem; calls: number };
  const core = await loadCoreModule({ wasmBinary: readFileSync(wasmPath) });
  const job = prepare(core, problem);
  job.run(); // warm up
  parentPort!.postMessage('ready');
  parentPort!.on('message', () => {
    const start = performance.now();
    for (let i = 0; i < calls; i++) job.run();
    parentPort!.postMessage((performance.now() - start) / 1000);
  });
} else {
  await main();
}


/** `count` mesh vertices, evenly spread over the mesh (cycling when it is smaller). */
function subsample(positions: Float64Array, count: number): Float64Array {
  const n = positions.length / 3;
  const step = Math.max(1, Math.floor(n / count));
  const out = new Float64Array(3 * count);
  for (let i = 0; i < count; i++) {
    const v = (i * step + Math.floor(i / n)) % n;
    out.set(positions.subarray(3 * v, 3 * v + 3), 3 * i);
  }
  return out;
}


/** Milliseconds of CPU time this process has used (all threads; the kernels run on this one). */
function cpuMs(): number {
  const { user, system } = process.cpuUsage();
  return (user + system) / 1000;
}

/**
 * Median over `reps` of seconds per call, each measurement repeating for >= `budget` s of
 * wall time — or, with `clock` = cpuMs, of this process's CPU time, which time slices lost to
 * other processes do not inflate (the same-run Green/MVC ratios use it).
 */
function timePerCall(run: () => void, budget: number, reps: number, clock: () => number = () => performance.now()): number {
  const samples: number[] = [];
  for (let r = 0; r < reps; r++) {
    let calls = 0;
    const start = clock();
    let now = start;
    do {
      run();
      calls++;
      now = clock();
    } while (now - start < budget * 1000);
    samples.push((now - start) / 1000 / calls);
  }
  return median(samples);
}

function startWorker(problem: Problem, calls: number): Promise<{ worker: Worker; go(): Promise<number> }> {
  return new Promise((resolve, reject) => {
    // The worker runs this same file; it registers tsx's loader first (workers do not inherit it).
    const bootstrap = `import('tsx/esm/api').then((tsx) => { tsx.register(); return import(${JSON.stringify(import.meta.url)}); })`;
    const worker = new Worker(bootstrap, { eval: true, workerData: { problem, calls } });
    worker.once('error', reject);
    worker.once('message', () =>
      resolve({
        worker,
        go: () => new Promise<number>((done) => {
          worker.once('message', (seconds: number) => done(seconds));
          worker.postMessage('go');
        }),
      }),
    );
  });
}

/** Wall seconds for the given workers to each run their share, started together. */
async function parallelSeconds(workers: { go(): Promise<number> }[]): Promise<number> {
  const start = performance.now();
  await Promise.all(workers.map((w) => w.go()));
  return (performance.now() - start) / 1000;
}

async function main(): Promise<void> {
  const args = new Map<string, string>();
  for (let i = 2; i < process.argv.length; i += 2) args.set(process.argv[i].replace(/^--/, ''), process.argv[i + 1]);
  const budget = Number(args.get('seconds') ?? 0.25);
  const reps = Number(args.get('reps') ?? 5);
  const core = await loadCoreModule({ wasmBinary: readFileSync(wasmPath) });

  const fixtures = fileURLToPath(new URL('../tests/fixtures/', import.meta.url));
  const shared = fileURLToPath(new URL('../../shared/data/', import.meta.url));
  const pairs: { label: string; mesh: string; cage: string }[] = [
    ['spot', 'spot_cage200'], ['cow', 'cow_lazycage200'], ['camel', 'camel_lazycage500'],
    ['man', 'man_cage320'], ['diplodocus', 'diplodocus_cage200'], ['bunny', 'bunny_cage200'],
  ].map(([m, c]) => ({ label: `${m}+${c}`, mesh: fixtures + m + '.obj', cage: fixtures + c + '.obj' }));
  for (const [label, m, c] of [
    ['seed Horse_2+Horse_2_Cage', 'seed/Horse_2.obj', 'seed/Horse_2_Cage.obj'],
    ['armadillo+armadillo_cage500', 'meshes/armadillo.obj', 'cages/armadillo_cage500.obj'],
  ]) {
    if (existsSync(shared + m) && existsSync(shared + c)) pairs.push({ label, mesh: shared + m, cage: shared + c });
  }

  // --part interpolation (or mvc) runs one half only; green-frame the Green frame alone.
  const part = args.get('part') ?? 'all';
  const results: Record<string, unknown>[] = [];
  if (part !== 'interpolation' && part !== 'green-frame') {
    // Both kernels run for a while on the first pair before anything is timed: V8 runs wasm in
    // its baseline compiler until a function has been hot for a while, and the first pair's MVC
    // figure otherwise read 13.1 ns per pair against 7.9 measured warm (Green/MVC 0.72).
    const first = pairs[0];
    const problem: Problem = { points: readObj(first.mesh).positions, cage: readObj(first.cage).positions, triangles: readObj(first.cage).triangles };
    for (const green of [false, true, false, true]) {
      const job = prepare(core, problem, false, green);
      timePerCall(() => job.run(), 0.25, 1);
      job.free();
    }
  }
  for (const pair of part === 'interpolation' || part === 'green-frame' ? [] : pairs) {
    const mesh = readObj(pair.mesh);
    const cage = readObj(pair.cage);
    const t = cage.triangles.length / 3;
    const meshVertices = mesh.positions.length / 3;
    // Probe the speed, then size the point sets so one call takes ~1/10 of the budget.
    const probe = (count: number, reference: boolean) => {
      const job = prepare(core, { points: subsample(mesh.positions, count), cage: cage.positions, triangles: cage.triangles }, reference);
      const start = performance.now();
      job.run();
      const seconds = (performance.now() - start) / 1000;
      job.free();
      return seconds / (count * t);
    };
    probe(256, false); // compile/warm up
    const fastCount = Math.max(64, Math.min(meshVertices, Math.round((0.1 * budget) / (probe(1024, false) * t))));
    const referenceCount = Math.max(16, Math.round((0.1 * budget) / (probe(32, true) * t)));
    const problem: Problem = { points: subsample(mesh.positions, fastCount), cage: cage.positions, triangles: cage.triangles };

    const fast = prepare(core, problem);
    const fastNs = (timePerCall(() => fast.run(), budget, reps) * 1e9) / (fastCount * t);
    fast.free();
    // Green against MVC on the same points, interleaved so that load from other processes hits
    // both alike, in CPU time: the ratio is the median over adjacent (MVC, Green) measurements.
    const green = prepare(core, problem, false, true);
    const mvcAgain = prepare(core, problem);
    const pairRatios: number[] = [], greenSamples: number[] = [];
    for (let r = 0; r < 3 * reps; r++) {
      const mvcSample = timePerCall(() => mvcAgain.run(), budget / 3, 1, cpuMs);
      const greenSample = timePerCall(() => green.run(), budget / 3, 1, cpuMs);
      pairRatios.push(greenSample / mvcSample);
      greenSamples.push((greenSample * 1e9) / (fastCount * t));
    }
    const greenNs = median(greenSamples);
    const greenOverMvc = median(pairRatios);
    green.free();
    mvcAgain.free();
    const reference = prepare(core, { ...problem, points: subsample(mesh.positions, referenceCount) }, true);
    const referenceNs = (timePerCall(() => reference.run(), budget, reps) * 1e9) / (referenceCount * t);
    reference.free();

    // 1 worker with all the points vs 2 workers with half each, same number of calls.
    const calls = Math.max(1, Math.round(budget / ((fastNs * 1e-9 * fastCount * t))));
    const half = Math.floor(fastCount / 2) * 3;
    const one = [await startWorker(problem, calls)];
    const two = [
      await startWorker({ ...problem, points: problem.points.slice(0, half) }, calls),
      await startWorker({ ...problem, points: problem.points.slice(half) }, calls),
    ];
    const oneSeconds: number[] = [];
    const twoSeconds: number[] = [];
    for (let r = 0; r < reps; r++) {
      oneSeconds.push(await parallelSeconds(one));
      twoSeconds.push(await parallelSeconds(two));
    }
    for (const w of [...one, ...two]) await w.worker.terminate();
    const pairsPerRun = calls * fastCount * t;
    const oneWorkerNs = (median(oneSeconds) * 1e9) / pairsPerRun;
    const twoWorkersNs = (median(twoSeconds) * 1e9) / pairsPerRun;
    const row = {
      pair: pair.label,
      cage_vertices: cage.positions.length / 3,
      cage_triangles: t,
      points: fastCount,
      optimized_ns_per_pair: round(fastNs),
      reference_wasm_ns_per_pair: round(referenceNs),
      optimized_over_reference_wasm: round(fastNs / referenceNs, 3),
      green_ns_per_pair: round(greenNs),
      green_over_mvc: round(greenOverMvc, 3),
      one_worker_ns_per_pair: round(oneWorkerNs),
      two_workers_ns_per_pair: round(twoWorkersNs),
      two_worker_speedup: round(oneWorkerNs / twoWorkersNs, 3),
    };
    console.error(JSON.stringify(row));
    results.push(row);
  }

  const interpolation: Record<string, number | string>[] = [];
  for (const [points, cageVertices] of part === 'mvc' || part === 'green-frame' ? [] : [[100_000, 300], [1_000_000, 200]]) {
    for (const store of ALL_WEIGHT_STORES) {
      const row = benchInterpolation(core, points, cageVertices, store, reps);
      console.error(JSON.stringify(row));
      interpolation.push(row);
    }
    if (cageVertices === SPHERE_VERTICES) {
      const sphere = sphereCage();
      const cap = connectedGroup(sphere, sphere[0], Math.round(0.1 * cageVertices)); // around the north pole
      for (const [store, rowOrder] of [['float16', undefined], ['fixed16', undefined], ['fixed16', pairedRowOrder(cageVertices, sphere, false)]] as const) {
        const row = benchInterpolation(core, points, cageVertices, store, reps, { moved: cap, rowOrder });
        const connected = { points, cage_vertices: cageVertices, store, rows: rowOrder ? 'paired by adjacency' : 'in vertex order', moved_vertices: cap.length, moved_10pct_connected_ms: row.moved_10pct_ms };
        console.error(JSON.stringify(connected));
        interpolation.push(connected);
      }
    }
  }
  const green = part === 'mvc' ? null : benchGreenFrame(core, 100_000, 300, Math.max(15, 3 * reps));
  if (green) console.error(JSON.stringify(green));
  const byOptimized = results.map((r) => r.optimized_ns_per_pair as number);
  console.log(JSON.stringify({
    benchmark: 'mvc_wasm',
    unit: `ns per point-triangle pair (median of ${reps}); interpolation in ms`,
    node: process.version,
    pairs: results,
    median_optimized_ns_per_pair: median(byOptimized),
    median_green_over_mvc: results.length ? median(results.map((r) => r.green_over_mvc as number)) : null,
    interpolation,
    green_frame_100k_x_300: green,
  }));
}

/**
 * Median ms of full and 10%-moved frames for n points × c cage vertices in one weight store
 * (random normalized weights, written in blocks as workers would deliver them). Every cage
 * vertex is displaced from its rest position, so a full frame reads every weight.
 */
function benchInterpolation(
  core: CoreModule,
  n: number,
  c: number,
  store: WeightStore,
  reps: number,
  drag: { moved?: Int32Array; rowOrder?: Int32Array } = {},
): Record<string, number | string> {
  let seed = 12345;
  const next = () => ((seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0) / 4294967296);
  const rest = new Float64Array(3 * n).map(() => next() * 10);
  const restCage = new Float64Array(3 * c).map(() => next() * 10);
  const interpolator = new Interpolator(core, rest, restCage, { store, rowOrder: drag.rowOrder });
  const blockPoints = 65536; // a multiple of the fixed16 store's blocks
  const block = new Float32Array(blockPoints * c);
  const sums = new Float64Array(blockPoints);
  for (let first = 0; first < n; first += blockPoints) {
    const count = Math.min(blockPoints, n - first);
    const w = block.subarray(0, count * c);
    sums.fill(0);
    for (let v = 0; v < c; v++) for (let p = 0; p < count; p++) sums[p] += w[v * count + p] = next();
    for (let v = 0; v < c; v++) for (let p = 0; p < count; p++) w[v * count + p] /= sums[p];
    interpolator.setCoordinateColumns(first, w, count);
  }
  const cage = restCage.map((x) => x + next() - 0.5);
  const frames = Math.max(15, 3 * reps);
  const fullMs: number[] = [];
  interpolator.full(cage);
  for (let i = 0; i < frames; i++) {
    cage[0] += 1e-3;
    const start = performance.now();
    interpolator.full(cage);
    fullMs.push(performance.now() - start);
  }
  const moved = drag.moved ?? new Int32Array(Math.round(0.1 * c)).map((_, i) => (i * 7) % c);
  interpolator.beginMoved(cage);
  const movedMs: number[] = [];
  for (let i = 0; i < 3 * frames; i++) {
    for (const v of moved) cage[3 * v] += 1e-3;
    const start = performance.now();
    interpolator.moved(moved, cage);
    movedMs.push(performance.now() - start);
  }
  interpolator.dispose();
  return {
    points: n,
    cage_vertices: c,
    store,
    moved_vertices: moved.length,
    full_ms: round(median(fullMs), 3),
    moved_10pct_ms: round(median(movedMs), 3),
    weights_mb: round(weightBytes(n, c, store) / 1e6, 1),
  };
}

/**
 * Median ms of a Green full frame in each of its stores, against the MVC full frame (float32,
 * what 'auto' picks for MVC at this size) on the same φ values, alternating, same run, CPU
 * time: float32 and float16 (φ pass = the MVC kernel on the φ block, per-face s n' from the
 * cage, ψ pass), and fixed16 (φ and ψ rows in one pass of integer dot products,
 * wasm/src/mvc/fixed16_weights.h). The cage's 2c − 4 faces (a closed genus-0 cage's
 * count) are random triples: the cost does not depend on the topology.
 */
function benchGreenFrame(core: CoreModule, n: number, c: number, frames: number): Record<string, number> {
  let seed = 777;
  const next = () => ((seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0) / 4294967296);
  const f = 2 * c - 4;
  const rows = c + f, pairCount = Math.ceil(rows / 2);
  const triangles = new Int32Array(3 * f);
  for (let t = 0; t < f; t++) for (let k = 0; k < 3; k++) triangles[3 * t + k] = (t + k * 97) % c;
  const cage = new Float64Array(3 * c).map(() => next() * 10);
  const alloc = (bytes: number) => core._malloc(bytes) >>> 0;
  const phi = alloc(4 * n * c), psi = alloc(4 * n * f), phi16 = alloc(2 * n * c), psi16 = alloc(2 * n * f), base = alloc(12 * n), out = alloc(12 * n);
  const codes = alloc(2 * core._cd_fixed16_code_count(n, rows)), scales = alloc(4 * core._cd_fixed16_scale_count(n, rows));
  const rest = alloc(24 * c), posed = alloc(24 * c), displacement = alloc(24 * c), tris = alloc(12 * f), vectors = alloc(24 * f);
  const rowVectors = alloc(48 * pairCount); // fixed16: φ rows' displacements, then ψ rows' s n' − n (an odd count's padding 0)
  new Float32Array(core.HEAPU8.buffer, phi, n * c).forEach((_, i, a) => (a[i] = next() / c));
  new Float32Array(core.HEAPU8.buffer, psi, n * f).forEach((_, i, a) => (a[i] = 0.01 * (next() - 0.5)));
  new Float32Array(core.HEAPU8.buffer, base, 3 * n).forEach((_, i, a) => (a[i] = next() * 10));
  core._cd_floats_to_weights16(phi, n * c, phi16);
  core._cd_floats_to_weights16(psi, n * f, psi16); // the float16 ψ store (scale 1: |ψ| < 0.01 here)
  core._cd_fixed16_quantize(phi, n, 0, c, rows, n, codes, 2 * n, scales, rows, 0); // φ rows 0..c − 1
  core._cd_fixed16_quantize(psi, n, c, f, rows, n, codes, 2 * n, scales, rows, 0); // ψ rows c..c + f − 1
  new Float64Array(core.HEAPU8.buffer, rowVectors, 6 * pairCount).fill(0);
  new Float64Array(core.HEAPU8.buffer, rest, 3 * c).set(cage);
  new Int32Array(core.HEAPU8.buffer, tris, 3 * f).set(triangles);
  const orientation = core._cd_green_orientation(rest, tris, f);
  const { float32, float16 } = WEIGHT_STORES;
  const mvcMs: number[] = [];
  const greenMs = Object.fromEntries(ALL_WEIGHT_STORES.map((s) => [s, [] as number[]])) as Record<WeightStore, number[]>;
  const ratios = Object.fromEntries(ALL_WEIGHT_STORES.map((s) => [s, [] as number[]])) as Record<WeightStore, number[]>;
  for (let i = 0; i < frames + 1; i++) {
    const view = new Float64Array(core.HEAPU8.buffer, posed, 3 * c);
    const d = new Float64Array(core.HEAPU8.buffer, displacement, 3 * c);
    for (let k = 0; k < 3 * c; k++) d[k] = (view[k] = cage[k] * (1 + 0.01 * (i + 1))) - cage[k];
    // CPU time per frame (see timePerCall): the ratios are what the goals are stated in.
    let start = cpuMs();
    core._cd_interpolate_full(phi, float32, n, c, displacement, base, out);
    const mvc = cpuMs() - start;
    const frame: Record<WeightStore, number> = { float32: 0, float16: 0, fixed16: 0 };
    start = cpuMs();
    core._cd_interpolate_full(phi, float32, n, c, displacement, base, out);
    core._cd_green_face_vectors(rest, posed, rest, tris, orientation, 0, f, vectors);
    core._cd_green_add_face_columns(psi, n, 0, f, vectors, out);
    frame.float32 = cpuMs() - start;
    start = cpuMs();
    core._cd_interpolate_full(phi16, float16, n, c, displacement, base, out);
    core._cd_green_face_vectors(rest, posed, rest, tris, orientation, 0, f, vectors);
    core._cd_green_add_face_columns16(psi16, 1, n, 0, f, vectors, out);
    frame.float16 = cpuMs() - start;
    start = cpuMs();
    core.HEAPU8.copyWithin(rowVectors, displacement, displacement + 24 * c);
    core._cd_green_face_vectors(rest, posed, rest, tris, orientation, 0, f, rowVectors + 24 * c);
    core._cd_fixed16_add_pairs(codes, scales, n, rows, 0, pairCount, rowVectors, base, out);
    frame.fixed16 = cpuMs() - start;
    if (i === 0) continue; // the first frame warms up
    mvcMs.push(mvc);
    for (const store of ALL_WEIGHT_STORES) greenMs[store].push(frame[store]), ratios[store].push(frame[store] / mvc);
  }
  for (const p of [phi, psi, phi16, psi16, codes, scales, base, out, rest, posed, displacement, tris, vectors, rowVectors]) core._free(p);
  const row: Record<string, number> = { cage_faces: f, mvc_full_same_run_ms: round(median(mvcMs), 3) };
  for (const store of ALL_WEIGHT_STORES) {
    row[`green_${store}_full_ms`] = round(median(greenMs[store]), 3);
    row[`green_${store}_full_over_mvc_full`] = round(median(ratios[store]), 3);
  }
  row.green_float32_mb = round((4 * n * rows) / 1e6, 1);
  row.green_float16_mb = round((2 * n * rows) / 1e6, 1);
  row.green_fixed16_mb = round(fixed16Bytes(n, rows) / 1e6, 1);
  return row;
}

/**
 * A closed UV sphere's triangles with SPHERE_VERTICES = 2 + 18 · 11 vertices (18 rings of 11 and
 * two poles), its vertices numbered in a seeded random order: a generated cage's numbering
 * follows its simplification, not its surface, and ring by ring would pair neighbours by itself.
 */
function sphereCage(): Int32Array {
  const rings = 18, segments = 11;
  const label = Int32Array.from({ length: SPHERE_VERTICES }, (_, i) => i);
  let seed = 4242;
  for (let i = label.length - 1; i > 0; i--) {
    seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0;
    const j = seed % (i + 1);
    [label[i], label[j]] = [label[j], label[i]];
  }
  const ring = (r: number, s: number) => label[2 + r * segments + (s % segments)];
  const north = label[0], south = label[1];
  const triangles: number[] = [];
  for (let s = 0; s < segments; s++) {
    triangles.push(north, ring(0, s), ring(0, s + 1), south, ring(rings - 1, s + 1), ring(rings - 1, s));
    for (let r = 0; r + 1 < rings; r++) triangles.push(ring(r, s), ring(r + 1, s), ring(r + 1, s + 1), ring(r, s), ring(r + 1, s + 1), ring(r, s + 1));
  }
  return Int32Array.from(triangles);
}

/** `count` vertices edge-connected to `start`, nearest first (breadth-first): what an S-group moves. */
function connectedGroup(triangles: Int32Array, start: number, count: number): Int32Array {
  const neighbours = new Map<number, Set<number>>();
  for (let i = 0; i < triangles.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      const a = triangles[i + k], b = triangles[i + ((k + 1) % 3)];
      if (!neighbours.has(a)) neighbours.set(a, new Set());
      if (!neighbours.has(b)) neighbours.set(b, new Set());
      neighbours.get(a)!.add(b), neighbours.get(b)!.add(a);
    }
  }
  const group = [start], seen = new Set(group);
  for (let i = 0; i < group.length && group.length < count; i++) {
    for (const u of neighbours.get(group[i]) ?? []) if (!seen.has(u) && group.length < count) seen.add(u), group.push(u);
  }
  return Int32Array.from(group);
}

function round(x: number, digits = 2): number {
  const f = 10 ** digits;
  return Math.round(x * f) / f;
}
