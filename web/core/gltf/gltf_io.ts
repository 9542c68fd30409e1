// The one place that makes a gltf-transform reader/writer: every extension gltf-transform knows
// is registered (so materials, lights, texture transforms, KTX2 images … are read and written
// back as they were), and the codecs a file needs are loaded on first use only:
// - EXT_meshopt_compression: the `meshoptimizer` decoder (and encoder for compressed export);
// - KHR_draco_mesh_compression: the `draco3dgltf` decoder;
// - KHR_mesh_quantization needs no codec (integer attributes are read as they are).
// No three.js, no DOM: the page, its workers and the CLI share it.
import type { Document, WebIO } from '@gltf-transform/core';

/** Extensions that compress geometry; a read document has them disposed (it holds plain data). */
export const COMPRESSION_EXTENSIONS = ['EXT_meshopt_compression', 'KHR_draco_mesh_compression'] as const;

/** Extensions the reader can decode (the app reads the geometry inside them). */
export const READABLE_GEOMETRY_EXTENSIONS = [...COMPRESSION_EXTENSIONS, 'KHR_mesh_quantization'] as const;

export interface IoNeeds {
  meshoptDecoder?: boolean;
  meshoptEncoder?: boolean;
  dracoDecoder?: boolean;
}

/** The needs of a file whose JSON lists `extensionsUsed`. */
export function needsOf(extensionsUsed: unknown): IoNeeds {
  const used = Array.isArray(extensionsUsed) ? extensionsUsed : [];
  return { meshoptDecoder: used.includes('EXT_meshopt_compression'), dracoDecoder: used.includes('KHR_draco_mesh_compression') };
}

let draco: Promise<unknown> | null = null;

/**
 * The draco decoder module (one per thread, made on first use). In Node its wasm is read from
 * the package; in a page or worker it is fetched from the URL the bundler gives the file.
 */
function dracoDecoder(): Promise<unknown> {
  draco ??= (async () => {
    const module = await import('draco3dgltf');
    const create = (module.default ?? module).createDecoderModule;
    const node = typeof process !== 'undefined' && !!process.versions?.node;
    if (node) return create({});
    const url = new URL('../../../node_modules/draco3dgltf/draco_decoder_gltf.wasm', import.meta.url);
    const response = await fetch(url);
    if (!response.ok) throw new Error(`the Draco decoder could not be loaded (HTTP ${response.status})`);
    return create({ wasmBinary: new Uint8Array(await response.arrayBuffer()) });
  })();
  return draco;
}

/** A WebIO with every extension and the codecs asked for. */
export async function gltfIO(needs: IoNeeds = {}): Promise<WebIO> {
  const [{ Logger, WebIO }, { ALL_EXTENSIONS }] = await Promise.all([import('@gltf-transform/core'), import('@gltf-transform/extensions')]);
  const io = new WebIO().setLogger(new Logger(Logger.Verbosity.SILENT)).registerExtensions(ALL_EXTENSIONS);
  const dependencies: Record<string, unknown> = {};
  if (needs.meshoptDecoder || needs.meshoptEncoder) {
    const { MeshoptDecoder, MeshoptEncoder } = await import('meshoptimizer');
    await MeshoptDecoder.ready;
    dependencies['meshopt.decoder'] = MeshoptDecoder;
    if (needs.meshoptEncoder) {
      await MeshoptEncoder.ready;
      dependencies['meshopt.encoder'] = MeshoptEncoder;
    }
  }
  if (needs.dracoDecoder) dependencies['draco3d.decoder'] = await dracoDecoder();
  return io.registerDependencies(dependencies);
}

/** Drops the compression extensions of a read document (its data is decoded already). */
export function disposeCompression(document: Document): void {
  for (const extension of document.getRoot().listExtensionsUsed()) {
    if ((COMPRESSION_EXTENSIONS as readonly string[]).includes(extension.extensionName)) extension.dispose();
  }
}
