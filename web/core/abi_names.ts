// Lists that cross the C ABI (status codes, topology report fields, cage steps and timings) are
// exported by the wasm core by name and count (cd_<list>_count, cd_<list>_name); this reads
// them, once per module. The wasm is the source: TypeScript maps by name, never by a copied order.
import type { CoreModule } from './wasm_module';

export type AbiList = 'status' | 'topology_field' | 'cage_step' | 'cage_timing' | 'cage_quality_field';

const cache = new WeakMap<CoreModule, Map<AbiList, readonly string[]>>();

export function abiNames(core: CoreModule, list: AbiList): readonly string[] {
  let lists = cache.get(core);
  if (!lists) cache.set(core, (lists = new Map()));
  let names = lists.get(list);
  if (!names) {
    const count = core[`_cd_${list}_count`]();
    names = Array.from({ length: count }, (_, i) => cString(core, core[`_cd_${list}_name`](i)));
    lists.set(list, names);
  }
  return names;
}

/** Index of `name` in the list, or an error naming what the wasm lacks (a build mismatch). */
export function abiIndex(core: CoreModule, list: AbiList, name: string): number {
  const index = abiNames(core, list).indexOf(name);
  if (index < 0) throw new Error(`the wasm core has no ${list.replace('_', ' ')} '${name}' (rebuild it: npm run build:wasm)`);
  return index;
}

function cString(core: CoreModule, pointer: number): string {
  const heap = core.HEAPU8;
  let end = pointer >>> 0;
  while (heap[end] !== 0) end++;
  // slice, not subarray: TextDecoder refuses views of a SharedArrayBuffer (the threaded core's heap).
  return new TextDecoder().decode(heap.slice(pointer >>> 0, end));
}
