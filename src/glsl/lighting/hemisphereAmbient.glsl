// slHemisphereAmbient — any number of HemisphereLights (plus ambient lights) in one step.
// Each hemisphere light is mix(ground, sky, 0.5·n·up + 0.5) = (sky+ground)/2 + ½(sky−ground)(n·up),
// which is affine in n, so their sum is base + gradient·n: `base` gathers every light's mean
// (and the AmbientLights), `gradient` = Σ ½(sky−ground) ⊗ up (packLights folds them). Exact,
// and no loop per pixel. n: unit normal in the space the lights were folded in.
// Twin: hemisphereAmbient in src/reference/lighting/hemisphereAmbient.ts
#ifndef SL_FNC_HEMISPHEREAMBIENT
#define SL_FNC_HEMISPHEREAMBIENT
vec3 slHemisphereAmbient(vec3 n, vec3 base, mat3 gradient) {
  return base + gradient * n;
}
#endif
