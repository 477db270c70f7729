import { add, scale, type Vec3 } from '../vec3';

/**
 * Twin of slDisplaceByHeight (src/glsl/texture/displaceByHeight.glsl): a vertex moved along its normal by
 * height × scale. In the vertex shader the height comes from textureLod at an explicit
 * level: there are no derivatives there, so no automatic level.
 */
export const displaceByHeight = (position: Vec3, normal: Vec3, height: number, heightScale: number): Vec3 => add(position, scale(normal, height * heightScale));
