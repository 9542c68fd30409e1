// The GLB writer and reader, checked against independent parties: the Khronos glTF validator,
// three.js's own GLTFLoader + AnimationMixer (what a web viewer does), and the app's curve.
import { describe, expect, it } from 'vitest';
import validator from 'gltf-validator';
import { AnimationMixer, LoopOnce, type Mesh, type BufferAttribute } from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { writeAnimationGlb, writePoseGlb } from '../../web/core/gltf/glb_writer';
import { readGltf } from '../../web/core/gltf/gltf_reader';
import { maxDifference, spotAnimation, type AnimationFixture } from './support/animation_fixture';
import { loadCoreForTests } from './support/load_core';
import { GreenInterpolator } from '../../web/core/green_interpolator';
import { computeGreenCoordinates } from '../../web/core/green';
import { CurveEvaluator, basisVector } from '../../web/core/animation/cage_curve';
import { BakeLimitError, bakeSamples, bakeSamplesAsync, derivativeWeights, sampleSlopes } from '../../web/core/gltf/bake';

async function validate(bytes: Uint8Array) {
  const report = await validator.validateBytes(bytes, { maxIssues: 50 });
  return report.issues as { numErrors: number; numWarnings: number; messages: Array<{ code: string; message: string; severity: number }> };
}

function parseWithThree(bytes: Uint8Array): Promise<import('three/examples/jsm/loaders/GLTFLoader.js').GLTF> {
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
  return new Promise((resolve, reject) => new GLTFLoader().parse(buffer, '', resolve, reject));
}

/** What three.js draws: base + Σ influence_j · target_j (morphTargetsRelative), per vertex of the file. */
function threeMorphed(mesh: Mesh): Float64Array {
  const position = mesh.geometry.getAttribute('position') as BufferAttribute;
  const targets = mesh.geometry.morphAttributes.position as BufferAttribute[];
  expect(mesh.geometry.morphTargetsRelative).toBe(true);
  const influences = mesh.morphTargetInfluences!;
  const out = new Float64Array(position.count * 3);
  for (let i = 0; i < position.count; i++) {
    for (let k = 0; k < 3; k++) {
      let x = position.getComponent(i, k);
      for (let j = 0; j < targets.length; j++) x += influences[j] * targets[j].getComponent(i, k);
      out[3 * i + k] = x;
    }
  }
  return out;
}

async function checkAgainstThree(f: AnimationFixture, bytes: Uint8Array): Promise<number> {
  const gltf = await parseWithThree(bytes);
  expect(gltf.animations).toHaveLength(1);
  const clip = gltf.animations[0];
  expect(clip.duration).toBeCloseTo(f.settings.duration, 6);
  let mesh: Mesh | undefined;
  gltf.scene.traverse((o) => { if ((o as Mesh).isMesh) mesh = o as Mesh; });
  const mixer = new AnimationMixer(gltf.scene);
  const action = mixer.clipAction(clip);
  action.setLoop(LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  const n = f.mesh.positions.length / 3;
  let worst = 0;
  for (let i = 0; i < 20; i++) {
    const t = (i / 19) * f.settings.duration;
    mixer.setTime(t);
    const shown = threeMorphed(mesh!);
    const app = f.appMesh(t);
    // The first N file vertices are the source vertices (seam copies follow and match them).
    worst = Math.max(worst, maxDifference(shown.subarray(0, 3 * n), app));
  }
  return worst / f.diagonal;
}

describe('GLB export', () => {
  it('spline animation: valid (0 errors), three.js plays the app\'s curve within 1e-4 of the diagonal at 20 times', async () => {
    const f = await spotAnimation('spline');
    const result = await writeAnimationGlb({ mesh: f.mesh, keyMeshes: f.keyMeshes, project: f.project });
    const issues = await validate(result.bytes);
    expect(issues.messages.filter((m) => m.severity === 0)).toEqual([]);
    expect(issues.numErrors).toBe(0);
    expect(result.morphTargets).toBe(3);
    expect(result.vertices).toBeGreaterThan(2930); // spot has UV seams
    const error = await checkAgainstThree(f, result.bytes);
    console.log(`spline GLB: ${result.bytes.length} bytes, ${issues.numWarnings} validator warnings, max error vs W·curve(t) ${error.toExponential(2)} of the diagonal`);
    expect(error).toBeLessThan(1e-4);
    // Far below the bound: the curve is expressed exactly, only float32 storage differs.
    expect(error).toBeLessThan(2e-6);
  });

  it('linear animation: the same with LINEAR weights', async () => {
    const f = await spotAnimation('linear');
    const result = await writeAnimationGlb({ mesh: f.mesh, keyMeshes: f.keyMeshes, project: f.project });
    expect((await validate(result.bytes)).numErrors).toBe(0);
    const error = await checkAgainstThree(f, result.bytes);
    console.log(`linear GLB: max error ${error.toExponential(2)} of the diagonal`);
    expect(error).toBeLessThan(2e-6);
  });

  it('each morph target decodes to its key\'s mesh', async () => {
    const f = await spotAnimation();
    const { bytes } = await writeAnimationGlb({ mesh: f.mesh, keyMeshes: f.keyMeshes, project: f.project });
    for (let k = 0; k < 3; k++) {
      const weights = [0, 0, 0];
      weights[k] = 1;
      const { mesh } = await readGltf('anim.glb', bytes, { weights: () => weights });
      expect(maxDifference(mesh.positions, f.keyMeshes[k]) / f.diagonal).toBeLessThan(1e-6);
    }
  });

  it('round trip: the mesh (as float32), its UVs, the cage, keys, times and settings come back', async () => {
    const f = await spotAnimation();
    const { bytes } = await writeAnimationGlb({ mesh: f.mesh, keyMeshes: f.keyMeshes, project: f.project });
    const { mesh, project } = await readGltf('anim.glb', bytes);
    expect(Array.from(mesh.positions)).toEqual(Array.from(f.mesh.positions, Math.fround));
    expect(Array.from(mesh.triangles)).toEqual(Array.from(f.mesh.triangles));
    expect(project).toBeDefined();
    expect(project!.coordinates).toBe('mvc');
    expect(project!.settings).toEqual(f.settings);
    expect(Array.from(project!.cage.positions)).toEqual(Array.from(f.cage.positions));
    expect(Array.from(project!.cage.triangles)).toEqual(Array.from(f.cage.triangles));
    expect(project!.keys).toEqual(f.track.snapshot());
    // Every triangle corner keeps its texture coordinate.
    const uvOf = (m: typeof mesh, t: number, c: number): number[] => {
      const o = m.obj!;
      const v = m.triangles[3 * t + c];
      let face = 0, seen = 0;
      while (seen + (o.faceOffsets[face + 1] - o.faceOffsets[face] - 2) <= t) { seen += o.faceOffsets[face + 1] - o.faceOffsets[face] - 2; face++; }
      for (let j = o.faceOffsets[face]; j < o.faceOffsets[face + 1]; j++) {
        if (o.cornerVertex[j] === v) { const i = o.texcoordOffsets[o.cornerTexcoord[j]]; return [o.texcoords[i], o.texcoords[i + 1]]; }
      }
      throw new Error('corner not found');
    };
    let worst = 0;
    for (let t = 0; t < mesh.triangles.length / 3; t += 7) {
      for (let c = 0; c < 3; c++) {
        const a = uvOf(f.mesh, t, c), b = uvOf(mesh, t, c);
        worst = Math.max(worst, Math.abs(a[0] - b[0]), Math.abs(a[1] - b[1]));
      }
    }
    expect(worst).toBeLessThan(1e-7);
    // Writing what was read gives the same file contents again.
    const again = await writeAnimationGlb({ mesh, keyMeshes: f.keyMeshes, project: project! });
    const second = await readGltf('again.glb', again.bytes);
    expect(Array.from(second.mesh.positions)).toEqual(Array.from(mesh.positions));
    expect(second.project!.keys).toEqual(project!.keys);
  });

  it('pose export: the deformed mesh alone, valid, read back as float32', async () => {
    const f = await spotAnimation();
    const shown = f.appMesh(0.8);
    const result = await writePoseGlb(f.mesh, shown);
    expect((await validate(result.bytes)).numErrors).toBe(0);
    expect(result.morphTargets).toBe(0);
    const { mesh, project } = await readGltf('pose.glb', result.bytes);
    expect(project).toBeUndefined();
    expect(mesh.positions.length).toBe(3 * result.vertices);
    const gltf = await parseWithThree(result.bytes);
    expect(gltf.animations).toHaveLength(0);
    expect(maxDifference(mesh.positions.subarray(0, shown.length), shown)).toBe(0);
  });

  it('refuses an animation without keys, or with meshes that do not match', async () => {
    const f = await spotAnimation();
    await expect(writeAnimationGlb({ mesh: f.mesh, keyMeshes: [], project: { ...f.project, keys: [] } })).rejects.toThrow(/no keys/);
    await expect(writeAnimationGlb({ mesh: f.mesh, keyMeshes: f.keyMeshes.slice(1), project: f.project })).rejects.toThrow(/2 key meshes for 3 keys/);
  });
});

describe('GLB export of a deformation not linear in the cage (Green coordinates): baked samples', () => {
  it('bakes spline samples that three.js plays within 1e-4 of the diagonal of W(curve(t)) at 20 times', async () => {
    const f = await spotAnimation('spline');
    const core = await loadCoreForTests();
    const n = f.mesh.positions.length / 3;
    const green = new GreenInterpolator(core, f.mesh.positions, f.cage.positions, f.cage.triangles);
    try {
      green.setCoordinateColumns(0, computeGreenCoordinates(core, f.mesh.positions, f.cage.positions, f.cage.triangles), n);
      const curve = new CurveEvaluator();
      const cage = new Float64Array(f.cage.positions.length);
      const greenAt = (t: number) => { curve.evaluate(f.track.times, f.track.displayed, 'spline', t, cage); return green.full(cage).slice(); };
      // Green is not linear in the cage: the keys-as-targets blend would be off between keys.
      const keyMeshes = f.track.displayed.map((d) => green.full(d).slice());
      const t = 0.75;
      const blend = new Float64Array(3 * n);
      const b = new Float64Array(3);
      basisVector(f.track.times, 3, 'spline', t, b);
      for (let i = 0; i < blend.length; i++) blend[i] = b[0] * keyMeshes[0][i] + b[1] * keyMeshes[1][i] + b[2] * keyMeshes[2][i];
      const naive = maxDifference(blend, greenAt(t)) / f.diagonal;
      expect(naive).toBeGreaterThan(1e-4);

      const starts = [0, ...f.track.keys.map((k) => k.time), f.settings.duration];
      const baked = bakeSamples(starts, greenAt, 1e-4 * f.diagonal, 1 / 240);
      expect(baked.times.slice().sort((x, y) => x - y)).toEqual(baked.times);
      for (const s of starts) expect(baked.times).toContain(s);
      const result = await writeAnimationGlb({ mesh: f.mesh, keyMeshes, project: { ...f.project, coordinates: 'green' }, baked });
      expect((await validate(result.bytes)).numErrors).toBe(0);
      expect(result.morphTargets).toBe(baked.times.length);
      const error = await checkAgainstThree({ ...f, appMesh: greenAt }, result.bytes);
      console.log(`Green, baked: ${baked.times.length} samples (keys-only blend would be ${naive.toExponential(2)} off), ${result.bytes.length} bytes, max error ${error.toExponential(2)} of the diagonal`);
      expect(error).toBeLessThan(1e-4);
      const { project } = await readGltf('green.glb', result.bytes);
      expect(project!.coordinates).toBe('green');
      expect(project!.keys).toEqual(f.track.snapshot());
    } finally {
      green.dispose();
    }
  });

  it('takes tangents from up to 5 samples, exact for quartics, never across a break', () => {
    const x = [0, 0.1, 0.25, 0.3, 0.5];
    const quartic = (t: number) => 3 - t + 2 * t * t - 5 * t ** 3 + 7 * t ** 4;
    const slope = (t: number) => -1 + 4 * t - 15 * t * t + 28 * t ** 3;
    for (let at = 0; at < x.length; at++) {
      const w = derivativeWeights(x, at);
      expect(w.reduce((s, wj, j) => s + wj * quartic(x[j]), 0)).toBeCloseTo(slope(x[at]), 9);
    }
    // |t − 1| has a kink at the break t = 1: the in-tangent there is −1, the out-tangent +1.
    const times = [0, 0.3, 0.6, 1, 1.2, 1.7, 2];
    const { inSlopes, outSlopes } = sampleSlopes(times, times.map((t) => t === 0 || t === 1 || t === 2));
    const f = times.map((t) => Math.abs(t - 1));
    const apply = (w: Float64Array) => w.reduce((s, wj, j) => s + wj * f[j], 0);
    expect(apply(inSlopes[3])).toBeCloseTo(-1, 12);
    expect(apply(outSlopes[3])).toBeCloseTo(1, 12);
    for (let k = 1; k < times.length - 1; k++) expect(apply(outSlopes[k])).toBeCloseTo(times[k] < 1 ? -1 : 1, 12);
  });

  it('bakes in slices that give the event loop turns, with the same samples, and stops when cancelled', async () => {
    // A curve with a kink and fast wiggles: the bake needs several rounds of splits.
    const calls: number[] = [];
    const motion = (t: number) => { calls.push(t); return Float32Array.of(Math.sin(9 * t), Math.abs(t - 0.4), t * t * t); };
    const sync = bakeSamples([0, 0.4, 1], motion, 1e-4, 1e-4);
    const syncCalls = calls.splice(0);
    expect(sync.times.length).toBeGreaterThan(8);
    let turns = 0, pauses = 0;
    const samplesSeen: number[] = [];
    const timer = setInterval(() => turns++, 0);
    try {
      const paced = await bakeSamplesAsync([0, 0.4, 1], motion, 1e-4, 1e-4, {
        sliceMs: 0,
        progress: (p) => { pauses++; samplesSeen.push(p.samples); },
      });
      expect(paced.times).toEqual(sync.times);
      expect(paced.meshes).toEqual(sync.meshes);
      expect(paced.inSlopes).toEqual(sync.inSlopes);
      expect(calls.splice(0)).toEqual(syncCalls);
    } finally {
      clearInterval(timer);
    }
    // One pause per mesh evaluated (sliceMs 0), and other tasks ran meanwhile.
    expect(pauses).toBeGreaterThanOrEqual(syncCalls.length);
    expect(turns).toBeGreaterThan(0);
    expect(samplesSeen.at(-1)).toBe(sync.times.length);

    // A check that throws (the user cancelled) stops the bake: no further meshes are asked for.
    class Stop extends Error {}
    let checks = 0;
    const stopped = bakeSamplesAsync([0, 0.4, 1], motion, 1e-4, 1e-4, { sliceMs: 0, check: () => { if (++checks === 3) throw new Stop(); } });
    await expect(stopped).rejects.toBeInstanceOf(Stop);
    expect(calls.length).toBe(3);
  });

  it('stops with a message when the bound needs more samples than allowed', () => {
    const wiggle = (t: number) => Float32Array.of(Math.sin(40 * t), 0, 0);
    expect(() => bakeSamples([0, 1], wiggle, 1e-9, 1e-6, 16)).toThrow(BakeLimitError);
  });
});
