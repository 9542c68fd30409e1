// The three.js scene: renderer, orbit camera, lights, and on-demand rendering (a frame is drawn
// only when something changed, so an idle page costs nothing).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

export class Viewer {
  readonly renderer: THREE.WebGLRenderer;
  readonly scene = new THREE.Scene();
  readonly camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
  readonly controls: OrbitControls;
  /** Called before each drawn frame (per-frame deformation updates go here). */
  beforeRender: (() => void) | null = null;
  private frameRequested = false;
  private framesDrawn = 0;
  /** Pixels of the canvas covered by the panel (right) and the status line and timeline (bottom). */
  private readonly insets = { right: 0, bottom: 0 };

  constructor(readonly container: HTMLElement) {
    // No MSAA: it halves the frame time of software rendering (447 → 212 ms per drag frame on a
    // 100k-vertex mesh in headless chromium) for a small loss of edge quality.
    this.renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.setClearColor(0x26272d);
    container.appendChild(this.renderer.domElement);

    this.scene.add(new THREE.HemisphereLight(0xeef2ff, 0x3a3530, 1.6));
    const key = new THREE.DirectionalLight(0xffffff, 1.8);
    key.position.set(1, 1.4, 1.2);
    this.camera.add(key); // the light follows the camera so every side is lit when orbiting
    this.scene.add(this.camera);

    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => this.requestFrame());

    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  requestFrame(): void {
    if (this.frameRequested) return;
    this.frameRequested = true;
    requestAnimationFrame(this.drawFrame);
  }

  /** Bound once, so requesting a frame allocates nothing. */
  private readonly drawFrame = () => {
    this.frameRequested = false;
    this.beforeRender?.();
    this.renderer.render(this.scene, this.camera);
    this.framesDrawn++;
  };

  get frameCount(): number {
    return this.framesDrawn;
  }

  /**
   * Makes `up` the world's up direction for the camera and the orbit controls. OrbitControls
   * reads camera.up only when constructed (its private _quat), so that rotation is set here too.
   */
  setUp(up: readonly [number, number, number]): void {
    this.camera.up.set(up[0], up[1], up[2]).normalize();
    const controls = this.controls as unknown as { _quat?: THREE.Quaternion; _quatInverse?: THREE.Quaternion };
    if (!controls._quat || !controls._quatInverse) throw new Error('OrbitControls no longer keeps its up rotation in _quat');
    controls._quat.setFromUnitVectors(this.camera.up, new THREE.Vector3(0, 1, 0));
    controls._quatInverse.copy(controls._quat).invert();
    this.controls.update();
    this.requestFrame();
  }

  /**
   * Declares the canvas strips that overlays cover, so the view's centre and framing use the
   * part that stays visible (the camera's principal point moves there by a view offset; picking
   * and project() follow, since both go through the camera's projection).
   */
  setInsets(right: number, bottom: number): void {
    const { clientWidth: w, clientHeight: h } = this.container;
    // On a narrow screen the panel floats over most of the view: centring beside it would push the
    // mesh off the edge, so only insets that leave at least half the canvas are honoured.
    this.insets.right = right > 0 && right < w / 2 ? right : 0;
    this.insets.bottom = bottom > 0 && bottom < h / 2 ? bottom : 0;
    this.resize();
  }

  /** Frames the camera on a bounding sphere, looking from the front-right and slightly above. */
  frame(center: THREE.Vector3, radius: number): void {
    const { clientWidth: w, clientHeight: h } = this.container;
    // Half-angle tangents of the visible part of the canvas, vertically and horizontally.
    const tanVertical = Math.tan(THREE.MathUtils.degToRad(this.camera.fov / 2));
    const visibleHeight = h > 0 ? (h - this.insets.bottom) / h : 1;
    const visibleWidth = h > 0 ? (w - this.insets.right) / h : this.camera.aspect;
    const tanVisible = tanVertical * Math.min(visibleHeight, visibleWidth);
    const distance = (radius / Math.sin(Math.atan(tanVisible))) * 1.05;
    // (0.55, 0.35, 1) in a Y-up world, turned so that its "up" part follows camera.up.
    const direction = new THREE.Vector3(0.55, 0.35, 1)
      .normalize()
      .applyQuaternion(new THREE.Quaternion().setFromUnitVectors(new THREE.Vector3(0, 1, 0), this.camera.up));
    this.camera.position.copy(center).addScaledVector(direction, distance);
    this.camera.near = distance / 100;
    this.camera.far = distance * 100;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(center);
    this.controls.update();
    this.requestFrame();
  }

  /** Client-pixel position of a world point. */
  project(world: THREE.Vector3): { x: number; y: number } {
    const p = world.clone().project(this.camera);
    const rect = this.renderer.domElement.getBoundingClientRect();
    return { x: rect.left + ((p.x + 1) / 2) * rect.width, y: rect.top + ((1 - p.y) / 2) * rect.height };
  }

  private resize() {
    const { clientWidth: w, clientHeight: h } = this.container;
    if (w === 0 || h === 0) return;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    // The visible part's centre becomes the image centre: the full image is shifted by half the insets.
    if (this.insets.right || this.insets.bottom) this.camera.setViewOffset(w, h, this.insets.right / 2, this.insets.bottom / 2, w, h);
    else this.camera.clearViewOffset();
    this.camera.updateProjectionMatrix();
    this.requestFrame();
  }
}
