// Animation costs in WebAssembly under Node. Prints one JSON object on its last line:
//   - playback frame, 100k points × 300 cage vertices, 5 keys: the curve evaluated into the
//     preallocated cage buffer (CurveEvaluator) plus the full W·cage update (Interpolator.full),
//     median ms, beside the full update alone (what a frame costs without animation);
//   - GLB export of the man sample (17,495 vertices, 162-vertex cage, real MVC weights) with 5
//     keys: median ms of writeAnimationGlb (key meshes already computed, as the page has them)
//     and of the key meshes, the file size, and the share link length for the same 5 keys.
//
//   bash wasm/build.sh && npx tsx bench/animation.bench.ts [--reps 15]
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { Interpolator } from '../web/core/interpolator';
import { loadCoreModule } from '../web/core/wasm_module';
import { computeWeights } from '../web/core/mvc';
import { CurveEvaluator } from '../web/core/animation/cage_curve';
import { KeyTrack, DEFAULT_ANIMATION_SETTINGS } from '../web/core/animation/key_track';
import { writeAnimationGlb } from '../web/core/gltf/glb_writer';
import { encodeShareLink } from '../web/core/share_link';
import { parseObj } from '../web/core/obj_parser';
import { rotateBeyond } from '../tests/unit/support/animation_fixture';
import { median } from './support/median';

const args = new Map<string, string>();
for (let i = 2; i < process.argv.length; i += 2) args.set(process.argv[i].replace(/^--/, ''), process.argv[i + 1]);
const reps = Number(args.get('reps') ?? 15);
const round = (x: number, d = 3) => Math.round(x * 10 ** d) / 10 ** d;

const core = await loadCoreModule({ wasmBinary: readFileSync(fileURLToPath(new URL('../web/core/generated/cagedeform_core.wasm', import.meta.url))) });

let playback: object, glb: object;

// ---- playback frame, 100k × 300 ----------------------------------------------------------------
{
  const N = 100_000, C = 300, K = 5;
  // Random normalized weights, deterministic (the kernel's cost does not depend on the values).
  let seed = 12345;
  const random = () => ((seed = (Math.imul(seed, 1664525) + 1013904223) >>> 0) / 2 ** 32);
  // Rest positions and a rest cage the keys all differ from, so every frame reads every weight.
  const interpolator = new Interpolator(core, Float64Array.from({ length: 3 * N }, () => random()), new Float64Array(3 * C).fill(-1));
  const block = new Float32Array(N * C);
  for (let p = 0; p < N; p++) {
    let sum = 0;
    for (let c = 0; c < C; c++) sum += block[c * N + p] = random();
    for (let c = 0; c < C; c++) block[c * N + p] /= sum;
  }
  interpolator.setCoordinateColumns(0, block, N);
  const times = Float64Array.from({ length: K }, (_, k) => k * 0.8);
  const keys = Array.from({ length: K }, () => Float64Array.from({ length: 3 * C }, () => random()));
  const cage = new Float64Array(3 * C);
  const curve = new CurveEvaluator();
  const frame: number[] = [], curveOnly: number[] = [], fullOnly: number[] = [];
  for (let r = 0; r < reps; r++) {
    const t = ((r * 0.37) % 1) * 3.2;
    let start = performance.now();
    curve.evaluate(times, keys, 'spline', t, cage);
    const afterCurve = performance.now();
    interpolator.full(cage);
    frame.push(performance.now() - start);
    curveOnly.push(afterCurve - start);
    start = performance.now();
    interpolator.full(keys[r % K]);
    fullOnly.push(performance.now() - start);
  }
  interpolator.dispose();
  playback = { points: N, cageVertices: C, keys: K, frameMs: round(median(frame)), curveMs: round(median(curveOnly), 4), fullOnlyMs: round(median(fullOnly)) };
  console.error('playback', JSON.stringify(playback));
}

// ---- GLB export, man with 5 keys ---------------------------------------------------------------
{
  const samples = (f: string) => fileURLToPath(new URL('../public/samples/' + f, import.meta.url));
  const mesh = parseObj('man.obj', readFileSync(samples('man.obj')));
  const cage = parseObj('man_cage320.obj', readFileSync(samples('man_cage320.obj')));
  const rest = cage.positions;
  const settings = { ...DEFAULT_ANIMATION_SETTINGS };
  const track = new KeyTrack(rest);
  const poses = [rest, rotateBeyond(rest, 0.8, 30), rotateBeyond(rotateBeyond(rest, 0.8, -20), 0.2, 25), rotateBeyond(rest, 0.2, -30), rest];
  poses.forEach((pose, k) => track.add(k * 0.9, pose, [1, 1, 1], settings.duration));
  const n = mesh.positions.length / 3, c = rest.length / 3;
  const interpolator = new Interpolator(core, mesh.positions, rest);
  interpolator.setCoordinateColumns(0, computeWeights(core, mesh.positions, rest, cage.triangles), n);
  const meshTimes: number[] = [], writeTimes: number[] = [];
  let bytes = 0;
  for (let r = 0; r < Math.max(3, Math.floor(reps / 3)); r++) {
    let start = performance.now();
    const keyMeshes = track.displayed.map((d) => interpolator.full(d).slice());
    meshTimes.push(performance.now() - start);
    start = performance.now();
    const result = await writeAnimationGlb({ mesh, keyMeshes, project: { coordinates: 'mvc', cage: { positions: rest, triangles: cage.triangles }, settings, keys: track.snapshot() } });
    writeTimes.push(performance.now() - start);
    bytes = result.bytes.length;
  }
  interpolator.dispose();
  const link = await encodeShareLink({
    version: 2, mesh: { kind: 'sample', id: 'man' }, cage: { kind: 'sample', id: 'man' }, restCage: rest, cagePositions: poses[2],
    camera: { position: [0, 1, 3], target: [0, 0.5, 0] }, animation: { settings, playhead: 1.8, keys: track.snapshot() },
  });
  glb = { mesh: 'man.obj', vertices: n, cageVertices: c, keys: 5, exportMs: round(median(writeTimes), 1), keyMeshesMs: round(median(meshTimes), 1), bytes, linkCharacters: link.length };
  console.error('glb', JSON.stringify(glb));
}

console.log(JSON.stringify({ playback, glb }));
