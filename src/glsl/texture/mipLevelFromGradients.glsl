// slMipLevelFromGradients — the level of detail λ from the change of uv to the next pixel across (dx) and up
// (dy), for a texture of size texels (OpenGL ES 3.0 §3.8.10): λ = log2(max(|dx·size|, |dy·size|)).
// λ ≤ 0 is magnification; each +1 is a level coarser. WebGL2 has no textureQueryLod, so this is
// how a shader learns the level the hardware would pick (up to the hardware's own approximation
// of the lengths): in a fragment shader, slMipLevelFromGradients(dFdx(uv), dFdy(uv), size).
// Twin: mipLevelFromGradients in src/reference/texture/mipLevelFromGradients.ts
#ifndef SL_FNC_MIPLEVELFROMGRADIENTS
#define SL_FNC_MIPLEVELFROMGRADIENTS
float slMipLevelFromGradients(vec2 dx, vec2 dy, vec2 size) {
  vec2 a = dx * size;
  vec2 b = dy * size;
  return 0.5 * log2(max(dot(a, a), dot(b, b)));
}
#endif
