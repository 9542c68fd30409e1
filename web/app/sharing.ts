// Share links: what the current scene is made of (sample, URL or fingerprinted file; sample,
// generated or fingerprinted cage), the cage displacement and the camera, in the URL fragment.
// Opening one rebuilds the same deformed mesh; files are asked for and checked by SHA-256.
import { encodeShareLink, type ShareCageRef, type ShareMeshRef, type SharePose } from '../core/share_link';
import { sha256Hex } from '../core/sha256';
import type { CageDocument, MeshDocument } from './app';
import type { CagePose } from './cage_pose';
import type { Viewer } from './viewer';

export async function meshReference(mesh: MeshDocument): Promise<ShareMeshRef> {
  const origin = mesh.origin;
  if (origin.kind === 'sample') return { kind: 'sample', id: origin.id };
  if (origin.kind === 'url') return { kind: 'url', url: origin.url };
  return { kind: 'file', name: mesh.mesh.name, sha256: await sha256Hex(origin.bytes) };
}

export function cageReference(cage: CageDocument, mesh: MeshDocument): ShareCageRef {
  if (cage.source === 'sample' && mesh.origin.kind === 'sample') return { kind: 'sample', id: mesh.origin.id };
  if (cage.source === 'generated') return { kind: 'generated', ...cage.params };
  if (!cage.sha256) throw new Error('this cage cannot be named in a link (its file fingerprint is missing)');
  return { kind: 'file', name: cage.name, sha256: cage.sha256 };
}

/** The fragment (without '#') describing the scene as shown: the pose and its stretch apart. */
export async function shareFragment(mesh: MeshDocument, cage: CageDocument, cagePose: CagePose, viewer: Viewer): Promise<string> {
  const camera = viewer.camera;
  const pose: SharePose = {
    version: 1,
    mesh: await meshReference(mesh),
    cage: cageReference(cage, mesh),
    restCage: cage.positions,
    cagePositions: cagePose.pose,
    stretch: cagePose.stretch,
    camera: {
      position: camera.position.toArray() as [number, number, number],
      target: viewer.controls.target.toArray() as [number, number, number],
      up: camera.up.toArray() as [number, number, number],
      fov: camera.fov,
    },
  };
  return encodeShareLink(pose);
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
