// slProbeIrradiance — the band-2 (quadratic) part of three.js's LightProbe irradiance at the unit
// normal n of the lighting space: Σ q_k·m_k(n) over the monomials x², y², z², xy, xz, yz. The
// constant and linear bands are folded into the ambient colour and the hemisphere gradient on the
// CPU (src/materials/lighting/probeFold.ts), which also turns the coefficients into the lighting
// space: per pixel only these six products remain (the whole SH per pixel cost a CPU rasteriser
// as much as a light).
// Reads the uniform vec3 slProbeQuadratic[6] (declared by the material; zero without probes).
// Twin: probeIrradiance in src/reference/lighting/probeIrradiance.ts
#ifndef SL_FNC_PROBEIRRADIANCE
#define SL_FNC_PROBEIRRADIANCE
vec3 slProbeIrradiance(vec3 n) {
  return slProbeQuadratic[0] * (n.x * n.x) + slProbeQuadratic[1] * (n.y * n.y) + slProbeQuadratic[2] * (n.z * n.z)
    + slProbeQuadratic[3] * (n.x * n.y) + slProbeQuadratic[4] * (n.x * n.z) + slProbeQuadratic[5] * (n.y * n.z);
}
#endif
