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
/**
 * The textures' first sizes: 4096 lights (256 KiB) and 262144 list entries (1 MiB). A texture
 * grown during a render was read one render late on native WebGPU (the first frame after 300
 * lights became 1000 read the old lists; the WebGL backend did not), so they start big enough
 * for the scenes we test: 1000 lights of range 1.5 over a floor take 141129 entries.
 */
const FIRST_LIGHT_ROWS = 16;
const FIRST_INDEX_ROWS = 64;

const floatTexture = (width: number, height: number, format: typeof RGBAFormat | typeof RedFormat) => {
  const t = new DataTexture(new Float32Array(width * height * (format === RGBAFormat ? 4 : 1)), width, height, format, FloatType);
  t.needsUpdate = true;
  return t;
};

/** A texture grown in place: the same object with a bigger image, its GPU copy dropped so three makes a new one. */
function regrow(texture: DataTexture, image: { data: Float32Array; width: number; height: number }): void {
  texture.image = image;
  texture.dispose();
  texture.needsUpdate = true;
}

export class PackedClusters {
  private readonly u = createClusterUniforms();
  private readonly clusters = new ClusterData();
  private readonly lights = floatTexture(LIGHTS_A_ROW * 4, FIRST_LIGHT_ROWS, RGBAFormat);
  // the lists' texture the shader reads; ClusterData swaps in a bigger one when they grow (see adoptIndices)
  private readonly indices = this.u.slClusterIndices.value;

  private readonly grid = uniform(this.u.slClusterGrid.value).setGroup(renderGroup);
  private readonly params = uniform(this.u.slClusterParams.value).setGroup(renderGroup);
  // one set per shader stage, as PackedLightsData keeps a uniform array per stage
  private readonly stages = new Map<string, { table: TextureNode; indices: TextureNode; lights: TextureNode }>();
  private tableEmpty = true;
  /** How the last update drew the lights past the uniform loop: binned, shared by every cluster, or none. */
  mode: 'clustered' | 'shared' | 'none' = 'none';
  /** Counts the updates that wrote a texture (PackedLightsNode shows it to three's observer, see there). */
  version = 0;

  constructor() {
    const width = this.indices.image.width;
    this.indices.image = { data: new Float32Array(width * FIRST_INDEX_ROWS), width, height: FIRST_INDEX_ROWS };
    this.indices.needsUpdate = true;
  }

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
      this.adoptIndices();
      this.tableEmpty = false;
      this.mode = 'clustered';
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
    if (rows > this.lights.image.height) regrow(this.lights, { data: new Float32Array(LIGHTS_A_ROW * 4 * 4 * rows * 2), width: LIGHTS_A_ROW * 4, height: rows * 2 });
    const data = this.lights.image.data as Float32Array;
    writeLightTexels(lights, data.subarray(0, lights.length * PACKED_LIGHT_FLOATS));
    this.lights.needsUpdate = true;
  }

  /** Every cluster lists lights first … first + count − 1: all of them looped, none culled. */
  private shareList(first: number, count: number, limits: ClusterLimits): void {
    const perRow = this.indices.image.width;
    const rows = Math.ceil(count / perRow);
    if (rows > this.indices.image.height) {
      if (rows > limits.capabilities.maxTextureSize) throw new RangeError(`shading-lab: PackedLighting holds at most ${perRow * limits.capabilities.maxTextureSize} lights on this GPU; the scene has ${first + count}.`);
      regrow(this.indices, { data: new Float32Array(perRow * rows * 2), width: perRow, height: rows * 2 });
    }
    const indices = this.indices;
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
  }

  // ClusterData grows the lists by swapping in a new texture (which it filled): its image moves into ours
  private adoptIndices(): void {
    const made = this.u.slClusterIndices.value;
    if (made === this.indices) return;
    regrow(this.indices, made.image as { data: Float32Array; width: number; height: number });
    this.u.slClusterIndices.value = this.indices;
  }

  private clearTable(): void {
    const table = this.u.slClusterTable.value;
    (table.image.data as Float32Array).fill(0);
    table.needsUpdate = true;
    this.tableEmpty = true;
  }

  /** The shader: the lights of p's cluster, each handed to `direct` (p in view space). */
  setup(stage: string, p: V3, direct: Direct): void {
    let s = this.stages.get(stage);
    if (!s) this.stages.set(stage, (s = { table: texture(this.u.slClusterTable.value), indices: texture(this.indices), lights: texture(this.lights) }));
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
