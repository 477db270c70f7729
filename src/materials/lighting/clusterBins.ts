// The CPU side of clustered light culling: each frame, the lights' view-space spheres (centre,
// range) are binned into the clusters (screen tiles × depth slices) that slClusterIndex
// (src/glsl/lighting/clusterIndex.glsl) finds for a fragment, so that the fragment loops over
// its own cluster's list only. Runtime code: it keeps its own copy of the slice formula; the
// twin (src/reference/lighting/clusterIndex.ts) is the specification the tests hold it to.
//
// Conservative: every visible point inside a light's sphere finds that light in its cluster.
// Per light and per slice it touches, the part of the sphere in that slice's depth interval is
// bounded by a box, whose 8 corners are projected; the tiles they span get the light.

export interface ClusterGrid { tilesX: number; tilesY: number; slices: number }

export interface ClusterView {
  /** three's camera.projectionMatrix.elements: 16 numbers, column-major. */
  projection: ArrayLike<number>;
  near: number;
  far: number;
  orthographic: boolean;
}

export interface ClusterLists {
  /** per cluster (index = (slice * tilesY + tileY) * tilesX + tileX): first entry in `indices` */
  offsets: Uint32Array;
  /** per cluster: how many lights */
  counts: Uint32Array;
  /** light indices (into the caller's sphere list), cluster after cluster; ascending within a cluster */
  indices: Uint32Array;
  /** entries used in `indices` */
  total: number;
}

/**
 * Widening of every range, in tiles and in slices: the GPU finds a fragment's cluster in 32-bit
 * floats, so a point on a cluster's edge may land in the neighbour; a thousandth of a cluster
 * covers that rounding at a negligible cost in tightness.
 */
const SLACK = 1e-3;

/** Numbers per (light, slice) record kept between the two passes: light, slice, tileX0, tileX1, tileY0, tileY1. */
const RECORD = 6;

/**
 * slClusterIndex's sliceScaleBias for a camera: the slice of depth z is floor(log(z)·scale + bias)
 * (perspective) or floor(z·scale + bias) (orthographic), slice 0 starting at near, `slices` at far.
 */
export function clusterSliceScaleBias(near: number, far: number, slices: number, orthographic: boolean): [number, number] {
  const scale = orthographic ? slices / (far - near) : slices / Math.log(far / near);
  return [scale, -(orthographic ? near : Math.log(near)) * scale];
}

// Scratch reused from frame to frame (grown, never shrunk), so that binning allocates nothing
// once the scene's size has been seen: the records of the first pass, the slices' depth bounds.
let records = new Int32Array(0);
let sliceNear = new Float64Array(0);
let sliceFar = new Float64Array(0);
let diff = new Int32Array(0);
const matrix = new Float64Array(16);
const rect = new Float64Array(4);

/**
 * Bins view-space spheres (x, y, z, radius) × n into the grid's clusters; reuses `out`'s buffers when big enough.
 * Tiles count from the bottom left (device coordinates −1, −1), as slClusterIndex does. A sphere
 * nothing of which is seen (behind the near plane, beyond far, beside the frustum) is in no list.
 * `indices` may be longer than `total`; `offsets` and `counts` are exactly one per cluster.
 */
export function binLights(spheres: Float32Array, n: number, grid: ClusterGrid, view: ClusterView, out?: ClusterLists): ClusterLists {
  checkInputs(spheres, n, grid, view);
  const clusters = grid.tilesX * grid.tilesY * grid.slices;
  const lists = out && out.offsets.length === clusters && out.counts.length === clusters ? out : emptyLists(clusters, out);
  if (records.length < n * grid.slices * RECORD) records = new Int32Array(n * grid.slices * RECORD);
  prepareSlices(grid.slices, view);
  for (let i = 0; i < 16; i++) matrix[i] = view.projection[i];
  const table = grid.slices * (grid.tilesY + 1) * (grid.tilesX + 1);
  if (diff.length < table) diff = new Int32Array(table);
  diff.fill(0, 0, table);
  const used = collectRecords(spheres, n, grid, view);
  countClusters(grid, lists.counts);
  let total = 0;
  for (let c = 0; c < clusters; c++) {
    lists.offsets[c] = total;
    total += lists.counts[c];
    lists.counts[c] = 0; // counted again while filling, as each cluster's cursor
  }
  // a quarter to spare, so that lights moving about do not reallocate every frame
  if (lists.indices.length < total) lists.indices = new Uint32Array(Math.ceil(total * 1.25));
  fill(used, grid, lists);
  lists.total = total;
  return lists;
}

function emptyLists(clusters: number, out?: ClusterLists): ClusterLists {
  const lists = out ?? { offsets: new Uint32Array(0), counts: new Uint32Array(0), indices: new Uint32Array(0), total: 0 };
  lists.offsets = new Uint32Array(clusters);
  lists.counts = new Uint32Array(clusters);
  return lists;
}

/** Each slice's depth interval, widened by SLACK slices on both sides. */
function prepareSlices(slices: number, view: ClusterView): void {
  if (sliceNear.length < slices) {
    sliceNear = new Float64Array(slices);
    sliceFar = new Float64Array(slices);
  }
  const [scale, bias] = clusterSliceScaleBias(view.near, view.far, slices, view.orthographic);
  const depthAt = (s: number) => (view.orthographic ? (s - bias) / scale : Math.exp((s - bias) / scale));
  for (let s = 0; s < slices; s++) {
    sliceNear[s] = depthAt(s - SLACK);
    sliceFar[s] = depthAt(s + 1 + SLACK);
  }
}

/**
 * First pass: per light, the tile rectangle of each slice it reaches, added to `diff` (a
 * (tilesX + 1) × (tilesY + 1) difference table per slice, see countClusters). Returns the records written.
 */
function collectRecords(spheres: Float32Array, n: number, grid: ClusterGrid, view: ClusterView): number {
  const { tilesX, tilesY, slices } = grid;
  const [scale, bias] = clusterSliceScaleBias(view.near, view.far, slices, view.orthographic);
  const sliceOf = (z: number) => (view.orthographic ? z : Math.log(z)) * scale + bias;
  let used = 0;
  for (let i = 0; i < n; i++) {
    const x = spheres[4 * i], y = spheres[4 * i + 1], depth = -spheres[4 * i + 2], r = spheres[4 * i + 3];
    if (!(r >= 0) || !Number.isFinite(x + y + depth + r)) throw new Error(`binLights: sphere ${i} is (${x}, ${y}, ${-depth}, radius ${r}); expected a finite centre and a finite radius ≥ 0 (lights of unlimited range belong in the global list)`);
    // the sphere's depth range, clamped to what the camera sees
    const near = Math.max(depth - r, view.near);
    const far = Math.min(depth + r, view.far);
    if (near > far) continue;
    const s0 = Math.max(Math.floor(sliceOf(near) - SLACK), 0);
    const s1 = Math.min(Math.floor(sliceOf(far) + SLACK), slices - 1);
    for (let s = s0; s <= s1; s++) {
      const lo = Math.max(near, sliceNear[s]);
      const hi = Math.min(far, sliceFar[s]);
      if (lo > hi) continue;
      // the widest cross-section of the sphere within [lo, hi] bounds its part there
      const t = Math.min(Math.max(depth, lo), hi) - depth;
      const rho = Math.sqrt(Math.max(r * r - t * t, 0));
      if (!projectBox(x - rho, x + rho, y - rho, y + rho, -hi, -lo)) fullScreen();
      const tx0 = Math.max(Math.floor((rect[0] * 0.5 + 0.5) * tilesX - SLACK), 0);
      const tx1 = Math.min(Math.floor((rect[1] * 0.5 + 0.5) * tilesX + SLACK), tilesX - 1);
      const ty0 = Math.max(Math.floor((rect[2] * 0.5 + 0.5) * tilesY - SLACK), 0);
      const ty1 = Math.min(Math.floor((rect[3] * 0.5 + 0.5) * tilesY + SLACK), tilesY - 1);
      if (tx0 > tx1 || ty0 > ty1) continue; // beside the frustum: nothing of it is seen in this slice
      const k = used * RECORD;
      records[k] = i;
      records[k + 1] = s;
      records[k + 2] = tx0;
      records[k + 3] = tx1;
      records[k + 4] = ty0;
      records[k + 5] = ty1;
      used++;
      // the rectangle's corners in the slice's difference table: counting costs O(1) a record, not a cluster
      const corner = (s * (tilesY + 1) + ty0) * (tilesX + 1) + tx0, up = (ty1 - ty0 + 1) * (tilesX + 1), right = tx1 - tx0 + 1;
      diff[corner]++;
      diff[corner + right]--;
      diff[corner + up]--;
      diff[corner + up + right]++;
    }
  }
  return used;
}

/**
 * The normalised-device rectangle (minX, maxX, minY, maxY, into `rect`) of a view-space box.
 * A projective map with w > 0 over a box takes its extremes at the box's corners. Returns
 * false when some corner has w ≤ 0 (a projection that is not a camera's in front of its near
 * plane), for which the caller takes the whole screen.
 */
function projectBox(x0: number, x1: number, y0: number, y1: number, z0: number, z1: number): boolean {
  const m = matrix;
  let minX = Infinity, maxX = -Infinity, minY = Infinity, maxY = -Infinity;
  for (let c = 0; c < 8; c++) {
    const x = c & 1 ? x1 : x0, y = c & 2 ? y1 : y0, z = c & 4 ? z1 : z0;
    const w = m[3] * x + m[7] * y + m[11] * z + m[15];
    if (!(w > 0)) return false;
    const nx = (m[0] * x + m[4] * y + m[8] * z + m[12]) / w;
    const ny = (m[1] * x + m[5] * y + m[9] * z + m[13]) / w;
    if (nx < minX) minX = nx;
    if (nx > maxX) maxX = nx;
    if (ny < minY) minY = ny;
    if (ny > maxY) maxY = ny;
  }
  rect[0] = minX;
  rect[1] = maxX;
  rect[2] = minY;
  rect[3] = maxY;
  return true;
}

function fullScreen(): void {
  rect[0] = -1;
  rect[1] = 1;
  rect[2] = -1;
  rect[3] = 1;
}

/**
 * Each cluster's count from the difference table: a record adds +1 at its rectangle's first
 * corner, −1 past each far edge and +1 past both, so sums along x then along y give, at every
 * tile, the number of rectangles covering it.
 */
function countClusters(grid: ClusterGrid, counts: Uint32Array): void {
  const { tilesX, tilesY, slices } = grid;
  const w = tilesX + 1;
  for (let s = 0; s < slices; s++) {
    const base = s * (tilesY + 1) * w;
    for (let ty = 0; ty < tilesY; ty++) {
      const row = base + ty * w;
      let sum = 0;
      for (let tx = 0; tx < tilesX; tx++) {
        sum += diff[row + tx];
        // the rows below were already summed along x: add the one just below
        diff[row + tx] = sum + (ty > 0 ? diff[row - w + tx] : 0);
        counts[(s * tilesY + ty) * tilesX + tx] = diff[row + tx];
      }
    }
  }
}

/** Second pass: each record's light written into its clusters, after the prefix sum made `offsets`. */
function fill(used: number, grid: ClusterGrid, lists: ClusterLists): void {
  const { tilesX, tilesY } = grid;
  const { offsets, counts, indices } = lists;
  const rec = records;
  for (let k = 0; k < used * RECORD; k += RECORD) {
    const light = rec[k], s = rec[k + 1], tx0 = rec[k + 2], tx1 = rec[k + 3], ty1 = rec[k + 5];
    for (let ty = rec[k + 4]; ty <= ty1; ty++) {
      const row = (s * tilesY + ty) * tilesX;
      for (let c = row + tx0; c <= row + tx1; c++) indices[offsets[c] + counts[c]++] = light;
    }
  }
}

function checkInputs(spheres: Float32Array, n: number, grid: ClusterGrid, view: ClusterView): void {
  for (const key of ['tilesX', 'tilesY', 'slices'] as const) {
    const v = grid[key];
    if (!Number.isInteger(v) || v < 1 || v > 65535) throw new Error(`binLights: grid.${key} is ${v}; expected a whole number from 1 to 65535`);
  }
  if (!Number.isInteger(n) || n < 0 || spheres.length < 4 * n) throw new Error(`binLights: n is ${n} with ${spheres.length} floats of spheres; expected a whole number ≥ 0 with 4·n floats (x, y, z, radius per light)`);
  if (!view.projection || view.projection.length < 16) throw new Error(`binLights: view.projection has ${view.projection?.length ?? 'no'} elements; expected the camera's projectionMatrix.elements (16, column-major)`);
  const { near, far, orthographic } = view;
  if (!Number.isFinite(near) || !Number.isFinite(far) || far <= near || (!orthographic && near <= 0)) {
    throw new Error(`binLights: view near ${near}, far ${far}; expected finite near < far${orthographic ? '' : ', near > 0 for a perspective camera'}`);
  }
}
