// hemisphereIrradiance — three.js's HemisphereLight: ground colour below, sky above,
// mixed by 0.5·(n·up) + 0.5. Colours already include the light's intensity.
vec3 hemisphereIrradiance(vec3 n, vec3 up, vec3 skyColor, vec3 groundColor) {
  return mix(groundColor, skyColor, 0.5 * dot(n, up) + 0.5);
}
