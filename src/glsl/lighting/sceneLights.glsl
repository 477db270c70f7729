// sceneLights — three.js's lights (and the material's fixed lights) as uniforms with a live
// count, so adding, removing or hiding a light never needs a new program (three's own
// materials recompile on every change of light count: three.js issue 20304).
// Directional, point and spot lights share one packed form and one loop:
//   position.w = 0: a direction towards the light (unit), else a position (w = 1);
//   falloff = (1/cut-off distance, decay, spot scale, spot offset); lights without a cut-off
//   get 0, non-spots a cone that lets everything through, directional lights a decay of 0,
//   so every kind runs the same code with no branch and no division but one. Ambient and hemisphere lights arrive folded (hemisphereAmbient).
// Positions and directions are already in the lighting space (view or world).
// With SL_UNROLLED_LIGHTS the count is compiled in instead (the material's lightLoop:
// 'unrolled'), as three does it: faster per pixel where loops are dear, a program per count.
uniform vec3 slAmbientLight;
uniform mat3 slHemisphereGradient;
uniform vec4 slLightPosition[SL_MAX_LIGHTS];
uniform vec3 slLightColor[SL_MAX_LIGHTS];
uniform vec3 slLightAxis[SL_MAX_LIGHTS];
uniform vec4 slLightFalloff[SL_MAX_LIGHTS];
uniform int slLightCount;

// One packed light's share at point p (unit normal n, unit eye vector e), added to the sums.
void phongPackedLight(inout LightSums sums, vec4 position, vec3 color, vec3 axis, vec4 falloff, vec3 p, vec3 n, vec3 e, float shininess) {
  vec3 toLight = position.xyz - p * position.w;
  float d2 = dot(toLight, toLight);
  float invD = inversesqrt(d2);
  vec3 l = toLight * invD;
  float k = distanceAttenuation(d2 * invD, falloff.x, falloff.y) * spotAttenuation(dot(l, axis), falloff.z, falloff.w);
  phongLight(sums, n, l, e, color * k, shininess);
}

// The whole model at point p with unit normal n and unit eye vector e.
PhongTerms phongSceneLights(PhongSurface s, vec3 p, vec3 n, vec3 e) {
  LightSums sums = LightSums(hemisphereAmbient(n, slAmbientLight, slHemisphereGradient), vec3(0.0), vec3(0.0));
#ifdef SL_UNROLLED_LIGHTS
  #pragma unroll_loop_start
  for ( int i = 0; i < SL_UNROLLED_LIGHT_COUNT; i ++ ) {
    phongPackedLight(sums, slLightPosition[ i ], slLightColor[ i ], slLightAxis[ i ], slLightFalloff[ i ], p, n, e, s.shininess);
  }
  #pragma unroll_loop_end
#else
  for (int i = 0; i < slLightCount; i++) {
    phongPackedLight(sums, slLightPosition[i], slLightColor[i], slLightAxis[i], slLightFalloff[i], p, n, e, s.shininess);
  }
#endif
  return phongTerms(s, sums);
}
