// Stanford PLY reader: `ascii`, `binary_little_endian` and `binary_big_endian`.
//
// The `vertex` element must have scalar x, y, z properties (any numeric type, any order; other
// properties are skipped by their size). The `face` element must have a list property
// `vertex_indices` or `vertex_index` (any count and index types). Every other element is skipped.
// Polygons are triangulated by polygon_triangulation.ts. Refused with MeshFormatError: a bad
// header, data that ends early, an index out of range, a non-finite coordinate, a face with fewer
// than 3 vertices, no faces.
import { MAX_FACES, MAX_VERTICES, MAX_MESH_FILE_BYTES, MeshFormatError, type MeshReadLimits, type ParsedMesh } from './mesh_types';
import { TextScanner, decodeText } from './text_scanner';
import { overusedVertex, triangulatePolygon } from './polygon_triangulation';

type Format = 'ascii' | 'binary_little_endian' | 'binary_big_endian';
type ScalarType = 'int8' | 'uint8' | 'int16' | 'uint16' | 'int32' | 'uint32' | 'float32' | 'float64';

const typeNames: Record<string, ScalarType> = {
  char: 'int8', int8: 'int8', uchar: 'uint8', uint8: 'uint8',
  short: 'int16', int16: 'int16', ushort: 'uint16', uint16: 'uint16',
  int: 'int32', int32: 'int32', uint: 'uint32', uint32: 'uint32',
  float: 'float32', float32: 'float32', double: 'float64', float64: 'float64',
};
const typeSize: Record<ScalarType, number> = {
  int8: 1, uint8: 1, int16: 2, uint16: 2, int32: 4, uint32: 4, float32: 4, float64: 8,
};

interface Property {
  name: string;
  type: ScalarType;
  /** For list properties: the type of the count. */
  countType?: ScalarType;
}
interface Element {
  name: string;
  count: number;
  properties: Property[];
}
interface Header {
  format: Format;
  elements: Element[];
  /** Offset of the first data byte. */
  dataStart: number;
  /** Number of header lines (the data of an ASCII file starts on the next line). */
  lines: number;
}

/** Reads the header, refusing anything not understood. */
function readHeader(name: string, bytes: Uint8Array): Header {
  const limit = Math.min(bytes.length, 1 << 20);
  let p = 0, lineNo = 0;
  let format: Format | undefined;
  const elements: Element[] = [];
  for (;;) {
    if (p >= limit) throw new MeshFormatError(name, "bad PLY header: no 'end_header' line");
    let e = p;
    while (e < limit && bytes[e] !== 10 && bytes[e] !== 13) e++;
    if (e >= limit) throw new MeshFormatError(name, "bad PLY header: no 'end_header' line");
    lineNo++;
    const text = decodeText(bytes.subarray(p, e)).trim();
    p = e + (bytes[e] === 13 && bytes[e + 1] === 10 ? 2 : 1);
    const words = text.split(/\s+/);
    const bad = (why: string): never => { throw new MeshFormatError(name, 'bad PLY header: ' + why, lineNo); };
    if (lineNo === 1) {
      if (text !== 'ply') bad("the file does not start with 'ply'");
      continue;
    }
    switch (words[0]) {
      case '':
      case 'comment':
      case 'obj_info':
        break;
      case 'format':
        if (words[1] !== 'ascii' && words[1] !== 'binary_little_endian' && words[1] !== 'binary_big_endian') {
          bad(`unknown format '${words[1] ?? ''}' (expected ascii, binary_little_endian or binary_big_endian)`);
        }
        if (words[2] !== '1.0') bad(`unsupported version '${words[2] ?? ''}' (expected 1.0)`);
        format = words[1] as Format;
        break;
      case 'element': {
        if (words.length !== 3 || !/^\d{1,10}$/.test(words[2])) bad(`cannot read '${text}' (expected: element <name> <count>)`);
        elements.push({ name: words[1], count: Number(words[2]), properties: [] });
        break;
      }
      case 'property': {
        const element = elements[elements.length - 1];
        if (!element) bad(`'${text}' comes before any element`);
        if (words[1] === 'list') {
          const countType = typeNames[words[2]], type = typeNames[words[3]];
          if (words.length !== 5 || !countType || !type) {
            bad(`cannot read '${text}' (expected: property list <count type> <index type> <name>)`);
          }
          if (countType === 'float32' || countType === 'float64') bad(`a list count cannot be of type ${words[2]}`);
          element.properties.push({ name: words[4], type, countType });
        } else {
          const type = typeNames[words[1]];
          if (words.length !== 3 || !type) bad(`unknown property type in '${text}'`);
          element.properties.push({ name: words[2], type });
        }
        break;
      }
      case 'end_header':
        if (!format) bad("no 'format' line before 'end_header'");
        return { format: format!, elements, dataStart: p, lines: lineNo };
      default:
        bad(`unknown header line '${text.slice(0, 40)}'`);
    }
  }
}

/** Reads scalars from binary data, refusing reads past the end. */
class BinaryReader {
  private readonly view: DataView;
  pos: number;
  constructor(
    bytes: Uint8Array,
    start: number,
    private readonly little: boolean,
    private readonly truncated: () => never,
  ) {
    this.view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
    this.pos = start;
  }
  skip(bytes: number): void {
    if (this.pos + bytes > this.view.byteLength) this.truncated();
    this.pos += bytes;
  }
  remaining(): number {
    return this.view.byteLength - this.pos;
  }
  read(type: ScalarType): number {
    const size = typeSize[type], p = this.pos, v = this.view;
    if (p + size > v.byteLength) this.truncated();
    this.pos = p + size;
    switch (type) {
      case 'int8': return v.getInt8(p);
      case 'uint8': return v.getUint8(p);
      case 'int16': return v.getInt16(p, this.little);
      case 'uint16': return v.getUint16(p, this.little);
      case 'int32': return v.getInt32(p, this.little);
      case 'uint32': return v.getUint32(p, this.little);
      case 'float32': return v.getFloat32(p, this.little);
      case 'float64': return v.getFloat64(p, this.little);
    }
  }
}

/** Where the parts of the mesh sit in the vertex and face elements. */
interface Layout {
  vertex: Element;
  xyz: [number, number, number];
  face?: Element;
  faceList: number;
}

function findLayout(name: string, elements: Element[], maxVertices: number, maxFaces: number): Layout {
  const vertex = elements.find((e) => e.name === 'vertex');
  if (!vertex) throw new MeshFormatError(name, "bad PLY header: no 'vertex' element");
  const xyz = ['x', 'y', 'z'].map((axis) => {
    const i = vertex.properties.findIndex((p) => p.name === axis);
    if (i < 0) throw new MeshFormatError(name, `bad PLY header: the vertex element has no '${axis}' property`);
    if (vertex.properties[i].countType) throw new MeshFormatError(name, `bad PLY header: vertex '${axis}' is a list`);
    return i;
  }) as [number, number, number];
  if (vertex.count > maxVertices) {
    throw new MeshFormatError(name, `the mesh has ${vertex.count.toLocaleString('en-US')} vertices, more than the limit of ${maxVertices.toLocaleString('en-US')}`);
  }
  const face = elements.find((e) => e.name === 'face');
  let faceList = -1;
  if (face) {
    faceList = face.properties.findIndex((p) => (p.name === 'vertex_indices' || p.name === 'vertex_index') && p.countType);
    if (faceList < 0) throw new MeshFormatError(name, "bad PLY header: the face element has no 'vertex_indices' list");
    const indexType = face.properties[faceList].type;
    if (indexType === 'float32' || indexType === 'float64') {
      throw new MeshFormatError(name, `bad PLY header: face vertex indices cannot be of type ${indexType}`);
    }
    if (face.count > maxFaces) {
      throw new MeshFormatError(name, `the mesh has ${face.count.toLocaleString('en-US')} faces, more than the limit of ${maxFaces.toLocaleString('en-US')}`);
    }
  }
  return { vertex, xyz, face, faceList };
}

/** Collected data: positions and polygons (corner list with offsets). */
interface Collected {
  positions: Float64Array;
  offsets: Int32Array;
  corners: Int32Array;
}

/** Grows an Int32Array to hold at least `need` items. */
function ensure(a: Int32Array<ArrayBuffer>, need: number): Int32Array<ArrayBuffer> {
  if (need <= a.length) return a;
  const b = new Int32Array(Math.max(need, 2 * a.length));
  b.set(a);
  return b;
}

function readBinary(name: string, bytes: Uint8Array, header: Header, layout: Layout): Collected {
  let where = '';
  const reader = new BinaryReader(bytes, header.dataStart, header.format === 'binary_little_endian', () => {
    throw new MeshFormatError(name, `the binary data ends early (in ${where})`);
  });
  const { vertex, xyz, face, faceList } = layout;
  const positions = new Float64Array(3 * vertex.count);
  let offsets = new Int32Array(1), corners: Int32Array<ArrayBuffer> = new Int32Array(0), cornerCount = 0;
  for (const element of header.elements) {
    // A row is at least its scalars plus its list counts: refuse impossible counts before allocating.
    let minRow = 0;
    for (const p of element.properties) minRow += typeSize[p.countType ?? p.type];
    if (element.count * minRow > reader.remaining()) {
      throw new MeshFormatError(name, `the binary data ends early: ${element.count} ${element.name} records need at least ${element.count * minRow} bytes, ${reader.remaining()} are left`);
    }
    if (element === face) {
      offsets = new Int32Array(element.count + 1);
      corners = new Int32Array(3 * element.count);
    }
    for (let r = 0; r < element.count; r++) {
      where = `${element.name} ${r + 1} of ${element.count}`;
      const props = element.properties;
      for (let k = 0; k < props.length; k++) {
        const p = props[k];
        if (p.countType) {
          const n = reader.read(p.countType);
          if (n < 0) throw new MeshFormatError(name, `negative list length ${n} (in ${where})`);
          if (n * typeSize[p.type] > reader.remaining()) throw new MeshFormatError(name, `the binary data ends early (in ${where})`);
          if (element === face && k === faceList) {
            corners = ensure(corners, cornerCount + n);
            for (let i = 0; i < n; i++) corners[cornerCount++] = reader.read(p.type);
          } else {
            reader.skip(n * typeSize[p.type]);
          }
        } else if (element === vertex) {
          const value = reader.read(p.type);
          const axis = k === xyz[0] ? 0 : k === xyz[1] ? 1 : k === xyz[2] ? 2 : -1;
          if (axis >= 0) positions[3 * r + axis] = value;
        } else {
          reader.skip(typeSize[p.type]);
        }
      }
      if (element === face) offsets[r + 1] = cornerCount;
    }
  }
  return { positions, offsets, corners: corners.subarray(0, cornerCount) };
}

function readAscii(name: string, bytes: Uint8Array, header: Header, layout: Layout): Collected {
  const s = new TextScanner(name, bytes, header.dataStart);
  s.line = header.lines + 1;
  const { vertex, xyz, face, faceList } = layout;
  let where = '';
  const next = (): void => {
    for (;;) {
      s.skipBlanks();
      if (!s.atLineEnd()) return;
      if (s.eof()) throw new MeshFormatError(name, `the file ends early (in ${where})`);
      s.endLine();
    }
  };
  const integer = (what: string): number => {
    next();
    const value = s.readNumber(what);
    if (!Number.isInteger(value)) s.fail(`the ${what} '${value}' is not an integer`);
    return value;
  };
  if (vertex.count > bytes.length / 2) {
    throw new MeshFormatError(name, `the file ends early: the header declares ${vertex.count} vertices, more than the data could hold`);
  }
  const positions = new Float64Array(3 * vertex.count);
  let offsets = new Int32Array(1), corners: Int32Array<ArrayBuffer> = new Int32Array(0), cornerCount = 0;
  for (const element of header.elements) {
    if (element.count > bytes.length / 2) {
      throw new MeshFormatError(name, `the file ends early: the header declares ${element.count} ${element.name} records, more than the data could hold`);
    }
    if (element === face) {
      offsets = new Int32Array(element.count + 1);
      corners = new Int32Array(3 * element.count);
    }
    for (let r = 0; r < element.count; r++) {
      where = `${element.name} ${r + 1} of ${element.count}`;
      const props = element.properties;
      for (let k = 0; k < props.length; k++) {
        const p = props[k];
        if (p.countType) {
          const n = integer('list count');
          if (n < 0) s.fail(`negative list count ${n}`);
          if (n > (bytes.length - s.pos) / 2 + 1) throw new MeshFormatError(name, `the file ends early (in ${where}, a list of ${n} values)`);
          const isFace = element === face && k === faceList;
          if (isFace) corners = ensure(corners, cornerCount + n);
          for (let i = 0; i < n; i++) {
            if (isFace) {
              const index = integer('vertex index');
              if (index < 0 || index >= vertex.count) {
                s.fail(`vertex index ${index} out of range (the file has ${vertex.count} vertices; PLY indices start at 0)`);
              }
              corners[cornerCount++] = index;
            }
            else { next(); s.readNumber(p.name); }
          }
        } else {
          next();
          const value = s.readNumber(element === vertex ? 'coordinate' : p.name);
          if (element === vertex) {
            const axis = k === xyz[0] ? 0 : k === xyz[1] ? 1 : k === xyz[2] ? 2 : -1;
            if (axis >= 0) positions[3 * r + axis] = value;
          }
        }
      }
      if (element === face) offsets[r + 1] = cornerCount;
    }
  }
  return { positions, offsets, corners: corners.subarray(0, cornerCount) };
}

/**
 * Reads a PLY file.
 * @param[in] name   file name, used in error messages
 * @param[in] bytes   the whole file
 * @param[in] limits  optional lower vertex / face limits (defaults MAX_VERTICES, MAX_FACES)
 * @returns positions and triangles (polygons triangulated); no `obj` records
 * @throws MeshFormatError naming the file and the reason
 */
export function parsePly(name: string, bytes: Uint8Array, limits: MeshReadLimits = {}): ParsedMesh {
  if (bytes.length > MAX_MESH_FILE_BYTES) {
    throw new MeshFormatError(name, `the file is ${(bytes.length / 1048576).toFixed(1)} MiB, more than the ${MAX_MESH_FILE_BYTES / 1048576} MiB limit`);
  }
  if (bytes.length === 0) throw new MeshFormatError(name, 'the file is empty (0 bytes)');
  const header = readHeader(name, bytes);
  const layout = findLayout(name, header.elements,
    Math.min(limits.maxVertices ?? MAX_VERTICES, MAX_VERTICES), Math.min(limits.maxFaces ?? MAX_FACES, MAX_FACES));
  const { positions, offsets, corners } =
    header.format === 'ascii' ? readAscii(name, bytes, header, layout) : readBinary(name, bytes, header, layout);
  const vertexCount = layout.vertex.count;
  for (let i = 0; i < positions.length; i++) {
    if (!Number.isFinite(positions[i])) {
      throw new MeshFormatError(name, `vertex ${Math.floor(i / 3) + 1} has a non-finite coordinate (${positions[i]})`);
    }
  }
  const faceCount = layout.face?.count ?? 0;
  if (faceCount === 0) throw new MeshFormatError(name, `the file has no faces (${vertexCount} points only)`);
  let triangleCount = 0;
  for (let f = 0; f < faceCount; f++) {
    const n = offsets[f + 1] - offsets[f];
    if (n < 3) throw new MeshFormatError(name, `face ${f + 1} has ${n} vertices (a face needs at least 3)`);
    for (let c = offsets[f]; c < offsets[f + 1]; c++) {
      if (corners[c] < 0 || corners[c] >= vertexCount) {
        throw new MeshFormatError(name, `face ${f + 1} uses vertex index ${corners[c]}, out of range (the file has ${vertexCount} vertices; PLY indices start at 0)`);
      }
    }
    const overused = overusedVertex(corners, offsets[f], n);
    if (overused >= 0) throw new MeshFormatError(name, `face ${f + 1} visits vertex ${overused} more than twice (not a polygon)`);
    triangleCount += n - 2;
  }
  const triangles = new Int32Array(3 * triangleCount);
  for (let f = 0, t = 0; f < faceCount; f++) {
    t += 3 * triangulatePolygon(positions, corners, offsets[f], offsets[f + 1] - offsets[f], triangles, t);
  }
  return { name, positions, triangles, polygonCount: faceCount };
}
