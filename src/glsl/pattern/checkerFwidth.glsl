// slCheckerFwidth — the checker with each axis's edges one pixel wide ('fwidth'), combined by slCheckerCombine.
// uv: texture coordinates; f: periods per unit of uv; w: the width (fraction of a period).
// dx, dy: the screen derivatives of uv, dFdx(uv) and dFdy(uv).
// w is not used (the same signature as the other patterns).
// Twin: checkerFwidth in src/reference/pattern/checker.ts
#ifndef SL_FNC_CHECKERFWIDTH
#define SL_FNC_CHECKERFWIDTH
#include <sl_pulseSmooth>
#include <sl_fwidthEdge>
#include <sl_checkerCombine>
float slCheckerFwidth(vec2 uv, vec2 dx, vec2 dy, float f, float w) {
  vec2 x = uv * f * 0.5;
  vec2 gx = dx * f * 0.5, gy = dy * f * 0.5;
  return slCheckerCombine(slPulseSmooth(x.x, 0.5, slFwidthEdge(gx.x, gy.x)), slPulseSmooth(x.y, 0.5, slFwidthEdge(gx.y, gy.y)));
}
#endif
