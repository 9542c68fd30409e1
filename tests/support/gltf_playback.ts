// three.js's own player for exported files: GLTFLoader + AnimationMixer, the morphed positions
// of every mesh in world space, placed in the order of the merged mesh the app reads from the
// same file (the reader's parts, by each object's (mesh, primitive) association).
import { AnimationMixer, LoopOnce, Vector3, type BufferAttribute, type Mesh } from 'three';
import { GLTFLoader, type GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { MeshoptDecoder } from 'meshoptimizer';
import type { GltfLayout } from '../../web/core/mesh_types';

// GLTFLoader reads images through `self.URL` (a page or worker global); in Node the texture
// then fails to decode (no image decoder) and the loader goes on without it, as it does in a
// browser for a broken image: the geometry and animation are what is played.
(globalThis as { self?: unknown }).self ??= globalThis;

export async function parseWithThree(bytes: Uint8Array): Promise<GLTF> {
  await MeshoptDecoder.ready;
  const buffer = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength) as ArrayBuffer;
  const loader = new GLTFLoader().setMeshoptDecoder(MeshoptDecoder);
  return new Promise((resolve, reject) => loader.parse(buffer, '', resolve, reject));
}

/**
 * @param layout  the parts of the mesh the app read (ParsedMesh.gltf)
 * @returns the world positions (merged order) three.js shows at time t, and the clip's duration
 */
export async function threePlayer(bytes: Uint8Array, layout: GltfLayout, vertexCount: number) {
  const gltf = await parseWithThree(bytes);
  const clip = gltf.animations.find((a) => a.name === 'cage animation');
  if (!clip) throw new Error('the file has no cage animation');
  const mixer = new AnimationMixer(gltf.scene);
  const action = mixer.clipAction(clip);
  action.setLoop(LoopOnce, 1);
  action.clampWhenFinished = true;
  action.play();
  const meshes: Array<{ object: Mesh; first: number }> = [];
  gltf.scene.traverse((o) => {
    if (!(o as Mesh).isMesh) return;
    const a = gltf.parser.associations.get(o) as { meshes?: number; primitives?: number } | undefined;
    const part = layout.parts.find((p) => p.mesh === a?.meshes && p.primitive === a?.primitives);
    if (part) meshes.push({ object: o as Mesh, first: part.firstVertex });
  });
  if (meshes.length !== layout.parts.length) throw new Error(`three.js made ${meshes.length} meshes for ${layout.parts.length} parts`);
  return {
    duration: clip.duration,
    at(t: number): Float64Array {
      mixer.setTime(t);
      gltf.scene.updateMatrixWorld(true);
      const out = new Float64Array(3 * vertexCount);
      const v = new Vector3();
      for (const { object, first } of meshes) {
        const position = object.geometry.getAttribute('position') as BufferAttribute;
        const targets = (object.geometry.morphAttributes.position ?? []) as BufferAttribute[];
        const influences = object.morphTargetInfluences ?? [];
        for (let i = 0; i < position.count; i++) {
          v.fromBufferAttribute(position, i);
          for (let j = 0; j < targets.length; j++) {
            v.x += influences[j] * targets[j].getX(i); v.y += influences[j] * targets[j].getY(i); v.z += influences[j] * targets[j].getZ(i);
          }
          v.applyMatrix4(object.matrixWorld);
          out[3 * (first + i)] = v.x; out[3 * (first + i) + 1] = v.y; out[3 * (first + i) + 2] = v.z;
        }
      }
      return out;
    },
  };
}
