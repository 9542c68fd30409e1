// Share links: what is shown, mapped to and from the link format (web/core/share_link.ts): the
// mesh (sample, URL or fingerprinted file), the cage (sample, generated with its settings, or
// fingerprinted file), the cage displacement, the stretch, the camera, the coordinates kind and
// the animation keys; an edited cage as its edits on top of the cage it came from.
import { encodeShareLink, SHARE_LINK_VERSION, type ShareCageRef, type ShareMeshRef } from '../core/share_link';
import { sha256Hex } from '../core/sha256';
import type { CageDocument, MeshDocument, ShownState } from './documents';

export async function meshReference(mesh: MeshDocument): Promise<ShareMeshRef> {
  const origin = mesh.origin;
  if (origin.kind === 'sample') return { kind: 'sample', id: origin.id };
  if (origin.kind === 'url') return { kind: 'url', url: origin.url };
  return { kind: 'file', name: mesh.mesh.name, sha256: await sha256Hex(origin.bytes) };
}

export function cageReference(cage: CageDocument, mesh: MeshDocument): ShareCageRef {
  if (cage.edit) return cageReference(cage.edit.base, mesh);
  if (cage.source === 'sample' && mesh.origin.kind === 'sample') return { kind: 'sample', id: mesh.origin.id };
  if (cage.source === 'generated' && cage.settings) return { kind: 'generated', settings: cage.settings };
  if (!cage.sha256) throw new Error('this cage cannot be named in a link (its file fingerprint is missing)');
  return { kind: 'file', name: cage.name, sha256: cage.sha256 };
}

/** The fragment (without '#') describing what is shown: the pose and its stretch apart. */
export async function shareFragment(state: ShownState): Promise<string> {
  return encodeShareLink({
    // Format 3 carries an edited cage, format 2 the coordinates and animation sections; without
    // them the link stays in format 1, which older versions of the app open too.
    version: state.cage.edit ? SHARE_LINK_VERSION : state.coordinates === 'green' || state.animation ? 2 : 1,
    mesh: await meshReference(state.mesh),
    cage: cageReference(state.cage, state.mesh),
    restCage: state.cage.positions,
    cagePositions: state.pose.pose,
    stretch: state.pose.stretch,
    camera: state.camera,
    coordinates: state.coordinates,
    animation: state.animation,
    cageEdit: state.cage.edit && {
      base: { positions: state.cage.edit.base.positions, triangles: state.cage.edit.base.triangles },
      cage: { positions: state.cage.positions, triangles: state.cage.triangles },
      keptVertices: state.cage.edit.keptVertices,
    },
  });
}

/** Puts the text on the clipboard; false when the browser refuses (then show it instead). */
export async function copyToClipboard(text: string): Promise<boolean> {
  try {
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    return false;
  }
}
