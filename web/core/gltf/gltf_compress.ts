// The compressed export: KHR_mesh_quantization (positions and morph targets 14 bits over each
// mesh's box, target normals 8, texture coordinates 12) and EXT_meshopt_compression (its FILTER
// method: normals as octahedral filters), through @gltf-transform (loaded on first use). Vertices are not reordered, so the
// file's vertex order and count stay the opened file's. With 14 bits a coordinate moves by at
// most half a step, 1/32766 of the box's extent along its axis, well inside the 1e-4 of the
// diagonal the app promises (tests/unit/gltf_document_export.test.ts measures it on `man`).
import type { Document } from '@gltf-transform/core';

export async function compressDocument(document: Document): Promise<void> {
  const [{ quantize }, { EXTMeshoptCompression }] = await Promise.all([import('@gltf-transform/functions'), import('@gltf-transform/extensions')]);
  await document.transform(quantize({ quantizePosition: 14, quantizeNormal: 8, quantizeTexcoord: 12, pattern: /^(POSITION|TEXCOORD|JOINTS|WEIGHTS|COLOR)(_\d+)?$/, patternTargets: /^(POSITION|TEXCOORD|JOINTS|WEIGHTS|COLOR|NORMAL|TANGENT)(_\d+)?$/ }));
  document.createExtension(EXTMeshoptCompression).setRequired(true).setEncoderOptions({ method: EXTMeshoptCompression.EncoderMethod.FILTER });
}
