// Saves text as a file through the browser's download mechanism.
export function downloadText(fileName: string, text: string, type = 'model/obj'): void {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const link = document.createElement('a');
  link.href = url;
  link.download = fileName;
  document.body.appendChild(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** `spot.obj` → `spot-deformed.obj`. */
export function derivedName(name: string, suffix: string): string {
  const dot = name.lastIndexOf('.');
  return (dot > 0 ? name.slice(0, dot) : name) + '-' + suffix + '.obj';
}
