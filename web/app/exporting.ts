// Export: the deformed mesh (original vertex order, faces and texture coordinates, normals
// recomputed) or the posed cage, as OBJ text or a download; the animation or the pose as GLB.
import { writeCageObj, writeObj } from '../core/obj_writer';
import { writeAnimationGlb, writePoseGlb, type ExportMaterial } from '../core/gltf/glb_writer';
import { exportMaterialOf } from '../core/mtl';
import type { Scene } from './scene_builder';
import type { Animator } from './animation/animator';
import { bakeSamplesAsync, type BakedSamples, type BakePacing } from '../core/gltf/bake';
import type { AnimationSettings } from '../core/animation/key_track';
import { derivedName, downloadText } from './download';
import { readGltfDocument } from '../core/gltf/gltf_reader';
import type { Document } from '@gltf-transform/core';
import { gltfSourceBytes } from './documents';

export type ExportKind = 'mesh' | 'cage';
export type GlbKind = 'animation' | 'pose' | 'compressed';

/** The opened glTF file's document, read again (the export starts from it), or undefined for other formats. */
async function sourceDocument(scene: Scene): Promise<Document | undefined> {
  const bytes = gltfSourceBytes(scene.mesh);
  return bytes ? readGltfDocument(scene.mesh.mesh.name, bytes) : undefined;
}

/** An OBJ's MTL material when its .mtl came with it (mtl.ts). */
function objExportMaterial(doc: Scene['mesh']): ExportMaterial | undefined {
  return doc.companions ? exportMaterialOf(doc.mesh, doc.companions) : undefined;
}

/** The deformed mesh shown as GLB: the opened glTF with the deformed positions, or the mesh alone. */
export async function exportPoseGlb(scene: Scene): Promise<Uint8Array> {
  scene.deformer.flush();
  const positions = scene.meshView.current.slice();
  return (await writePoseGlb(scene.mesh.mesh, positions, { source: await sourceDocument(scene), material: objExportMaterial(scene.mesh) })).bytes;
}

/**
 * The animation as GLB: the rest mesh, one morph target per key (its mesh through the same
 * interpolator that shows it), the weight animation and the project (cage, keys, settings),
 * all as they were when the export started. A Green bake runs in slices (`pacing`: progress,
 * cancel), leaving the page responsive.
 */
export async function exportAnimationGlb(scene: Scene, animator: Animator, report?: AnimationExportReport, pacing: BakePacing = {}, compressed = false): Promise<Uint8Array> {
  const state = animator.state();
  if (state.keys.length === 0) throw new Error('the animation has no keys yet: press K (or + Key) to store poses first');
  scene.deformer.flush();
  // The meshes computed ahead for playback where they are held (the same full frames: the same bits).
  const held = scene.deformer.keyMeshes, revision = animator.revision;
  const keyMeshes = animator.keyDisplays().map((display, k) => held?.heldMesh(revision, k)?.slice() ?? scene.interpolator.full(display).slice());
  scene.deformer.invalidate(); // the interpolator's output is the shown pose's again on the next frame
  // MVC is linear in the cage, so the keys are exact morph targets; Green is not: baked samples.
  const baked = LINEAR_IN_CAGE[scene.kind] ? undefined : await bakeScene(scene, animator.frozenCurve(), state.settings, pacing, state.keys.map((k) => k.time));
  const write = async (compress: boolean) => writeAnimationGlb({
    mesh: scene.mesh.mesh,
    keyMeshes,
    project: { coordinates: scene.kind, cage: { positions: scene.cage.positions, triangles: scene.cage.triangles }, settings: state.settings, keys: state.keys },
    baked,
    source: await sourceDocument(scene),
    compressed: compress,
    material: objExportMaterial(scene.mesh),
  });
  const result = await write(compressed);
  // The compressed file's note gives the uncompressed size beside it.
  const plain = compressed ? await write(false) : result;
  if (report) {
    report.morphTargets = result.morphTargets; report.baked = baked !== undefined; report.keys = state.keys.length;
    if (compressed) report.uncompressedBytes = plain.bytes.length;
  }
  return result.bytes;
}

/** What an animation export held, for the message the page shows. */
export interface AnimationExportReport { morphTargets?: number; baked?: boolean; keys?: number; uncompressedBytes?: number }

/** Files above this size get a warning that says why they are large. */
export const LARGE_EXPORT_BYTES = 16 * 1024 * 1024;

/** The note after an export: its size and, for a large baked file, why and what would be smaller. */
export function exportMessage(name: string, bytes: number, report: AnimationExportReport): { text: string; warn: boolean } {
  const sized = (b: number) => (b >= 1024 * 1024 ? `${(b / (1024 * 1024)).toFixed(1)} MiB` : `${(b / 1024).toFixed(0)} KiB`);
  const size = sized(bytes);
  if (report.uncompressedBytes) {
    const ratio = report.uncompressedBytes / bytes;
    return { text: `${name}: ${size} compressed (quantized + meshopt), ${sized(report.uncompressedBytes)} uncompressed (${ratio.toFixed(1)}× smaller); positions and morph targets within 1e-4 of the model's diagonal.`, warn: false };
  }
  if (!report.baked) return { text: `${name}: ${size}.`, warn: false };
  const why = `${name}: ${size}. With Green coordinates the mesh is not linear in the cage, so the animation is baked as ${report.morphTargets} samples (one morph target each) to stay within 1e-4 of what the page shows; with mean value coordinates the file holds one target per key (${report.keys}).`;
  return { text: why, warn: bytes >= LARGE_EXPORT_BYTES };
}

/** Whether the mesh is a fixed linear map of the cage (mesh = W · cage). */
const LINEAR_IN_CAGE: Record<Scene['kind'], boolean> = { mvc: true, green: false };

/** Samples within 1e-4 of the rest mesh's diagonal (checked at quarter points, half that), no closer than an eighth of a frame. */
async function bakeScene(
  scene: Scene,
  cageAt: (t: number, out: Float64Array) => void,
  settings: AnimationSettings,
  pacing: BakePacing,
  keyTimes: readonly number[],
): Promise<BakedSamples> {
  const rest = scene.mesh.mesh.positions;
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < rest.length; i++) { lo[i % 3] = Math.min(lo[i % 3], rest[i]); hi[i % 3] = Math.max(hi[i % 3], rest[i]); }
  const diagonal = Math.hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  const cage = new Float64Array(scene.cage.positions.length);
  const starts = [...new Set([0, ...keyTimes, settings.duration])].sort((a, b) => a - b);
  const meshAt = (t: number) => {
    cageAt(t, cage);
    return scene.interpolator.full(cage).slice();
  };
  // Frames drawn during a pause must not build on the bake's last output.
  const paced: BakePacing = { ...pacing, progress: (p) => { scene.deformer.invalidate(); pacing.progress?.(p); } };
  try {
    return await bakeSamplesAsync(starts, meshAt, 1e-4 * diagonal, 1 / (8 * settings.fps), paced);
  } finally {
    scene.deformer.invalidate();
  }
}

/** The rest cage being edited in edit cage mode: Export cage writes it instead of the posed cage. */
export interface EditedRestCage {
  positions: Float64Array;
  triangles: Int32Array;
}

export function exportObj(scene: Scene, kind: ExportKind, edited: EditedRestCage | null = null): string {
  scene.deformer.flush();
  if (kind === 'mesh') return writeObj(scene.mesh.mesh, scene.meshView.current, { normals: true });
  if (edited) return writeCageObj(edited.positions, edited.triangles, `edited rest cage of ${scene.mesh.mesh.name} (${scene.cage.name})`);
  return writeCageObj(scene.deformer.pose.display, scene.cage.triangles, `cage of ${scene.mesh.mesh.name} (${scene.cage.name})`);
}

export function downloadObj(scene: Scene, kind: ExportKind, edited: EditedRestCage | null = null): void {
  const name = scene.mesh.mesh.name;
  const base = kind === 'mesh' ? name : name.replace(/\.[^.]*$/, '') + '-cage.obj';
  downloadText(derivedName(base, edited && kind === 'cage' ? 'edited' : 'deformed'), exportObj(scene, kind, edited));
}
