import { clamp, type Vec3 } from '../vec3';

/** A 4×4 matrix as three.js stores it (Matrix4.elements): 16 numbers, column-major. */
export type Mat4 = ArrayLike<number>;

/** (tilesX, tilesY, slices, 1 for orthographic / 0 for perspective), as slClusterIndex takes it. */
export type ClusterGridVec = readonly [number, number, number, number];

/**
 * Twin of slClusterIndex (src/glsl/lighting/clusterIndex.glsl): the (tileX, tileY, slice) of a
 * view-space point, each clamped into the grid.
 */
export function clusterIndex(viewPosition: Vec3, projection: Mat4, grid: ClusterGridVec, sliceScaleBias: readonly [number, number]): [number, number, number] {
  const [x, y, z] = viewPosition;
  const p = projection;
  const cx = p[0] * x + p[4] * y + p[8] * z + p[12];
  const cy = p[1] * x + p[5] * y + p[9] * z + p[13];
  const cw = p[3] * x + p[7] * y + p[11] * z + p[15];
  const tileX = Math.floor(((cx / cw) * 0.5 + 0.5) * grid[0]);
  const tileY = Math.floor(((cy / cw) * 0.5 + 0.5) * grid[1]);
  const depth = -z;
  const d = grid[3] > 0.5 ? depth : Math.log(Math.max(depth, 1e-30));
  const slice = Math.floor(d * sliceScaleBias[0] + sliceScaleBias[1]);
  return [clamp(tileX, 0, grid[0] - 1), clamp(tileY, 0, grid[1] - 1), clamp(slice, 0, grid[2] - 1)];
}

/**
 * The sliceScaleBias argument of slClusterIndex for a camera's near and far planes: slice 0
 * starts at near and slice `slices` at far, evenly in log z (perspective) or in z (orthographic).
 */
export function sliceScaleBias(near: number, far: number, slices: number, orthographic: boolean): [number, number] {
  if (orthographic) {
    const scale = slices / (far - near);
    return [scale, -near * scale];
  }
  const scale = slices / Math.log(far / near);
  return [scale, -Math.log(near) * scale];
}
