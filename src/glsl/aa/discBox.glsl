// slDiscBox — the average of a lattice of discs (radius r, one centred in each unit cell) over the
// axis-aligned box [p0, p1] (cell units), in closed form. A(x, y) = ∫0^x∫0^y disc is built from
// slDiscSegment and slDiscQuadrant, and the box average is its second difference. Full cells and
// strips are separable, so their differences are taken as products of differences (no
// cancellation); only the corner terms need a four-term difference, whose values are O(r²):
// accurate for boxes of area >~ (r/32)².
// Twin: discBox in src/reference/aa/discBox.ts
#ifndef SL_FNC_DISCBOX
#define SL_FNC_DISCBOX
#include <sl_discSegment>
#include <sl_discQuadrant>
float slDiscBox(vec2 p0, vec2 p1, float r) {
  r = max(r, 1e-6);
  vec2 n0 = floor(p0), n1 = floor(p1);
  vec2 q0 = p0 - n0 - 0.5, q1 = p1 - n1 - 0.5; // offsets from the cells' disc centres
  float M = 3.14159265358979 * r * r;
  // Area of the disc left of q (per cell): 2·G(q) + M/2, G(q) = sign(q)·S(|q|).
  float gx0 = sign(q0.x) * slDiscSegment(abs(q0.x), r), gx1 = sign(q1.x) * slDiscSegment(abs(q1.x), r);
  float gy0 = sign(q0.y) * slDiscSegment(abs(q0.y), r), gy1 = sign(q1.y) * slDiscSegment(abs(q1.y), r);
  float dnx = n1.x - n0.x, dny = n1.y - n0.y;
  // A = nx·ny·M + nx·row(qy) + ny·col(qx) + corner(qx, qy), with row/col = 2G + M/2 the disc area
  // below/left of q in one cell: the separable parts' second differences are products.
  float sep = M * dnx * dny + dnx * 2.0 * (gy1 - gy0) + dny * 2.0 * (gx1 - gx0);
  // The Gx + Gy + M/4 parts of the corners cancel in the second difference; the g parts do not.
  float g = slDiscQuadrant(q1.x, q1.y, abs(gx1), abs(gy1), r) - slDiscQuadrant(q0.x, q1.y, abs(gx0), abs(gy1), r)
          - slDiscQuadrant(q1.x, q0.y, abs(gx1), abs(gy0), r) + slDiscQuadrant(q0.x, q0.y, abs(gx0), abs(gy0), r);
  vec2 size = max(p1 - p0, vec2(1e-12));
  return clamp((sep + g) / (size.x * size.y), 0.0, 1.0);
}
#endif
