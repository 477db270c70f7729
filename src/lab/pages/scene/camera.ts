import { createOrbitCamera } from '../../core/orbitCamera';
import type { Viewport } from '../../core/viewport';

/** The page's viewpoint: the models from the front, a little above; orbit stays above the ground. */
export function createSceneCamera(view: Viewport) {
  return createOrbitCamera(view, {
    fov: 38,
    far: 80,
    home: { position: [0.9, 2.3, 6.4], target: [0.1, 0.7, -0.2] },
    maxPolarAngle: Math.PI * 0.48,
  });
}
