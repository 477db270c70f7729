// slProbeIrradiance — three.js's LightProbe lights, summed on the CPU into one set of nine spherical-harmonic
// coefficients, at the unit normal n of the lighting space (view, or world with SL_WORLD_SPACE).
// Reads the uniform vec3 slLightProbe[9] (declared by the material; zero without probes) and
// needs three's <common> and <lights_pars_begin> (shGetIrradianceAt, on the world normal).
// Twin: probeIrradiance in src/reference/lighting/probeIrradiance.ts
#ifndef SL_FNC_PROBEIRRADIANCE
#define SL_FNC_PROBEIRRADIANCE
vec3 slProbeIrradiance(vec3 n) {
#ifdef SL_WORLD_SPACE
  return shGetIrradianceAt(n, slLightProbe);
#else
  return shGetIrradianceAt(transformNormalByInverseViewMatrix(n, viewMatrix), slLightProbe);
#endif
}
#endif
