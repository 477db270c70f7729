import type { Vec3 } from '../vec3';

/**
 * Twin of slLevelColor (src/glsl/texture/levelColor.glsl): one colour per mip level (linear RGB,
 * every component a multiple of 0.2 so an RGBA8 texture stores it exactly), blended
 * between neighbours for a fractional level. The coloured mip chain paints level k
 * with levelColor(k) and the heat map paints the estimated λ with levelColor(λ), so
 * the two pictures read with one legend.
 */
export const LEVEL_COLORS: readonly Vec3[] = [
  [1, 0.2, 0.2], // 0 red
  [1, 0.6, 0], // 1 orange
  [1, 1, 0.2], // 2 yellow
  [0.2, 0.8, 0.2], // 3 green
  [0, 0.8, 0.8], // 4 cyan
  [0.2, 0.4, 1], // 5 blue
  [0.6, 0.2, 1], // 6 violet
  [1, 0.2, 0.8], // 7 magenta
  [1, 1, 1], // 8 white
  [0.6, 0.6, 0.6], // 9 grey
  [0.2, 0.2, 0.2], // 10 dark grey
  [0.4, 0.2, 0], // 11 brown
];

export function levelColor(level: number): Vec3 {
  const l = Math.min(Math.max(level, 0), LEVEL_COLORS.length - 1);
  const i = Math.floor(l);
  const a = LEVEL_COLORS[i];
  const b = LEVEL_COLORS[Math.min(i + 1, LEVEL_COLORS.length - 1)];
  const t = l - i;
  return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];
}
