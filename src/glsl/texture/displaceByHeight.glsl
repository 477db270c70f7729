// slDisplaceByHeight — a vertex position moved along its normal by height × scale (a height map).
// In the vertex shader, read height with slSampleLevel (textureLod): there are no
// derivatives there, so the hardware cannot pick a level by itself.
// Twin: displaceByHeight in src/reference/texture/displaceByHeight.ts
#ifndef SL_FNC_DISPLACEBYHEIGHT
#define SL_FNC_DISPLACEBYHEIGHT
vec3 slDisplaceByHeight(vec3 position, vec3 normal, float height, float scale) {
  return position + normal * (height * scale);
}
#endif
