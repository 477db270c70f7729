import { PerspectiveCamera, Vector3, type WebGLRenderer } from 'three';
import type { DemoLayout } from './page';
import { describeTurn, turnedCamera } from './secondCamera';
import { createDivider } from './splitDivider';
import './view.css';

export interface LayoutOptions {
  /** The page's camera (or pass it to render): side-by-side and two-cameras set its aspect per half. */
  camera?: PerspectiveCamera;
  /** two-cameras: the right half's camera; otherwise the first turned about `target`. */
  second?: PerspectiveCamera;
  /** two-cameras: degrees the second viewpoint is turned about the up axis (default 90) and raised (default 0). */
  azimuth?: number;
  elevation?: number;
  /** What the second viewpoint turns about: pass orbit.target (default the origin). */
  target?: Vector3;
}

/** Draws one half (or the whole) with the camera it should use. */
export type Draw = (camera: PerspectiveCamera | undefined) => void;

export interface SplitView {
  /** Where the divider is, 0..1 of the width (split layout). */
  fraction: number;
  readonly layout: DemoLayout;
  /**
   * 'split': one picture, the divider between the two renders; 'side-by-side': two half-width
   * views of one camera; 'two-cameras': the right half from a second viewpoint.
   */
  setLayout(layout: DemoLayout, options?: LayoutOptions): void;
  setLabels(left: string, right: string): void;
  /** Off: nothing is compared — one full view (two-cameras still shows both viewpoints, both drawn by `left`). */
  setEnabled(on: boolean): void;
  /**
   * Draws the left part with `left` and the right with `right` (scissored parts of one canvas;
   * each callback renders whatever it likes, e.g. the same scene with another material). In
   * two-cameras the page's camera is posed as the second for `right`, and restored after.
   */
  render(renderer: WebGLRenderer, left: Draw, right: Draw, camera?: PerspectiveCamera): void;
  dispose(): void;
}

function label(side: 'left' | 'right') {
  const element = document.createElement('div');
  element.className = `split-label split-label-${side}`;
  const text = document.createElement('span');
  const viewpoint = document.createElement('span');
  viewpoint.className = 'split-label-view';
  element.append(text, viewpoint);
  return { element, text, viewpoint };
}

interface LayoutState {
  enabled: boolean;
  layout: DemoLayout;
  options: LayoutOptions;
  texts: [string, string];
}
type Label = ReturnType<typeof label>;
interface Parts {
  host: HTMLElement;
  divider: ReturnType<typeof createDivider>;
  gutter: HTMLElement;
  left: Label;
  right: Label;
}

/** What is on screen for a layout: the divider or the gutter, and the labels (with the viewpoints in two-cameras). */
function showLayout({ host, divider, gutter, left, right }: Parts, { enabled, layout, options, texts }: LayoutState): void {
  const two = layout === 'two-cameras' || (enabled && layout === 'side-by-side');
  divider.element.style.display = enabled && layout === 'split' ? '' : 'none';
  gutter.style.display = two ? '' : 'none';
  right.element.style.display = enabled || two ? '' : 'none';
  left.text.textContent = texts[0];
  right.text.textContent = layout === 'two-cameras' && !enabled ? texts[0] : texts[1];
  const cams = layout === 'two-cameras';
  left.viewpoint.textContent = cams ? 'your camera' : '';
  right.viewpoint.textContent = cams ? (options.second ? 'second camera' : describeTurn(options.azimuth ?? 90, options.elevation ?? 0)) : '';
  host.dataset.layout = layout;
}

// Scratch cameras for posing the page's camera as the second viewpoint (drawing is synchronous).
const posed = new PerspectiveCamera();
const saved = new PerspectiveCamera();
const origin = new Vector3();

/** Two half-width views, each with the camera's aspect set for its half; in two-cameras the right from the second viewpoint. */
function renderHalves(renderer: WebGLRenderer, drawLeft: Draw, drawRight: Draw, camera: PerspectiveCamera, w: number, h: number, { layout, options }: LayoutState): void {
  const half = Math.round(w / 2);
  const aspect = camera.aspect;
  const part = (x: number, width: number, draw: Draw) => {
    camera.aspect = width / h;
    camera.updateProjectionMatrix();
    renderer.setViewport(x, 0, width, h);
    renderer.setScissor(x, 0, width, h);
    draw(camera);
  };
  part(0, half, drawLeft);
  if (layout === 'two-cameras') {
    saved.copy(camera, false);
    const second = options.second ?? turnedCamera(camera, options.target ?? origin, options.azimuth ?? 90, options.elevation ?? 0, posed);
    camera.copy(second, false);
    part(half, w - half, drawRight);
    camera.copy(saved, false);
  } else part(half, w - half, drawRight);
  camera.aspect = aspect;
  camera.updateProjectionMatrix();
}

/** One picture: left of the divider by one draw, right of it by the other (or all by the left one when off). */
function renderDivided(renderer: WebGLRenderer, drawLeft: Draw, drawRight: Draw, camera: PerspectiveCamera | undefined, w: number, h: number, split: number | null): void {
  renderer.setViewport(0, 0, w, h);
  renderer.setScissor(0, 0, split ?? w, h);
  drawLeft(camera);
  if (split === null) return;
  renderer.setScissor(split, 0, w - split, h);
  drawRight(camera);
}

/** Two renders compared on one canvas, as in the lecture's side-by-side slides: split by a divider, side by side, or from two cameras. */
export function createSplitView(host: HTMLElement): SplitView {
  const divider = createDivider(host, () => undefined);
  const gutter = document.createElement('div');
  gutter.className = 'split-gutter';
  const parts: Parts = { host, divider, gutter, left: label('left'), right: label('right') };
  host.append(gutter, parts.left.element, parts.right.element);
  const state: LayoutState = { enabled: true, layout: 'split', options: {}, texts: ['', ''] };
  const show = () => showLayout(parts, state);

  const view: SplitView = {
    get fraction() {
      return divider.fraction;
    },
    set fraction(f: number) {
      divider.fraction = f;
    },
    get layout() {
      return state.layout;
    },
    setLayout(l, o = {}) {
      if (!['split', 'side-by-side', 'two-cameras'].includes(l)) throw new RangeError(`layout "${String(l)}" is not one of split, side-by-side, two-cameras`);
      state.layout = l;
      state.options = o;
      show();
    },
    setLabels(l, r) {
      state.texts = [l, r];
      show();
    },
    setEnabled(on) {
      state.enabled = on;
      show();
    },
    render(renderer, drawLeft, drawRight, cam) {
      const [w, h] = [host.clientWidth, host.clientHeight];
      const camera = cam ?? state.options.camera;
      const { layout, enabled } = state;
      renderer.setScissorTest(true);
      if (layout !== 'split' && camera && (enabled || layout === 'two-cameras')) renderHalves(renderer, drawLeft, layout === 'two-cameras' && !enabled ? drawLeft : drawRight, camera, w, h, state);
      else renderDivided(renderer, drawLeft, drawRight, camera, w, h, enabled ? Math.round(w * divider.fraction) : null);
      renderer.setScissorTest(false);
      renderer.setViewport(0, 0, w, h);
    },
    dispose() {
      divider.dispose();
      gutter.remove();
      parts.left.element.remove();
      parts.right.element.remove();
      delete host.dataset.layout;
    },
  };
  show();
  return view;
}
