// slSRGBTransferOETF — three's sRGBTransferOETF (linear to sRGB-encoded, colorspace_pars_fragment)
// without pow(): 1.055·x^(1/2.4) − 0.055 as a quartic in u = x^(1/4), two square roots, fitted by
// weighted least squares to minimax on [0.0031308, 1]; x·12.92 below, as three's. Within
// 0.011/255 of three's form, so it changes an 8-bit output on about 0.5% of values, by 1/255.
// Why: a rasteriser that emulates pow() (SwiftShader: log2 and exp2 in software, per channel)
// spent a tenth of a one-light frame on three's form; a GPU spends about the same on either.
// Twin: sRGBTransferOETF in src/reference/output.ts
#ifndef SL_FNC_SRGBTRANSFEROETF
#define SL_FNC_SRGBTRANSFEROETF
vec4 slSRGBTransferOETF(vec4 value) {
  vec3 u = sqrt(sqrt(max(value.rgb, 0.0)));
  vec3 curve = (((0.08129393 * u - 0.33540458) * u + 1.12259039) * u + 0.19617101) * u - 0.06461618;
  return vec4(mix(curve, value.rgb * 12.92, vec3(lessThanEqual(value.rgb, vec3(0.0031308)))), value.a);
}
#endif
