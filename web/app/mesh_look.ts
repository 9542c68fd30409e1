// How the dense mesh looks: per part a material, and per vertex texture coordinates and colours,
// laid out over the merged mesh the core reads (mesh.gltf.parts). For glTF, three.js's own
// GLTFLoader reads the same bytes (a compressed file: the plain file the core decodes it to),
// and `parser.associations` names the (mesh, primitive) of each object it made, so each part
// gets the loader's material (PBR factors and textures, normal, occlusion, emissive,
// metallic-roughness, alpha mode, double-sided, KHR_texture_transform) and its geometry's `uv`
// and `color` (COLOR_0). What three.js cannot show (an extension it does not know, a texture
// that did not load, KTX2 textures: their transcoder runs in a blob: worker, which the page's
// policy does not allow) is named in `notes`; the mesh opens either way.
import type * as THREE from 'three';
import { mergedVertex, type GltfLayout, type ParsedMesh } from '../core/mesh_types';
import { layoutForGltf } from '../core/gltf/vertex_layout';
import { plainGltf } from '../core/gltf/gltf_reader';
import { baseName, materialRuns, mtllibNames, parseMtl, type MtlMaterial } from '../core/mtl';
import { mtlMaterial } from './materials';

export interface LookPart {
  /** Triangles firstTriangle … + triangleCount of the merged mesh. */
  firstTriangle: number;
  triangleCount: number;
  /** null: no material could be made (drawn plain). */
  material: THREE.Material | null;
  vertexColors: boolean;
}

export interface MeshLook {
  parts: LookPart[];
  /**
   * View vertices beyond the N mesh vertices (a UV seam split for the view, OBJ): the mesh vertex
   * each copies, with the view's triangles. Absent: view vertices are the mesh's.
   */
  split?: { source: Int32Array; triangles: Uint32Array };
  /** Two numbers per view vertex (three.js's convention, as the materials' textures expect), or null. */
  uv: Float32Array | null;
  /** Four numbers (linear RGBA) per view vertex, or null. */
  color: Float32Array | null;
  /** What cannot be shown, for one message. */
  notes: string[];
  /** Releases the loader's materials and textures. */
  dispose(): void;
}

/** Extensions GLTFLoader shows (its EXTENSIONS list, less KTX2, which needs a blob: worker here). */
const SHOWN_EXTENSIONS = new Set([
  'KHR_draco_mesh_compression', 'KHR_lights_punctual', 'KHR_materials_clearcoat', 'KHR_materials_diffuse_roughness',
  'KHR_materials_dispersion', 'KHR_materials_ior', 'KHR_materials_sheen', 'KHR_materials_specular',
  'KHR_materials_transmission', 'KHR_materials_iridescence', 'KHR_materials_anisotropy', 'KHR_materials_unlit',
  'KHR_materials_volume', 'KHR_texture_transform', 'KHR_mesh_quantization', 'KHR_materials_emissive_strength',
  'EXT_materials_bump', 'EXT_texture_webp', 'EXT_texture_avif', 'EXT_meshopt_compression',
]);

/** Extensions that change nothing shown (the app's own data, metadata). */
const INVISIBLE_EXTENSIONS = new Set(['KHR_xmp_json_ld', 'KHR_materials_variants']);

type Json = {
  extensionsUsed?: string[];
  textures?: Array<{ name?: string; source?: number; extensions?: Record<string, unknown> }>;
  images?: Array<{ name?: string }>;
};

/**
 * @param bytes  the glTF file (plain: not meshopt- or Draco-compressed; KHR_mesh_quantization is fine)
 * @param mesh   the mesh the core read from the same file
 */
export async function gltfLook(bytes: Uint8Array, mesh: ParsedMesh): Promise<MeshLook> {
  const layout = mesh.gltf!;
  const { GLTFLoader } = await import('three/examples/jsm/loaders/GLTFLoader.js');
  const buffer = bytes.slice().buffer as ArrayBuffer;
  const loader = new GLTFLoader();
  const gltf = await new Promise<import('three/examples/jsm/loaders/GLTFLoader.js').GLTF>((resolve, reject) => loader.parse(buffer, '', resolve, reject));
  const json = gltf.parser.json as Json;
  const notes: string[] = [];
  const unknown = (json.extensionsUsed ?? []).filter((e) => !SHOWN_EXTENSIONS.has(e) && !INVISIBLE_EXTENSIONS.has(e));
  if (unknown.includes('KHR_texture_basisu')) notes.push('KTX2 (KHR_texture_basisu) textures are not shown (they are kept in the export)');
  const others = unknown.filter((e) => e !== 'KHR_texture_basisu');
  if (others.length) notes.push(`the extension${others.length > 1 ? 's' : ''} ${others.join(', ')} ${others.length > 1 ? 'are' : 'is'} not shown (kept in the export)`);
  const textures = await Promise.all((json.textures ?? []).map((_, i) => gltf.parser.getDependency('texture', i).catch(() => null)));
  const textureName = (i: number) => json.textures![i].name ?? json.images?.[json.textures![i].source ?? -1]?.name;
  const missing = textures.flatMap((t, i) => (t || json.textures![i].extensions?.KHR_texture_basisu ? [] : [textureName(i) ? `'${textureName(i)}'` : `${i}`]));
  if (missing.length) notes.push(`texture${missing.length > 1 ? 's' : ''} ${missing.join(', ')} could not be loaded`);

  const objects = new Map<string, THREE.Mesh>();
  gltf.scene.traverse((o) => {
    const a = gltf.parser.associations.get(o) as { meshes?: number; primitives?: number } | undefined;
    if ((o as THREE.Mesh).isMesh && a?.meshes !== undefined) objects.set(`${a.meshes}/${a.primitives ?? 0}`, o as THREE.Mesh);
  });
  const look = fillLook(layout, mesh.positions.length / 3, (mesh, primitive) => objects.get(`${mesh}/${primitive}`));
  look.notes.unshift(...notes);
  const owned = new Set<THREE.Material>();
  objects.forEach((o) => (Array.isArray(o.material) ? o.material : [o.material]).forEach((m) => owned.add(m)));
  look.dispose = () => {
    owned.forEach((m) => m.dispose());
    textures.forEach((t) => t?.dispose());
    objects.forEach((o) => o.geometry.dispose());
  };
  return look;
}

/** The look of the merged mesh from the loader's object of each part. */
function fillLook(layout: GltfLayout, vertexCount: number, objectOf: (mesh: number, primitive: number) => THREE.Mesh | undefined): MeshLook {
  const parts: LookPart[] = [];
  let uv: Float32Array | null = null, color: Float32Array | null = null;
  const filled = new Uint8Array(vertexCount);
  const notes: string[] = [];
  let missingParts = 0;
  for (const part of layout.parts) {
    const object = objectOf(part.mesh, part.primitive);
    if (!object || Array.isArray(object.material)) {
      missingParts++;
      parts.push({ firstTriangle: part.firstTriangle, triangleCount: part.triangleCount, material: null, vertexColors: false });
      continue;
    }
    const geometry = object.geometry;
    const uvAttribute = geometry.getAttribute('uv'), colorAttribute = geometry.getAttribute('color');
    parts.push({ firstTriangle: part.firstTriangle, triangleCount: part.triangleCount, material: object.material, vertexColors: !!colorAttribute });
    for (let j = 0; j < part.vertexCount; j++) {
      const v = mergedVertex(layout, part.firstVertex + j);
      if (filled[v]) continue; // a seam copy of an earlier version's export: its first use
      filled[v] = 1;
      if (uvAttribute) {
        uv ??= new Float32Array(2 * vertexCount);
        uv[2 * v] = uvAttribute.getX(j); uv[2 * v + 1] = uvAttribute.getY(j);
      }
      if (colorAttribute) {
        if (!color) color = new Float32Array(4 * vertexCount).fill(1);
        color[4 * v] = colorAttribute.getX(j); color[4 * v + 1] = colorAttribute.getY(j); color[4 * v + 2] = colorAttribute.getZ(j);
        color[4 * v + 3] = colorAttribute.itemSize > 3 ? colorAttribute.getW(j) : 1;
      }
    }
  }
  if (missingParts) notes.push(`${missingParts} part${missingParts > 1 ? 's have' : ' has'} no material three.js could make (shown plain)`);
  return { parts, uv, color, notes, dispose: () => undefined };
}

/** Image types a dropped texture may have, by extension. */
const IMAGE_TYPES: Record<string, string> = { png: 'image/png', jpg: 'image/jpeg', jpeg: 'image/jpeg', webp: 'image/webp' };

/** A texture from an image file's bytes (decoded before it returns). */
async function textureOf(name: string, bytes: Uint8Array): Promise<THREE.Texture> {
  const { TextureLoader } = await import('three');
  const type = IMAGE_TYPES[name.toLowerCase().split('.').pop() ?? ''] ?? 'application/octet-stream';
  const url = URL.createObjectURL(new Blob([bytes.slice().buffer as ArrayBuffer], { type }));
  try {
    return await new TextureLoader().loadAsync(url);
  } finally {
    URL.revokeObjectURL(url);
  }
}

/**
 * An OBJ's look: its texture coordinates, the vertices split at UV seams for the view (the glTF
 * export's layout, vertex_layout.ts), and, when its .mtl (and images) came with it, a material
 * per `usemtl` run; null without UVs or materials.
 * @param companions  files given with the OBJ (undefined for samples: nothing is asked for)
 */
export async function objLook(mesh: ParsedMesh, companions?: ReadonlyMap<string, Uint8Array>): Promise<MeshLook | null> {
  const notes: string[] = [];
  const libraries = mtllibNames(mesh);
  const materials = new Map<string, MtlMaterial>();
  for (const library of libraries) {
    const bytes = companions?.get(baseName(library).toLowerCase());
    if (bytes) parseMtl(new TextDecoder().decode(bytes)).forEach((m) => materials.set(m.name, m));
    else if (companions) notes.push(`its material library ${baseName(library)} was not given: drop it together with the .obj (and its images) to see its materials`);
  }
  const textures = new Map<string, THREE.Texture | null>();
  for (const m of materials.values()) {
    if (!m.diffuseMap || textures.has(m.diffuseMap)) continue;
    const file = baseName(m.diffuseMap);
    const bytes = companions?.get(file.toLowerCase());
    if (!bytes) notes.push(`the image ${file} (map_Kd of ${m.name}) was not given`);
    textures.set(m.diffuseMap, bytes ? await textureOf(file, bytes).catch(() => (notes.push(`the image ${file} could not be decoded`), null)) : null);
  }
  const parts: LookPart[] = materials.size === 0 ? [] : materialRuns(mesh).map((run) => {
    const m = materials.get(run.material);
    return { firstTriangle: run.firstTriangle, triangleCount: run.triangleCount, material: m ? mtlMaterial(m, (m.diffuseMap && textures.get(m.diffuseMap)) || null) : null, vertexColors: false };
  });
  const withUv = !!mesh.obj && mesh.obj.texcoordOffsets.length > 1;
  if (!withUv && parts.length === 0 && notes.length === 0) return null;
  const look: MeshLook = { parts, uv: null, color: null, notes, dispose: () => { parts.forEach((p) => p.material?.dispose()); textures.forEach((t) => t?.dispose()); } };
  if (withUv) {
    const layout = layoutForGltf(mesh);
    const uv = layout.uv!;
    for (let i = 1; i < uv.length; i += 2) uv[i] = 1 - uv[i]; // back to OBJ's v up (three.js's textures flip)
    look.uv = uv;
    look.split = { source: layout.seamSource, triangles: layout.indices };
  }
  return look;
}

/**
 * The look of a mesh read from `bytes`; a look that fails to load is one with a note (the mesh
 * opens plain).
 */
export async function lookFor(name: string, bytes: Uint8Array, mesh: ParsedMesh, companions?: ReadonlyMap<string, Uint8Array>): Promise<MeshLook | null> {
  if (!mesh.gltf) return objLook(mesh, companions);
  try {
    return await gltfLook(await plainGltf(name, bytes), mesh);
  } catch (error) {
    const why = error instanceof Error ? error.message.slice(0, 160) : String(error);
    return { parts: [], uv: null, color: null, notes: [`its materials could not be loaded (${why}); it is shown plain`], dispose: () => undefined };
  }
}
