// slDots — a disc of diameter w (a fraction of the cell) centred in each cell of uv·f; coverage
// 1 inside (color1). The unfiltered point sample ('none').
// uv: texture coordinates; f: periods per unit of uv; w: the disc's diameter (fraction of the cell).
// Twin: dots in src/reference/pattern/dots.ts
#ifndef SL_FNC_DOTS
#define SL_FNC_DOTS
float slDots(vec2 uv, float f, float w) {
  return 1.0 - step(0.5 * w, length(fract(uv * f) - 0.5));
}
#endif
