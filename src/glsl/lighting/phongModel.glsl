// phongModel — the classic local lighting model, kept as two sums so that a surface colour
// (vertex colour, texture, pattern) can multiply the diffuse and ambient part alone:
//   color = add + scaled * surface
//   scaled = c_a·l_a + Σ max(n·l,0)·c_light·c_d      add = c_e + Σ s·c_light·c_s
// SL_SPECULAR_PHONG picks (e·r)^p, otherwise Blinn's (n·h)^p; SL_TWO_SIDED flips n towards each light.
struct PhongSurface {
  vec3 emissive;
  vec3 ambient;
  vec3 diffuse;
  vec3 specular;
  float shininess;
};

struct PhongTerms {
  vec3 scaled;
  vec3 add;
};

PhongTerms phongBegin(PhongSurface s, vec3 ambientLight) {
  return PhongTerms(s.ambient * ambientLight, s.emissive);
}

float specularTerm(vec3 n, vec3 l, vec3 e, float p) {
#ifdef SL_SPECULAR_PHONG
  return phongSpecular(n, l, e, p);
#else
  return blinnSpecular(n, l, e, p);
#endif
}

// Adds one light arriving from unit direction l with colour × intensity cl.
void phongLight(inout PhongTerms t, PhongSurface s, vec3 n, vec3 l, vec3 e, vec3 cl) {
#ifdef SL_TWO_SIDED
  n = faceforward(n, -l, n);
#endif
  t.scaled += lambert(n, l) * cl * s.diffuse;
  t.add += specularTerm(n, l, e, s.shininess) * cl * s.specular;
}

vec3 phongColor(PhongTerms t, vec3 surface) {
  return t.add + t.scaled * surface;
}
