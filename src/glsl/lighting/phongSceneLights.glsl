// slPhongSceneLights — every light of the scene (and the material's fixed lights) at point p with unit normal
// n and unit eye vector e, as light sums; specularColor c_s, shininess p. three.js's lights as
// data with a live count, so adding, removing or hiding a light never needs a new program
// (three's own materials recompile on every change of light count: three.js issue 20304).
// Ambient, hemisphere and probe lights arrive folded; directional, point and spot lights share
// one packed form and one loop. Positions and directions are in the lighting space (view, or
// world with SL_WORLD_SPACE). With SL_UNROLLED_LIGHTS the loop is the material's
// slPhongUnrolledLights instead (lightLoop: 'unrolled'): the light count written into its source,
// which three unrolls, as three does it, a program per count (a count cannot live in a library file).
// A program specialised to the scene (SL_SPECIALISED, lightLoop 'auto') leaves out the hemisphere
// gradient and the probe term unless SL_HEMISPHERE / SL_PROBE say the scene has them, and loops
// the material's way: SL_INLINE_LIGHTS lights unrolled from the uniform block
// (slPhongInlineLights), or the pixel's cluster (SL_CLUSTERED, slPhongClusteredLights).
// Reads the uniforms (declared by the material, litShaders.ts) slAmbientLight, slHemisphereGradient,
// slLightCount, and those of slProbeIrradiance and slPhongLightSlot; with SL_DEBUG_LIGHT_COUNT
// it sets the material's slLightsEvaluated.
// Twin: phongSceneLights in src/reference/lighting/sceneLights.ts
#ifndef SL_FNC_PHONGSCENELIGHTS
#define SL_FNC_PHONGSCENELIGHTS
#include <sl_lightSums>
#include <sl_hemisphereAmbient>
#include <sl_probeIrradiance>
#include <sl_phongLightSlot>
SlLightSums slPhongSceneLights(vec3 p, vec3 n, vec3 e, vec3 specularColor, float shininess) {
#if !defined( SL_SPECIALISED ) || defined( SL_HEMISPHERE )
  vec3 ambient = slHemisphereAmbient(n, slAmbientLight, slHemisphereGradient);
#else
  vec3 ambient = slAmbientLight;
#endif
#if !defined( SL_SPECIALISED ) || defined( SL_PROBE )
  ambient += slProbeIrradiance(n);
#endif
  SlLightSums sums = SlLightSums(ambient, vec3(0.0), vec3(0.0));
#if defined( SL_CLUSTERED )
  slPhongClusteredLights(sums, p, n, e, specularColor, shininess);
#elif defined( SL_INLINE_LIGHTS )
  slPhongInlineLights(sums, p, n, e, specularColor, shininess);
#elif defined( SL_UNROLLED_LIGHTS )
  slPhongUnrolledLights(sums, p, n, e, specularColor, shininess);
#else
  // do … while, not for: SwiftShader runs a loop body once more than the loop iterates when
  // the test comes first (a last pass with every pixel masked off, but paid for). No `if`
  // around it either, as CPU renderers pay for code a branch skips: with no lights, row 0
  // holds a black light (BLACK_LIGHT), which adds exactly nothing.
  int i = 0;
  do {
    slPhongLightSlot(sums, i, p, n, e, specularColor, shininess);
  } while (++i < slLightCount);
#ifdef SL_DEBUG_LIGHT_COUNT
  slLightsEvaluated = float(slLightCount);
#endif
#endif
  return sums;
}
#endif
