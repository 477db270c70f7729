// slDiscSegment — area of the part of a disc of radius r centred at 0 with 0 <= x <= X (X >= 0):
// ∫0^X sqrt(r² - t²) dt, the area of a strip of the half disc.
// Twin: discSegment in src/reference/aa/discBox.ts
#ifndef SL_FNC_DISCSEGMENT
#define SL_FNC_DISCSEGMENT
#include <sl_asinPositive>
float slDiscSegment(float X, float r) {
  X = min(X, r);
  return 0.5 * (X * sqrt(max(r * r - X * X, 0.0)) + r * r * slAsinPositive(X / r));
}
#endif
