// slPhongShapedLight — slPhongPackedLight for a light whose shape the program knows: `shape` is
// a constant of the program, so the compiler keeps only the terms that shape leaves variable.
//   shape & 3: the kind, 0 directional, 1 point, 2 spot;
//   (shape >> 2) & 3: the decay, exactly 0, 1 or 2, or 3 for another (read from position.w);
//   shape & 16: a cut-off distance (colorCutoff.a is not 0).
// For a light of that shape it adds what slPhongPackedLight adds (same parameters): a directional
// light has no falloff, a point light no cone, no cut-off a window of exactly 1, and
// 1 / max(d^decay, 0.01) is 1, min(1/d, 100) or min(1/d², 100) for decays 0, 1 and 2 (no pow()).
// Twin: phongShapedLight in src/reference/lighting/lightShape.ts
#ifndef SL_FNC_PHONGSHAPEDLIGHT
#define SL_FNC_PHONGSHAPEDLIGHT
#include <sl_lightSums>
#include <sl_cutoffWindow>
#include <sl_distanceAttenuation>
#include <sl_spotAttenuation>
#include <sl_phongLight>
void slPhongShapedLight(inout SlLightSums sums, int shape, vec4 position, vec4 colorCutoff, vec4 spot, float shadow, vec3 p, vec3 n, vec3 e, vec3 specularColor, float shininess) {
  int kind = shape & 3;
  int decay = (shape >> 2) & 3;
  if (kind == 0) {
    slPhongLight(sums, n, position.xyz, e, colorCutoff.rgb * shadow, specularColor, shininess);
    return;
  }
  vec3 toLight = position.xyz - p;
  float d2 = dot(toLight, toLight);
  float invD = inversesqrt(d2);
  vec3 l = toLight * invD;
  float k;
  if (decay == 0) k = 1.0;
  else if (decay == 1) k = min(invD, 100.0);
  else if (decay == 2) k = min(invD * invD, 100.0);
  else k = slDistanceAttenuation(d2 * invD, 0.0, position.w);
  if ((shape & 16) != 0) k *= slCutoffWindow(d2 * invD * colorCutoff.a);
  // spot.xyz carries the cone's scale already, hence scale 1 here
  if (kind == 2) k *= slSpotAttenuation(dot(l, spot.xyz), 1.0, spot.w);
  slPhongLight(sums, n, l, e, colorCutoff.rgb * (k * shadow), specularColor, shininess);
}
#endif
