// Export: the deformed mesh (original vertex order, faces and texture coordinates, normals
// recomputed) or the posed cage, as OBJ text or a download.
import { writeCageObj, writeObj } from '../core/obj_writer';
import type { Scene } from './scene_builder';
import { derivedName, downloadText } from './download';

export type ExportKind = 'mesh' | 'cage';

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
