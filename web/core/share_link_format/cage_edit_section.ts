// The edited-cage section (tag 'E', format 3): a rest cage the user edited, carried on top of
// the cage the link names (sample, generated or file), so the receiver rebuilds that cage and
// then the edited one, bit for bit. Written in whichever of two forms is shorter:
//   0 = edits:  base vertex and triangle counts (varints); the removed base vertices (count, then
//               ascending differences); for the kept ones runs of unmoved / moved vertices
//               (the moved ones' positions as f64); the added vertices (count, f64 positions);
//               the removed base triangles (count, ascending differences); the added triangles
//               (count, then three vertex indices each as varints). The edited cage is the kept
//               base vertices in their order, then the added ones; the kept base triangles in
//               their order, then the added ones (what every topology edit keeps,
//               cage_edit/cage_topology_edit.ts).
//   1 = cage:   vertex count, f64 positions, triangle count, three varints per triangle.
// Both start with the edited cage's fingerprint: the SHA-256 of its positions (f64, little
// endian) followed by its triangles (int32, little endian), checked after rebuilding, so a link
// whose base cage came out differently says so instead of showing another cage.
import { fail, damaged } from './errors';
import { ByteReader, ByteWriter } from './bytes';
import { MAX_SHARE_CAGE_VERTICES } from './formats';

export interface CageGeometryRef {
  positions: Float64Array;
  triangles: Int32Array;
}

/** An edited cage as the encoder takes it: the cage, the one it was edited from, and which base vertex each kept one is. */
export interface EditedCage {
  base: CageGeometryRef;
  cage: CageGeometryRef;
  /** Base index of each of the first keptVertices.length vertices of `cage` (ascending). */
  keptVertices: Int32Array;
}

/** The decoded section: the bytes to apply to the receiver's base cage (applyCageEdit). */
export interface EncodedCageEdit {
  form: 'edits' | 'cage';
  fingerprint: Uint8Array;
  body: Uint8Array;
}

const MAX_SHARE_CAGE_TRIANGLES = 2 * MAX_SHARE_CAGE_VERTICES;

/** SHA-256 of positions (f64 LE) then triangles (int32 LE). */
export async function cageFingerprint(cage: CageGeometryRef): Promise<Uint8Array> {
  const bytes = new Uint8Array(cage.positions.length * 8 + cage.triangles.length * 4);
  const view = new DataView(bytes.buffer);
  cage.positions.forEach((x, i) => view.setFloat64(8 * i, x, true));
  const offset = cage.positions.length * 8;
  cage.triangles.forEach((x, i) => view.setInt32(offset + 4 * i, x, true));
  if (!globalThis.crypto?.subtle) fail('this page is not in a secure context (https or localhost), so an edited cage cannot be fingerprinted');
  return new Uint8Array(await crypto.subtle.digest('SHA-256', bytes));
}

function writeFullCage(w: ByteWriter, cage: CageGeometryRef): void {
  w.varint(cage.positions.length / 3);
  for (const x of cage.positions) w.f64(x);
  w.varint(cage.triangles.length / 3);
  for (const i of cage.triangles) w.varint(i);
}

function sameTriangle(T: Int32Array, t: number, U: Int32Array, u: number, map: Int32Array): boolean {
  return map[T[3 * t]] === U[3 * u] && map[T[3 * t + 1]] === U[3 * u + 1] && map[T[3 * t + 2]] === U[3 * u + 2];
}

/** The edits form, or null when `keptVertices` does not describe the edited cage (then the cage form is written). */
function writeEdits(w: ByteWriter, e: EditedCage): boolean {
  const { base, cage, keptVertices } = e;
  const nBase = base.positions.length / 3, n = cage.positions.length / 3;
  const kept = keptVertices.length;
  if (kept > n) return false;
  const map = new Int32Array(nBase).fill(-1); // base vertex -> edited vertex
  for (let i = 0; i < kept; i++) {
    const b = keptVertices[i];
    if (!(b >= 0 && b < nBase) || (i > 0 && b <= keptVertices[i - 1])) return false;
    map[b] = i;
  }
  w.varint(nBase);
  w.varint(base.triangles.length / 3);
  const removed: number[] = [];
  for (let b = 0; b < nBase; b++) if (map[b] < 0) removed.push(b);
  writeAscending(w, removed);
  w.varint(n - kept);
  // Runs over the kept vertices: unmoved, then moved with their positions.
  const moved = (i: number) => [0, 1, 2].some((k) => !Object.is(cage.positions[3 * i + k], base.positions[3 * keptVertices[i] + k]));
  for (let i = 0; i < kept;) {
    let still = 0;
    while (i + still < kept && !moved(i + still)) still++;
    w.varint(still);
    i += still;
    if (i === kept) break;
    let run = 0;
    while (i + run < kept && moved(i + run)) run++;
    w.varint(run);
    for (let k = 3 * i; k < 3 * (i + run); k++) w.f64(cage.positions[k]);
    i += run;
  }
  for (let k = 3 * kept; k < 3 * n; k++) w.f64(cage.positions[k]);
  // Triangles: the kept base ones are a subsequence of the base's, at the start of the edited list.
  const T = base.triangles, U = cage.triangles;
  const removedTriangles: number[] = [];
  let u = 0;
  for (let t = 0; t < T.length / 3; t++) {
    if (u < U.length / 3 && sameTriangle(T, t, U, u, map)) u++;
    else removedTriangles.push(t);
  }
  writeAscending(w, removedTriangles);
  w.varint(U.length / 3 - u);
  for (let k = 3 * u; k < U.length; k++) w.varint(U[k]);
  return true;
}

function writeAscending(w: ByteWriter, values: number[]): void {
  w.varint(values.length);
  let previous = -1;
  for (const v of values) { w.varint(v - previous - 1); previous = v; }
}

function readAscending(r: ByteReader, limit: number, what: string): number[] {
  const count = r.varint();
  if (count > limit) damaged(`more removed ${what} than there are`);
  const out: number[] = [];
  let previous = -1;
  for (let i = 0; i < count; i++) {
    previous += r.varint() + 1;
    if (previous >= limit) damaged(`a removed ${what.slice(0, -1)} is out of range`);
    out.push(previous);
  }
  return out;
}

/** Writes the section body (after its tag): the shorter of the two forms. */
export async function writeCageEdit(w: ByteWriter, edited: EditedCage): Promise<void> {
  const fingerprint = await cageFingerprint(edited.cage);
  const full = new ByteWriter();
  writeFullCage(full, edited.cage);
  const edits = new ByteWriter();
  const useEdits = writeEdits(edits, edited) && edits.length < full.length;
  w.u8(useEdits ? 0 : 1);
  w.bytes(fingerprint);
  const body = (useEdits ? edits : full).result();
  w.varint(body.length);
  w.bytes(body);
}

export function readCageEdit(r: ByteReader): EncodedCageEdit {
  const form = r.u8();
  if (form > 1) damaged(`unknown edited-cage form ${form}`);
  const fingerprint = r.bytes(32);
  const length = r.varint();
  return { form: form === 0 ? 'edits' : 'cage', fingerprint, body: r.bytes(length) };
}

function readPositions(r: ByteReader, count: number, out: Float64Array, offset: number): void {
  for (let k = 0; k < 3 * count; k++) {
    const x = r.f64();
    if (!Number.isFinite(x)) damaged('an edited cage position is not finite');
    out[offset + k] = x;
  }
}

function readTriangles(r: ByteReader, count: number, vertices: number, out: Int32Array, offset: number): void {
  for (let k = 0; k < 3 * count; k++) {
    const i = r.varint();
    if (i >= vertices) damaged('an edited cage triangle names a vertex that does not exist');
    out[offset + k] = i;
  }
}

function rebuild(base: CageGeometryRef, edit: EncodedCageEdit): CageGeometryRef {
  const r = new ByteReader(edit.body);
  if (edit.form === 'cage') {
    const n = r.varint();
    if (n < 4 || n > MAX_SHARE_CAGE_VERTICES) damaged(`the edited cage has ${n} vertices`);
    const positions = new Float64Array(3 * n);
    readPositions(r, n, positions, 0);
    const m = r.varint();
    if (m < 4 || m > MAX_SHARE_CAGE_TRIANGLES) damaged(`the edited cage has ${m} triangles`);
    const triangles = new Int32Array(3 * m);
    readTriangles(r, m, n, triangles, 0);
    if (!r.done()) damaged('there is unexpected data after the edited cage');
    return { positions, triangles };
  }
  const nBase = r.varint(), mBase = r.varint();
  if (nBase !== base.positions.length / 3 || mBase !== base.triangles.length / 3)
    fail(`the link edits a cage of ${nBase} vertices and ${mBase} triangles, but this cage has ${base.positions.length / 3} and ${base.triangles.length / 3}`);
  const removed = new Set(readAscending(r, nBase, 'vertices'));
  const added = r.varint();
  const kept = nBase - removed.size;
  if (kept + added > MAX_SHARE_CAGE_VERTICES) damaged('the edited cage has too many vertices');
  const n = kept + added;
  const positions = new Float64Array(3 * n);
  const map = new Int32Array(nBase).fill(-1);
  for (let b = 0, i = 0; b < nBase; b++) {
    if (removed.has(b)) continue;
    map[b] = i;
    positions.set(base.positions.subarray(3 * b, 3 * b + 3), 3 * i);
    i++;
  }
  for (let i = 0; i < kept;) {
    const still = r.varint();
    if (i + still > kept) damaged('the moved vertex runs do not add up');
    i += still;
    if (i === kept) break;
    const run = r.varint();
    if (run === 0 || i + run > kept) damaged('the moved vertex runs do not add up');
    readPositions(r, run, positions, 3 * i);
    i += run;
  }
  readPositions(r, added, positions, 3 * kept);
  const removedTriangles = new Set(readAscending(r, mBase, 'triangles'));
  const newTriangles = r.varint();
  const keptTriangles = mBase - removedTriangles.size;
  if (keptTriangles + newTriangles > MAX_SHARE_CAGE_TRIANGLES) damaged('the edited cage has too many triangles');
  const triangles = new Int32Array(3 * (keptTriangles + newTriangles));
  let u = 0;
  for (let t = 0; t < mBase; t++) {
    if (removedTriangles.has(t)) continue;
    for (let k = 0; k < 3; k++) {
      const v = map[base.triangles[3 * t + k]];
      if (v < 0) damaged('a kept triangle uses a removed vertex');
      triangles[3 * u + k] = v;
    }
    u++;
  }
  readTriangles(r, newTriangles, n, triangles, 3 * u);
  if (!r.done()) damaged('there is unexpected data after the cage edits');
  return { positions, triangles };
}

/**
 * The edited cage a link carries, rebuilt on the receiver's base cage and checked against the
 * fingerprint.
 * @throws ShareLinkError when the base cage does not fit or the result differs from the sender's
 */
export async function applyCageEdit(base: CageGeometryRef, edit: EncodedCageEdit): Promise<CageGeometryRef & { keptVertices: Int32Array }> {
  const cage = rebuild(base, edit);
  const fingerprint = await cageFingerprint(cage);
  if (!fingerprint.every((b, i) => b === edit.fingerprint[i]))
    fail('the edited cage in the link does not come out as it was made (the cage it was edited from differs here)');
  return { ...cage, keptVertices: keptOf(base, cage, edit) };
}

/** Which base vertex each leading vertex of the rebuilt cage is (none for the cage form). */
function keptOf(base: CageGeometryRef, _cage: CageGeometryRef, edit: EncodedCageEdit): Int32Array {
  if (edit.form === 'cage') return new Int32Array(0);
  const r = new ByteReader(edit.body);
  const nBase = r.varint();
  r.varint();
  const removed = new Set(readAscending(r, nBase, 'vertices'));
  const out: number[] = [];
  for (let b = 0; b < base.positions.length / 3; b++) if (!removed.has(b)) out.push(b);
  return Int32Array.from(out);
}
