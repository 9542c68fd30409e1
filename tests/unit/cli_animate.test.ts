// `cagedeform animate` and `cagedeform sample`, run as a user runs them (node bin/cagedeform.mjs).
import { execFile } from 'node:child_process';
import { mkdtempSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import validator from 'gltf-validator';
import { parseObj } from '../../web/core/obj_parser';
import { writeCageObj } from '../../web/core/obj_writer';
import { computeWeights } from '../../web/core/mvc';
import { Interpolator } from '../../web/core/interpolator';
import { CurveEvaluator, type Interpolation } from '../../web/core/animation/cage_curve';
import { fixturePath, loadCoreForTests } from './support/load_core';
import { maxDifference, rotateBeyond } from './support/animation_fixture';
import { malformedGltfDir } from './support/malformed_gltf_corpus';

const BIN = fileURLToPath(new URL('../../bin/cagedeform.mjs', import.meta.url));
const work = mkdtempSync(join(tmpdir(), 'cagedeform-animate-'));

function run(...args: string[]): Promise<{ code: number; stdout: string; stderr: string }> {
  return new Promise((resolve) => {
    execFile(process.execPath, [BIN, ...args], { timeout: 120_000 }, (error, stdout, stderr) =>
      resolve({ code: error ? (typeof error.code === 'number' ? error.code : 1) : 0, stdout, stderr }),
    );
  });
}
const lastJson = (stdout: string) => JSON.parse(stdout.trim().split('\n').pop()!);

const mesh = parseObj('spot.obj', readFileSync(fixturePath('spot.obj')));
const cage = parseObj('spot_cage200.obj', readFileSync(fixturePath('spot_cage200.obj')));
const poses = [
  rotateBeyond(cage.positions, 0.75, 30),
  rotateBeyond(cage.positions, 0.2, 25),
  rotateBeyond(rotateBeyond(cage.positions, 0.75, -15), 0.2, -20, 2),
];
const times = [0.25, 1, 2];
const posePaths = poses.map((p, k) => {
  const path = join(work, `pose${k + 1}.obj`);
  writeFileSync(path, writeCageObj(p, cage.triangles));
  return path;
});

/** The app's mesh W · curve(t), recomputed here from the pose files as written. */
async function appMeshes(interpolation: Interpolation, at: number[]): Promise<{ meshes: Float32Array[]; diagonal: number }> {
  const core = await loadCoreForTests();
  const n = mesh.positions.length / 3;
  const interpolator = new Interpolator(core, mesh.positions, cage.positions);
  interpolator.setCoordinateColumns(0, computeWeights(core, mesh.positions, cage.positions, cage.triangles), n);
  const keys = posePaths.map((p) => parseObj('pose.obj', readFileSync(p)).positions);
  const display = new Float64Array(cage.positions.length);
  const curve = new CurveEvaluator();
  const meshes = at.map((t) => { curve.evaluate(times, keys, interpolation, t, display); return interpolator.full(display).slice(); });
  interpolator.dispose();
  let lo = Infinity, hi = -Infinity, d2 = 0;
  for (let k = 0; k < 3; k++) {
    lo = Infinity; hi = -Infinity;
    for (let i = k; i < mesh.positions.length; i += 3) { lo = Math.min(lo, mesh.positions[i]); hi = Math.max(hi, mesh.positions[i]); }
    d2 += (hi - lo) ** 2;
  }
  return { meshes, diagonal: Math.sqrt(d2) };
}

describe('cagedeform animate / sample', () => {
  it('animate writes a valid GLB whose samples match W · spline(keys), within 1e-4 of the diagonal', async () => {
    const out = join(work, 'anim.glb');
    const { code, stdout, stderr } = await run('animate', fixturePath('spot.obj'), fixturePath('spot_cage200.obj'), ...posePaths,
      '--times', times.join(','), '--duration', '2.5', '--out', out);
    expect(stderr).toBe('');
    expect(code).toBe(0);
    const summary = lastJson(stdout);
    expect(summary).toMatchObject({ keys: 3, morphTargets: 3, bytes: statSync(out).size, interpolation: 'spline', duration: 2.5 });
    expect(summary.seconds).toBeGreaterThan(0);
    const report = await validator.validateBytes(new Uint8Array(readFileSync(out)));
    expect(report.issues.numErrors).toBe(0);

    const at = [0, 0.25, 0.6, 1.5, 2.4];
    const { meshes, diagonal } = await appMeshes('spline', at);
    let worst = 0;
    for (let i = 0; i < at.length; i++) {
      const objPath = join(work, `sample${i}.obj`);
      const sampled = await run('sample', out, '--time', String(at[i]), '--out', objPath);
      expect(sampled.code, sampled.stderr).toBe(0);
      expect(lastJson(sampled.stdout)).toMatchObject({ time: at[i], animated: true, clipStart: 0, clipEnd: 2.5, vertices: 2930, triangles: 5856 });
      const obj = parseObj('s.obj', readFileSync(objPath));
      expect(Array.from(obj.triangles)).toEqual(Array.from(mesh.triangles));
      expect(obj.obj!.texcoordOffsets.length - 1).toBeGreaterThan(2930); // UVs are written
      worst = Math.max(worst, maxDifference(obj.positions, meshes[i]) / diagonal);
    }
    console.log(`CLI animate + sample (spline): max error vs W·spline(keys) ${worst.toExponential(2)} of the diagonal`);
    expect(worst).toBeLessThan(1e-4);
  });

  it('--interpolation linear gives LINEAR weights that sample to the straight blend', async () => {
    const out = join(work, 'linear.glb');
    const { code, stdout } = await run('animate', fixturePath('spot.obj'), fixturePath('spot_cage200.obj'), ...posePaths,
      '--times', times.join(','), '--interpolation', 'linear', '--out', out);
    expect(code).toBe(0);
    expect(lastJson(stdout)).toMatchObject({ interpolation: 'linear', duration: 2 });
    const objPath = join(work, 'linear.obj');
    expect((await run('sample', out, '--time', '1.6', '--out', objPath)).code).toBe(0);
    const { meshes, diagonal } = await appMeshes('linear', [1.6]);
    expect(maxDifference(parseObj('l.obj', readFileSync(objPath)).positions, meshes[0]) / diagonal).toBeLessThan(1e-4);
  });

  it('a negative --time is a time before the clip: the player holds the first frame', async () => {
    const out = join(work, 'held.glb');
    expect((await run('animate', fixturePath('spot.obj'), fixturePath('spot_cage200.obj'), ...posePaths,
      '--times', times.join(','), '--out', out)).code).toBe(0);
    const before = join(work, 'before.obj'), start = join(work, 'start.obj');
    const sampled = await run('sample', out, '--time', '-3', '--out', before);
    expect(sampled.code, sampled.stderr).toBe(0);
    expect(lastJson(sampled.stdout)).toMatchObject({ time: -3 });
    expect((await run('sample', out, '--time', '0', '--out', start)).code).toBe(0);
    expect(readFileSync(before, 'utf8')).toBe(readFileSync(start, 'utf8'));
  });

  it('bad input exits 1 with one line naming the problem', async () => {
    const mesh = fixturePath('spot.obj'), cageFile = fixturePath('spot_cage200.obj');
    const cases: Array<[string[], RegExp]> = [
      [['animate', mesh, cageFile, ...posePaths, '--times', '0,1', '--out', join(work, 'x.glb')], /--times gives 2 times for 3 poses/],
      [['animate', mesh, cageFile, posePaths[0], posePaths[1], '--times', '1,1', '--out', join(work, 'x.glb')], /two poses are at 1 s/],
      [['animate', mesh, cageFile, posePaths[0], '--times', '1', '--interpolation', 'cubic', '--out', join(work, 'x.glb')], /unknown interpolation 'cubic'/],
      [['animate', mesh, cageFile, fixturePath('man_cage320.obj'), '--times', '1', '--out', join(work, 'x.glb')], /not a pose of the same cage/],
      [['animate', mesh, cageFile, posePaths[0], fixturePath('bunny_cage200.obj'), '--times', '0,1', '--out', join(work, 'x.glb')], /bunny_cage200\.obj has other faces than spot_cage200\.obj: not a pose of the same cage/],
      [['animate', mesh, cageFile, '--times', '1', '--out', join(work, 'x.glb')], /expected MESH CAGE POSE1/],
      [['sample', malformedGltfDir + 'truncated.glb', '--time', '1', '--out', join(work, 'x.obj')], /truncated\.glb: the file is truncated/],
      [['sample', fixturePath('spot.obj'), '--out', join(work, 'x.obj')], /--time T \(seconds\) is required/],
    ];
    for (const [args, message] of cases) {
      const r = await run(...args);
      expect(r.code, args.join(' ')).toBe(1);
      expect(r.stderr.trim().split('\n'), args.join(' ')).toHaveLength(1);
      expect(r.stderr).toMatch(message);
    }
  });
});
