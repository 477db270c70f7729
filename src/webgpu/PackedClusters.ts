// PackedLighting's lights beyond its uniform array, in the WebGL classes' textures and with their
// culling: with CLUSTER_THRESHOLD or more lights of finite range (or lightCulling 'clustered'),
// ClusterData (src/materials/lighting/clusterData.ts, the same CPU binning as PhongModelMaterial)
// bins them into CLUSTER_GRID each render and a pixel loops over its own cluster's list only;
// otherwise the lights that do not fit the uniform array form one list every cluster shares, so
// that no light is ever dropped. Which of the two is data, not shader: changing it, or the
// light count, builds no node material.
import { DataTexture, FloatType, RedFormat, RGBAFormat, type Camera } from 'three';
import { Loop, cameraProjectionMatrix, int, ivec2, renderGroup, texture, uniform } from 'three/tsl';
import type { Node, TextureNode } from 'three/webgpu';
import { ClusterData, createClusterUniforms, type ClusterLimits } from '../materials/lighting/clusterData';
import { writeLightTexels, type SourcedLight } from '../materials/lighting/packLights';
import { PACKED_LIGHT_FLOATS } from '../reference/lighting/sceneLights';
import { CLUSTER_THRESHOLD } from '../params/lighting';
import { slClusterIndex } from '../tsl/lighting/clusterIndex';
import { slLightSlotIncidence } from '../tsl/lighting/phongLightSlot';

export type LightCulling = 'auto' | 'clustered' | 'off';
type V3 = Node<'vec3'>;
type Direct = (l: V3, cl: V3) => void;
/** Lights a row of the light texture holds (four texels each), as slPhongLightSlot reads it. */
const LIGHTS_A_ROW = 256;

const floatTexture = (width: number, height: number, format: typeof RGBAFormat | typeof RedFormat) => {
  const t = new DataTexture(new Float32Array(width * height * (format === RGBAFormat ? 4 : 1)), width, height, format, FloatType);
  t.needsUpdate = true;
  return t;
};

export class PackedClusters {
  private readonly u = createClusterUniforms();
  private readonly clusters = new ClusterData();
  private lights = floatTexture(LIGHTS_A_ROW * 4, 1, RGBAFormat);
  private readonly grid = uniform(this.u.slClusterGrid.value).setGroup(renderGroup);
  private readonly params = uniform(this.u.slClusterParams.value).setGroup(renderGroup);
  // one set per shader stage, as PackedLightsData keeps a uniform array per stage
  private readonly stages = new Map<string, { table: TextureNode; indices: TextureNode; lights: TextureNode }>();
  private tableEmpty = true;
  /** How the last update drew the lights past the uniform loop: binned, shared by every cluster, or none. */
  mode: 'clustered' | 'shared' | 'none' = 'none';
  /** Counts the updates that wrote a texture (PackedLightsNode shows it to three's observer, see there). */
  version = 0;

  /**
   * Writes this render's lights (packLights' order: `global` lights of unlimited range first);
   * returns how many of them, from the first, the uniform loop is to read (at most `capacity`).
   */
  update(lights: readonly SourcedLight[], global: number, capacity: number, camera: Camera, limits: ClusterLimits, culling: LightCulling): number {
    const n = lights.length;
    const finite = n - global;
    const bin = global <= capacity && finite > 0 && (culling === 'clustered' || (culling === 'auto' && finite >= CLUSTER_THRESHOLD));
    if (bin) {
      this.writeLights(lights);
      this.clusters.invalidate(lights, global, camera);
      this.clusters.ensure(this.u, limits);
      this.tableEmpty = false;
      this.mode = 'clustered';
      this.refreshNodes();
      this.version++;
      return global;
    }
    const looped = Math.min(n, capacity);
    if (n > looped) {
      this.writeLights(lights);
      this.shareList(looped, n - looped, limits);
      this.mode = 'shared';
      this.version++;
    } else {
      if (!this.tableEmpty) {
        this.clearTable();
        this.version++;
      }
      this.mode = 'none';
    }
    return looped;
  }

  private writeLights(lights: readonly SourcedLight[]): void {
    const rows = Math.ceil(lights.length / LIGHTS_A_ROW);
    if (rows > this.lights.image.height) {
      this.lights.dispose();
      this.lights = floatTexture(LIGHTS_A_ROW * 4, rows * 2, RGBAFormat);
    }
    const data = this.lights.image.data as Float32Array;
    writeLightTexels(lights, data.subarray(0, lights.length * PACKED_LIGHT_FLOATS));
    this.lights.needsUpdate = true;
  }

  /** Every cluster lists lights first … first + count − 1: all of them looped, none culled. */
  private shareList(first: number, count: number, limits: ClusterLimits): void {
    const perRow = this.u.slClusterIndices.value.image.width;
    const rows = Math.ceil(count / perRow);
    if (rows > this.u.slClusterIndices.value.image.height) {
      if (rows > limits.capabilities.maxTextureSize) throw new RangeError(`shading-lab: PackedLighting holds at most ${perRow * limits.capabilities.maxTextureSize} lights on this GPU; the scene has ${first + count}.`);
      this.u.slClusterIndices.value.dispose();
      this.u.slClusterIndices.value = floatTexture(perRow, rows * 2, RedFormat);
    }
    const indices = this.u.slClusterIndices.value;
    const out = indices.image.data as Float32Array;
    for (let k = 0; k < count; k++) out[k] = first + k;
    indices.needsUpdate = true;
    const table = this.u.slClusterTable.value;
    const cells = table.image.data as Float32Array;
    for (let c = 0; c < cells.length; c += 2) {
      cells[c] = 0;
      cells[c + 1] = count;
    }
    table.needsUpdate = true;
    this.tableEmpty = false;
    this.u.slClusterParams.value.set(0, 0, first, perRow);
    this.refreshNodes();
  }

  private clearTable(): void {
    const table = this.u.slClusterTable.value;
    (table.image.data as Float32Array).fill(0);
    table.needsUpdate = true;
    this.tableEmpty = true;
  }

  // the binning and the list may have swapped a texture for a bigger one: the nodes follow
  private refreshNodes(): void {
    for (const s of this.stages.values()) {
      s.table.value = this.u.slClusterTable.value;
      s.indices.value = this.u.slClusterIndices.value;
      s.lights.value = this.lights;
    }
  }

  /** The shader: the lights of p's cluster, each handed to `direct` (p in view space). */
  setup(stage: string, p: V3, direct: Direct): void {
    let s = this.stages.get(stage);
    if (!s) this.stages.set(stage, (s = { table: texture(this.u.slClusterTable.value), indices: texture(this.u.slClusterIndices.value), lights: texture(this.lights) }));
    const { table, indices, lights } = s;
    const c = slClusterIndex(p, cameraProjectionMatrix, this.grid, this.params.xy).toVar();
    const cell = table.load(ivec2(c.y.mul(int(this.grid.x)).add(c.x), c.z)).toVar();
    const first = int(cell.x).toVar();
    const perRow = int(this.params.w).toVar();
    Loop(int(cell.y), ({ i }: { i: Node<'int'> }) => {
      const at = first.add(i).toVar();
      const row = at.div(perRow).toVar();
      const light = int(indices.load(ivec2(at.sub(row.mul(perRow)), row)).x);
      const { l, cl } = slLightSlotIncidence(lights, light, p);
      direct(l, cl);
    });
  }

  dispose(): void {
    this.clusters.dispose(this.u);
    this.lights.dispose();
  }
}
