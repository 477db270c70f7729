// slProbeIrradiance — three.js's LightProbe lights, summed on the CPU into one set of nine spherical-harmonic
// coefficients, at the unit normal n of the lighting space (view, or world with SL_WORLD_SPACE).
// Reads the uniform vec3 slLightProbe[9] (declared by the material; zero without probes) and
// needs three's <common>. three's shGetIrradianceAt, term for term, on the world normal, but
// reading the uniform at constant indices: passed as an array argument, the nine coefficients
// are copied per pixel, which a CPU rasteriser (SwiftShader) pays for dearly.
// Twin: probeIrradiance in src/reference/lighting/probeIrradiance.ts
#ifndef SL_FNC_PROBEIRRADIANCE
#define SL_FNC_PROBEIRRADIANCE
vec3 slProbeIrradiance(vec3 n) {
#ifdef SL_WORLD_SPACE
  vec3 w = n;
#else
  vec3 w = transformNormalByInverseViewMatrix(n, viewMatrix);
#endif
  float x = w.x, y = w.y, z = w.z;
  vec3 result = slLightProbe[0] * 0.886227;
  result += slLightProbe[1] * 2.0 * 0.511664 * y;
  result += slLightProbe[2] * 2.0 * 0.511664 * z;
  result += slLightProbe[3] * 2.0 * 0.511664 * x;
  result += slLightProbe[4] * 2.0 * 0.429043 * x * y;
  result += slLightProbe[5] * 2.0 * 0.429043 * y * z;
  result += slLightProbe[6] * (0.743125 * z * z - 0.247708);
  result += slLightProbe[7] * 2.0 * 0.429043 * x * z;
  result += slLightProbe[8] * 0.429043 * (x * x - y * y);
  return result;
}
#endif
