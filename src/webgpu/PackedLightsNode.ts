// A LightsNode whose shader does not depend on the packable lights (packableLights.ts): they go
// to PackedLightsData, the rest through three's own light nodes. Its cache key, which every render
// object's includes, hashes only the lights three handles and the data's capacity. Lights past
// the capacity, and many lights of finite range, go to the clusters (PackedClusters): no cap.
import type { Light } from 'three';
import { LightsNode, type LightingNode, type NodeBuilder } from 'three/webgpu';
import { isPackable } from './packableLights';
import { PackedLightsData } from './PackedLightsData';
import { PackedClusters, type LightCulling } from './PackedClusters';

/** Lights of the packed kinds a first shader's uniform array holds; more grow it (one rebuild per doubling, up to MAX_PACKED_LIGHTS). */
export const INITIAL_CAPACITY = 32;
/** 256 lights × 3 vec4 = 12 KiB: within the 16 KiB uniform buffer every WebGPU device has; more go to the clusters' textures. */
export const MAX_PACKED_LIGHTS = 256;

export class PackedLightsNode extends LightsNode {
  static get type(): string {
    return 'PackedLightsNode';
  }
  private builtin: Light[] = [];
  private readonly clusters = new PackedClusters();
  // three updates a render object's texture bindings only when its observer
  // (NodeMaterialObserver.needsRefresh, before each draw) sees a change, and of the lights it
  // looks at the builtin ones' shadow map sizes only: the clusters' textures change with no such
  // sign, and would be drawn stale. This stand-in, which three's observer alone is shown, has the
  // clusters' version as its "shadow map width". The version moves on at every render that
  // writes the textures, so that render's draws refresh their bindings (after this node's update).
  private readonly stamp = ((clusters: PackedClusters) => ({ castShadow: true, shadow: { mapSize: { get width() { return clusters.version; }, height: 0 } } }))(this.clusters);
  private observed: Light[] = [];
  private inOwnCall = false;
  data: PackedLightsData;

  constructor(private readonly culling: LightCulling = 'auto') {
    super();
    this.data = new PackedLightsData(INITIAL_CAPACITY, null, this.clusters, culling);
  }

  override setLights(lights: Light[]): this {
    const packed: Light[] = [];
    this.builtin = [];
    for (const light of lights) (isPackable(light) ? packed : this.builtin).push(light);
    const slots = PackedLightsData.slotsFor(packed);
    if (slots > this.data.capacity && this.data.capacity < MAX_PACKED_LIGHTS) {
      let capacity = this.data.capacity;
      while (capacity < slots && capacity < MAX_PACKED_LIGHTS) capacity *= 2;
      this.data = new PackedLightsData(capacity, null, this.clusters, this.culling);
    }
    this.data.setLights(packed);
    this.observed = [...this.builtin, this.stamp as unknown as Light];
    return super.setLights(lights);
  }

  /** How the last render drew the lights past the uniform loop (PackedClusters.mode): for tests and debugging. */
  get cullingMode(): PackedClusters['mode'] {
    return this.clusters.mode;
  }

  // three's LightsNode asks from customCacheKey and setupLightsNode (the real lights); its observer from elsewhere (with the stamp)
  override getBuiltinLights(): Light[] {
    return this.inOwnCall ? this.builtin : this.observed;
  }

  private own<T>(call: () => T): T {
    this.inOwnCall = true;
    try {
      return call();
    } finally {
      this.inOwnCall = false;
    }
  }

  override customCacheKey(): number {
    return this.own(() => super.customCacheKey()) * 31 + this.data.capacity;
  }

  // The data node is built with the light nodes (as three's DynamicLightsNode adds its own); it is no LightingNode, hence the cast.
  override setupLightsNode(builder: NodeBuilder): LightingNode[] {
    return [...this.own(() => super.setupLightsNode(builder)), this.data as unknown as LightingNode];
  }

  // Always lit: a scene losing its last light must not change the shader (it draws black, as three does with no lights).
  override get hasLights(): boolean {
    return true;
  }
}
