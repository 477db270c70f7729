// sceneLights — three.js's lights (and the material's fixed lights) as fixed-size uniform
// arrays with live counts, so adding, removing or hiding a light never needs a new program
// (three's own materials recompile on every change of light count: three.js issue 20304).
// Positions and directions arrive already in the lighting space (view or world).
struct SlDirectionalLight { vec3 direction; vec3 color; };
struct SlPointLight { vec3 position; vec3 color; float distance; float decay; };
struct SlSpotLight { vec3 position; vec3 direction; vec3 color; float distance; float decay; float coneCos; float penumbraCos; };
struct SlHemisphereLight { vec3 direction; vec3 skyColor; vec3 groundColor; };

uniform vec3 slAmbientLight;
uniform SlDirectionalLight slDirectionalLights[SL_MAX_DIRECTIONAL];
uniform SlPointLight slPointLights[SL_MAX_POINT];
uniform SlSpotLight slSpotLights[SL_MAX_SPOT];
uniform SlHemisphereLight slHemisphereLights[SL_MAX_HEMISPHERE];
uniform int slDirectionalCount;
uniform int slPointCount;
uniform int slSpotCount;
uniform int slHemisphereCount;

// The whole model at point p with unit normal n and unit eye vector e.
PhongTerms phongSceneLights(PhongSurface s, vec3 p, vec3 n, vec3 e) {
  vec3 ambient = slAmbientLight;
  for (int i = 0; i < SL_MAX_HEMISPHERE; i++) {
    if (i >= slHemisphereCount) break;
    SlHemisphereLight h = slHemisphereLights[i];
    ambient += hemisphereIrradiance(n, h.direction, h.skyColor, h.groundColor);
  }
  PhongTerms t = phongBegin(s, ambient);
  for (int i = 0; i < SL_MAX_DIRECTIONAL; i++) {
    if (i >= slDirectionalCount) break;
    phongLight(t, s, n, slDirectionalLights[i].direction, e, slDirectionalLights[i].color);
  }
  for (int i = 0; i < SL_MAX_POINT; i++) {
    if (i >= slPointCount) break;
    SlPointLight L = slPointLights[i];
    vec3 toLight = L.position - p;
    float d = length(toLight);
    phongLight(t, s, n, toLight / d, e, L.color * distanceAttenuation(d, L.distance, L.decay));
  }
  for (int i = 0; i < SL_MAX_SPOT; i++) {
    if (i >= slSpotCount) break;
    SlSpotLight L = slSpotLights[i];
    vec3 toLight = L.position - p;
    float d = length(toLight);
    vec3 l = toLight / d;
    float cone = spotAttenuation(L.coneCos, L.penumbraCos, dot(l, L.direction));
    phongLight(t, s, n, l, e, L.color * cone * distanceAttenuation(d, L.distance, L.decay));
  }
  return t;
}
