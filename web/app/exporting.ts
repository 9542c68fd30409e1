// Export: the deformed mesh (original vertex order, faces and texture coordinates, normals
// recomputed) or the posed cage, as OBJ text or a download; the animation or the pose as GLB.
import { writeCageObj, writeObj } from '../core/obj_writer';
import { writeAnimationGlb, writePoseGlb } from '../core/gltf/glb_writer';
import type { Scene } from './scene_builder';
import type { Animator } from './animation/animator';
import { derivedName, downloadText } from './download';

export type ExportKind = 'mesh' | 'cage';
export type GlbKind = 'animation' | 'pose';

/** The deformed mesh shown, alone, as GLB. */
export async function exportPoseGlb(scene: Scene): Promise<Uint8Array> {
  scene.deformer.flush();
  return (await writePoseGlb(scene.mesh.mesh, scene.meshView.current)).bytes;
}

/**
 * The animation as GLB: the rest mesh, one morph target per key (its mesh through the same
 * interpolator that shows it), the weight animation and the project (cage, keys, settings).
 */
export async function exportAnimationGlb(scene: Scene, animator: Animator): Promise<Uint8Array> {
  const state = animator.state();
  if (state.keys.length === 0) throw new Error('the animation has no keys yet: press K (or + Key) to store poses first');
  scene.deformer.flush();
  const keyMeshes = animator.keyDisplays().map((display) => scene.interpolator.full(display).slice());
  scene.deformer.invalidate(); // the interpolator's output is the shown pose's again on the next frame
  const result = await writeAnimationGlb({
    mesh: scene.mesh.mesh,
    keyMeshes,
    project: { coordinates: scene.kind, cage: { positions: scene.cage.positions, triangles: scene.cage.triangles }, settings: state.settings, keys: state.keys },
  });
  return result.bytes;
}

export function exportObj(scene: Scene, kind: ExportKind): string {
  scene.deformer.flush();
  if (kind === 'mesh') return writeObj(scene.mesh.mesh, scene.meshView.current, { normals: true });
  return writeCageObj(scene.deformer.pose.display, scene.cage.triangles, `cage of ${scene.mesh.mesh.name} (${scene.cage.name})`);
}

export function downloadObj(scene: Scene, kind: ExportKind): void {
  const name = scene.mesh.mesh.name;
  const base = kind === 'mesh' ? name : name.replace(/\.[^.]*$/, '') + '-cage.obj';
  downloadText(derivedName(base, 'deformed'), exportObj(scene, kind));
}
