// A seeded mutation fuzzer for mesh files: from one valid file and a seed it makes a damaged
// copy, the way files get damaged or hand-edited: bytes flipped, the file cut short, a range
// deleted or repeated, random bytes inserted; in text formats (OBJ, PLY, OFF) a number changed
// (counts in headers, indices in faces, coordinates) or a line deleted or repeated; in GLB a
// length or type field of the header or a chunk changed; in glTF JSON (a .gltf, or a GLB's
// JSON chunk) a field deleted or given a value of another type or size. The same (file, seed)
// always gives the same bytes (mulberry32), so a failure names a reproducible case.
export type SeedKind = 'text' | 'glb' | 'gltf';

export interface Mutation {
  bytes: Uint8Array;
  /** What was done, for messages: "changed number 12 to -1; flipped 2 bits". */
  what: string;
}

export function mulberry32(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

type Random = () => number;
type Operator = (bytes: Uint8Array, random: Random) => Mutation;

const int = (random: Random, n: number) => Math.floor(random() * n);
const pick = <T>(random: Random, items: readonly T[]): T => items[int(random, items.length)];

/** Numbers that break readers: zero, negative, off by one, huge, not a number, fractional. */
function oddNumber(random: Random, original: number): string {
  return pick(random, [
    '0', '-1', String(original + 1), String(original - 1), String(original * 2 + 7), '4294967296', '99999999999',
    '1e309', '-1e309', 'NaN', 'nan', '1.5', '-0', '', String(-original), '0x10', '1e-320',
  ]);
}

const flipBits: Operator = (bytes, random) => {
  const out = bytes.slice();
  const n = 1 + int(random, 4);
  for (let k = 0; k < n && out.length; k++) out[int(random, out.length)] ^= 1 << int(random, 8);
  return { bytes: out, what: `flipped ${n} bits` };
};

const truncate: Operator = (bytes, random) => {
  const at = int(random, bytes.length);
  return { bytes: bytes.slice(0, at), what: `cut at byte ${at} of ${bytes.length}` };
};

const deleteRange: Operator = (bytes, random) => {
  const at = int(random, bytes.length), length = 1 + int(random, 64);
  return { bytes: new Uint8Array([...bytes.subarray(0, at), ...bytes.subarray(at + length)]), what: `deleted ${length} bytes at ${at}` };
};

const repeatRange: Operator = (bytes, random) => {
  const at = int(random, bytes.length), length = 1 + int(random, 64);
  const range = bytes.subarray(at, at + length);
  return { bytes: new Uint8Array([...bytes.subarray(0, at + length), ...range, ...bytes.subarray(at + length)]), what: `repeated ${range.length} bytes at ${at}` };
};

const insertBytes: Operator = (bytes, random) => {
  const at = int(random, bytes.length + 1), length = 1 + int(random, 8);
  const junk = Array.from({ length }, () => int(random, 256));
  return { bytes: new Uint8Array([...bytes.subarray(0, at), ...junk, ...bytes.subarray(at)]), what: `inserted ${length} random bytes at ${at}` };
};

const latin1 = (bytes: Uint8Array) => Array.from(bytes, (b) => String.fromCharCode(b)).join('');
const fromLatin1 = (text: string) => Uint8Array.from(text, (c) => c.charCodeAt(0) & 0xff);

/** A number of the text replaced; `header` prefers the counts (PLY 'element' lines, OFF's count line, OBJ faces). */
function changeNumber(header: boolean): Operator {
  return (bytes, random) => {
    const text = latin1(bytes);
    const numbers = [...text.matchAll(/-?\d+(\.\d+)?([eE][-+]?\d+)?/g)];
    if (numbers.length === 0) return flipBits(bytes, random);
    let chosen = pick(random, numbers);
    if (header) {
      const counts = [...text.matchAll(/element \w+ (\d+)|^(?:\s*\d+\s+){1,2}\d+\s*$|^f .*$/gm)].slice(0, 200);
      const line = counts.length ? pick(random, counts) : null;
      const inside = line ? numbers.filter((m) => m.index! >= line.index! && m.index! < line.index! + line[0].length) : [];
      if (inside.length) chosen = pick(random, inside);
    }
    const value = oddNumber(random, Number(chosen[0]));
    const at = chosen.index!;
    return { bytes: fromLatin1(text.slice(0, at) + value + text.slice(at + chosen[0].length)), what: `changed number ${chosen[0]} at ${at} to '${value}'` };
  };
}

function lineEdit(kind: 'delete' | 'repeat'): Operator {
  return (bytes, random) => {
    const lines = latin1(bytes).split('\n');
    const at = int(random, lines.length);
    if (kind === 'delete') lines.splice(at, 1);
    else lines.splice(at, 0, lines[at]);
    return { bytes: fromLatin1(lines.join('\n')), what: `${kind === 'delete' ? 'deleted' : 'repeated'} line ${at + 1}` };
  };
}

/** The GLB's chunks: [offset of the chunk header, length, type]. */
function glbChunks(bytes: Uint8Array): { at: number; length: number; type: number }[] {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const chunks = [];
  for (let at = 12; at + 8 <= bytes.length; ) {
    const length = view.getUint32(at, true);
    chunks.push({ at, length, type: view.getUint32(at + 4, true) });
    at += 8 + length;
  }
  return chunks;
}

const glbField: Operator = (bytes, random) => {
  const out = bytes.slice();
  const view = new DataView(out.buffer);
  const chunks = glbChunks(bytes);
  const fields = [{ at: 4, name: 'version' }, { at: 8, name: 'total length' }];
  chunks.forEach((c, i) => fields.push({ at: c.at, name: `chunk ${i} length` }, { at: c.at + 4, name: `chunk ${i} type` }));
  const field = pick(random, fields);
  const old = view.getUint32(field.at, true);
  const value = pick(random, [0, 1, old + 4, Math.max(0, old - 4), old * 2, 0xffffffff, 0x7fffffff, int(random, 2 ** 32), 0x004e4942, 0x4e4f534a]) >>> 0;
  view.setUint32(field.at, value, true);
  return { bytes: out, what: `GLB ${field.name} ${old} set to ${value}` };
};

type Json = null | boolean | number | string | Json[] | { [key: string]: Json };

/** Every place in the JSON tree: its parent and key. */
function places(root: Json): { parent: Json[] | { [key: string]: Json }; key: string | number }[] {
  const out: { parent: Json[] | { [key: string]: Json }; key: string | number }[] = [];
  const walk = (node: Json) => {
    if (Array.isArray(node)) node.forEach((child, i) => (out.push({ parent: node, key: i }), walk(child)));
    else if (node && typeof node === 'object') for (const [key, child] of Object.entries(node)) out.push({ parent: node, key }), walk(child);
  };
  walk(root);
  return out;
}

/** One field of the JSON deleted or retyped; the result re-encoded. */
function mutateJson(json: Json, random: Random): string {
  const all = places(json);
  if (all.length === 0) return 'nothing to change';
  const { parent, key } = pick(random, all);
  const old = JSON.stringify((parent as Record<string | number, Json>)[key])?.slice(0, 40);
  if (random() < 0.4) {
    if (Array.isArray(parent)) parent.splice(key as number, 1);
    else delete parent[key as string];
    return `deleted ${key} (was ${old})`;
  }
  const values: Json[] = [null, 'x', -1, 0, 1.5, 1e9, 4294967296, [], {}, true, [0], { a: 1 }, '0', -0.5, 2 ** 53];
  const value = pick(random, values);
  (parent as Record<string | number, Json>)[key] = value;
  return `set ${key} (was ${old}) to ${JSON.stringify(value)}`;
}

const glbJson: Operator = (bytes, random) => {
  const chunks = glbChunks(bytes);
  const first = chunks[0];
  if (!first) return flipBits(bytes, random);
  const text = new TextDecoder().decode(bytes.subarray(first.at + 8, first.at + 8 + first.length));
  const json = JSON.parse(text) as Json;
  const what = mutateJson(json, random);
  let encoded = new TextEncoder().encode(JSON.stringify(json));
  const padded = new Uint8Array(Math.ceil(encoded.length / 4) * 4).fill(0x20);
  padded.set(encoded);
  encoded = padded;
  const rest = bytes.subarray(first.at + 8 + first.length);
  const out = new Uint8Array(20 + encoded.length + rest.length);
  const view = new DataView(out.buffer);
  out.set(bytes.subarray(0, 12));
  view.setUint32(8, out.length, true);
  view.setUint32(12, encoded.length, true);
  view.setUint32(16, first.type, true);
  out.set(encoded, 20);
  out.set(rest, 20 + encoded.length);
  return { bytes: out, what: 'GLB JSON: ' + what };
};

const gltfJson: Operator = (bytes, random) => {
  const json = JSON.parse(new TextDecoder().decode(bytes)) as Json;
  const what = mutateJson(json, random);
  return { bytes: new TextEncoder().encode(JSON.stringify(json)), what: 'glTF JSON: ' + what };
};

const GENERIC = [flipBits, truncate, deleteRange, repeatRange, insertBytes];
const OPERATORS: Record<SeedKind, Operator[]> = {
  text: [...GENERIC, changeNumber(false), changeNumber(true), changeNumber(true), lineEdit('delete'), lineEdit('repeat')],
  glb: [...GENERIC, glbField, glbField, glbJson, glbJson, glbJson],
  gltf: [...GENERIC, gltfJson, gltfJson, gltfJson, changeNumber(false)],
};

export function seedKind(name: string): SeedKind {
  return name.endsWith('.glb') ? 'glb' : name.endsWith('.gltf') ? 'gltf' : 'text';
}

/** The damaged copy number `seed` of `bytes`: one operator, or two in a row (a third of the time). */
export function mutate(bytes: Uint8Array, kind: SeedKind, seed: number): Mutation {
  const random = mulberry32(seed);
  const operators = OPERATORS[kind];
  const first = pick(random, operators)(bytes, random);
  if (random() >= 1 / 3) return first;
  // The second operator sees the first's output; a JSON operator may no longer parse it.
  const second = pick(random, GENERIC)(first.bytes, random);
  return { bytes: second.bytes, what: `${first.what}; ${second.what}` };
}
