// blinnSpecular — Blinn-Phong highlight max(n·h, 0)^p with the half vector h = normalize(l + e);
// zero where n·l <= 0. h is normalised by hand so that l = -e gives 0, not NaN.
float blinnSpecular(vec3 n, vec3 l, vec3 e, float p) {
  vec3 h = l + e;
  h *= inversesqrt(max(dot(h, h), 1e-12));
  float lit = 1.0 - step(dot(n, l), 0.0);
  return lit * pow(max(dot(n, h), 1e-8), p);
}
