// slDiscQuadrant — signed (odd in X and in Y) area of disc ∩ [0,X]×[0,Y] for a disc of radius r at 0:
// X·Y inside the disc, else S(X) + S(Y) − πr²/4; sx, sy: slDiscSegment of |X|, |Y| (the
// caller has them already).
// Twin: discQuadrant in src/reference/aa/discBox.ts
#ifndef SL_FNC_DISCQUADRANT
#define SL_FNC_DISCQUADRANT
float slDiscQuadrant(float X, float Y, float sx, float sy, float r) {
  float ax = min(abs(X), r);
  float ay = min(abs(Y), r);
  float inside = step(ax * ax + ay * ay, r * r);
  return sign(X) * sign(Y) * mix(sx + sy - 0.25 * 3.14159265358979 * r * r, ax * ay, inside);
}
#endif
