// sceneLights — three.js's lights (and the material's fixed lights) as uniforms with a live
// count, so adding, removing or hiding a light never needs a new program (three's own
// materials recompile on every change of light count: three.js issue 20304).
// Directional, point and spot lights share one packed form and one loop — loops are what
// cost in a fragment shader, not the data:
//   position.w = 0: a direction towards the light (unit), else a position (w = 1);
//   falloff = (cut-off distance, decay, cone cos, penumbra cos); non-spots get a cone that
//   lets everything through and directional lights a decay of 0, so every kind runs the
//   same code with no branch. Ambient and hemisphere lights arrive folded (hemisphereAmbient).
// Positions and directions are already in the lighting space (view or world).
uniform vec3 slAmbientLight;
uniform mat3 slHemisphereGradient;
uniform vec4 slLightPosition[SL_MAX_LIGHTS];
uniform vec3 slLightColor[SL_MAX_LIGHTS];
uniform vec3 slLightAxis[SL_MAX_LIGHTS];
uniform vec4 slLightFalloff[SL_MAX_LIGHTS];
uniform int slLightCount;

// The whole model at point p with unit normal n and unit eye vector e.
PhongTerms phongSceneLights(PhongSurface s, vec3 p, vec3 n, vec3 e) {
  LightSums sums = LightSums(hemisphereAmbient(n, slAmbientLight, slHemisphereGradient), vec3(0.0), vec3(0.0));
  for (int i = 0; i < slLightCount; i++) {
    vec4 position = slLightPosition[i];
    vec4 falloff = slLightFalloff[i];
    vec3 toLight = position.xyz - p * position.w;
    float d = length(toLight);
    vec3 l = toLight / d;
    float k = distanceAttenuation(d, falloff.x, falloff.y) * spotAttenuation(falloff.z, falloff.w, dot(l, slLightAxis[i]));
    phongLight(sums, n, l, e, slLightColor[i] * k, s.shininess);
  }
  return phongTerms(s, sums);
}
