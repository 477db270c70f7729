import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';

export interface ZoomOptions {
  /**
   * 'dolly' (default): the value is log2(home distance / distance), and wheel, pinch and +/− move
   * the camera. 'value': the camera stays; wheel and +/− step the value and the page applies it.
   */
  mode?: 'dolly' | 'value';
  /** The value's range (log2 units); in 'dolly' mode it bounds the camera's distance. */
  min?: number;
  max?: number;
  /** Per wheel notch or +/− press (default 0.25). */
  step?: number;
}

/** One zoom for the wheel, pinch, the +/− keys and a page's `zoom` control, in log2 units (0 = home). */
export interface ZoomValue {
  readonly value: number;
  /** From the page's control: applies the value without calling onChange. */
  set(z: number): void;
  /** After a wheel, pinch, +/− or Reset view; returns an unsubscribe. */
  onChange(cb: (z: number) => void): () => void;
}

export interface ZoomDriver extends ZoomValue {
  /** By `steps` of `step` (the +/− keys). */
  nudge(steps: number): void;
  /** The home view changed: 0 is now `distance` ('dolly'); Reset's value is the current one ('value'). */
  rehome(distance: number): void;
  /** Back to the home value, telling the listeners. */
  reset(): void;
  dispose(): void;
}

const WHEEL_NOTCH = 100; // deltaY of one mouse-wheel notch (DOM_DELTA_PIXEL)

/** Notches of a wheel event, whatever its delta mode (pixels, lines). */
const wheelNotches = (e: WheelEvent) => (e.deltaMode === WheelEvent.DOM_DELTA_PIXEL ? e.deltaY / WHEEL_NOTCH : e.deltaY / 3) || 0;

/** The camera `distance` from the orbit's target, along the direction it looks from now. */
function dollyTo(orbit: OrbitControls, distance: number): void {
  const offset = orbit.object.position.clone().sub(orbit.target);
  orbit.object.position.copy(orbit.target).addScaledVector(offset.normalize(), distance);
  orbit.update();
}

/** three's own distance limits from the zoom range, so wheel and pinch stop where the value does ('dolly'). */
function boundDistance(orbit: OrbitControls, homeDistance: number, min: number, max: number): void {
  if (Number.isFinite(max)) orbit.minDistance = homeDistance * Math.pow(2, -max);
  if (Number.isFinite(min)) orbit.maxDistance = homeDistance * Math.pow(2, -min);
}

export function createZoom(orbit: OrbitControls, canvas: HTMLElement, options: ZoomOptions, clearMomentum: () => void, interacted: () => void): ZoomDriver {
  const mode = options.mode ?? 'dolly';
  const min = options.min ?? -Infinity;
  const max = options.max ?? Infinity;
  const step = options.step ?? 0.25;
  const listeners = new Set<(z: number) => void>();
  const clamp = (z: number) => Math.min(max, Math.max(min, z));
  let homeDistance = Math.max(1e-6, orbit.getDistance());
  let homeValue = 0;
  let held = 0; // 'value' mode's value
  let last = 0;
  let quiet = false;
  const read = () => (mode === 'dolly' ? Math.log2(homeDistance / Math.max(1e-9, orbit.getDistance())) : held);
  const emit = () => {
    last = read();
    for (const l of listeners) l(last);
  };
  const write = (z: number) => {
    if (mode === 'value') {
      held = z;
      last = z;
      return;
    }
    quiet = true;
    clearMomentum();
    dollyTo(orbit, homeDistance * Math.pow(2, -z));
    quiet = false;
    last = read();
  };
  // 'dolly': three's own wheel and pinch move the camera; its change events carry the new value.
  const onChange = () => {
    if (quiet || mode !== 'dolly') return;
    if (Math.abs(read() - last) > 1e-9) emit();
  };
  orbit.addEventListener('change', onChange);
  const onWheel = (e: WheelEvent) => {
    e.preventDefault();
    driver.nudge(-wheelNotches(e));
  };
  if (mode === 'value') {
    orbit.enableZoom = false;
    canvas.addEventListener('wheel', onWheel, { passive: false });
  }
  const bound = () => mode === 'dolly' && boundDistance(orbit, homeDistance, min, max);
  bound();

  const driver: ZoomDriver = {
    get value() {
      return read();
    },
    set(z) {
      if (!Number.isFinite(z)) throw new RangeError(`zoom: ${String(z)} is not a number`);
      write(clamp(z));
    },
    onChange(cb) {
      listeners.add(cb);
      return () => listeners.delete(cb);
    },
    nudge(steps) {
      interacted();
      // Quantised, so that the value a page writes to its URL stays short.
      write(clamp(Math.round((read() + steps * step) * 1000) / 1000));
      emit();
    },
    rehome(distance) {
      homeDistance = Math.max(1e-6, distance);
      homeValue = held;
      last = read();
      bound();
    },
    reset() {
      // 'dolly': the camera's move home has already told the listeners (three's change event).
      if (mode === 'dolly') return;
      write(homeValue);
      emit();
    },
    dispose() {
      orbit.removeEventListener('change', onChange);
      canvas.removeEventListener('wheel', onWheel);
    },
  };
  return driver;
}
