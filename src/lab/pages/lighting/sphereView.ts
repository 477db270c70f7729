// The claims' geometry, from the camera's definition alone (no code shared with what draws):
// the unit sphere at the origin seen by the page's home camera, on the +z axis at distance
// CAMERA_DISTANCE with three's default 40° vertical field of view, looking at the centre.
// Points are kept in the plane x = 0, whose image is the middle column of a view whatever
// its width: side by side, the left view's middle is x = 0.25 of the canvas, the right's 0.75.
import { CAMERA_DISTANCE } from './camera';

export type V3 = readonly [number, number, number];

const FOV = 40; // createOrbitCamera's default
const TAN = Math.tan(((FOV / 2) * Math.PI) / 180);
const EYE: V3 = [0, 0, CAMERA_DISTANCE];

const sub = (a: V3, b: V3): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a: V3, b: V3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const unit = (a: V3): V3 => {
  const l = Math.hypot(a[0], a[1], a[2]);
  return [a[0] / l, a[1] / l, a[2] / l];
};

/** The canvas row (fraction from the top) a point is seen at. */
export const rowOf = (p: V3): number => 0.5 - (0.5 * (p[1] / (CAMERA_DISTANCE - p[2]))) / TAN;

/** The front point of the sphere seen at canvas row `y` in the middle column (its normal is itself). */
export function pointAtRow(y: number): V3 {
  const d = unit([0, (0.5 - y) * 2 * TAN, -1]);
  const b = dot(EYE, d);
  const t = -b - Math.sqrt(b * b - (dot(EYE, EYE) - 1));
  return [EYE[0] + t * d[0], EYE[1] + t * d[1], EYE[2] + t * d[2]];
}

/** A light of the claims: a direction towards it, or a position. */
export type ClaimLight = { direction: V3 } | { position: V3 };

/** l at a point p of the sphere: the direction, or towards the position. */
export const toLight = (light: ClaimLight, p: V3): V3 => ('direction' in light ? unit(light.direction) : unit(sub(light.position, p)));

/** e at a point p: towards the camera. */
export const toEye = (p: V3): V3 => unit(sub(EYE, p));

/** (n·h) at a point p of the sphere (n = p), h halfway between l and e. */
export const nDotH = (light: ClaimLight, p: V3): number => {
  const l = toLight(light, p);
  const e = toEye(p);
  return dot(p, unit([l[0] + e[0], l[1] + e[1], l[2] + e[2]]));
};

export const nDotL = (light: ClaimLight, p: V3): number => dot(p, toLight(light, p));

/**
 * Where a Blinn-Phong or Phong highlight peaks for a light in the plane x = 0: the point whose
 * normal halves l and e (n·h = 1, and there e·r = 1 too), found along the sphere's visible
 * meridian x = 0 by a fine search; as degrees above the centre.
 */
export function highlightAngle(light: ClaimLight): number {
  let best = -Infinity;
  let angle = 0;
  for (let i = -8900; i <= 8900; i++) {
    const p = pointAt(i / 100);
    if (dot(p, toEye(p)) <= 0) continue;
    const v = nDotH(light, p);
    if (v > best) {
      best = v;
      angle = i / 100;
    }
  }
  return angle;
}

/** The canvas row of the highlight's peak. */
export const highlightRow = (light: ClaimLight): number => rowAt(highlightAngle(light));

/** (e·r) at a point p of the sphere, r = reflect(−l, n) = 2(n·l)n − l: Phong's term. */
export const eDotR = (light: ClaimLight, p: V3): number => {
  const l = toLight(light, p);
  const k = 2 * dot(p, l);
  return dot(toEye(p), [k * p[0] - l[0], k * p[1] - l[1], k * p[2] - l[2]]);
};

/** The distance from a point p to a point light. */
export const distanceTo = (position: V3, p: V3): number => Math.hypot(...sub(position, p));

/** The canvas row of the sphere's point at `degrees` above the centre, on the middle column. */
export const rowAt = (degrees: number): number => rowOf(pointAt(degrees));
export const pointAt = (degrees: number): V3 => [0, Math.sin((degrees * Math.PI) / 180), Math.cos((degrees * Math.PI) / 180)];
