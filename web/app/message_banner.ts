// The banner for errors and warnings: says what failed, stays until dismissed or replaced,
// and never takes the user's work away with it. A warning may offer actions (buttons).
export interface BannerAction {
  label: string;
  run(): void;
}

export class MessageBanner {
  private lastError: string | null = null;

  constructor(private readonly element: HTMLElement) {}

  error(text: string): void {
    this.lastError = text;
    this.show(text, 'error');
  }

  warning(text: string, actions: readonly BannerAction[] = []): void {
    this.show(text, 'warning', actions);
  }

  /** Takes the banner down (what it said no longer holds). */
  hide(): void {
    this.element.hidden = true;
  }

  /** A successful action clears the last error (the banner too, if it shows one). */
  clearError(): void {
    if (this.lastError !== null && this.element.dataset.kind === 'error') this.element.hidden = true;
    this.lastError = null;
  }

  get lastErrorText(): string | null {
    return this.lastError;
  }

  private show(text: string, kind: 'error' | 'warning', actions: readonly BannerAction[] = []) {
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
    this.element.append(body);
    for (const action of actions) {
      const button = document.createElement('button');
      button.type = 'button';
      button.className = 'banner-action';
      button.textContent = action.label;
      button.onclick = () => action.run();
      this.element.append(button);
    }
    this.element.append(close);
    this.element.hidden = false;
  }
}
