// The MTL reader and the OBJ material runs (web/core/mtl.ts), on text written here.
import { describe, expect, it } from 'vitest';
import { exportMaterialOf, materialRuns, mtllibNames, parseMtl } from '../../web/core/mtl';
import { parseObj } from '../../web/core/obj_parser';

const text = (s: string) => new TextEncoder().encode(s);

describe('MTL', () => {
  it('reads Kd, d / Tr and map_Kd (options skipped, paths kept), ignoring the rest', () => {
    const materials = parseMtl('# made by hand\nKd 0 0 0\nnewmtl skin\nKd 0.8 0.5 0.25\nKs 1 1 1\nmap_Kd -s 2 2 1 -bm 0.5 maps/skin tex.png\n\nnewmtl glass\r\nTr 0.25\r\nnewmtl fog\nd -halo 0.5\nKd 2 -1 0.5\n');
    expect(materials).toEqual([
      { name: 'skin', diffuse: [0.8, 0.5, 0.25], opacity: 1, diffuseMap: 'maps/skin tex.png' },
      { name: 'glass', diffuse: [1, 1, 1], opacity: 0.75 },
      { name: 'fog', diffuse: [1, 0, 0.5], opacity: 0.5 },
    ]);
  });

  it('splits an OBJ\'s triangles where usemtl changes, counting polygons as count − 2 triangles', () => {
    const obj = parseObj('m.obj', text('mtllib a.mtl lib/b.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nf 1 2 3 4\nusemtl red\nf 1 2 5\nf 2 3 5\nusemtl blue\nusemtl green\nf 3 4 5 1\n'));
    expect(mtllibNames(obj)).toEqual(['a.mtl', 'lib/b.mtl']);
    expect(materialRuns(obj)).toEqual([
      { material: '', firstTriangle: 0, triangleCount: 2 },
      { material: 'red', firstTriangle: 2, triangleCount: 2 },
      { material: 'green', firstTriangle: 4, triangleCount: 2 },
    ]);
    expect(materialRuns(obj).reduce((n, r) => n + r.triangleCount, 0)).toBe(obj.triangles.length / 3);
  });

  it('the export material: the one with the most triangles, Kd to linear, its image embedded as given', () => {
    const obj = parseObj('m.obj', text('mtllib Lib.MTL\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nusemtl a\nf 1 2 3\nusemtl b\nf 1 2 3 4\n'));
    const png = new Uint8Array([137, 80, 78, 71, 1, 2, 3]);
    const files = new Map([['lib.mtl', text('newmtl a\nKd 1 0 0\nnewmtl b\nKd 0.5 1 0\nd 0.5\nmap_Kd C:\\\\maps\\\\B.PNG\n')], ['b.png', png]]);
    const m = exportMaterialOf(obj, files)!;
    expect(m.name).toBe('b');
    expect(m.baseColor[0]).toBeCloseTo(0.214, 3); // sRGB 0.5
    expect(m.baseColor.slice(1)).toEqual([1, 0, 0.5]);
    expect(m.image).toEqual({ bytes: png, mimeType: 'image/png' });
    expect(exportMaterialOf(obj, new Map())).toBeUndefined();
  });
});
