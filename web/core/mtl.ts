// Wavefront MTL, the part a viewer and a glTF export use: per `newmtl`, the diffuse colour `Kd`
// (sRGB, as modelling tools write it), the dissolve `d` (or `Tr` = 1 − d) and the diffuse
// texture `map_Kd` (its file name, options such as `-s 1 1 1` skipped). Other statements are
// ignored. Also the OBJ side: which material library files a mesh names (`mtllib`) and which
// material each run of triangles uses (`usemtl`). Pure TypeScript (no three.js, no DOM).
import type { ParsedMesh } from './mesh_types';

export interface MtlMaterial {
  name: string;
  /** sRGB diffuse colour, each in [0, 1]. */
  diffuse: [number, number, number];
  /** 1: opaque. */
  opacity: number;
  /** File name of the diffuse texture (as written, without its options), if any. */
  diffuseMap?: string;
}

/** Options of map_* statements and how many values each takes. */
const MAP_OPTIONS: Record<string, number> = { '-blendu': 1, '-blendv': 1, '-bm': 1, '-boost': 1, '-cc': 1, '-clamp': 1, '-imfchan': 1, '-mm': 2, '-o': 3, '-s': 3, '-t': 3, '-texres': 1 };

export function parseMtl(text: string): MtlMaterial[] {
  const out: MtlMaterial[] = [];
  let current: MtlMaterial | null = null;
  for (const raw of text.split(/\r\n|\r|\n/)) {
    const line = raw.replace(/#.*/, '').trim();
    if (!line) continue;
    const [keyword, ...rest] = line.split(/\s+/);
    const key = keyword.toLowerCase();
    if (key === 'newmtl') {
      current = { name: rest.join(' '), diffuse: [1, 1, 1], opacity: 1 };
      out.push(current);
    } else if (!current) {
      continue;
    } else if (key === 'kd' && rest.length >= 3) {
      const v = rest.slice(0, 3).map(Number);
      if (v.every(Number.isFinite)) current.diffuse = v.map((x) => Math.min(1, Math.max(0, x))) as [number, number, number];
    } else if (key === 'd' && Number.isFinite(Number(rest[rest.length - 1]))) {
      current.opacity = Math.min(1, Math.max(0, Number(rest[rest.length - 1])));
    } else if (key === 'tr' && Number.isFinite(Number(rest[0]))) {
      current.opacity = Math.min(1, Math.max(0, 1 - Number(rest[0])));
    } else if (key === 'map_kd') {
      let i = 0;
      while (i < rest.length && MAP_OPTIONS[rest[i].toLowerCase()] !== undefined) i += 1 + MAP_OPTIONS[rest[i].toLowerCase()];
      if (i < rest.length) current.diffuseMap = rest.slice(i).join(' ');
    }
  }
  return out;
}

/** The last path component of a file name written in an OBJ or MTL (either slash). */
export function baseName(path: string): string {
  return path.slice(Math.max(path.lastIndexOf('/'), path.lastIndexOf('\\')) + 1);
}

/** The material library files an OBJ names (`mtllib a.mtl b.mtl`), in order. */
export function mtllibNames(mesh: ParsedMesh): string[] {
  return (mesh.obj?.statements ?? []).flatMap((s) => (/^mtllib\s/i.test(s.text) ? s.text.replace(/^mtllib\s+/i, '').split(/\s+/) : []));
}

/** A run of triangles (in mesh.triangles' order) drawn with one material ('' before any usemtl). */
export interface MaterialRun {
  material: string;
  firstTriangle: number;
  triangleCount: number;
}

/** The OBJ's triangles split where `usemtl` changes the material (faces are triangulated in order: count − 2 each). */
export function materialRuns(mesh: ParsedMesh): MaterialRun[] {
  const obj = mesh.obj;
  const total = mesh.triangles.length / 3;
  if (!obj) return [{ material: '', firstTriangle: 0, triangleCount: total }];
  // Statements are in file order, so the faces before each are counted in one pass.
  let face = 0, triangle = 0;
  const firstTriangleOfFace = (target: number): number => {
    for (; face < target && face + 1 < obj.faceOffsets.length; face++) triangle += Math.max(0, obj.faceOffsets[face + 1] - obj.faceOffsets[face] - 2);
    return triangle;
  };
  const runs: MaterialRun[] = [];
  let material = '', start = 0;
  for (const s of obj.statements) {
    if (!/^usemtl\s/i.test(s.text)) continue;
    const at = firstTriangleOfFace(s.beforeFace);
    if (at > start) runs.push({ material, firstTriangle: start, triangleCount: at - start });
    material = s.text.replace(/^usemtl\s+/i, '');
    start = at;
  }
  if (total > start) runs.push({ material, firstTriangle: start, triangleCount: total - start });
  return runs;
}

const MIME_TYPES: Record<string, string> = { png: 'image/png', jpg: 'image/jpeg', jpeg: 'image/jpeg', webp: 'image/webp' };

/** sRGB to linear (the glTF base colour factor is linear). */
const linear = (c: number) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);

/**
 * The material a GLB export of the OBJ gets (one primitive, so one material): the MTL material
 * of the most triangles, with its map_Kd image embedded as given; undefined without one.
 * @param files  the files given with the OBJ, by lower-case name
 */
export function exportMaterialOf(mesh: ParsedMesh, files: ReadonlyMap<string, Uint8Array>): {
  name: string; baseColor: [number, number, number, number]; image?: { bytes: Uint8Array; mimeType: string };
} | undefined {
  const materials = new Map<string, MtlMaterial>();
  for (const library of mtllibNames(mesh)) {
    const bytes = files.get(baseName(library).toLowerCase());
    if (bytes) parseMtl(new TextDecoder().decode(bytes)).forEach((m) => materials.set(m.name, m));
  }
  const used = new Map<string, number>();
  for (const run of materialRuns(mesh)) if (materials.has(run.material)) used.set(run.material, (used.get(run.material) ?? 0) + run.triangleCount);
  const best = [...used.entries()].sort((a, b) => b[1] - a[1])[0];
  if (!best) return undefined;
  const m = materials.get(best[0])!;
  const out: { name: string; baseColor: [number, number, number, number]; image?: { bytes: Uint8Array; mimeType: string } } = {
    name: m.name, baseColor: [linear(m.diffuse[0]), linear(m.diffuse[1]), linear(m.diffuse[2]), m.opacity],
  };
  const file = m.diffuseMap && baseName(m.diffuseMap);
  const type = file && MIME_TYPES[file.toLowerCase().split('.').pop() ?? ''];
  const image = file && files.get(file.toLowerCase());
  if (image && type) out.image = { bytes: image, mimeType: type };
  return out;
}
