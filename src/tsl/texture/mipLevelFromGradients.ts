// TSL sibling of src/glsl/texture/mipLevelFromGradients.glsl; twin: mipLevelFromGradients in src/reference/texture/mipLevelFromGradients.ts.
import { dot, Fn, log2, max } from 'three/tsl';
import { fnLayout, type V2 } from '../aa/fnLayout';

/**
 * slMipLevelFromGradients: λ = log2(max(|dx·size|, |dy·size|)) (OpenGL ES 3.0 §3.8.10), the
 * level the hardware would pick; in a fragment stage, slMipLevelFromGradients(dFdx(uv), dFdy(uv), size).
 */
export const slMipLevelFromGradients = /* @__PURE__ */ Fn(([dx, dy, size]: [V2, V2, V2]) => {
  const a = dx.mul(size).toVar();
  const b = dy.mul(size).toVar();
  return log2(max(dot(a, a), dot(b, b))).mul(0.5);
}).setLayout(fnLayout('slMipLevelFromGradients', 'float', { dx: 'vec2', dy: 'vec2', size: 'vec2' }));
