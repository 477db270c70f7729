// slProbeIrradiance — three.js's LightProbe lights, summed on the CPU into one set of nine
// spherical-harmonic coefficients (slLightProbe, zero without probes), at the normal n of
// the lighting space. Evaluated by three's own shGetIrradianceAt on the world normal.
vec3 slProbeIrradiance(vec3 n) {
#ifdef SL_WORLD_SPACE
  return shGetIrradianceAt(n, slLightProbe);
#else
  return shGetIrradianceAt(transformNormalByInverseViewMatrix(n, viewMatrix), slLightProbe);
#endif
}
