// mipLevel — the level of detail the hardware would use at this fragment for uv on a
// texture of size texels: mipLevelFromGradients fed with dFdx(uv) and dFdy(uv).
// Fragment shader only. Needs mipLevelFromGradients.
float mipLevel(vec2 uv, vec2 size) {
  return mipLevelFromGradients(dFdx(uv), dFdy(uv), size);
}
