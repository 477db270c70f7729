// slPlaneUv — the exact uv seen at window position `frag` (pixels, gl_FragCoord convention) in a
// viewport of `viewport` pixels, on a three.js PlaneGeometry of size planeSize lying in its
// object's z = 0 plane: the ray through the pixel is intersected with the plane analytically
// (clipToObject = inverse(P·V·M)). The ground truth samples the pixel square through this
// projective map, not through derivatives. The ray is spanned by the near plane (z = -1) and
// z = 0, not the far plane: with a perspective camera, w at the far plane is ~near/far and
// float32 loses the far point (uv off by whole periods).
// Twin: planeUv in src/reference/aa/planeUv.ts
#ifndef SL_FNC_PLANEUV
#define SL_FNC_PLANEUV
vec2 slPlaneUv(vec2 frag, vec2 viewport, mat4 clipToObject, vec2 planeSize) {
  vec2 ndc = frag / viewport * 2.0 - 1.0;
  vec4 a = clipToObject * vec4(ndc, -1.0, 1.0);
  vec4 b = clipToObject * vec4(ndc, 0.0, 1.0);
  vec3 p0 = a.xyz / a.w;
  vec3 p1 = b.xyz / b.w;
  float t = p0.z / (p0.z - p1.z);
  vec3 p = mix(p0, p1, t);
  return p.xy / planeSize + 0.5;
}
#endif
