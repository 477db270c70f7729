// slSupersampleOffset — where sample (i, j) of an n×n grid lies in the pixel footprint, as an offset in the
// pattern's coordinate: the pixel square [-½, ½]² mapped by the screen derivatives (dx, dy) of
// the coordinate. The lecture's "over-sampling", done in the shader.
// Twin: supersampleOffset in src/reference/aa/supersample.ts
#ifndef SL_FNC_SUPERSAMPLEOFFSET
#define SL_FNC_SUPERSAMPLEOFFSET
vec2 slSupersampleOffset(vec2 dx, vec2 dy, int i, int j, int n) {
  vec2 s = (vec2(float(i), float(j)) + 0.5) / float(n) - 0.5;
  return dx * s.x + dy * s.y;
}
#endif
