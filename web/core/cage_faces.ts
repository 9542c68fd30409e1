// The faces around each cage vertex, for the Green interpolators' drags: a face's ψ term
// changes only when one of its corners moves, so a moved() frame reads the ψ rows of the faces
// around the moved vertices and no others. Built once (CSR over the T×3 corners); gathering
// allocates nothing.
export class CageFaces {
  /** faceList[faceStart[v] .. faceStart[v + 1]) are the faces with corner v. */
  private readonly faceStart: Int32Array;
  private readonly faceList: Int32Array;
  private readonly seen: Uint8Array;

  constructor(cageVertexCount: number, cageTriangles: Int32Array) {
    const c = cageVertexCount, t = cageTriangles.length / 3;
    this.faceStart = new Int32Array(c + 1);
    for (const v of cageTriangles) this.faceStart[v + 1]++;
    for (let v = 0; v < c; v++) this.faceStart[v + 1] += this.faceStart[v];
    this.faceList = new Int32Array(3 * t);
    const fill = this.faceStart.slice(0, c);
    for (let f = 0; f < t; f++) for (let k = 0; k < 3; k++) this.faceList[fill[cageTriangles[3 * f + k]]++] = f;
    this.seen = new Uint8Array(t);
  }

  /**
   * Writes the distinct faces with a corner among vertices[0 .. count) into `faces` (T long at
   * least), in the order first met.
   * @returns how many faces
   */
  around(vertices: Int32Array, count: number, faces: Int32Array): number {
    let found = 0;
    for (let j = 0; j < count; j++) {
      const v = vertices[j];
      for (let k = this.faceStart[v]; k < this.faceStart[v + 1]; k++) {
        const f = this.faceList[k];
        if (this.seen[f]) continue;
        this.seen[f] = 1;
        faces[found++] = f;
      }
    }
    for (let j = 0; j < found; j++) this.seen[faces[j]] = 0;
    return found;
  }
}
