// 2-D helpers for the pattern twins: plain tuples, so the twins read like the GLSL.
export type Vec2 = readonly [number, number];

export const dot2 = (a: Vec2, b: Vec2): number => a[0] * b[0] + a[1] * b[1];
export const length2 = (a: Vec2): number => Math.sqrt(dot2(a, a));
/** GLSL sign(): -1, 0 or 1. */
export const sign = (x: number): number => (x > 0 ? 1 : x < 0 ? -1 : 0);
