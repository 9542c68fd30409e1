// A glTF as a modelling tool writes one, built with gltf-transform for the tests: a rotated root
// node with a translated child and a camera; the child's mesh has two primitives (two boxes side
// by side), the first with a base-colour texture (a 2×2 PNG: red, green, blue, yellow texels,
// nearest filtering) and vertex colours (COLOR_0, white, so the texture shows as is), the second
// with a plain magenta material, double-sided. `pngBytes` writes the PNG (zlib from Node).
import { deflateSync, crc32 } from 'node:zlib';
import { Document, NodeIO, type Primitive } from '@gltf-transform/core';
import { ALL_EXTENSIONS } from '@gltf-transform/extensions';

/** A PNG of w×h RGBA pixels. */
export function pngBytes(w: number, h: number, rgba: ArrayLike<number>): Uint8Array {
  const chunk = (type: string, data: Uint8Array) => {
    const out = Buffer.alloc(12 + data.length);
    out.writeUInt32BE(data.length, 0);
    out.write(type, 4, 'latin1');
    Buffer.from(data).copy(out, 8);
    out.writeUInt32BE(crc32(Buffer.concat([Buffer.from(type, 'latin1'), Buffer.from(data)])) >>> 0, 8 + data.length);
    return out;
  };
  const header = Buffer.alloc(13);
  header.writeUInt32BE(w, 0); header.writeUInt32BE(h, 4);
  header[8] = 8; header[9] = 6; // 8 bits, RGBA
  const rows = Buffer.alloc(h * (1 + 4 * w));
  for (let y = 0; y < h; y++) for (let x = 0; x < 4 * w; x++) rows[y * (1 + 4 * w) + 1 + x] = rgba[y * 4 * w + x];
  return new Uint8Array(Buffer.concat([Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]), chunk('IHDR', header), chunk('IDAT', deflateSync(rows)), chunk('IEND', new Uint8Array(0))]));
}

/** The texture: red, green / blue, yellow. */
export const TEXTURE_PNG = pngBytes(2, 2, [255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255]);
export const SECOND_COLOR: [number, number, number, number] = [1, 0, 1, 1];

/** A subdivided box from (x0,y0,z0) to (x1,y1,z1), `n` quads a side, with UVs over each face. */
function box(doc: Document, lo: number[], hi: number[], n: number, colors: boolean): Primitive {
  const positions: number[] = [], uvs: number[] = [], indices: number[] = [];
  const buffer = doc.getRoot().listBuffers()[0];
  for (let axis = 0; axis < 3; axis++) {
    for (const side of [0, 1]) {
      const u = (axis + 1) % 3, v = (axis + 2) % 3;
      const first = positions.length / 3;
      for (let i = 0; i <= n; i++) for (let j = 0; j <= n; j++) {
        const p = [0, 0, 0];
        p[axis] = side ? hi[axis] : lo[axis];
        p[u] = lo[u] + (hi[u] - lo[u]) * (i / n);
        p[v] = lo[v] + (hi[v] - lo[v]) * (j / n);
        positions.push(...p);
        uvs.push(i / n, j / n);
      }
      for (let i = 0; i < n; i++) for (let j = 0; j < n; j++) {
        const a = first + i * (n + 1) + j, b = a + n + 1;
        if (side) indices.push(a, b, a + 1, a + 1, b, b + 1);
        else indices.push(a, a + 1, b, a + 1, b + 1, b);
      }
    }
  }
  const count = positions.length / 3;
  const prim = doc.createPrimitive()
    .setAttribute('POSITION', doc.createAccessor().setType('VEC3').setArray(new Float32Array(positions)).setBuffer(buffer))
    .setAttribute('TEXCOORD_0', doc.createAccessor().setType('VEC2').setArray(new Float32Array(uvs)).setBuffer(buffer))
    .setIndices(doc.createAccessor().setType('SCALAR').setArray(new Uint32Array(indices)).setBuffer(buffer));
  if (colors) prim.setAttribute('COLOR_0', doc.createAccessor().setType('VEC4').setArray(new Float32Array(4 * count).fill(1)).setBuffer(buffer));
  return prim;
}

/** The document (see the top of this file). */
export function texturedDocument(): Document {
  const doc = new Document();
  doc.createBuffer();
  const texture = doc.createTexture('checker').setImage(TEXTURE_PNG).setMimeType('image/png');
  const textured = doc.createMaterial('textured').setBaseColorTexture(texture).setMetallicFactor(0).setRoughnessFactor(1);
  doc.getRoot().listTextures(); // (keeps the texture referenced once)
  textured.getBaseColorTextureInfo()!.setMagFilter(9728).setMinFilter(9728);
  const second = doc.createMaterial('magenta').setBaseColorFactor(SECOND_COLOR).setMetallicFactor(0).setRoughnessFactor(1).setDoubleSided(true);
  const mesh = doc.createMesh('parts')
    .addPrimitive(box(doc, [-1, -0.5, -0.5], [0, 0.5, 0.5], 4, true).setMaterial(textured))
    .addPrimitive(box(doc, [0.2, -0.5, -0.5], [1.2, 0.5, 0.5], 4, false).setMaterial(second));
  const child = doc.createNode('child').setTranslation([0.3, 0, 0]).setMesh(mesh);
  const camera = doc.createCamera('camera').setType('perspective').setYFov(0.8).setZNear(0.1).setZFar(100).setAspectRatio(1.5);
  const cameraNode = doc.createNode('camera node').setTranslation([0, 0, 5]).setCamera(camera);
  const root = doc.createNode('root').setRotation([0, Math.sin(Math.PI / 12), 0, Math.cos(Math.PI / 12)]).addChild(child);
  doc.createScene('scene').addChild(root).addChild(cameraNode);
  doc.getRoot().setDefaultScene(doc.getRoot().listScenes()[0]);
  return doc;
}

export async function texturedGlb(): Promise<Uint8Array> {
  return new NodeIO().registerExtensions(ALL_EXTENSIONS).writeBinary(texturedDocument());
}
