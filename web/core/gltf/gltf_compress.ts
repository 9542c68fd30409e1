// The compressed export: KHR_mesh_quantization (quantize.ts: positions and morph targets 16 bits
// over each mesh's box, normals 8) and EXT_meshopt_compression (its FILTER method: normals as
// octahedral filters), through @gltf-transform/extensions (loaded on first use; the meshopt
// encoder is registered by gltf_io.ts). Vertices are not reordered, so the file's vertex order
// and count stay the opened file's. A coordinate moves by at most s / 65534 (s: the mesh's
// largest half extent or target component), far inside the 1e-4 of the diagonal the app
// promises (tests/unit/gltf_document_export.test.ts measures it on `man`).
import type { Document } from '@gltf-transform/core';
import { quantizeDocument } from './quantize';

export async function compressDocument(document: Document): Promise<void> {
  const { EXTMeshoptCompression, KHRMeshQuantization } = await import('@gltf-transform/extensions');
  if (quantizeDocument(document)) document.createExtension(KHRMeshQuantization).setRequired(true);
  document.createExtension(EXTMeshoptCompression).setRequired(true).setEncoderOptions({ method: EXTMeshoptCompression.EncoderMethod.FILTER });
}
