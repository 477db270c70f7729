// slSampleBias — the lecture's texture2D(tex, uv, bias): the hardware picks the mip level from the
// derivatives of uv (how far the next pixel is) and adds bias to it. bias > 0 reads coarser
// (blurrier) levels, bias < 0 finer (sharper, more aliasing). Fragment shader only: the vertex
// shader has no derivatives. The sum is clamped to the texture's levels; the bias itself to the
// device's MAX_TEXTURE_LOD_BIAS (at least 2).
// Twin: sampleBias in src/reference/texture/sampleLevel.ts
#ifndef SL_FNC_SAMPLEBIAS
#define SL_FNC_SAMPLEBIAS
vec4 slSampleBias(sampler2D tex, vec2 uv, float bias) {
  return texture(tex, uv, bias);
}
#endif
