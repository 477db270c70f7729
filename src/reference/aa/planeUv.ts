import type { Vec2 } from './vec2';

/**
 * Twin of slPlaneUv (src/glsl/aa/planeUv.glsl): the uv a PlaneGeometry of size planeSize (in its object's
 * z = 0 plane) shows at window position frag (pixels from the bottom-left, like gl_FragCoord).
 * clipToObject: inverse(projection · view · model), column-major (THREE.Matrix4.elements).
 */
export function planeUv(frag: Vec2, viewport: Vec2, clipToObject: ArrayLike<number>, planeSize: Vec2): Vec2 {
  const m = clipToObject;
  const nx = (frag[0] / viewport[0]) * 2 - 1;
  const ny = (frag[1] / viewport[1]) * 2 - 1;
  const apply = (z: number) => {
    const x = m[0] * nx + m[4] * ny + m[8] * z + m[12];
    const y = m[1] * nx + m[5] * ny + m[9] * z + m[13];
    const zz = m[2] * nx + m[6] * ny + m[10] * z + m[14];
    const w = m[3] * nx + m[7] * ny + m[11] * z + m[15];
    return [x / w, y / w, zz / w];
  };
  const p0 = apply(-1);
  const p1 = apply(0); // as the GLSL: near plane and z = 0 (see planeUv.glsl)
  const t = p0[2] / (p0[2] - p1[2]);
  const px = p0[0] + (p1[0] - p0[0]) * t;
  const py = p0[1] + (p1[1] - p0[1]) * t;
  return [px / planeSize[0] + 0.5, py / planeSize[1] + 0.5];
}

/** For the tests (no GLSL twin): the exact screen Jacobian of planeUv at a pixel (central differences of half a pixel): [d/dx, d/dy]. */
export function planeUvJacobian(frag: Vec2, viewport: Vec2, clipToObject: ArrayLike<number>, planeSize: Vec2): [Vec2, Vec2] {
  const at = (x: number, y: number) => planeUv([x, y], viewport, clipToObject, planeSize);
  const xp = at(frag[0] + 0.5, frag[1]), xm = at(frag[0] - 0.5, frag[1]);
  const yp = at(frag[0], frag[1] + 0.5), ym = at(frag[0], frag[1] - 0.5);
  return [
    [xp[0] - xm[0], xp[1] - xm[1]],
    [yp[0] - ym[0], yp[1] - ym[1]],
  ];
}
