// Saves text or bytes as a file through the browser's download mechanism.
export function downloadText(fileName: string, text: string, type = 'model/obj'): void {
  download(fileName, new Blob([text], { type }));
}

export function downloadBytes(fileName: string, bytes: Uint8Array, type: string): void {
  download(fileName, new Blob([bytes as Uint8Array<ArrayBuffer>], { type }));
}

function download(fileName: string, blob: Blob): void {
  const url = URL.createObjectURL(blob);
  const link = document.createElement('a');
  link.href = url;
  link.download = fileName;
  document.body.appendChild(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** `spot.obj` → `spot-deformed.obj` (or another extension). */
export function derivedName(name: string, suffix: string, extension = '.obj'): string {
  const dot = name.lastIndexOf('.');
  return (dot > 0 ? name.slice(0, dot) : name) + '-' + suffix + extension;
}
