// slSampleLevel — textureLod: the mip level is given, not estimated. level 0 is the full image;
// fractional levels blend two levels when the min filter is *_MIPMAP_LINEAR. Works in the
// vertex shader, where there are no derivatives to estimate a level from.
// Twin: sampleLevel in src/reference/texture/sampleLevel.ts
#ifndef SL_FNC_SAMPLELEVEL
#define SL_FNC_SAMPLELEVEL
vec4 slSampleLevel(sampler2D tex, vec2 uv, float level) {
  return textureLod(tex, uv, level);
}
#endif
