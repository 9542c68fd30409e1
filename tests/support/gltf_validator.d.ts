// Types for the parts of the Khronos glTF validator (npm gltf-validator, no types of its own) the tests use.
declare module 'gltf-validator' {
  export interface ValidationMessage { code: string; message: string; severity: number; pointer?: string }
  export interface ValidationReport {
    issues: { numErrors: number; numWarnings: number; numInfos: number; numHints: number; messages: ValidationMessage[] };
  }
  export function validateBytes(data: Uint8Array, options?: { maxIssues?: number; uri?: string }): Promise<ValidationReport>;
  const validator: { validateBytes: typeof validateBytes; version(): string };
  export default validator;
}
