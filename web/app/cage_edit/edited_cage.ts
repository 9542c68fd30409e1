// An edited cage as a document: made in edit cage mode or rebuilt from a link (format 3) on
// the cage the link names. Its edit origin is always a cage that is not itself edited.
import { applyCageEdit, type EncodedCageEdit } from '../../core/share_link';
import { composeKept } from '../../core/cage_edit/vertex_parents';
import type { CageDocument } from '../documents';

/**
 * The document of a cage edited from `from` (itself possibly edited).
 * @param kept  which vertex of `from` each of the first kept.length vertices is
 */
export function editedCageDocument(from: CageDocument, positions: Float64Array, triangles: Int32Array, kept: Int32Array): CageDocument {
  const base = from.edit?.base ?? from;
  const keptVertices = from.edit ? composeKept(from.edit.keptVertices, kept) : kept.slice();
  return { name: base.name + ' (edited)', positions, triangles, source: 'edited', edit: { base, keptVertices } };
}

/** The edited cage a link carries, rebuilt on the cage it names (checked against its fingerprint). */
export async function editedCageOf(base: CageDocument, edit: EncodedCageEdit): Promise<CageDocument> {
  const rebuilt = await applyCageEdit(base, edit);
  return editedCageDocument(base, rebuilt.positions, rebuilt.triangles, rebuilt.keptVertices);
}

