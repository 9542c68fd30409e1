import { describe, expect, it } from 'vitest';
import { readdirSync } from 'node:fs';
import { UpAxisMemory, axisVector, guessUpAxis, nearestAxis } from '../../web/app/up_axis';
import { readMeshFile } from '../support/read_mesh';
import { fixturePath } from './support/load_core';

describe('up axis', () => {
  it('shows the Z-up man upright and every other fixture mesh Y-up', () => {
    const meshes = readdirSync(fixturePath('')).filter((f) => f.endsWith('.obj') && !f.includes('cage'));
    expect(meshes).toContain('man.obj');
    for (const name of meshes) {
      const mesh = readMeshFile(fixturePath(name));
      expect(guessUpAxis(mesh.positions, name), name).toBe(name === 'man.obj' ? 'z' : 'y');
    }
  });

  it('follows the figure, not its coordinates: the man turned Y-up is guessed Y-up', () => {
    const man = readMeshFile(fixturePath('man.obj')).positions;
    const turned = man.slice();
    for (let i = 0; i < turned.length; i += 3) [turned[i + 1], turned[i + 2]] = [man[i + 2], -man[i + 1]];
    expect(guessUpAxis(turned, 'man_y_up.obj')).toBe('y');
    expect(guessUpAxis(man, 'man.glb')).toBe('y'); // glTF is Y-up by its specification
  });

  it('maps vectors to the nearest axis', () => {
    expect(nearestAxis(axisVector('z'))).toBe('z');
    expect(nearestAxis([0.1, 0.2, -0.9])).toBe('z');
    expect(nearestAxis([0.3, 0.9, 0.2])).toBe('y');
    expect(nearestAxis([-1, 0.1, 0])).toBe('x');
  });

  it('remembers a choice per mesh key and ignores what it did not write', () => {
    const store = new Map<string, string>();
    const storage = { getItem: (k: string) => store.get(k) ?? null, setItem: (k: string, v: string) => void store.set(k, v) };
    const memory = new UpAxisMemory(storage);
    expect(memory.recall('sample:man')).toBeNull();
    memory.remember('sample:man', 'y');
    expect(memory.recall('sample:man')).toBe('y');
    expect(memory.recall('sample:spot')).toBeNull();
    store.set('cagedeform.upAxis.sample:spot', 'sideways');
    expect(memory.recall('sample:spot')).toBeNull();
    const refusing = new UpAxisMemory({ getItem: () => { throw new Error('denied'); }, setItem: () => { throw new Error('denied'); } });
    expect(() => refusing.remember('k', 'z')).not.toThrow();
    expect(refusing.recall('k')).toBeNull();
  });
});
