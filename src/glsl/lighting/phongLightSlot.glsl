// slPhongLightSlot — light number i of the light texture added to the sums at point p (unit normal n, unit
// eye vector e). Each light is one row of four RGBA float texels of the uniform
// slLightData (declared by the material): texels 0–2 as slPhongPackedLight takes them, texel 3's
// x the light's shadow slot, whose factor slShadowOf(slot) gives (the material's, see
// shadowShaders.ts; 1 for SL_NO_SHADOW). Why a texture and not uniform arrays: a uniform
// array read at a loop index is a per-pixel gather on CPU renderers (SwiftShader, WebGL
// without a GPU), a texel fetch one load per texel; on GPUs both are cheap.
// Light i is in row i / 256, texels (i % 256) * 4 … + 3: any number of lights, in a texture
// of 1024 × ceil(n / 256) texels (the same floats, in the same order, as one row per light).
// Twin: phongLightSlot in src/reference/lighting/sceneLights.ts
#ifndef SL_FNC_PHONGLIGHTSLOT
#define SL_FNC_PHONGLIGHTSLOT
#include <sl_lightSums>
#include <sl_phongPackedLight>
void slPhongLightSlot(inout SlLightSums sums, int i, vec3 p, vec3 n, vec3 e, vec3 specularColor, float shininess) {
  ivec2 at = ivec2((i & 255) * 4, i >> 8);
  vec4 shadowTexel = texelFetch(slLightData, at + ivec2(3, 0), 0);
  slPhongPackedLight(sums, texelFetch(slLightData, at, 0), texelFetch(slLightData, at + ivec2(1, 0), 0), texelFetch(slLightData, at + ivec2(2, 0), 0), slShadowOf(int(shadowTexel.x)), p, n, e, specularColor, shininess);
}
#endif
