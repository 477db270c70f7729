import { length2, type Vec2 } from '../aa/vec2';

/** Twin of slRadialDirection (src/glsl/pattern/radialDirection.glsl): the unit vector along q, (1, 0) at q = 0. */
export function radialDirection(q: Vec2): Vec2 {
  const d = length2(q);
  return d >= 1e-12 ? [q[0] / d, q[1] / d] : [1, 0];
}
