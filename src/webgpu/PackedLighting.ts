// renderer.lighting = new PackedLighting(): three's WebGPURenderer lighting in which adding,
// removing, hiding or recolouring unshadowed ambient, hemisphere, directional, point and spot
// lights rebuilds no node material (ours, three's, lit or unlit). The light data has the WebGL
// classes' layout (src/materials/lighting/packLights.ts), and many lights of finite range are
// culled with their clusters (PackedClusters): there is no cap on lights.
import type { Object3D } from 'three';
import { Lighting, LightsNode } from 'three/webgpu';
import { PackedLightsNode } from './PackedLightsNode';
import type { LightCulling } from './PackedClusters';
import { LIGHTING_SCHEMA } from '../params/lighting';
import { validateParam } from '../params/schema';

export interface PackedLightingOptions {
  /** As the WebGL classes' lightCulling: 'auto' clusters from CLUSTER_THRESHOLD lights of finite range, 'clustered' always, 'off' never (every pixel loops over every light). */
  lightCulling?: LightCulling;
}

const noLights = /*@__PURE__*/ new LightsNode();

export class PackedLighting extends Lighting {
  private readonly nodes = new WeakMap<Object3D, LightsNode>();
  readonly lightCulling: LightCulling;

  constructor(options: PackedLightingOptions = {}) {
    super();
    this.lightCulling = validateParam('PackedLighting', 'lightCulling', LIGHTING_SCHEMA.lightCulling, options.lightCulling ?? LIGHTING_SCHEMA.lightCulling.default) as LightCulling;
  }

  override createNode(lights: Parameters<LightsNode['setLights']>[0] = []): LightsNode {
    return new PackedLightsNode(this.lightCulling).setLights(lights) as unknown as LightsNode;
  }

  // As three's: a lights node per scene; a lone renderable (a QuadMesh pass) has no lights.
  override getNode(scene: Object3D): LightsNode {
    if (!(scene as { isScene?: boolean }).isScene && !(scene as { isGroup?: boolean }).isGroup) return noLights;
    let node = this.nodes.get(scene);
    if (!node) {
      node = this.createNode();
      this.nodes.set(scene, node);
    }
    return node;
  }
}
