// sceneLights — three.js's lights (and the material's fixed lights) as data with a live
// count, so adding, removing or hiding a light never needs a new program (three's own
// materials recompile on every change of light count: three.js issue 20304).
// Directional, point and spot lights share one packed form and one loop. Each light is one
// row of four RGBA float texels in slLightData:
//   0: xyz a position, or for a directional light the unit direction towards it;
//      w the decay (≥ 0), or −1 for a directional light (its d is 1, so no falloff);
//   1: rgb the colour × intensity; a 1/cut-off distance, 0 for none;
//   2: xyz the spot axis × the cone's scale, w its offset (0 and 1 for a light with no cone);
//   3: x the light's shadow slot (SL_NO_SHADOW for none), see shadowSlots.glsl;
// so every kind runs the same code with no branch and no division but one. Ambient,
// hemisphere and light-probe lights arrive folded (hemisphereAmbient, slLightProbe).
// Why a texture and not uniform arrays: a uniform array read at a loop index is a per-pixel
// gather on CPU renderers (SwiftShader, WebGL without a GPU), a texel fetch is one load per
// texel; on GPUs both are cheap.
// Positions and directions are already in the lighting space (view or world).
// With SL_UNROLLED_LIGHTS the count is compiled in instead (the material's lightLoop:
// 'unrolled'), as three does it, a program per count: kept to compare the two approaches.
// The uniforms it reads (declared by the material, see litShaders.ts): slAmbientLight,
// slHemisphereGradient, slLightData, slLightCount; and slShadowOf (shadowSlots).

// One packed light's share at point p (unit normal n, unit eye vector e), added to the sums.
void phongPackedLight(inout LightSums sums, vec4 position, vec4 colorCutoff, vec4 spot, float shadow, vec3 p, vec3 n, vec3 e, vec3 specularColor, float shininess) {
  vec3 toLight = position.xyz - p * step(0.0, position.w);
  float d2 = dot(toLight, toLight);
  float invD = inversesqrt(d2);
  vec3 l = toLight * invD;
  // spot.xyz carries the cone's scale already, hence scale 1 here
  float k = distanceAttenuation(d2 * invD, colorCutoff.a, position.w) * spotAttenuation(dot(l, spot.xyz), 1.0, spot.w);
  slLight(sums, n, l, e, colorCutoff.rgb * (k * shadow), specularColor, shininess);
}

// Light number i of slLightData.
void phongLightSlot(inout LightSums sums, int i, vec3 p, vec3 n, vec3 e, vec3 specularColor, float shininess) {
  vec4 shadowTexel = texelFetch(slLightData, ivec2(3, i), 0);
  phongPackedLight(sums, texelFetch(slLightData, ivec2(0, i), 0), texelFetch(slLightData, ivec2(1, i), 0), texelFetch(slLightData, ivec2(2, i), 0), slShadowOf(int(shadowTexel.x)), p, n, e, specularColor, shininess);
}

// Every light at point p with unit normal n and unit eye vector e: the irradiance sums.
LightSums phongSceneLights(vec3 p, vec3 n, vec3 e, vec3 specularColor, float shininess) {
  vec3 ambient = hemisphereAmbient(n, slAmbientLight, slHemisphereGradient) + slProbeIrradiance(n);
  LightSums sums = LightSums(ambient, vec3(0.0), vec3(0.0));
#ifdef SL_UNROLLED_LIGHTS
  #pragma unroll_loop_start
  for ( int i = 0; i < SL_UNROLLED_LIGHT_COUNT; i ++ ) {
    phongLightSlot(sums, UNROLLED_LOOP_INDEX, p, n, e, specularColor, shininess);
  }
  #pragma unroll_loop_end
#else
  // do … while, not for: SwiftShader runs a loop body once more than the loop iterates when
  // the test comes first (a last pass with every pixel masked off, but paid for). No `if`
  // around it either, as CPU renderers pay for code a branch skips: with no lights, row 0
  // holds a black light (BLACK_LIGHT), which adds exactly nothing.
  int i = 0;
  do {
    phongLightSlot(sums, i, p, n, e, specularColor, shininess);
  } while (++i < slLightCount);
#endif
  return sums;
}
