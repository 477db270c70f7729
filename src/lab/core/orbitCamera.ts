import { PerspectiveCamera } from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import type { Viewport } from './viewport';

/** A perspective camera kept at the viewport's aspect, with damped orbit controls on its canvas. */
export function createOrbitCamera(view: Viewport, options: { fov?: number; near?: number; far?: number } = {}) {
  const camera = new PerspectiveCamera(options.fov ?? 40, 1, options.near ?? 0.1, options.far ?? 100);
  const orbit = new OrbitControls(camera, view.canvas);
  orbit.enableDamping = true;
  view.onResize((w, h) => {
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  });
  return { camera, orbit };
}
