// displaceByHeight — a vertex moved along its normal by height × scale (a height map).
// In the vertex shader, read height with sampleLevel (textureLod): there are no
// derivatives there, so the hardware cannot pick a level by itself.
vec3 displaceByHeight(vec3 position, vec3 normal, float height, float scale) {
  return position + normal * (height * scale);
}
