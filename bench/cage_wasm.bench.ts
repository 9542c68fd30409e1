// Automatic cage generation in WebAssembly under Node: seconds per step (median of 3 runs)
// for every fixture mesh (or every mesh of ../shared/data/meshes with --shared), and for
// bunny.obj Loop-subdivided once (~151k vertices), the >= 100k-vertex case whose target is
// <= 1 s; at s_F = 0.5 or at each of the --faces counts. Also rates each cage (closed,
// manifold, outward, inside, intersections, meanDistance, hausdorff, volumeRatio), and the
// reference cages beside the meshes (<mesh>_cage<N>.obj by nested cages, <mesh>_lazycage<N>.obj)
// the same way. Prints one JSON object, and with --faces a Markdown table on stderr;
// `cpuSeconds` (process CPU time) is the figure to trust on a busy machine, `seconds` are
// the core's steady-clock steps.
//
//   bash wasm/build.sh && npx tsx bench/cage_wasm.bench.ts [--runs 3] [--sparseness 0.5] [--faces 300,500,1000] [--shared 1] [--only bunny,spot] [--generator N] [--baseline DIR]
//   --faces N[,M...]  target face count mode instead of s_F, one result per count
//   --only A[,B...]   only the meshes whose names contain one of these
//   --generator N     this cage generator version instead of the default
//   --baseline DIR    a directory with another build's cagedeform_core.mjs and .wasm (e.g. main's
//                     web/core/generated copied away): its runs alternate with this build's on
//                     the same settings (a paired comparison on a busy machine); each result adds
//                     baselineCpuSeconds, speedup (baseline / this, CPU medians) and sameCage
//                     (the two cages equal bit for bit); without --generator each build runs
//                     its own default generator
import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { evaluateCage, generateCage, type CageSettings } from '../web/core/cage';
import { loadCoreModule, type CoreModule } from '../web/core/wasm_module';
import { readMeshFile as readObj } from '../tests/support/read_mesh';
import { median } from './support/median';

const args = new Map<string, string>();
for (let i = 2; i < process.argv.length; i += 2) args.set(process.argv[i].replace(/^--/, ''), process.argv[i + 1]);
const runs = Number(args.get('runs') ?? 3);
const sparseness = Number(args.get('sparseness') ?? 0.5);
const faceCounts = (args.get('faces') ?? '').split(',').map(Number).filter((f) => f > 0);
const generator = args.has('generator') ? Number(args.get('generator')) : undefined;
const settings: CageSettings[] = (faceCounts.length
  ? faceCounts.map((value) => ({ kind: 'faces' as const, value }))
  : [{ kind: 'sparseness' as const, value: sparseness }]
).map((s) => (generator === undefined ? s : { ...s, generator }));
const fixtures = fileURLToPath(new URL('../tests/fixtures/', import.meta.url));
const sharedMeshes = fileURLToPath(new URL('../../shared/data/meshes/', import.meta.url));
const meshDir = args.get('shared') && existsSync(sharedMeshes) ? sharedMeshes : fixtures;
const cageDir = meshDir === fixtures ? fixtures : fileURLToPath(new URL('../../shared/data/cages/', import.meta.url));
const only = (args.get('only') ?? '').split(',').filter((s) => s !== '');
const baselineDir = args.get('baseline');

interface Mesh {
  positions: Float64Array;
  triangles: Int32Array;
}


/** One step of Loop subdivision (boundary edges and their vertices: midpoints / kept). */
function loopSubdivide(mesh: Mesh): Mesh {
  const P = mesh.positions, T = mesh.triangles;
  const nv = P.length / 3, nt = T.length / 3;
  const edgeId = new Map<number, number>();
  const edgeEnds: number[] = [], edgeOpposite: number[][] = [];
  const key = (a: number, b: number) => Math.min(a, b) * nv + Math.max(a, b);
  for (let t = 0; t < nt; ++t)
    for (let k = 0; k < 3; ++k) {
      const a = T[3 * t + k], b = T[3 * t + ((k + 1) % 3)], c = T[3 * t + ((k + 2) % 3)];
      let e = edgeId.get(key(a, b));
      if (e === undefined) {
        e = edgeEnds.length / 2;
        edgeId.set(key(a, b), e);
        edgeEnds.push(a, b);
        edgeOpposite.push([]);
      }
      edgeOpposite[e].push(c);
    }
  const ne = edgeEnds.length / 2;
  const out = new Float64Array(3 * (nv + ne));
  const neighbours: number[][] = Array.from({ length: nv }, () => []);
  const boundary = new Uint8Array(nv);
  for (let e = 0; e < ne; ++e) {
    const a = edgeEnds[2 * e], b = edgeEnds[2 * e + 1];
    neighbours[a].push(b);
    neighbours[b].push(a);
    const opp = edgeOpposite[e];
    for (let x = 0; x < 3; ++x) {
      out[3 * (nv + e) + x] =
        opp.length === 2 ? 0.375 * (P[3 * a + x] + P[3 * b + x]) + 0.125 * (P[3 * opp[0] + x] + P[3 * opp[1] + x]) : 0.5 * (P[3 * a + x] + P[3 * b + x]);
    }
    if (opp.length !== 2) boundary[a] = boundary[b] = 1;
  }
  for (let v = 0; v < nv; ++v) {
    const n = neighbours[v].length;
    const beta = boundary[v] || n === 0 ? 0 : n === 3 ? 3 / 16 : 3 / (8 * n);
    for (let x = 0; x < 3; ++x) {
      let sum = 0;
      for (const w of neighbours[v]) sum += P[3 * w + x];
      out[3 * v + x] = (1 - n * beta) * P[3 * v + x] + beta * sum;
    }
  }
  const tris = new Int32Array(12 * nt);
  for (let t = 0; t < nt; ++t) {
    const [a, b, c] = [T[3 * t], T[3 * t + 1], T[3 * t + 2]];
    const ab = nv + edgeId.get(key(a, b))!, bc = nv + edgeId.get(key(b, c))!, ca = nv + edgeId.get(key(c, a))!;
    tris.set([a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca], 12 * t);
  }
  return { positions: out, triangles: tris };
}


const core = await loadCoreModule({ wasmBinary: readFileSync(new URL('../web/core/generated/cagedeform_core.wasm', import.meta.url)) });
// The baseline build's own glue: another build's minified import names need not match ours.
const baseline = baselineDir
  ? ((await (await import(pathToFileURL(resolve(baselineDir, 'cagedeform_core.mjs')).href)).default({
      wasmBinary: readFileSync(resolve(baselineDir, 'cagedeform_core.wasm')),
    })) as CoreModule)
  : undefined;
const sameCage = (a: { positions: Float64Array; triangles: Int32Array }, b: { positions: Float64Array; triangles: Int32Array }) =>
  a.positions.length === b.positions.length && a.triangles.length === b.triangles.length &&
  a.positions.every((x, i) => Object.is(x, b.positions[i])) && a.triangles.every((x, i) => x === b.triangles[i]);
const cases: { name: string; mesh: Mesh }[] = readdirSync(meshDir)
  // Cages among the fixtures: the reference cages and the generator fixtures (spot_faces300_generator1_…).
  .filter((f) => f.endsWith('.obj') && !f.includes('cage') && !f.includes('generator'))
  .filter((f) => only.length === 0 || only.some((o) => f.includes(o)))
  .sort()
  .map((f) => ({ name: f.replace(/\.obj$/, ''), mesh: readObj(meshDir + f) }));
if (only.length === 0 || only.some((o) => 'bunny-loop1'.includes(o)))
  cases.push({ name: 'bunny-loop1', mesh: loopSubdivide(readObj(fixtures + 'bunny.obj')) });

type Quality = ReturnType<typeof evaluateCage>;
const valid = (q: Quality) => q.closed && q.manifold && q.outward && q.insideFraction === 1 && q.intersections === 0 && q.selfIntersections === 0;
/** One table cell: mean distance / Hausdorff / volume ratio (faces[, CPU seconds]), "!" for a broken promise. */
const cell = (q: Quality, faces: number, cpuSeconds?: number) =>
  `${q.meanDistance.toFixed(4)} / ${q.hausdorff.toFixed(3)} / ${q.volumeRatio.toFixed(2)} (${faces}${cpuSeconds === undefined ? '' : `, ${cpuSeconds.toFixed(2)} s`})${valid(q) ? '' : ' !'}`;
const rows: string[] = [];

const results = [];
const references = [];
for (const { name, mesh } of cases) {
  const cells: string[] = [];
  for (const params of settings) {
    const steps: Record<string, number[]> = {};
    const wall: number[] = [], cpu: number[] = [], baselineCpu: number[] = [];
    let cage = generateCage(core, mesh.positions, mesh.triangles, params);  // warm-up, also the checked cage
    // Settings without a version mean each build's own default.
    const baselineParams: CageSettings = { ...params, generator: params.generator ?? baseline?._cd_cage_generator_version() };
    const baselineCage = baseline && generateCage(baseline, mesh.positions, mesh.triangles, baselineParams);
    for (let r = 0; r < runs; ++r) {
      if (baseline) {
        const cpuStart = process.cpuUsage();
        generateCage(baseline, mesh.positions, mesh.triangles, baselineParams);
        const used = process.cpuUsage(cpuStart);
        baselineCpu.push((used.user + used.system) / 1e6);
      }
      const start = performance.now(), cpuStart = process.cpuUsage();
      cage = generateCage(core, mesh.positions, mesh.triangles, params);
      wall.push((performance.now() - start) / 1000);
      const used = process.cpuUsage(cpuStart);
      cpu.push((used.user + used.system) / 1e6);
      for (const [k, v] of Object.entries(cage.timings)) (steps[k] ??= []).push(v);
    }
    const q = evaluateCage(core, mesh.positions, mesh.triangles, cage.positions, cage.triangles);
    const seconds: Record<string, number> = {};
    for (const [k, v] of Object.entries(steps)) seconds[k] = Number(median(v).toFixed(5));
    results.push({
      mesh: name,
      settings: params,
      vertices: mesh.positions.length / 3,
      cageVertices: cage.positions.length / 3,
      cageFaces: cage.triangles.length / 3,
      wallSeconds: Number(median(wall).toFixed(4)),
      cpuSeconds: Number(median(cpu).toFixed(4)),
      seconds,
      closed: q.closed,
      manifold: q.manifold,
      outward: q.outward,
      inside: q.insideFraction,
      intersections: q.intersections,
      selfIntersections: q.selfIntersections,
      meanDistance: Number(q.meanDistance.toFixed(5)),
      hausdorff: Number(q.hausdorff.toFixed(5)),
      volumeRatio: Number(q.volumeRatio.toFixed(4)),
      ...(baselineCage && {
        baselineCpuSeconds: Number(median(baselineCpu).toFixed(4)),
        speedup: Number((median(baselineCpu) / median(cpu)).toFixed(3)),
        sameCage: sameCage(cage, baselineCage),
      }),
    });
    cells.push(cell(q, cage.triangles.length / 3, median(cpu)));
    const compared = baselineCage ? `; baseline ${median(baselineCpu).toFixed(3)} s cpu, ${sameCage(cage, baselineCage) ? 'same cage' : 'another cage'}` : '';
    console.error(`${name} ${JSON.stringify(params)}: ${median(wall).toFixed(3)} s wall, ${median(cpu).toFixed(3)} s cpu${compared}`);
  }
  const nested: string[] = [], lazy: string[] = [];
  const referenceFiles = existsSync(cageDir) ? readdirSync(cageDir).filter((f) => /^(.*)_(cage|lazycage)\d+\.obj$/.exec(f)?.[1] === name).sort() : [];
  for (const file of referenceFiles) {
    const ref = readObj(cageDir + file);
    const q = evaluateCage(core, mesh.positions, mesh.triangles, ref.positions, ref.triangles);
    const faces = ref.triangles.length / 3;
    references.push({ mesh: name, file, faces, meanDistance: Number(q.meanDistance.toFixed(5)), hausdorff: Number(q.hausdorff.toFixed(5)), volumeRatio: Number(q.volumeRatio.toFixed(4)), valid: valid(q) });
    (file.includes('_lazycage') ? lazy : nested).push(cell(q, faces));
  }
  rows.push(`| ${name} | ${cells.join(' | ')} | ${nested.join('<br>') || '–'} | ${lazy.join('<br>') || '–'} |`);
}
if (faceCounts.length) {
  console.error('\nmean distance / Hausdorff (over the bbox diagonal) / volume ratio (faces, CPU seconds); ! = broken promise');
  console.error(`| mesh | ${faceCounts.map((f) => `${f} faces`).join(' | ')} | nested cages | lazy cage |`);
  console.error(`|---|${faceCounts.map(() => '---|').join('')}---|---|`);
  for (const row of rows) console.error(row);
}
// One line: scripts/bench.sh keeps the last line of each benchmark.
console.log(JSON.stringify({ bench: 'cage_wasm', settings, runs, meshes: meshDir === fixtures ? 'tests/fixtures' : '../shared/data/meshes', node: process.version, ...(baselineDir && { baseline: baselineDir }), results, references }));
