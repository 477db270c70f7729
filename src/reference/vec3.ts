// Tiny vector maths for the TypeScript twins: plain tuples, so the twins read like the GLSL.
export type Vec3 = readonly [number, number, number];

export const add = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const mul = (a: Vec3, b: Vec3): Vec3 => [a[0] * b[0], a[1] * b[1], a[2] * b[2]];
export const scale = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
export const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const length = (a: Vec3): number => Math.sqrt(dot(a, a));
export const normalize = (a: Vec3): Vec3 => scale(a, 1 / length(a));
export const mix = (a: Vec3, b: Vec3, t: number): Vec3 => add(scale(a, 1 - t), scale(b, t));
/** GLSL reflect(i, n) = i - 2·(n·i)·n */
export const reflect = (i: Vec3, n: Vec3): Vec3 => sub(i, scale(n, 2 * dot(n, i)));
/** GLSL faceforward(n, i, nref): n if nref·i < 0, else -n. */
export const faceforward = (n: Vec3, i: Vec3, nref: Vec3): Vec3 => (dot(nref, i) < 0 ? n : scale(n, -1));

export const clamp = (x: number, lo: number, hi: number): number => Math.min(Math.max(x, lo), hi);
export const step = (edge: number, x: number): number => (x < edge ? 0 : 1);
export const smoothstep = (e0: number, e1: number, x: number): number => {
  const t = clamp((x - e0) / (e1 - e0), 0, 1);
  return t * t * (3 - 2 * t);
};
export const fract = (x: number): number => x - Math.floor(x);
export const mixScalar = (a: number, b: number, t: number): number => a * (1 - t) + b * t;
