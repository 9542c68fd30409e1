// A large, closed, consistently oriented test mesh made on the spot (no big fixture in git).

/** Torus grid as OBJ text: `around` × `tube` vertices, R = 1, r ≈ 0.35, with a wobble so no two rings are congruent. */
export function torusObj(around: number, tube: number): string {
  const lines: string[] = ['# torus made by tests/support/torus.ts'];
  for (let i = 0; i < around; i++) {
    const u = (2 * Math.PI * i) / around;
    for (let j = 0; j < tube; j++) {
      const v = (2 * Math.PI * j) / tube;
      const r = 0.35 * (1 + 0.05 * Math.sin(3 * u + 2 * v));
      const x = (1 + r * Math.cos(v)) * Math.cos(u), y = (1 + r * Math.cos(v)) * Math.sin(u), z = r * Math.sin(v);
      lines.push(`v ${x.toFixed(6)} ${y.toFixed(6)} ${z.toFixed(6)}`);
    }
  }
  const id = (i: number, j: number) => 1 + (i % around) * tube + (j % tube);
  for (let i = 0; i < around; i++)
    for (let j = 0; j < tube; j++) lines.push(`f ${id(i, j)} ${id(i + 1, j)} ${id(i + 1, j + 1)}`, `f ${id(i, j)} ${id(i + 1, j + 1)} ${id(i, j + 1)}`);
  return lines.join('\n') + '\n';
}
