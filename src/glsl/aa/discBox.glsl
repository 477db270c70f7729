// discBox — the average of a lattice of discs (radius r, one centred in each unit cell) over an
// axis-aligned box [p0, p1] (cell units), in closed form (asin by a polynomial). A(x, y) = ∫0^x∫0^y disc is built from
//   discSegment(X) = ∫0^X sqrt(r² - t²) dt        (area of a strip of the half disc; odd in X)
//   discQuadrant(X, Y) = area of disc ∩ [0,X]×[0,Y] = X·Y inside the disc, else S(X)+S(Y)-πr²/4
// and the box average is its second difference. Full cells and strips are separable, so their
// differences are taken as products of differences (no cancellation); only the corner terms
// need a four-term difference, whose values are O(r²): accurate for boxes of area >~ (r/32)².
const float SL_PI = 3.14159265358979;

// asin(z) for z in [0, 1] (Abramowitz & Stegun 4.4.46, |error| <= 2e-8 rad, below float32's
// own): several times cheaper than asin() on software rasterisers. The 8-term form matters: the
// 4-term one (5e-5) is fine for asin itself but its slope error shows in the box differences.
float asinPositive(float z) {
  float p = -0.0012624911;
  p = p * z + 0.0066700901;
  p = p * z - 0.0170881256;
  p = p * z + 0.0308918810;
  p = p * z - 0.0501743046;
  p = p * z + 0.0889789874;
  p = p * z - 0.2145988016;
  p = p * z + 1.5707963050;
  return 1.5707963268 - sqrt(max(1.0 - z, 0.0)) * p;
}

// Area of the part of a disc of radius r centred at 0 with 0 <= x <= X (X >= 0).
float discSegment(float X, float r) {
  X = min(X, r);
  return 0.5 * (X * sqrt(max(r * r - X * X, 0.0)) + r * r * asinPositive(X / r));
}

// Signed (odd in X and in Y) area of disc ∩ [0,X]×[0,Y]; sx, sy: discSegment of |X|, |Y|.
float discQuadrant(float X, float Y, float sx, float sy, float r) {
  float ax = min(abs(X), r);
  float ay = min(abs(Y), r);
  float inside = step(ax * ax + ay * ay, r * r);
  return sign(X) * sign(Y) * mix(sx + sy - 0.25 * SL_PI * r * r, ax * ay, inside);
}

float discBox(vec2 p0, vec2 p1, float r) {
  r = max(r, 1e-6);
  vec2 n0 = floor(p0), n1 = floor(p1);
  vec2 q0 = p0 - n0 - 0.5, q1 = p1 - n1 - 0.5; // offsets from the cells' disc centres
  float M = SL_PI * r * r;
  // Area of the disc left of q (per cell): 2·G(q) + M/2, G(q) = sign(q)·S(|q|).
  float gx0 = sign(q0.x) * discSegment(abs(q0.x), r), gx1 = sign(q1.x) * discSegment(abs(q1.x), r);
  float gy0 = sign(q0.y) * discSegment(abs(q0.y), r), gy1 = sign(q1.y) * discSegment(abs(q1.y), r);
  float dnx = n1.x - n0.x, dny = n1.y - n0.y;
  // A = nx·ny·M + nx·row(qy) + ny·col(qx) + corner(qx, qy), with row/col = 2G + M/2 the disc area
  // below/left of q in one cell: the separable parts' second differences are products.
  float sep = M * dnx * dny + dnx * 2.0 * (gy1 - gy0) + dny * 2.0 * (gx1 - gx0);
  // The Gx + Gy + M/4 parts of the corners cancel in the second difference; the g parts do not.
  float g = discQuadrant(q1.x, q1.y, abs(gx1), abs(gy1), r) - discQuadrant(q0.x, q1.y, abs(gx0), abs(gy1), r)
          - discQuadrant(q1.x, q0.y, abs(gx1), abs(gy0), r) + discQuadrant(q0.x, q0.y, abs(gx0), abs(gy0), r);
  vec2 size = max(p1 - p0, vec2(1e-12));
  return clamp((sep + g) / (size.x * size.y), 0.0, 1.0);
}
