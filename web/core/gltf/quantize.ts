// KHR_mesh_quantization for the compressed export, written here because @gltf-transform/functions
// cannot load in the page (its texture code compiles functions from strings, which the page's
// Content-Security-Policy forbids). Per mesh, with o the centre of its positions' box and s the
// largest of the box's half extents and of the morph targets' |components|:
//   POSITION   q = round((x − o) / s · 32767)   int16 normalized: x = o + s · q / 32767
//   targets    q = round(d / s · 32767)         int16 normalized
//   NORMAL     q = round(n · 127)               int8 normalized (target deltas clamped to [−1, 1])
// so a coordinate moves by at most s / 65534, and the dequantization x = o + s·x̂ goes into the
// node: with the node's T, R, S, the new node is T + R(S ⊙ o), R, S·s, and each child's
// translation and scale are divided back, t_c' = (t_c − o) / s, S_c' = S_c / s, so every other
// node keeps its world transform. Meshes whose nodes are skinned (their transform is not used)
// or have animated translation, rotation or scale (nor children that do) stay float.
import type { Accessor, Document, Mesh, Node } from '@gltf-transform/core';

/** Rotates v by the unit quaternion q = [x, y, z, w]. */
function rotate(q: number[], v: number[]): number[] {
  const [x, y, z, w] = q;
  const tx = 2 * (y * v[2] - z * v[1]), ty = 2 * (z * v[0] - x * v[2]), tz = 2 * (x * v[1] - y * v[0]);
  return [v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx)];
}

/** Whether the mesh can be quantized: its nodes unskinned and not (nor their children) moved by animations. */
function quantizable(document: Document, nodes: Node[]): boolean {
  const moved = new Set<Node>();
  for (const animation of document.getRoot().listAnimations()) {
    for (const channel of animation.listChannels()) {
      const node = channel.getTargetNode();
      if (node && channel.getTargetPath() !== 'weights') moved.add(node);
    }
  }
  return nodes.length > 0 && nodes.every((n) => !n.getSkin() && !moved.has(n) && n.listChildren().every((c) => !moved.has(c)));
}

function floatAttribute(a: Accessor | null): a is Accessor {
  return !!a && a.getComponentType() === 5126 && a.getType() === 'VEC3';
}

function quantized(document: Document, source: Accessor, scale: number, offset: readonly number[], bits: 8 | 16, clamp: boolean): Accessor {
  const max = bits === 16 ? 32767 : 127;
  const n = source.getCount();
  const out = bits === 16 ? new Int16Array(3 * n) : new Int8Array(3 * n);
  const v = [0, 0, 0];
  for (let i = 0; i < n; i++) {
    source.getElement(i, v);
    for (let c = 0; c < 3; c++) {
      let x = (v[c] - offset[c]) / scale;
      if (clamp) x = Math.min(1, Math.max(-1, x));
      out[3 * i + c] = Math.round(x * max);
    }
  }
  return document.createAccessor(source.getName()).setType('VEC3').setArray(out).setNormalized(true).setBuffer(source.getBuffer());
}

/** Swaps an attribute for its quantized copy; the old one goes when nothing else uses it. */
function replace(old: Accessor, next: Accessor, set: (a: Accessor) => void): void {
  set(next);
  if (old.listParents().every((p) => p.propertyType === 'Root')) old.dispose();
}

function quantizeMesh(document: Document, mesh: Mesh, nodes: Node[]): boolean {
  const primitives = mesh.listPrimitives();
  if (!primitives.every((p) => floatAttribute(p.getAttribute('POSITION')) && p.listTargets().every((t) => !t.getAttribute('POSITION') || floatAttribute(t.getAttribute('POSITION'))))) return false;
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  const v = [0, 0, 0];
  let delta = 0;
  for (const p of primitives) {
    const position = p.getAttribute('POSITION')!;
    for (let i = 0; i < position.getCount(); i++) {
      position.getElement(i, v);
      for (let c = 0; c < 3; c++) { lo[c] = Math.min(lo[c], v[c]); hi[c] = Math.max(hi[c], v[c]); }
    }
    for (const t of p.listTargets()) {
      const d = t.getAttribute('POSITION');
      for (let i = 0; d && i < d.getCount(); i++) { d.getElement(i, v); delta = Math.max(delta, Math.abs(v[0]), Math.abs(v[1]), Math.abs(v[2])); }
    }
  }
  const offset = lo.map((l, c) => (l + hi[c]) / 2);
  const scale = Math.max(delta, ...lo.map((l, c) => (hi[c] - l) / 2));
  if (!(scale > 0) || !Number.isFinite(scale)) return false;
  const zero = [0, 0, 0];
  for (const p of primitives) {
    const position = p.getAttribute('POSITION')!;
    replace(position, quantized(document, position, scale, offset, 16, false), (a) => p.setAttribute('POSITION', a));
    const normal = p.getAttribute('NORMAL');
    if (floatAttribute(normal)) replace(normal, quantized(document, normal, 1, zero, 8, true), (a) => p.setAttribute('NORMAL', a));
    for (const t of p.listTargets()) {
      const d = t.getAttribute('POSITION'), dn = t.getAttribute('NORMAL');
      if (d) replace(d, quantized(document, d, scale, zero, 16, false), (a) => t.setAttribute('POSITION', a));
      if (floatAttribute(dn)) replace(dn, quantized(document, dn, 1, zero, 8, true), (a) => t.setAttribute('NORMAL', a));
    }
  }
  for (const node of nodes) {
    const t = node.getTranslation(), r = node.getRotation(), s = node.getScale();
    const moved = rotate(r, [s[0] * offset[0], s[1] * offset[1], s[2] * offset[2]]);
    node.setTranslation([t[0] + moved[0], t[1] + moved[1], t[2] + moved[2]]).setScale([s[0] * scale, s[1] * scale, s[2] * scale]);
    for (const child of node.listChildren()) {
      const ct = child.getTranslation(), cs = child.getScale();
      child.setTranslation([(ct[0] - offset[0]) / scale, (ct[1] - offset[1]) / scale, (ct[2] - offset[2]) / scale]).setScale([cs[0] / scale, cs[1] / scale, cs[2] / scale]);
    }
  }
  return true;
}

/** Quantizes every mesh that can be (see the top of this file); true when any was. */
export function quantizeDocument(document: Document): boolean {
  const root = document.getRoot();
  let any = false;
  for (const mesh of root.listMeshes()) {
    const nodes = root.listNodes().filter((n) => n.getMesh() === mesh);
    if (quantizable(document, nodes) && quantizeMesh(document, mesh, nodes)) any = true;
  }
  return any;
}
