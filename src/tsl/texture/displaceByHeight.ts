// TSL sibling of src/glsl/texture/displaceByHeight.glsl; twin: displaceByHeight in src/reference/texture/displaceByHeight.ts.
import { Fn } from 'three/tsl';
import { fnLayout, type F, type V3 } from '../aa/fnLayout';

/** slDisplaceByHeight: position moved along its normal by height × scale (read height with slSampleLevel in the vertex stage). */
export const slDisplaceByHeight = /* @__PURE__ */ Fn(([position, normal, height, scale]: [V3, V3, F, F]) => position.add(normal.mul(height.mul(scale)))).setLayout(
  fnLayout('slDisplaceByHeight', 'vec3', { position: 'vec3', normal: 'vec3', height: 'float', scale: 'float' }),
);
