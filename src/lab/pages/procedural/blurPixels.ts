import { Raycaster, Vector2, type Camera, type Object3D } from 'three';

/**
 * Blur in pixels. The material's `blur` is half of each edge, in periods of the pattern
 * coordinate x = u·f; a pixel spans |∂x/∂X| + |∂x/∂Y| periods (fwidth of x). An edge
 * `pixels` wide is therefore smoothstep over ±pixels·fwidth/2 — with pixels = 1 exactly
 * the 'fwidth' mode's edge (slFwidthEdge) — capped at half a period, the widest edge a period holds.
 */
export function blurFromPixels(pixels: number, periodsPerPixel: number): number {
  return Math.min(0.5, Math.max(0, 0.5 * pixels * periodsPerPixel));
}

const raycaster = new Raycaster();
const ndc = new Vector2();

function uvAt(mesh: Object3D, camera: Camera, x: number, y: number): Vector2 | null {
  raycaster.setFromCamera(ndc.set(x, y), camera);
  const hit = raycaster.intersectObject(mesh, false)[0];
  return hit?.uv ? hit.uv.clone() : null;
}

/**
 * fwidth of u at the centre of the view: |∂u/∂X| + |∂u/∂Y| per drawing-buffer pixel, from
 * the uv the probe has under the centre pixel and under its right and upper neighbours
 * (three's raycast, the same interpolated uv the shader gets). null when the centre misses the probe.
 */
export function uvFwidthAtCentre(mesh: Object3D, camera: Camera, bufferWidth: number, bufferHeight: number): number | null {
  const c = uvAt(mesh, camera, 0, 0);
  const right = uvAt(mesh, camera, 2 / bufferWidth, 0);
  const up = uvAt(mesh, camera, 0, 2 / bufferHeight);
  if (!c || !right || !up) return null;
  return Math.abs(right.x - c.x) + Math.abs(up.x - c.x);
}
