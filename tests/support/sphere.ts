// A closed UV sphere made on the spot (no big fixture in git), the playback bench's mesh.

/** Vertices of uvSphereObj(rings, segments): the rings plus the two poles. */
export function uvSphereVertexCount(rings: number, segments: number): number {
  return rings * segments + 2;
}

/**
 * Unit UV sphere as OBJ text: `rings` latitude rings of `segments` vertices between the two
 * poles, 2 · rings · segments triangles, outward-facing, with a small wobble of the radius so no
 * two rings are congruent. 958 × 1045 gives 1,001,112 vertices, 479 × 525 gives 251,477.
 */
export function uvSphereObj(rings: number, segments: number): string {
  const lines: string[] = ['# UV sphere made by tests/support/sphere.ts'];
  lines.push('v 0 0 1');
  for (let i = 1; i <= rings; i++) {
    const theta = (Math.PI * i) / (rings + 1);
    for (let j = 0; j < segments; j++) {
      const phi = (2 * Math.PI * j) / segments;
      const r = 1 + 0.03 * Math.sin(3 * theta) * Math.cos(2 * phi);
      lines.push(`v ${(r * Math.sin(theta) * Math.cos(phi)).toFixed(6)} ${(r * Math.sin(theta) * Math.sin(phi)).toFixed(6)} ${(r * Math.cos(theta)).toFixed(6)}`);
    }
  }
  lines.push('v 0 0 -1');
  const south = rings * segments + 2;
  const id = (i: number, j: number) => 2 + (i - 1) * segments + (j % segments); // 1-based
  for (let j = 0; j < segments; j++) lines.push(`f 1 ${id(1, j)} ${id(1, j + 1)}`);
  for (let i = 1; i < rings; i++)
    for (let j = 0; j < segments; j++) lines.push(`f ${id(i, j)} ${id(i + 1, j)} ${id(i + 1, j + 1)}`, `f ${id(i, j)} ${id(i + 1, j + 1)} ${id(i, j + 1)}`);
  for (let j = 0; j < segments; j++) lines.push(`f ${south} ${id(rings, j + 1)} ${id(rings, j)}`);
  return lines.join('\n') + '\n';
}
