// The worker request loop's outputs (worker_protocol.ts BlockOutput): a bind asked to write its
// block gets it written, point-major, at the given offset through the scope, and answers with an
// empty block, the next such block laid in the same buffer; a scope that cannot write outputs
// (the browser's) answers with an error.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { serveCoreRequests, type WorkerScope } from '../../web/core/core_worker_loop';
import type { CoreReply, CoreRequest } from '../../web/core/worker_protocol';
import { computeWeights } from '../../web/core/mvc';
import { parseObj } from '../../web/core/obj_parser';
import { fixturePath, loadCoreForTests } from './support/load_core';

function loop(writeOutput?: WorkerScope['writeOutput']) {
  const replies: CoreReply[] = [];
  let answered: () => void = () => undefined;
  const scope: WorkerScope = {
    onmessage: null,
    postMessage: (reply) => {
      replies.push(reply);
      if (reply.type !== 'progress') answered();
    },
    close: () => undefined,
    writeOutput,
  };
  serveCoreRequests(scope, loadCoreForTests);
  const send = (request: CoreRequest) =>
    new Promise<CoreReply>((resolve) => {
      answered = () => resolve(replies[replies.length - 1]);
      scope.onmessage!({ data: request });
    });
  return send;
}

describe('core worker loop outputs', async () => {
  const cage = parseObj('cage.obj', readFileSync(fixturePath('spot_cage200.obj')));
  const mesh = parseObj('spot.obj', readFileSync(fixturePath('spot.obj')));
  const points = mesh.positions.slice(0, 3 * 37);
  const request = (output?: { handle: number; byteOffset: number }): CoreRequest => ({
    type: 'mvc', id: 7, points: points.slice(), cageVertices: cage.positions.slice(), cageTriangles: cage.triangles.slice(), order: 'point-major', output,
  });

  it('writes the point-major block at the offset and answers with an empty block', async () => {
    const writes: { handle: number; bytes: Uint8Array; byteOffset: number }[] = [];
    const send = loop(async (handle, bytes, byteOffset) => void writes.push({ handle, bytes: bytes.slice(), byteOffset }));
    const reply = await send(request({ handle: 5, byteOffset: 4096 }));
    expect(reply).toMatchObject({ type: 'result', id: 7 });
    expect((reply as { value: Float32Array }).value.length).toBe(0);
    expect(writes.map((w) => [w.handle, w.byteOffset])).toEqual([[5, 4096]]);
    const written = new Float32Array(writes[0].bytes.buffer);
    const C = cage.positions.length / 3;
    const elementMajor = computeWeights(await loadCoreForTests(), points, cage.positions, cage.triangles);
    expect(written.length).toBe(37 * C);
    for (let p = 0; p < 37; p++) for (let c = 0; c < C; c++) expect(written[p * C + c]).toBe(elementMajor[c * 37 + p]);
  });

  it('lays the next written block in the buffer of one already written (no new memory per chunk), each block still its own points', async () => {
    const writes: { buffer: ArrayBufferLike; values: Float32Array }[] = [];
    const send = loop(async (_handle, bytes) => void writes.push({ buffer: bytes.buffer, values: new Float32Array(bytes.buffer, bytes.byteOffset, bytes.byteLength / 4).slice() }));
    const core = await loadCoreForTests();
    const C = cage.positions.length / 3;
    for (let k = 0; k < 3; k++) {
      const part = mesh.positions.slice(3 * 37 * k, 3 * 37 * (k + 1));
      await send({ type: 'mvc', id: k, points: part.slice(), cageVertices: cage.positions.slice(), cageTriangles: cage.triangles.slice(), order: 'point-major', output: { handle: 5, byteOffset: 0 } });
      expect(writes[k].values).toEqual(computeWeights(core, part, cage.positions, cage.triangles, 'point-major'));
      expect(writes[k].values.length).toBe(37 * C);
    }
    expect(writes[1].buffer).toBe(writes[0].buffer);
    expect(writes[2].buffer).toBe(writes[0].buffer);
  });

  it('answers with an error when the scope cannot write outputs, and with the block when none is asked for', async () => {
    const send = loop();
    const refused = await send(request({ handle: 5, byteOffset: 0 }));
    expect(refused).toMatchObject({ type: 'error', id: 7, fatal: false });
    expect((refused as { message: string }).message).toMatch(/cannot write to an output/);
    const block = await send(request());
    expect((block as { value: Float32Array }).value.length).toBe(37 * (cage.positions.length / 3));
  });
});
