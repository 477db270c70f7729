// TSL sibling of src/glsl/aa/planeUv.glsl; twin: planeUv in src/reference/aa/planeUv.ts.
import { Fn, mix, vec4 } from 'three/tsl';
import { fnLayout, type M4, type V2 } from './fnLayout';

/**
 * slPlaneUv: the exact uv at window position frag (gl_FragCoord convention, y up) on a
 * PlaneGeometry of size planeSize in its object's z = 0 plane (clipToObject = inverse(P·V·M)):
 * the pixel's ray is met with the plane analytically, spanned by z = -1 and z = 0 (not the
 * far plane, whose w float32 cannot hold).
 */
export const slPlaneUv = /* @__PURE__ */ Fn(([frag, viewport, clipToObject, planeSize]: [V2, V2, M4, V2]) => {
  const ndc = frag.div(viewport).mul(2).sub(1).toVar();
  const a = clipToObject.mul(vec4(ndc, -1, 1)).toVar();
  const b = clipToObject.mul(vec4(ndc, 0, 1)).toVar();
  const p0 = a.xyz.div(a.w).toVar();
  const p1 = b.xyz.div(b.w).toVar();
  const t = p0.z.div(p0.z.sub(p1.z));
  return mix(p0, p1, t).xy.div(planeSize).add(0.5);
}).setLayout(fnLayout('slPlaneUv', 'vec2', { frag: 'vec2', viewport: 'vec2', clipToObject: 'mat4', planeSize: 'vec2' }));
