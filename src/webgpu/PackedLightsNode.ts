// A LightsNode whose shader does not depend on the packable lights (packableLights.ts): they go
// to PackedLightsData, the rest through three's own light nodes. Its cache key, which every render
// object's includes, hashes only the lights three handles and the data's capacity.
import type { Light } from 'three';
import { LightsNode, type LightingNode, type NodeBuilder } from 'three/webgpu';
import { isPackable } from './packableLights';
import { PackedLightsData } from './PackedLightsData';

/** Lights of the packed kinds a first shader holds; more grow it (one rebuild per doubling, up to MAX_PACKED_LIGHTS). */
export const INITIAL_CAPACITY = 32;
/** 256 lights × 3 vec4 = 12 KiB: within the 16 KiB uniform buffer every WebGPU device has. */
export const MAX_PACKED_LIGHTS = 256;

export class PackedLightsNode extends LightsNode {
  static get type(): string {
    return 'PackedLightsNode';
  }
  private builtin: Light[] = [];
  data = new PackedLightsData(INITIAL_CAPACITY);
  private warned = false;

  override setLights(lights: Light[]): this {
    const packed: Light[] = [];
    this.builtin = [];
    for (const light of lights) (isPackable(light) ? packed : this.builtin).push(light);
    const slots = PackedLightsData.slotsFor(packed);
    if (slots > this.data.capacity && this.data.capacity < MAX_PACKED_LIGHTS) {
      let capacity = this.data.capacity;
      while (capacity < slots && capacity < MAX_PACKED_LIGHTS) capacity *= 2;
      this.data = new PackedLightsData(capacity);
    }
    if (slots > MAX_PACKED_LIGHTS && !this.warned) {
      this.warned = true;
      console.warn(`shading-lab: PackedLighting draws ${MAX_PACKED_LIGHTS} directional, point and spot lights; the scene has ${slots}, the rest are left out.`);
    }
    this.data.setLights(packed);
    return super.setLights(lights);
  }

  override getBuiltinLights(): Light[] {
    return this.builtin;
  }

  override customCacheKey(): number {
    return super.customCacheKey() * 31 + this.data.capacity;
  }

  // The data node is built with the light nodes (as three's DynamicLightsNode adds its own); it is no LightingNode, hence the cast.
  override setupLightsNode(builder: NodeBuilder): LightingNode[] {
    return [...super.setupLightsNode(builder), this.data as unknown as LightingNode];
  }

  // Always lit: a scene losing its last light must not change the shader (it draws black, as three does with no lights).
  override get hasLights(): boolean {
    return true;
  }
}
