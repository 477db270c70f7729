// slSampleGrad — textureGrad with the screen-space derivatives of uv scaled by gradScale: the hardware
// filters as if the next pixel were gradScale times further away. gradScale 1 is the automatic
// level; 2 is one level coarser, and (unlike a bias) the anisotropic footprint is scaled too, so
// anisotropic filtering widens along its axis. Fragment shader only.
// Twin: sampleGrad in src/reference/texture/sampleLevel.ts
#ifndef SL_FNC_SAMPLEGRAD
#define SL_FNC_SAMPLEGRAD
vec4 slSampleGrad(sampler2D tex, vec2 uv, float gradScale) {
  return textureGrad(tex, uv, dFdx(uv) * gradScale, dFdy(uv) * gradScale);
}
#endif
