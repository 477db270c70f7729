/** What the keyboard does on the focused canvas. */
export interface CameraKeyActions {
  /** Radians: azimuth (around the up axis) and polar (towards the bottom). */
  orbit(azimuth: number, polar: number): void;
  zoom(steps: number): void;
  reset(): void;
}

const STEP = (5 * Math.PI) / 180;
const BIG_STEP = (15 * Math.PI) / 180;

/**
 * Arrow keys turn the view as a drag in that direction would (drag or press right: the scene
 * turns right; up: its front rolls up, the camera going lower), + and − zoom, R or Home
 * resets. Shift takes bigger steps.
 */
export function bindCameraKeys(canvas: HTMLElement, actions: CameraKeyActions): () => void {
  const onKey = (e: KeyboardEvent) => {
    if (e.altKey || e.ctrlKey || e.metaKey) return;
    const a = e.shiftKey ? BIG_STEP : STEP;
    switch (e.key) {
      case 'ArrowLeft':
        actions.orbit(a, 0);
        break;
      case 'ArrowRight':
        actions.orbit(-a, 0);
        break;
      case 'ArrowUp':
        actions.orbit(0, a);
        break;
      case 'ArrowDown':
        actions.orbit(0, -a);
        break;
      case '+':
      case '=':
        actions.zoom(1);
        break;
      case '-':
      case '_':
        actions.zoom(-1);
        break;
      case 'r':
      case 'R':
      case 'Home':
        actions.reset();
        break;
      default:
        return;
    }
    e.preventDefault();
  };
  canvas.addEventListener('keydown', onKey);
  return () => canvas.removeEventListener('keydown', onKey);
}
