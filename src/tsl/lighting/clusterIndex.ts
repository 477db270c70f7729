// slClusterIndex — the cluster (tileX, tileY, slice) of clustered light culling that a view-space
// point falls in, each clamped into the grid. Tiles split the screen evenly from the point's
// normalised device coordinates (tileY 0 at the bottom); slices split the view depth
// z = −viewPosition.z evenly in log z (perspective) or in z (orthographic, grid.w = 1), with the
// scale and bias computed once per frame on the CPU (clusterSliceScaleBias).
// Twin: clusterIndex in src/reference/lighting/clusterIndex.ts (GLSL sibling: src/glsl/lighting/clusterIndex.glsl)
import { Fn, clamp, floor, ivec3, log, max, select, vec3, vec4 } from 'three/tsl';
import type { Node } from 'three/webgpu';
import type { Mat4, Vec3, Vec4 } from './types';
import { layout } from './layout';

export const slClusterIndex = Fn(([viewPosition, projection, grid, sliceScaleBias]: [Vec3, Mat4, Vec4, Node<'vec2'>]) => {
  const clip = projection.mul(vec4(viewPosition, 1.0)).toVar();
  const tile = floor(clip.xy.div(clip.w).mul(0.5).add(0.5).mul(grid.xy));
  const z = viewPosition.z.negate();
  // a point behind a perspective camera (z ≤ 0) has no log: it reads slice 0
  const depth = select(grid.w.greaterThan(0.5), z, log(max(z, 1e-30)));
  const slice = floor(depth.mul(sliceScaleBias.x).add(sliceScaleBias.y));
  return ivec3(clamp(vec3(tile, slice), vec3(0.0), grid.xyz.sub(1.0)));
}).setLayout(layout('slClusterIndex', 'ivec3', ['viewPosition', 'vec3'], ['projection', 'mat4'], ['grid', 'vec4'], ['sliceScaleBias', 'vec2']));
