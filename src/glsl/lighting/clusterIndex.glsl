// slClusterIndex — the cluster of clustered light culling that a view-space point falls in:
// (tileX, tileY, slice), each clamped into the grid. Tiles split the screen evenly, from the
// point's normalised device coordinates (tileY 0 at the bottom, as gl_FragCoord counts).
// Slices split the view depth z = −viewPosition.z: evenly in log z for a perspective camera,
// so that a cluster is about as deep as it is wide at every distance, and evenly in z for an
// orthographic one, whose cells do not widen with distance.
// grid: (tilesX, tilesY, slices, 1 for orthographic / 0 for perspective).
// sliceScaleBias: computed once per frame on the CPU, so that the slice is
// floor(log(z)·scale + bias) (perspective) or floor(z·scale + bias) (orthographic) with no
// division here. A point behind a perspective camera (z ≤ 0) has no log: it reads slice 0.
// Twin: clusterIndex in src/reference/lighting/clusterIndex.ts
#ifndef SL_FNC_CLUSTERINDEX
#define SL_FNC_CLUSTERINDEX
ivec3 slClusterIndex(vec3 viewPosition, mat4 projection, vec4 grid, vec2 sliceScaleBias) {
  vec4 clip = projection * vec4(viewPosition, 1.0);
  vec2 tile = floor((clip.xy / clip.w * 0.5 + 0.5) * grid.xy);
  float z = -viewPosition.z;
  float depth = grid.w > 0.5 ? z : log(max(z, 1e-30));
  float slice = floor(depth * sliceScaleBias.x + sliceScaleBias.y);
  return ivec3(clamp(vec3(tile, slice), vec3(0.0), grid.xyz - 1.0));
}
#endif
