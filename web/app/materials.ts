// Every material the dense mesh is drawn with is made here (one place for a shader hook to go):
// - the plain material of meshes without their own (OBJ, PLY, OFF without MTL);
// - the asset's own materials: glTF's as three.js's GLTFLoader made them, copied so that vertex
//   colours follow whether the part has COLOR_0; an OBJ's MTL material (core/mtl.ts) as three.js's
//   MTLLoader makes one: a MeshPhongMaterial with Kd (sRGB) as its colour and map_Kd as its map;
// - the UV checker (a black-and-white checker texture over the texture coordinates);
// - the influence view (vertex colours, the influence values' colour ramp).
import * as THREE from 'three';
import type { MtlMaterial } from '../core/mtl';

export const PLAIN_COLOR = 0xd9c9b0;

/** Which look the mesh has: its own materials, a UV checker, or the influence colours. */
export type MeshLookMode = 'asset' | 'checker' | 'influence';

export function plainMaterial(): THREE.MeshStandardMaterial {
  return new THREE.MeshStandardMaterial({ color: PLAIN_COLOR, roughness: 0.65, metalness: 0.0, side: THREE.DoubleSide });
}

/** A copy of a loader's material for one part: vertex colours on when the part has them. */
export function assetMaterial(source: THREE.Material, vertexColors: boolean): THREE.Material {
  const material = source.clone();
  (material as THREE.MeshStandardMaterial).vertexColors = vertexColors;
  return material;
}

/** An MTL material (double-sided: scans are often open). */
export function mtlMaterial(m: MtlMaterial, map: THREE.Texture | null): THREE.MeshPhongMaterial {
  const color = new THREE.Color().setRGB(m.diffuse[0], m.diffuse[1], m.diffuse[2], THREE.SRGBColorSpace);
  if (map) map.colorSpace = THREE.SRGBColorSpace;
  return new THREE.MeshPhongMaterial({ name: m.name, color, map, transparent: m.opacity < 1, opacity: m.opacity, side: THREE.DoubleSide });
}

/** The material of the influence view: white, modulated by the per-vertex colours. */
export function influenceMaterial(): THREE.MeshStandardMaterial {
  return new THREE.MeshStandardMaterial({ color: 0xffffff, roughness: 0.65, metalness: 0.0, side: THREE.DoubleSide, vertexColors: true });
}

/** Squares along each texture axis of the checker (the texture repeats once over [0, 1]). */
export const CHECKER_SQUARES = 16;

/** The UV checker: CHECKER_SQUARES² squares over [0, 1]², light grey and dark grey, nearest filtering. */
export function checkerMaterial(): THREE.MeshStandardMaterial {
  const size = CHECKER_SQUARES;
  const data = new Uint8Array(4 * size * size);
  for (let y = 0; y < size; y++) for (let x = 0; x < size; x++) {
    const v = (x + y) % 2 === 0 ? 235 : 40;
    data.set([v, v, v, 255], 4 * (y * size + x));
  }
  const texture = new THREE.DataTexture(data, size, size, THREE.RGBAFormat);
  texture.magFilter = THREE.NearestFilter;
  texture.minFilter = THREE.NearestFilter;
  texture.wrapS = texture.wrapT = THREE.RepeatWrapping;
  texture.colorSpace = THREE.SRGBColorSpace;
  texture.needsUpdate = true;
  return new THREE.MeshStandardMaterial({ map: texture, roughness: 0.8, metalness: 0.0, side: THREE.DoubleSide });
}

/** Disposes a material and the textures it owns (the checker's; loaders' textures are shared and disposed with their look). */
export function disposeMaterial(material: THREE.Material): void {
  if (material instanceof THREE.MeshStandardMaterial && material.map instanceof THREE.DataTexture) material.map.dispose();
  material.dispose();
}
