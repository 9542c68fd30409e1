// Export into the user's own glTF (document_export.ts) and the compressed export, checked against
// independent parties: gltf-transform reading the file back (materials, images byte for byte,
// nodes, camera, COLOR_0), the Khronos validator, and three.js's GLTFLoader + AnimationMixer
// playing it against the app's curve (W · curve(t), from the wasm MVC weights).
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import validator from 'gltf-validator';
import { NodeIO, type Document } from '@gltf-transform/core';
import { ALL_EXTENSIONS, EXTMeshoptCompression, KHRDracoMeshCompression } from '@gltf-transform/extensions';
import { draco, meshopt, quantize } from '@gltf-transform/functions';
import { MeshoptDecoder, MeshoptEncoder } from 'meshoptimizer';
import draco3d from 'draco3dgltf';
import { writeAnimationGlb, writePoseGlb } from '../../web/core/gltf/glb_writer';
import { readGltf, readGltfDocument } from '../../web/core/gltf/gltf_reader';
import { parseObj } from '../../web/core/obj_parser';
import { computeWeights } from '../../web/core/mvc';
import { Interpolator } from '../../web/core/interpolator';
import { KeyTrack, type AnimationSettings } from '../../web/core/animation/key_track';
import { CurveEvaluator } from '../../web/core/animation/cage_curve';
import type { ParsedMesh } from '../../web/core/mesh_types';
import type { ProjectData } from '../../web/core/gltf/project_data';
import { fixturePath, loadCoreForTests } from './support/load_core';
import { rotateBeyond } from './support/animation_fixture';
import { TEXTURE_PNG, texturedGlb } from '../support/textured_asset';
import { threePlayer } from '../support/gltf_playback';

async function io(): Promise<NodeIO> {
  await MeshoptDecoder.ready;
  await MeshoptEncoder.ready;
  return new NodeIO().registerExtensions(ALL_EXTENSIONS).registerDependencies({
    'meshopt.decoder': MeshoptDecoder, 'meshopt.encoder': MeshoptEncoder,
    'draco3d.decoder': await draco3d.createDecoderModule(), 'draco3d.encoder': await draco3d.createEncoderModule(),
  });
}

/** An axis-aligned box cage 1.3× the mesh's box (8 vertices, 12 outward triangles). */
function boxCage(positions: Float64Array): { positions: Float64Array; triangles: Int32Array } {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < positions.length; i++) { lo[i % 3] = Math.min(lo[i % 3], positions[i]); hi[i % 3] = Math.max(hi[i % 3], positions[i]); }
  const c = lo.map((l, i) => (l + hi[i]) / 2), h = lo.map((l, i) => 0.65 * (hi[i] - l));
  const p: number[] = [];
  for (let i = 0; i < 8; i++) p.push(c[0] + (i & 1 ? h[0] : -h[0]), c[1] + (i & 2 ? h[1] : -h[1]), c[2] + (i & 4 ? h[2] : -h[2]));
  const t = [0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4, 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5];
  return { positions: new Float64Array(p), triangles: new Int32Array(t) };
}

/** Keys on a box cage and the app's mesh at any time (W · curve(t)). */
async function animate(mesh: ParsedMesh, keys: number) {
  const core = await loadCoreForTests();
  const cage = boxCage(mesh.positions);
  const settings: AnimationSettings = { duration: 4, fps: 30, loop: true, interpolation: 'spline' };
  const track = new KeyTrack(cage.positions);
  for (let k = 0; k < keys; k++) track.add(0.3 + (3.4 * k) / Math.max(1, keys - 1), rotateBeyond(cage.positions, 0.5, 25 - 12 * k, k % 3), [1, 1 + 0.1 * k, 1], settings.duration);
  const interpolator = new Interpolator(core, mesh.positions, cage.positions);
  interpolator.setCoordinateColumns(0, computeWeights(core, mesh.positions, cage.positions, cage.triangles), mesh.positions.length / 3);
  const keyMeshes = track.displayed.map((d) => interpolator.full(d).slice());
  const project: ProjectData = { coordinates: 'mvc', cage, settings, keys: track.snapshot() };
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < mesh.positions.length; i++) { lo[i % 3] = Math.min(lo[i % 3], mesh.positions[i]); hi[i % 3] = Math.max(hi[i % 3], mesh.positions[i]); }
  const curve = new CurveEvaluator();
  const display = new Float64Array(cage.positions.length);
  return {
    keyMeshes, project, settings,
    diagonal: Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]),
    appMesh(t: number): Float32Array {
      curve.evaluate(track.times, track.displayed, settings.interpolation, t, display);
      return interpolator.full(display).slice();
    },
  };
}

function maxDiff(a: ArrayLike<number>, b: ArrayLike<number>): number {
  expect(a.length).toBe(b.length);
  let worst = 0;
  for (let i = 0; i < a.length; i++) worst = Math.max(worst, Math.abs(a[i] - b[i]));
  return worst;
}

async function validate(bytes: Uint8Array) {
  const report = await validator.validateBytes(bytes, { maxIssues: 50 });
  return report.issues as { numErrors: number; messages: Array<{ code: string; message: string; severity: number; pointer?: string }> };
}

/** Plays `bytes` at five times against the app's curve; returns the worst error over the diagonal. */
async function playError(bytes: Uint8Array, mesh: ParsedMesh, anim: Awaited<ReturnType<typeof animate>>): Promise<number> {
  const player = await threePlayer(bytes, mesh.gltf!, mesh.positions.length / 3);
  let worst = 0;
  for (const t of [0, 0.7, 1.9, 2.6, 4]) worst = Math.max(worst, maxDiff(player.at(t), anim.appMesh(t)) / anim.diagonal);
  return worst;
}

describe('export into the opened glTF', () => {
  it('keeps materials, the image byte for byte, nodes, camera and COLOR_0; both primitives get the targets; valid; three.js plays it within 1e-4', async () => {
    const input = await texturedGlb();
    const { mesh } = await readGltf('asset.glb', input);
    expect(mesh.gltf!.parts.map((p) => [p.mesh, p.primitive, p.firstVertex, p.vertexCount])).toEqual([[0, 0, 0, 150], [0, 1, 150, 150]]);
    const anim = await animate(mesh, 3);
    const result = await writeAnimationGlb({ mesh, keyMeshes: anim.keyMeshes, project: anim.project, source: await readGltfDocument('asset.glb', input) });
    const issues = await validate(result.bytes);
    expect(issues.messages.filter((m) => m.severity === 0)).toEqual([]);
    expect(issues.numErrors).toBe(0);

    const doc: Document = await (await io()).readBinary(result.bytes);
    const root = doc.getRoot();
    expect(root.listMaterials().map((m) => m.getName())).toEqual(['textured', 'magenta']);
    expect(root.listMaterials()[1].getBaseColorFactor()).toEqual([1, 0, 1, 1]);
    expect(root.listTextures()).toHaveLength(1);
    expect(Buffer.from(root.listTextures()[0].getImage()!).equals(Buffer.from(TEXTURE_PNG))).toBe(true);
    expect(root.listNodes().map((n) => [n.getName(), n.listChildren().map((c) => c.getName())])).toEqual([['child', []], ['camera node', []], ['root', ['child']]]);
    expect(root.listNodes()[2].getRotation()[1]).toBeCloseTo(Math.sin(Math.PI / 12), 7);
    expect(root.listCameras().map((c) => [c.getName(), c.getYFov()])).toEqual([['camera', Math.fround(0.8)].map((x) => (typeof x === 'number' ? expect.closeTo(x, 6) : x))]);
    const primitives = root.listMeshes()[0].listPrimitives();
    expect(primitives[0].getAttribute('COLOR_0')!.getCount()).toBe(150);
    expect(primitives[0].getMaterial()!.getName()).toBe('textured');
    expect(primitives.map((p) => p.listTargets().length)).toEqual([3, 3]);
    expect(root.listMeshes()[0].getExtras()).toEqual({ targetNames: ['key 1 (0.300 s)', 'key 2 (2.000 s)', 'key 3 (3.700 s)'] });
    expect(Object.keys(root.getExtras())).toContain('cagedeform');

    const error = await playError(result.bytes, mesh, anim);
    console.log(`textured two-part GLB in three.js vs W·curve(t) at 5 times: ${error.toExponential(2)} of the diagonal`);
    expect(error).toBeLessThan(1e-4);

    // The file opens again as the same mesh with its project, and a second export replaces the targets.
    const again = await readGltf('again.glb', result.bytes);
    expect(Array.from(again.mesh.positions)).toEqual(Array.from(mesh.positions));
    expect(again.project!.keys).toHaveLength(3);
    const second = await writeAnimationGlb({ mesh: again.mesh, keyMeshes: anim.keyMeshes.slice(0, 2), project: { ...anim.project, keys: anim.project.keys.slice(0, 2) }, source: await readGltfDocument('again.glb', result.bytes) });
    const secondDoc = await (await io()).readBinary(second.bytes);
    expect(secondDoc.getRoot().listMeshes()[0].listPrimitives().map((p) => p.listTargets().length)).toEqual([2, 2]);
    expect(secondDoc.getRoot().listAnimations()).toHaveLength(1);
    expect((await validate(second.bytes)).numErrors).toBe(0);
  });

  it('the pose export writes the deformed positions into the same primitives', async () => {
    const input = await texturedGlb();
    const { mesh } = await readGltf('asset.glb', input);
    const anim = await animate(mesh, 2);
    const pose = anim.appMesh(1.3);
    const { bytes } = await writePoseGlb(mesh, pose, { source: await readGltfDocument('asset.glb', input) });
    expect((await validate(bytes)).numErrors).toBe(0);
    const back = await readGltf('pose.glb', bytes);
    expect(maxDiff(back.mesh.positions, pose) / anim.diagonal).toBeLessThan(1e-6);
    expect(back.mesh.gltf!.parts).toEqual(mesh.gltf!.parts);
  });
});

describe('compressed glTF in and out', () => {
  it('meshopt- and Draco-compressed inputs open as the same mesh', async () => {
    const plain = await texturedGlb();
    const { mesh } = await readGltf('asset.glb', plain);
    const codecs = await io();
    for (const [label, transform] of [['meshopt', meshopt({ encoder: MeshoptEncoder })], ['draco', draco()]] as const) {
      const doc = await codecs.readBinary(plain);
      await doc.transform(...(label === 'meshopt' ? [quantize(), transform] : [transform]));
      const bytes = await codecs.writeBinary(doc);
      const used = doc.getRoot().listExtensionsUsed().map((e) => e.extensionName);
      expect(used).toContain(label === 'meshopt' ? EXTMeshoptCompression.EXTENSION_NAME : KHRDracoMeshCompression.EXTENSION_NAME);
      const read = await readGltf(`${label}.glb`, bytes);
      // The encoders may reorder vertices and triangles: compare the sorted triangle corners.
      const corners = (m: ParsedMesh) => Array.from(m.triangles, (v) => [m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]])
        .sort((a, b) => a[0] - b[0] || a[1] - b[1] || a[2] - b[2]).flat();
      const error = maxDiff(corners(read.mesh), corners(mesh));
      console.log(`${label} input (${bytes.length} bytes, plain ${plain.length}): ${read.mesh.triangles.length / 3} triangles, position error ${error.toExponential(2)}`);
      expect(read.mesh.triangles.length).toBe(mesh.triangles.length);
      expect(error).toBeLessThan(1e-3); // 14-bit quantization (meshopt) or Draco's 14 bits, over a box 2.5 wide
      // Its export (decoded, quantized positions kept, float targets) is valid and plays the app's curve.
      const anim = await animate(read.mesh, 2);
      const out = await writeAnimationGlb({ mesh: read.mesh, keyMeshes: anim.keyMeshes, project: anim.project, source: await readGltfDocument(`${label}.glb`, bytes) });
      expect((await validate(out.bytes)).numErrors).toBe(0);
      expect(await playError(out.bytes, read.mesh, anim)).toBeLessThan(1e-4);
    }
  });

  it('quantization keeps every node\'s world placement: a mesh node with a child mesh node, both quantized', async () => {
    const codecs = await io();
    const doc = await codecs.readBinary(await texturedGlb());
    const root = doc.getRoot();
    const child = root.listNodes().find((n) => n.getName() === 'child')!;
    child.setScale([2, 1, 0.5]);
    child.addChild(doc.createNode('grandchild').setTranslation([0.5, 3, -1]).setRotation([0, 0, Math.sin(0.3), Math.cos(0.3)]).setMesh(doc.createMesh('copy').addPrimitive(root.listMeshes()[0].listPrimitives()[1].clone())));
    const before = await codecs.writeBinary(doc);
    const { mesh } = await readGltf('before.glb', before);
    const anim = await animate(mesh, 2);
    const small = (await writeAnimationGlb({ mesh, keyMeshes: anim.keyMeshes, project: anim.project, source: await readGltfDocument('before.glb', before), compressed: true })).bytes;
    expect((await validate(small)).numErrors).toBe(0);
    const after = await readGltf('after.glb', small);
    expect(after.mesh.gltf!.parts.map((p) => p.name)).toEqual(['child', 'child', 'grandchild']);
    const error = maxDiff(after.mesh.positions, mesh.positions) / anim.diagonal;
    const played = await playError(small, mesh, anim);
    console.log(`quantized hierarchy: rest within ${error.toExponential(2)}, played within ${played.toExponential(2)} of the diagonal`);
    expect(error).toBeLessThan(1e-4);
    expect(played).toBeLessThan(1e-4);
  });

  it('on man with 5 keys the compressed export is at least 3× smaller and plays within 1e-4 of the diagonal', async () => {
    // man.obj through a plain GLB, so the mesh has the glTF layout the player maps by.
    const obj = parseObj('man.obj', readFileSync(fixturePath('man.obj')));
    const plainMan = await writePoseGlb(obj, obj.positions);
    const { mesh } = await readGltf('man.glb', plainMan.bytes);
    const anim = await animate(mesh, 5);
    const make = async (compressed: boolean) => (await writeAnimationGlb({ mesh, keyMeshes: anim.keyMeshes, project: anim.project, source: await readGltfDocument('man.glb', plainMan.bytes), compressed })).bytes;
    const plain = await make(false), small = await make(true);
    expect((await validate(small)).numErrors).toBe(0);
    const ratio = plain.length / small.length;
    const plainError = await playError(plain, mesh, anim), error = await playError(small, mesh, anim);
    console.log(`man, 5 keys: plain ${plain.length} bytes, compressed ${small.length} bytes (${ratio.toFixed(2)}× smaller); plays within ${plainError.toExponential(2)} / ${error.toExponential(2)} of the diagonal`);
    expect(ratio).toBeGreaterThanOrEqual(3);
    expect(error).toBeLessThan(1e-4);
  }, 120_000);
});
