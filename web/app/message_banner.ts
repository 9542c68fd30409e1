// The banner for errors and warnings: says what failed, stays until dismissed or replaced,
// and never takes the user's work away with it.
export class MessageBanner {
  private lastError: string | null = null;

  constructor(private readonly element: HTMLElement) {}

  error(text: string): void {
    this.lastError = text;
    this.show(text, 'error');
  }

  warning(text: string): void {
    this.show(text, 'warning');
  }

  /** A successful action clears the last error (the banner too, if it shows one). */
  clearError(): void {
    if (this.lastError !== null && this.element.dataset.kind === 'error') this.element.hidden = true;
    this.lastError = null;
  }

  get lastErrorText(): string | null {
    return this.lastError;
  }

  private show(text: string, kind: 'error' | 'warning') {
    this.element.replaceChildren();
    this.element.className = kind;
    this.element.dataset.kind = kind;
    const body = document.createElement('span');
    body.textContent = text;
    const close = document.createElement('button');
    close.type = 'button';
    close.ariaLabel = 'Dismiss';
    close.textContent = '×';
    close.onclick = () => (this.element.hidden = true);
    this.element.append(body, close);
    this.element.hidden = false;
  }
}
