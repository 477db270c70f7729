// slSpotAttenuation — three.js's spot cone, smoothstep(coneCos, penumbraCos, angleCos), with the division done
// once per light on the CPU: scale = 1/(penumbraCos − coneCos), offset = −coneCos·scale.
// angleCos: cosine between the spot's axis and the direction from the light to the point.
// scale 0, offset 1 gives 1 everywhere (a light with no cone).
// Twin: spotAttenuation in src/reference/lighting/spotAttenuation.ts
#ifndef SL_FNC_SPOTATTENUATION
#define SL_FNC_SPOTATTENUATION
float slSpotAttenuation(float angleCos, float scale, float offset) {
  float t = clamp(angleCos * scale + offset, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}
#endif
