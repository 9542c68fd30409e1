// Files in: drag-and-drop anywhere on the page and a file picker. When a mesh is already open,
// a dropped file could be either a new mesh or a cage for it, so the user is asked.
import { MESH_FILE_EXTENSIONS } from '../core/parse_mesh';

export type FileRole = 'mesh' | 'cage';

export interface FileInputOptions {
  /** Whether a mesh is open (then the role of a dropped file is asked). */
  hasMesh(): boolean;
  open(name: string, bytes: Uint8Array, role: FileRole): void;
  /** Reports a file that could not even be read. */
  error(message: string): void;
}

export class FileInput {
  /** When set, gets every dropped or picked file first (e.g. a file a share link asks for). */
  intercept: ((name: string, bytes: Uint8Array) => Promise<boolean>) | null = null;
  private readonly picker = document.createElement('input');
  private pickerRole: FileRole = 'mesh';

  constructor(
    private readonly options: FileInputOptions,
    private readonly dropHint: HTMLElement,
  ) {
    this.picker.type = 'file';
    this.picker.accept = MESH_FILE_EXTENSIONS.join(',');
    this.picker.hidden = true;
    this.picker.dataset.testid = 'file-picker';
    document.body.appendChild(this.picker);
    this.picker.addEventListener('change', () => {
      const file = this.picker.files?.[0];
      this.picker.value = '';
      if (file) void this.read(file, this.pickerRole);
    });

    let depth = 0;
    window.addEventListener('dragenter', (e) => {
      if (!hasFiles(e)) return;
      e.preventDefault();
      depth++;
      this.dropHint.hidden = false;
    });
    window.addEventListener('dragover', (e) => {
      if (hasFiles(e)) e.preventDefault();
    });
    window.addEventListener('dragleave', () => {
      depth = Math.max(0, depth - 1);
      if (depth === 0) this.dropHint.hidden = true;
    });
    window.addEventListener('drop', (e) => {
      e.preventDefault();
      depth = 0;
      this.dropHint.hidden = true;
      const file = e.dataTransfer?.files[0];
      if (!file) return;
      if (this.intercept || !this.options.hasMesh()) void this.read(file, 'mesh');
      else void this.askRole(file.name).then((role) => role && this.read(file, role));
    });
  }

  /** Opens the system file picker for a mesh or a cage. */
  pick(role: FileRole): void {
    this.pickerRole = role;
    this.picker.click();
  }

  private async read(file: File, role: FileRole) {
    let bytes: Uint8Array;
    try {
      bytes = new Uint8Array(await file.arrayBuffer());
    } catch (error) {
      this.options.error(`Could not read ${file.name}: ${error instanceof Error ? error.message : String(error)}`);
      return;
    }
    if (this.intercept && (await this.intercept(file.name, bytes))) return;
    this.options.open(file.name, bytes, role);
  }

  /** A small dialog: is the dropped file a new mesh or a cage for the current one? */
  private askRole(name: string): Promise<FileRole | null> {
    return new Promise((resolve) => {
      const dialog = document.createElement('dialog');
      dialog.className = 'role-dialog';
      const text = document.createElement('p');
      text.textContent = `Open ${name} as…`;
      const buttons = document.createElement('div');
      const choose = (role: FileRole | null) => () => {
        dialog.close();
        dialog.remove();
        resolve(role);
      };
      for (const [label, role] of [
        ['New mesh', 'mesh'],
        ['Cage for the current mesh', 'cage'],
        ['Cancel', null],
      ] as const) {
        const button = document.createElement('button');
        button.type = 'button';
        button.textContent = label;
        button.dataset.role = role ?? 'cancel';
        button.onclick = choose(role);
        buttons.appendChild(button);
      }
      dialog.addEventListener('cancel', choose(null));
      dialog.append(text, buttons);
      document.body.appendChild(dialog);
      dialog.showModal();
    });
  }
}

function hasFiles(e: DragEvent): boolean {
  return Array.from(e.dataTransfer?.types ?? []).includes('Files');
}
