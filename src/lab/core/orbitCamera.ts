import { PerspectiveCamera, Spherical, Vector3, type Vector3Like } from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { bindCameraKeys } from './cameraKeys';
import { createZoom, type ZoomDriver, type ZoomOptions, type ZoomValue } from './cameraZoom';
import { readSessionEntry, writeSession } from './sessionStore';
import type { Viewport } from './viewport';

type Triple = [number, number, number];
/** A viewpoint: the camera's position and the point it orbits. */
interface Pose {
  position: Triple;
  target: Triple;
}

export interface OrbitCameraOptions {
  fov?: number;
  near?: number;
  far?: number;
  /** Where the user's view is kept across remounts (demo changes) in this tab: default the page id; '' = not kept. */
  key?: string;
  /** Start at home and forget a kept view (a demo with `ownCamera: true`). */
  fresh?: boolean;
  /** The home view; otherwise the camera's pose at the first frame, or `orbit.setHome`. */
  home?: { position: Triple; target?: Triple };
  /** three's OrbitControls limits; a page with a ground plane keeps maxPolarAngle below π/2. */
  minPolarAngle?: number;
  maxPolarAngle?: number;
  minDistance?: number;
  maxDistance?: number;
  zoom?: ZoomOptions;
}

const SAME = 1e-4;
const samePose = (a: Pose, b: Pose) => [...a.position, ...a.target].every((v, i) => Math.abs(v - [...b.position, ...b.target][i]) < SAME);
const triple = (v: Vector3Like): Triple => [v.x, v.y, v.z];
const isPose = (p: unknown): p is Pose => {
  const q = p as Pose | undefined;
  return !!q && typeof q === 'object' && [q.position, q.target].every((t) => Array.isArray(t) && t.length === 3 && t.every(Number.isFinite));
};
/** The lab's scenes are a few units across: a kept coordinate past this is no view of them (1e308 overflows the matrices). */
const MAX_COORDINATE = 1e4;
const MIN_DISTANCE = 1e-4;

/** Why a kept view cannot be drawn, in words; null when it can. */
export function undrawableView(kept: unknown): string | null {
  const k = kept as { home?: unknown; view?: unknown } | null;
  if (!k || typeof k !== 'object' || !isPose(k.home) || !isPose(k.view)) return 'it is not a camera position and target of three finite numbers each';
  const { position, target } = k.view;
  if ([...position, ...target].some((c) => Math.abs(c) > MAX_COORDINATE)) return `a coordinate is beyond ±${MAX_COORDINATE}`;
  const d = Math.hypot(position[0] - target[0], position[1] - target[1], position[2] - target[2]);
  if (!(d >= MIN_DISTANCE)) return 'the camera sits on the point it looks at';
  return null;
}

/** The page id in the route (#/<id>?…): the default key a view is kept under. */
const routeId = () => {
  const raw = location.hash.replace(/^#\/?/, '').split('?')[0] ?? '';
  try {
    return decodeURIComponent(raw);
  } catch {
    return raw; // the shell mounts no page for such an address: only a key
  }
};

/**
 * three's OrbitControls with the lab's view: a home view (Reset view), the user's view kept
 * per page for the tab so that it survives a demo change, and programmatic orbiting for the keys.
 */
export class LabOrbitControls extends OrbitControls {
  private home: Pose | null = null;
  private started = false;
  private moved = false;
  private zoomDriver: ZoomDriver | null = null;
  private readonly cleanups: (() => void)[] = [];

  constructor(
    camera: PerspectiveCamera,
    canvas: HTMLElement,
    private readonly keep: { key: string; fresh: boolean; dropped?: (why: string | null) => void },
  ) {
    super(camera, canvas);
    this.addEventListener('start', () => (this.moved = true));
    this.addEventListener('change', () => {
      if (this.started && this.moved) this.keepView();
    });
  }

  /** The page's own viewpoint (its view controls, a probe): goes there; Reset view comes back to it. */
  setHome(position: Vector3Like, target: Vector3Like = this.target): void {
    const pose: Pose = { position: triple(position), target: triple(target) };
    if (this.started && this.home && samePose(pose, this.home)) return;
    this.home = pose;
    this.moved = false;
    this.goTo(pose);
    this.zoomDriver?.rehome(this.homeDistance());
    // Once drawing, a new home is the page moving the view: the kept one is stale.
    if (this.started) this.forget();
  }

  /** Back to the home view; the kept view is forgotten. */
  resetView(): void {
    if (!this.home) this.home = this.pose();
    this.moved = false;
    this.goTo(this.home);
    this.forget();
    this.zoomDriver?.reset();
  }

  /** Turns the camera about the target: radians of azimuth and of polar angle (towards the bottom), within the limits. */
  orbitBy(azimuth: number, polar: number): void {
    this.moved = true;
    const offset = this.object.position.clone().sub(this.target);
    const s = new Spherical().setFromVector3(offset);
    s.theta += azimuth;
    s.phi = Math.min(this.maxPolarAngle, Math.max(this.minPolarAngle, s.phi + polar));
    s.makeSafe();
    this.clearMomentum();
    this.object.position.copy(this.target).add(offset.setFromSpherical(s));
    this.update();
  }

  /** @internal createOrbitCamera's zoom, and what to undo on dispose. */
  attach(zoom: ZoomDriver, cleanups: (() => void)[]): void {
    this.zoomDriver = zoom;
    this.cleanups.push(() => zoom.dispose(), ...cleanups);
  }

  /** @internal The user moved the view (keys, wheel): from now on it is kept. */
  userMoved(): void {
    this.moved = true;
  }

  override dispose(): void {
    super.dispose();
    for (const c of this.cleanups.splice(0)) c();
  }

  /** @internal Before the first frame: the page has placed the camera; a kept view with that home comes back. */
  firstFrame(): void {
    if (this.started) return;
    this.started = true;
    if (!this.home) this.home = this.pose();
    this.zoomDriver?.rehome(this.homeDistance());
    const entry = this.keep.key ? readSessionEntry(this.storeKey()) : { found: false as const };
    if (this.keep.fresh) return this.forget();
    if (!entry.found) return;
    const kept = entry.value;
    // Storage is the user's to edit and may be anything: a view that cannot be drawn is dropped, in words.
    const why = entry.readable ? undrawableView(kept) : 'it is not JSON';
    if (why !== null) {
      this.forget();
      this.keep.dropped?.(`The view kept for this page in this tab could not be drawn (${why}): dropped; showing the page's own view.`);
      return;
    }
    const { home, view } = kept as { home: Pose; view: Pose };
    if (samePose(home, this.home)) {
      this.goTo(view);
      this.moved = true;
    }
  }

  /** @internal Stops a drag's damped glide, so that a view set in code stays where it was put. */
  clearMomentum(): void {
    const inner = this as unknown as { _sphericalDelta: Spherical; _panOffset: Vector3; _scale: number };
    inner._sphericalDelta.set(0, 0, 0);
    inner._panOffset.set(0, 0, 0);
    inner._scale = 1;
  }

  private homeDistance(): number {
    return this.home ? new Vector3(...this.home.position).distanceTo(new Vector3(...this.home.target)) : this.getDistance();
  }

  private pose(): Pose {
    return { position: triple(this.object.position), target: triple(this.target) };
  }

  private goTo(p: Pose): void {
    this.clearMomentum();
    this.target.fromArray(p.target);
    this.object.position.fromArray(p.position);
    this.update();
  }

  private storeKey() {
    return `view.${this.keep.key}`;
  }

  private keepView(): void {
    if (this.keep.key && this.home) writeSession(this.storeKey(), { home: this.home, view: this.pose() });
  }

  private forget(): void {
    if (this.keep.key) writeSession(this.storeKey(), undefined);
  }
}

function resetButton(orbit: LabOrbitControls): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.className = 'view-tool view-reset';
  b.textContent = 'Reset view';
  b.title = 'Back to the demo’s own viewpoint (R or Home on the view)';
  b.addEventListener('click', () => orbit.resetView());
  return b;
}

/**
 * A perspective camera kept at the viewport's aspect, with damped orbit controls on its canvas,
 * a Reset view button, keyboard orbit on the focused canvas, and one zoom for wheel and page.
 */
export function createOrbitCamera(view: Viewport, options: OrbitCameraOptions = {}): { camera: PerspectiveCamera; orbit: LabOrbitControls; zoom: ZoomValue } {
  const camera = new PerspectiveCamera(options.fov ?? 40, 1, options.near ?? 0.1, options.far ?? 100);
  const dropped = (why: string | null) => view.notice('kept-view', why);
  const orbit = new LabOrbitControls(camera, view.canvas, { key: options.key ?? routeId(), fresh: !!options.fresh, dropped });
  // The user moving the view has read the note about the dropped one.
  orbit.addEventListener('start', () => dropped(null));
  orbit.enableDamping = true;
  if (options.minPolarAngle !== undefined) orbit.minPolarAngle = options.minPolarAngle;
  if (options.maxPolarAngle !== undefined) orbit.maxPolarAngle = options.maxPolarAngle;
  if (options.minDistance !== undefined) orbit.minDistance = options.minDistance;
  if (options.maxDistance !== undefined) orbit.maxDistance = options.maxDistance;
  if (options.home) orbit.setHome(new Vector3(...options.home.position), new Vector3(...(options.home.target ?? [0, 0, 0])));
  const zoom = createZoom(orbit, view.canvas, options.zoom ?? {}, () => orbit.clearMomentum(), () => orbit.userMoved());
  view.onResize((w, h) => {
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  });
  view.beforeFrame(() => orbit.firstFrame());
  const unbindKeys = bindCameraKeys(view.canvas, {
    orbit: (a, p) => orbit.orbitBy(a, p),
    zoom: (steps) => zoom.nudge(steps),
    reset: () => orbit.resetView(),
  });
  view.canvas.tabIndex = 0;
  view.canvas.setAttribute('role', 'application');
  view.canvas.setAttribute('aria-roledescription', '3D view');
  view.canvas.setAttribute('aria-label', 'Rendered view: drag or arrow keys to orbit, wheel or + and − to zoom, R to reset the view');
  const button = resetButton(orbit);
  view.tools.prepend(button);
  orbit.attach(zoom, [unbindKeys, () => button.remove()]);
  return { camera, orbit, zoom };
}
