// Built-in sample meshes with their cages, served from public/samples/. Only files whose licence
// allows redistribution are shipped (see public/samples/LICENSES.md).
export interface Sample {
  id: string;
  label: string;
  mesh: string;
  cage: string;
}

export const SAMPLES: readonly Sample[] = [
  { id: 'spot', label: 'Spot the cow (2,930 vertices)', mesh: 'samples/spot.obj', cage: 'samples/spot_cage200.obj' },
  { id: 'man', label: 'Man (17,495 vertices)', mesh: 'samples/man.obj', cage: 'samples/man_cage320.obj' },
  { id: 'camel', label: 'Camel (9,770 vertices)', mesh: 'samples/camel.obj', cage: 'samples/camel_lazycage500.obj' },
];

export const DEFAULT_SAMPLE = SAMPLES[0];

export function sampleById(id: string): Sample | undefined {
  return SAMPLES.find((s) => s.id === id);
}
