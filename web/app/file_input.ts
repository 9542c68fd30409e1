// Files in: drag-and-drop anywhere on the page and a file picker. When a mesh is already open,
// a dropped file could be either a new mesh or a cage for it, so the user is asked. Several
// files at once (an OBJ with its .mtl and images): the mesh file is opened and the others come
// with it as its companion files (keyed by lower-case file name).
import { MESH_FILE_EXTENSIONS } from '../core/parse_mesh';

export type FileRole = 'mesh' | 'cage';

/** Files the picker also offers, to give with a mesh: an OBJ's material libraries and images. */
const COMPANION_EXTENSIONS = ['.mtl', '.png', '.jpg', '.jpeg', '.webp'];

/** Files given together with a mesh (material libraries, images), by lower-case file name. */
export type CompanionFiles = Map<string, Uint8Array>;

/** The mesh file of several given together (the first with a mesh extension), and the rest. */
function splitFiles(files: File[]): { main: File; others: File[] } | null {
  if (files.length === 0) return null;
  const isMesh = (f: File) => MESH_FILE_EXTENSIONS.some((e) => f.name.toLowerCase().endsWith(e));
  const main = files.find(isMesh) ?? files[0];
  return { main, others: files.filter((f) => f !== main) };
}

export interface FileInputOptions {
  /** Whether a mesh is open (then the role of a dropped file is asked). */
  hasMesh(): boolean;
  open(name: string, bytes: Uint8Array, role: FileRole, companions: CompanionFiles): void;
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
    this.picker.accept = [...MESH_FILE_EXTENSIONS, ...COMPANION_EXTENSIONS].join(',');
    this.picker.multiple = true;
    this.picker.hidden = true;
    this.picker.dataset.testid = 'file-picker';
    document.body.appendChild(this.picker);
    this.picker.addEventListener('change', () => {
      const files = splitFiles(Array.from(this.picker.files ?? []));
      this.picker.value = '';
      if (files) void this.read(files.main, this.pickerRole, files.others);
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
      const files = splitFiles(Array.from(e.dataTransfer?.files ?? []));
      if (!files) return;
      const { main, others } = files;
      if (this.intercept || !this.options.hasMesh()) void this.read(main, 'mesh', others);
      else void this.askRole(main.name).then((role) => role && this.read(main, role, others));
    });
  }

  /** Opens the system file picker for a mesh or a cage. */
  pick(role: FileRole): void {
    this.pickerRole = role;
    this.picker.click();
  }

  private async read(file: File, role: FileRole, others: File[] = []) {
    let bytes: Uint8Array;
    const companions: CompanionFiles = new Map();
    let reading = file;
    try {
      bytes = new Uint8Array(await file.arrayBuffer());
      for (const other of others) {
        reading = other;
        companions.set(other.name.toLowerCase(), new Uint8Array(await other.arrayBuffer()));
      }
    } catch (error) {
      this.options.error(`Could not read ${reading.name}: ${error instanceof Error ? error.message : String(error)}`);
      return;
    }
    if (this.intercept && (await this.intercept(file.name, bytes))) return;
    this.options.open(file.name, bytes, role, companions);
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
