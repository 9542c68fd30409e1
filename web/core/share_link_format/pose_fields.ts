// The payload's leading fields: what mesh, what cage (its reference, or the settings and
// generator of a generated one) and the camera.
import { CAGE_SYMMETRY_AXES, cageGeneratorOf, cageSettingsFromLegacy, type CageSettings } from '../cage';
import { damaged, fail } from './errors';
import { fromHex, toHex, type ByteReader, type ByteWriter } from './bytes';
import { IMPLIED_CAGE_GENERATOR, type ShareLinkVersion } from './formats';
import type { ShareCageRef, ShareCamera, ShareMeshRef, Vec3 } from './types';

const MESH_KINDS = ['sample', 'url', 'file'] as const;
const CAGE_KINDS = ['sample', 'generated', 'file'] as const;

export function writeMesh(w: ByteWriter, mesh: ShareMeshRef): void {
  w.u8(MESH_KINDS.indexOf(mesh.kind));
  if (mesh.kind === 'sample') w.string(mesh.id);
  else if (mesh.kind === 'url') w.string(mesh.url);
  else { w.string(mesh.name); w.bytes(fromHex(mesh.sha256)); }
}

export function readMesh(r: ByteReader): ShareMeshRef {
  const kind = r.u8();
  if (kind === 0) return { kind: 'sample', id: r.string(64, 'mesh sample id') };
  if (kind === 1) return { kind: 'url', url: r.string(2048, 'mesh URL') };
  if (kind === 2) return { kind: 'file', name: r.string(1024, 'mesh file name'), sha256: toHex(r.bytes(32)) };
  return fail(`unknown mesh kind ${kind}`);
}

export function writeCage(w: ByteWriter, cage: ShareCageRef, format: ShareLinkVersion): void {
  w.u8(CAGE_KINDS.indexOf(cage.kind));
  if (cage.kind === 'sample') w.string(cage.id);
  else if (cage.kind === 'file') { w.string(cage.name); w.bytes(fromHex(cage.sha256)); }
  else {
    const generator = cageGeneratorOf(cage.settings);
    const symmetry = cage.settings.symmetry;
    const flag = (generator !== IMPLIED_CAGE_GENERATOR[format] ? 4 : 0) | (symmetry ? 8 : 0);
    if (cage.settings.kind === 'sparseness') { w.u8(1 | flag); w.f64(cage.settings.value); }
    else { w.u8(2 | flag); w.varint(cage.settings.value); }
    if (flag & 4) w.varint(generator);
    if (symmetry) w.u8(CAGE_SYMMETRY_AXES.indexOf(symmetry));
  }
}

export function readCage(r: ByteReader, format: ShareLinkVersion): ShareCageRef {
  const kind = r.u8();
  if (kind === 0) return { kind: 'sample', id: r.string(64, 'cage sample id') };
  if (kind === 2) return { kind: 'file', name: r.string(1024, 'cage file name'), sha256: toHex(r.bytes(32)) };
  if (kind !== 1) return fail(`unknown cage kind ${kind}`);
  // Flags: 1 = a sparseness follows (f64), 2 = a target face count follows (varint), 4 = the
  // generator version follows (varint; absent: IMPLIED_CAGE_GENERATOR), 8 = the symmetry axis
  // follows (u8, the index in CAGE_SYMMETRY_AXES; absent: none, as in every link before it).
  // This app writes exactly one of 1 and 2; links made before CageSettings may have both or
  // neither, read as then.
  const flags = r.u8();
  if (flags > 15) damaged('unknown cage options');
  const sparseness = flags & 1 ? r.f64() : undefined;
  const targetFaces = flags & 2 ? r.varint() : undefined;
  const generator = flags & 4 ? r.varint() : IMPLIED_CAGE_GENERATOR[format];
  const settings: CageSettings = { ...cageSettingsFromLegacy({ sparseness, targetFaces }), generator };
  if (flags & 8) settings.symmetry = CAGE_SYMMETRY_AXES[r.u8()] ?? damaged('unknown cage symmetry axis');
  return { kind: 'generated', settings };
}

export function writeCamera(w: ByteWriter, c: ShareCamera): void {
  w.u8((c.up ? 1 : 0) | (c.fov !== undefined ? 2 : 0));
  for (const x of [...c.position, ...c.target, ...(c.up ?? [])]) w.f32(x);
  if (c.fov !== undefined) w.f32(c.fov);
}

export function readCamera(r: ByteReader): ShareCamera {
  const flags = r.u8();
  if (flags > 3) damaged('unknown camera options');
  const vec = (): Vec3 => [r.f32(), r.f32(), r.f32()];
  const camera: ShareCamera = { position: vec(), target: vec() };
  if (flags & 1) camera.up = vec();
  if (flags & 2) camera.fov = r.f32();
  return camera;
}
