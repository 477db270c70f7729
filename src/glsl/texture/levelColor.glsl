// slLevelColor — one colour per mip level (linear RGB; red, orange, yellow, green, cyan, blue, violet,
// magenta, white, grey, dark grey, brown), blended between neighbours for a fractional level
// (clamped to 0 … 11). The coloured mip chain paints level k with slLevelColor(k), so a heat map
// of λ and the hardware's choice of level read with the same legend.
// Twin: levelColor in src/reference/texture/levelColor.ts
#ifndef SL_FNC_LEVELCOLOR
#define SL_FNC_LEVELCOLOR
const vec3 SL_LEVEL_COLORS[12] = vec3[12](
  vec3(1.0, 0.2, 0.2), vec3(1.0, 0.6, 0.0), vec3(1.0, 1.0, 0.2), vec3(0.2, 0.8, 0.2),
  vec3(0.0, 0.8, 0.8), vec3(0.2, 0.4, 1.0), vec3(0.6, 0.2, 1.0), vec3(1.0, 0.2, 0.8),
  vec3(1.0, 1.0, 1.0), vec3(0.6, 0.6, 0.6), vec3(0.2, 0.2, 0.2), vec3(0.4, 0.2, 0.0)
);

vec3 slLevelColor(float level) {
  float l = clamp(level, 0.0, 11.0);
  int i = int(floor(l));
  return mix(SL_LEVEL_COLORS[i], SL_LEVEL_COLORS[min(i + 1, 11)], l - float(i));
}
#endif
