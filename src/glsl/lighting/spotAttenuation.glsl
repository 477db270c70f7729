// spotAttenuation — three.js's spot cone: smoothstep from the cone's edge to the penumbra's inner edge.
// angleCos is the cosine between the spot's axis and the direction from the light to the point.
float spotAttenuation(float coneCos, float penumbraCos, float angleCos) {
  return smoothstep(coneCos, penumbraCos, angleCos);
}
