// slRadialDirection — the unit vector along q (from a centre: the dot's cell centre, the rings' centre), and
// (1, 0) at q = 0, where any unit vector will do: the direction across which a radial
// pattern changes, onto which the pixel footprint is projected.
// Twin: radialDirection in src/reference/pattern/radialDirection.ts
#ifndef SL_FNC_RADIALDIRECTION
#define SL_FNC_RADIALDIRECTION
vec2 slRadialDirection(vec2 q) {
  float d = length(q);
  return mix(vec2(1.0, 0.0), q / max(d, 1e-12), step(1e-12, d));
}
#endif
