// phongModel — the classic local lighting model, kept as two sums so that a surface colour
// (vertex colour, texture, pattern) can multiply the diffuse and ambient part alone:
//   color = add + scaled * surface
//   scaled = c_a·l_a + c_d·Σ max(n·l,0)·c_light      add = c_e + c_s·Σ s·c_light
// The lights are summed first (LightSums) and the material's colours multiply the sums once:
// the same maths, but the loop over lights carries 6 floats instead of the whole material.
// SL_SPECULAR_PHONG picks (e·r)^p, otherwise Blinn's (n·h)^p; SL_TWO_SIDED flips n towards each light.
struct PhongSurface {
  vec3 emissive;
  vec3 ambient;
  vec3 diffuse;
  vec3 specular;
  float shininess;
};

struct LightSums {
  vec3 ambient;
  vec3 diffuse;
  vec3 specular;
};

struct PhongTerms {
  vec3 scaled;
  vec3 add;
};

float specularTerm(vec3 n, vec3 l, vec3 e, float p) {
#ifdef SL_SPECULAR_PHONG
  return phongSpecular(n, l, e, p);
#else
  return blinnSpecular(n, l, e, p);
#endif
}

// Adds one light arriving from unit direction l with colour × intensity cl; p is the shininess.
void phongLight(inout LightSums sums, vec3 n, vec3 l, vec3 e, vec3 cl, float p) {
#ifdef SL_TWO_SIDED
  n = faceforward(n, -l, n);
#endif
  sums.diffuse += lambert(n, l) * cl;
  sums.specular += specularTerm(n, l, e, p) * cl;
}

PhongTerms phongTerms(PhongSurface s, LightSums sums) {
  return PhongTerms(s.ambient * sums.ambient + s.diffuse * sums.diffuse, s.emissive + s.specular * sums.specular);
}

vec3 phongColor(PhongTerms t, vec3 surface) {
  return t.add + t.scaled * surface;
}
