// SlLightSums — the local lighting model kept as light sums, so that the material's colours (uniform,
// vertex colour, texture, pattern) multiply them once, after the loop over the lights:
// ambient = l_a (irradiance of ambient, hemisphere and probe lights), diffuse = Σ max(n·l,0)·c_light,
// specular = Σ s·c_light (brdf 'classic') or Σ (n·l)·c_light·BRDF (brdf 'three', c_s inside).
// Twin: LightSums (interface) in src/reference/lighting/phongModel.ts
#ifndef SL_STRUCT_LIGHTSUMS
#define SL_STRUCT_LIGHTSUMS
struct SlLightSums {
  vec3 ambient;
  vec3 diffuse;
  vec3 specular;
};
#endif
