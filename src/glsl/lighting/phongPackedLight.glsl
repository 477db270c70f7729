// slPhongPackedLight — one directional, point or spot light in the packed form (see slPhongLightSlot) added
// to the sums at point p (unit normal n, unit eye vector e), times its shadow factor (1 = lit):
//   position: xyz a position, or the unit direction towards a directional light; w the decay
//             (>= 0), or −1 for a directional light (its d is then 1, so no falloff);
//   colorCutoff: rgb colour × intensity, a 1/cut-off distance (0: none);
//   spot: xyz the spot axis × the cone's scale, w its offset (0, 0, 0, 1 for no cone);
// so every kind runs the same code, with no branch and no division but one.
// Twin: phongPackedLight in src/reference/lighting/sceneLights.ts
#ifndef SL_FNC_PHONGPACKEDLIGHT
#define SL_FNC_PHONGPACKEDLIGHT
#include <sl_lightSums>
#include <sl_distanceAttenuation>
#include <sl_spotAttenuation>
#include <sl_phongLight>
void slPhongPackedLight(inout SlLightSums sums, vec4 position, vec4 colorCutoff, vec4 spot, float shadow, vec3 p, vec3 n, vec3 e, vec3 specularColor, float shininess) {
  vec3 toLight = position.xyz - p * step(0.0, position.w);
  float d2 = dot(toLight, toLight);
  float invD = inversesqrt(d2);
  vec3 l = toLight * invD;
  // spot.xyz carries the cone's scale already, hence scale 1 here
  float k = slDistanceAttenuation(d2 * invD, colorCutoff.a, position.w) * slSpotAttenuation(dot(l, spot.xyz), 1.0, spot.w);
  slPhongLight(sums, n, l, e, colorCutoff.rgb * (k * shadow), specularColor, shininess);
}
#endif
