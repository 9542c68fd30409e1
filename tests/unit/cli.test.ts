// The command-line tool, run as a user runs it (node bin/cagedeform.mjs), on the fixtures.
import { execFile } from 'node:child_process';
import { mkdtempSync, readFileSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { parseObj } from '../../web/core/obj_parser';
import { computeWeights } from '../../web/core/mvc';
import { computeGreenCoordinates } from '../../web/core/green';
import { prepareCage } from '../../web/core/cage_checks';
import { fixturePath, loadCoreForTests } from './support/load_core';

const BIN = fileURLToPath(new URL('../../bin/cagedeform.mjs', import.meta.url));
const work = mkdtempSync(join(tmpdir(), 'cagedeform-cli-'));

function run(...args: string[]): Promise<{ code: number; stdout: string; stderr: string }> {
  return new Promise((resolve) => {
    execFile(process.execPath, [BIN, ...args], { timeout: 120_000 }, (error, stdout, stderr) =>
      resolve({ code: error ? (typeof error.code === 'number' ? error.code : 1) : 0, stdout, stderr }),
    );
  });
}

const lastJson = (stdout: string) => JSON.parse(stdout.trim().split('\n').pop()!);

describe('cagedeform CLI', () => {
  it('--help lists every subcommand', async () => {
    const { code, stdout } = await run('--help');
    expect(code).toBe(0);
    for (const command of ['info', 'bind', 'deform', 'cage']) expect(stdout).toMatch(new RegExp('^  ' + command + ' ', 'm'));
  });

  it('info prints the counts as the last JSON line', async () => {
    const { code, stdout } = await run('info', fixturePath('spot.obj'));
    expect(code).toBe(0);
    expect(lastJson(stdout)).toMatchObject({ name: 'spot.obj', vertices: 2930, triangles: 5856, closed: true, outward: true });
  });

  it('bad input exits 1 with one line naming the problem', async () => {
    const missing = await run('info', join(work, 'nope.obj'));
    expect(missing.code).toBe(1);
    expect(missing.stderr.trim().split('\n')).toHaveLength(1);
    expect(missing.stderr).toMatch(/cannot read .*nope\.obj: ENOENT/);
    const junk = join(work, 'junk.obj');
    writeFileSync(junk, 'v 0 0 0\nv 1 0 0\nf 1 2 9\n');
    const bad = await run('info', junk);
    expect(bad.code).toBe(1);
    expect(bad.stderr).toMatch(/junk\.obj, line 3: .*out of range/);
    expect((await run('bind', fixturePath('spot.obj'))).stderr).toMatch(/expected MESH CAGE/);
    expect((await run('frobnicate')).code).toBe(1);
  });

  it('bind writes rows that sum to 1 and reproduce each vertex (linear precision)', async () => {
    const out = join(work, 'w.f32');
    const { code, stdout } = await run('bind', fixturePath('spot.obj'), fixturePath('spot_cage200.obj'), '--out', out, '--workers', '2');
    expect(code).toBe(0);
    const summary = lastJson(stdout);
    expect(summary).toMatchObject({ vertices: 2930, cageVertices: 102, cageTriangles: 200, workers: 2 });
    expect(statSync(out).size).toBe(4 * 2930 * 102);
    const bytes = readFileSync(out);
    const w = new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4);
    const mesh = parseObj('spot.obj', readFileSync(fixturePath('spot.obj')));
    const cage = parseObj('cage.obj', readFileSync(fixturePath('spot_cage200.obj')));
    let worst = 0;
    for (let p = 0; p < 2930; p++) {
      let sum = 0;
      const x = [0, 0, 0];
      for (let c = 0; c < 102; c++) {
        const weight = w[p * 102 + c];
        sum += weight;
        for (let k = 0; k < 3; k++) x[k] += weight * cage.positions[3 * c + k];
      }
      expect(Math.abs(sum - 1)).toBeLessThan(1e-5);
      for (let k = 0; k < 3; k++) worst = Math.max(worst, Math.abs(x[k] - mesh.positions[3 * p + k]));
    }
    expect(worst).toBeLessThan(1e-5 * 2); // spot's diagonal is about 2
  });

  it('bind writes the same bytes with 1 and 3 workers, each row the in-process weights of its vertex (MVC and Green)', async () => {
    // man has 17,495 vertices: three chunks of 8,192 rows, written by whichever worker got them.
    const mesh = parseObj('man.obj', readFileSync(fixturePath('man.obj')));
    const cageFile = parseObj('cage.obj', readFileSync(fixturePath('man_cage320.obj')));
    const core = await loadCoreForTests();
    const cage = prepareCage(core, 'cage.obj', cageFile.positions, cageFile.triangles);
    const n = mesh.positions.length / 3;
    for (const kind of ['mvc', 'green'] as const) {
      const files = [];
      for (const workers of ['1', '3']) {
        const out = join(work, `${kind}${workers}.f32`);
        const { code, stdout } = await run('bind', fixturePath('man.obj'), fixturePath('man_cage320.obj'), '--out', out, '--workers', workers, '--coordinates', kind);
        expect(code).toBe(0);
        expect(lastJson(stdout).workers).toBe(Number(workers));
        files.push(readFileSync(out));
      }
      expect(files[0].equals(files[1])).toBe(true);
      const rows = new Float32Array(files[0].buffer, files[0].byteOffset, files[0].byteLength / 4);
      const columns = rows.length / n;
      expect(columns).toBe(kind === 'mvc' ? cageFile.positions.length / 3 : cageFile.positions.length / 3 + cage.triangles.length / 3);
      // Element-major blocks from the kernel in this thread, for points spread over every chunk.
      const kernel = kind === 'mvc' ? computeWeights : computeGreenCoordinates;
      const sample = [0, 1, 8191, 8192, 8193, 16383, 16384, n - 1];
      for (const p of sample) {
        const block = kernel(core, mesh.positions.subarray(3 * p, 3 * p + 3), cageFile.positions, cage.triangles);
        expect(Array.from(rows.subarray(p * columns, (p + 1) * columns))).toEqual(Array.from(block));
      }
    }
  });

  it('deform moves the mesh with a scaled cage by the same scale, keeping order and faces', async () => {
    const cageText = readFileSync(fixturePath('spot_cage200.obj'), 'utf8');
    const posed = cageText.replace(/^v (\S+) (\S+) (\S+)/gm, (_, x, y, z) => `v ${2 * +x} ${+y} ${+z}`);
    writeFileSync(join(work, 'posed.obj'), posed);
    const out = join(work, 'deformed.obj');
    const { code } = await run('deform', fixturePath('spot.obj'), fixturePath('spot_cage200.obj'), join(work, 'posed.obj'), '--out', out);
    expect(code).toBe(0);
    const original = parseObj('spot.obj', readFileSync(fixturePath('spot.obj')));
    const deformed = parseObj('deformed.obj', readFileSync(out));
    expect(Array.from(deformed.triangles)).toEqual(Array.from(original.triangles));
    let worst = 0;
    for (let i = 0; i < original.positions.length; i++) {
      const expected = i % 3 === 0 ? 2 * original.positions[i] : original.positions[i];
      worst = Math.max(worst, Math.abs(deformed.positions[i] - expected));
    }
    expect(worst).toBeLessThan(4e-5);
  });

  it('bind --coordinates green writes φ then ψ columns that reproduce each vertex', async () => {
    const out = join(work, 'g.f32');
    const { code, stdout } = await run('bind', fixturePath('spot.obj'), fixturePath('spot_cage200.obj'), '--out', out, '--coordinates', 'green');
    expect(code).toBe(0);
    expect(lastJson(stdout)).toMatchObject({ vertices: 2930, cageVertices: 102, cageTriangles: 200, coordinates: 'green', columns: 302 });
    expect(statSync(out).size).toBe(4 * 2930 * 302);
    const bytes = readFileSync(out);
    const w = new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4);
    const mesh = parseObj('spot.obj', readFileSync(fixturePath('spot.obj')));
    const cage = parseObj('cage.obj', readFileSync(fixturePath('spot_cage200.obj')));
    // Outward unit normals (spot_cage200 winds outward: info reports outward: true).
    const normals = new Float64Array(3 * 200);
    for (let t = 0; t < 200; t++) {
      const [a, b, c] = [0, 1, 2].map((i) => cage.triangles[3 * t + i]);
      const u = [0, 1, 2].map((k) => cage.positions[3 * b + k] - cage.positions[3 * a + k]);
      const v = [0, 1, 2].map((k) => cage.positions[3 * c + k] - cage.positions[3 * a + k]);
      const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
      const length = Math.hypot(...n);
      normals.set(n.map((x) => x / length), 3 * t);
    }
    let worst = 0;
    for (let p = 0; p < 2930; p++) {
      const x = [0, 0, 0];
      for (let c = 0; c < 102; c++) for (let k = 0; k < 3; k++) x[k] += w[p * 302 + c] * cage.positions[3 * c + k];
      for (let t = 0; t < 200; t++) for (let k = 0; k < 3; k++) x[k] += w[p * 302 + 102 + t] * normals[3 * t + k];
      for (let k = 0; k < 3; k++) worst = Math.max(worst, Math.abs(x[k] - mesh.positions[3 * p + k]));
    }
    expect(worst).toBeLessThan(1e-5 * 2);
    const bad = await run('bind', fixturePath('spot.obj'), fixturePath('spot_cage200.obj'), '--out', out, '--coordinates', 'harmonic');
    expect(bad.code).toBe(1);
    expect(bad.stderr).toMatch(/--coordinates: unknown coordinates "harmonic" \(expected mvc or green\)/);
  });

  it('deform --coordinates green moves the mesh by the similarity that moved the cage', async () => {
    const cageText = readFileSync(fixturePath('spot_cage200.obj'), 'utf8');
    const posed = cageText.replace(/^v (\S+) (\S+) (\S+)/gm, (_, x, y, z) => `v ${1.5 * +z + 1} ${1.5 * +y} ${-1.5 * +x}`);
    writeFileSync(join(work, 'posed_similar.obj'), posed);
    const out = join(work, 'deformed_green.obj');
    const { code, stdout } = await run('deform', fixturePath('spot.obj'), fixturePath('spot_cage200.obj'), join(work, 'posed_similar.obj'), '--out', out, '--coordinates', 'green');
    expect(code).toBe(0);
    expect(lastJson(stdout)).toMatchObject({ coordinates: 'green' });
    const original = parseObj('spot.obj', readFileSync(fixturePath('spot.obj')));
    const deformed = parseObj('deformed_green.obj', readFileSync(out));
    let worst = 0;
    for (let p = 0; p < original.positions.length; p += 3) {
      const [x, y, z] = [original.positions[p], original.positions[p + 1], original.positions[p + 2]];
      const expected = [1.5 * z + 1, 1.5 * y, -1.5 * x];
      for (let k = 0; k < 3; k++) worst = Math.max(worst, Math.abs(deformed.positions[p + k] - expected[k]));
    }
    expect(worst).toBeLessThan(1e-5 * 3);
  });

  it('cage writes an enclosing cage and reports its measured quality', async () => {
    const out = join(work, 'cage.obj');
    const { code, stdout } = await run('cage', fixturePath('cow.obj'), '--faces', '300', '--out', out);
    expect(code).toBe(0);
    const summary = lastJson(stdout);
    expect(summary).toMatchObject({ closed: true, manifold: true, outward: true, inside: 1, intersections: 0, selfIntersections: 0 });
    expect(summary.meanDistance).toBeGreaterThan(0);
    expect(summary.hausdorff).toBeGreaterThan(summary.meanDistance);
    expect(summary.volumeRatio).toBeGreaterThan(1);
    expect(parseObj('cage.obj', readFileSync(out)).triangles.length / 3).toBe(summary.faces);
  });

  it('cage --generator-version 1 writes the cage of commit f09d58e, and refuses a version it does not have', async () => {
    const out = join(work, 'cage_v1.obj');
    const { code, stdout } = await run('cage', fixturePath('spot.obj'), '--faces', '300', '--generator-version', '1', '--out', out);
    expect(code).toBe(0);
    expect(lastJson(stdout).generatorVersion).toBe(1);
    const reference = parseObj('ref.obj', readFileSync(fixturePath('spot_faces300_generator1_f09d58e.obj')));
    const written = parseObj('cage_v1.obj', readFileSync(out));
    expect(Array.from(written.triangles)).toEqual(Array.from(reference.triangles));
    let worst = 0;
    for (let i = 0; i < reference.positions.length; i++) worst = Math.max(worst, Math.abs(written.positions[i] - reference.positions[i]));
    expect(worst).toBeLessThan(1e-9); // the OBJ writer's rounding
    for (const version of [7, 8]) {
      const newest = await run('cage', fixturePath('spot.obj'), '--faces', '300', '--generator-version', String(version), '--out', join(work, `cage_v${version}.obj`));
      expect(newest.code).toBe(0);
      expect(lastJson(newest.stdout)).toMatchObject({ generatorVersion: version, closed: true, manifold: true, inside: 1, intersections: 0 });
    }
    const newer = await run('cage', fixturePath('spot.obj'), '--generator-version', '99', '--out', join(work, 'x.obj'));
    expect(newer.code).toBe(1);
    expect(newer.stderr).toMatch(/--generator-version: the cage generator version 99 is newer than this app's/);
  });

  it('cage --sparseness makes the cage --faces makes for the face count it chooses', async () => {
    const bySparseness = await run('cage', fixturePath('cow.obj'), '--sparseness', '0.5', '--out', join(work, 'sF.obj'));
    expect(bySparseness.code).toBe(0);
    const sF = lastJson(bySparseness.stdout);
    const byFaces = await run('cage', fixturePath('cow.obj'), '--faces', String(sF.faces), '--out', join(work, 'faces.obj'));
    const faces = lastJson(byFaces.stdout);
    for (const key of ['faces', 'vertices', 'meanDistance', 'hausdorff', 'volumeRatio'] as const) expect(sF[key]).toBe(faces[key]);
    expect(readFileSync(join(work, 'sF.obj'), 'utf8').split('\n').slice(1)).toEqual(readFileSync(join(work, 'faces.obj'), 'utf8').split('\n').slice(1));
    expect(sF.volumeRatio).toBeLessThan(1.3);
  });

  it('cage --symmetry x reports how many vertices pair with their reflection, and refuses an axis it does not know', async () => {
    const out = join(work, 'cage_sym.obj');
    const { code, stdout } = await run('cage', fixturePath('man.obj'), '--faces', '300', '--symmetry', 'x', '--out', out);
    expect(code).toBe(0);
    const summary = lastJson(stdout);
    expect(summary).toMatchObject({ symmetry: 'x', closed: true, manifold: true, outward: true, inside: 1, intersections: 0, selfIntersections: 0 });
    expect(summary.mirrorPaired).toBeGreaterThanOrEqual(0.95);
    const bad = await run('cage', fixturePath('spot.obj'), '--symmetry', 'w', '--out', join(work, 'x.obj'));
    expect(bad.code).toBe(1);
    expect(bad.stderr).toMatch(/--symmetry: the cage symmetry w is not one of x, y, z/);
    const old = await run('cage', fixturePath('spot.obj'), '--symmetry', 'x', '--generator-version', '4', '--out', join(work, 'x.obj'));
    expect(old.code).toBe(1);
    expect(old.stderr).toMatch(/the cage symmetry needs generator version 5 or later/);
  });
});
