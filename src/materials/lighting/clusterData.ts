import { DataTexture, FloatType, RedFormat, RGFormat, Uniform, Vector4, WebGPUCoordinateSystem, type Camera } from 'three';
import { binLights, clusterSliceScaleBias, type ClusterGrid, type ClusterLists, type ClusterView } from './clusterBins';
import type { SourcedLight } from './packLights';

/** Screen tiles × depth slices; a cluster's list is found from the pixel's ndc and view depth (slClusterIndex). */
export const CLUSTER_GRID: ClusterGrid = { tilesX: 32, tilesY: 18, slices: 24 };
/** Light indices a row of slClusterIndices holds. */
const INDEX_ROW = 4096;

const floatTexture = (data: Float32Array, width: number, height: number, format: typeof RGFormat | typeof RedFormat) => {
  const t = new DataTexture(data, width, height, format, FloatType);
  t.needsUpdate = true;
  return t;
};

/**
 * What clustered shaders read: per cluster (offset, count) into a list of light rows
 * (slClusterTable, RG float, tilesX·tilesY × slices), the lists (slClusterIndices, R float,
 * INDEX_ROW a row), the grid and the depth slicing (in the block SlLights).
 */
export function createClusterUniforms() {
  const { tilesX, tilesY, slices } = CLUSTER_GRID;
  return {
    slClusterTable: { value: floatTexture(new Float32Array(2 * tilesX * tilesY * slices), tilesX * tilesY, slices, RGFormat) },
    slClusterIndices: { value: floatTexture(new Float32Array(INDEX_ROW), INDEX_ROW, 1, RedFormat) },
    /** tilesX, tilesY, slices, 1 for an orthographic camera */
    slClusterGrid: new Uniform(new Vector4(tilesX, tilesY, slices, 0)),
    /** the depth slicing's scale and bias (slClusterIndex), the first light row of the lists (the global lights come before) */
    slClusterParams: new Uniform(new Vector4(0, 0, 0, 0)),
  };
}
export type ClusterUniforms = ReturnType<typeof createClusterUniforms>;

/** What the binning needs of a renderer: the largest texture side (WebGLRenderer has it; WebGPURenderer's lighting passes its own). */
export interface ClusterLimits {
  capabilities: { maxTextureSize: number };
}

// near and far from the projection itself (works for any camera, an ArrayCamera's too); a
// projection for WebGPU maps depth to 0…1 rather than −1…1 (WebGPURenderer's cameras)
function depthRange(p: ArrayLike<number>, orthographic: boolean, zeroToOne: boolean): [number, number] {
  if (zeroToOne) return orthographic ? [p[14] / p[10], (p[14] - 1) / p[10]] : [p[14] / p[10], p[14] / (p[10] + 1)];
  return orthographic ? [(p[14] + 1) / p[10], (p[14] - 1) / p[10]] : [p[14] / (p[10] - 1), p[14] / (p[10] + 1)];
}

/**
 * A pack's clusters: binned on demand, at most once per packing (so only when a clustered
 * program draws), into textures that grow as the lists do.
 */
export class ClusterData {
  private lights: readonly SourcedLight[] = [];
  private global = 0;
  private camera: Camera | null = null;
  private binned = true;
  private spheres = new Float32Array(0);
  private lists: ClusterLists | undefined;

  /** The lights changed (a new packing): the next clustered draw bins them again. */
  invalidate(lights: readonly SourcedLight[], global: number, camera: Camera): void {
    this.lights = lights;
    this.global = global;
    this.camera = camera;
    this.binned = false;
  }

  /** Bins the finite-range lights into the uniforms, once per packing. */
  ensure(u: ClusterUniforms, renderer: ClusterLimits): void {
    if (this.binned || !this.camera) return;
    this.binned = true;
    const p = this.camera.projectionMatrix.elements;
    const orthographic = p[15] === 1;
    const finite = this.lights.length - this.global;
    if (this.spheres.length < finite * 4) this.spheres = new Float32Array(finite * 8);
    let farthest = 0;
    for (let i = 0; i < finite; i++) {
      const L = this.lights[this.global + i];
      const v = L.view ?? [0, 0, 0];
      this.spheres.set([v[0], v[1], v[2], L.range], i * 4);
      farthest = Math.max(farthest, -v[2] + L.range);
    }
    let [near, far] = depthRange(p, orthographic, this.camera.coordinateSystem === WebGPUCoordinateSystem);
    // an infinite far plane slices to the farthest light instead
    if (!Number.isFinite(far) || far <= near) far = Math.max(farthest, near * 2);
    const view: ClusterView = { projection: p, near, far, orthographic };
    this.lists = binLights(this.spheres, finite, CLUSTER_GRID, view, this.lists);
    this.upload(u, renderer, near, far, orthographic);
  }

  private upload(u: ClusterUniforms, renderer: ClusterLimits, near: number, far: number, orthographic: boolean): void {
    const lists = this.lists!;
    const table = u.slClusterTable.value;
    const cells = table.image.data as Float32Array;
    for (let c = 0; c < lists.counts.length; c++) {
      cells[c * 2] = lists.offsets[c];
      cells[c * 2 + 1] = lists.counts[c];
    }
    table.needsUpdate = true;
    const rows = Math.max(1, Math.ceil(lists.total / INDEX_ROW));
    if (rows > u.slClusterIndices.value.image.height) {
      if (rows > renderer.capabilities.maxTextureSize) throw new RangeError(`shading-lab: ${lists.total} light entries in clusters; this GPU holds at most ${INDEX_ROW * renderer.capabilities.maxTextureSize}. Give the lights a smaller distance.`);
      u.slClusterIndices.value.dispose();
      u.slClusterIndices.value = floatTexture(new Float32Array(INDEX_ROW * rows * 2), INDEX_ROW, rows * 2, RedFormat);
    }
    const indices = u.slClusterIndices.value;
    const out = indices.image.data as Float32Array;
    for (let k = 0; k < lists.total; k++) out[k] = lists.indices[k] + this.global;
    indices.needsUpdate = true;
    const [scale, bias] = clusterSliceScaleBias(near, far, CLUSTER_GRID.slices, orthographic);
    u.slClusterGrid.value.w = orthographic ? 1 : 0;
    u.slClusterParams.value.set(scale, bias, this.global, INDEX_ROW);
  }

  dispose(u: ClusterUniforms): void {
    u.slClusterTable.value.dispose();
    u.slClusterIndices.value.dispose();
  }
}
