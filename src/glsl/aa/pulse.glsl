// pulse — the lecture's stripe test as a coverage function of the continuous coordinate x:
// 1 where fract(x) < w (color1), else 0. The unfiltered point sample ('none').
// pulseCentre — offset of x from the centre of its pulse, in [-0.5, 0.5): the pulse is |c| < w/2.
float pulse(float x, float w) {
  return 1.0 - step(w, fract(x));
}

float pulseCentre(float x, float w) {
  return fract(x - 0.5 * w + 0.5) - 0.5;
}
