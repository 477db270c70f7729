// slRings — concentric rings around uv (0.5, 0.5): ρ = f·|uv - (0.5, 0.5)|, color1 where fract(ρ) < w.
// The unfiltered point sample ('none').
// uv: texture coordinates; f: periods per unit of uv; w: the width (fraction of a period).
// Twin: rings in src/reference/pattern/rings.ts
#ifndef SL_FNC_RINGS
#define SL_FNC_RINGS
#include <sl_pulse>
#include <sl_ringsCoord>
float slRings(vec2 uv, float f, float w) {
  return slPulse(slRingsCoord(uv, f), w);
}
#endif
