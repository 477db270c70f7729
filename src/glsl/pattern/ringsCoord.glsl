// slRingsCoord — the rings' continuous coordinate ρ = f·|uv - (0.5, 0.5)|. Its screen derivatives come
// from uv's by the chain rule: f·n·duv, n the radial unit vector (slRadialDirection).
// Twin: ringsCoord in src/reference/pattern/rings.ts
#ifndef SL_FNC_RINGSCOORD
#define SL_FNC_RINGSCOORD
float slRingsCoord(vec2 uv, float f) {
  return f * length(uv - 0.5);
}
#endif
