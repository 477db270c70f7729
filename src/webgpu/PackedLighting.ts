// renderer.lighting = new PackedLighting(): three's WebGPURenderer lighting in which adding,
// removing, hiding or recolouring unshadowed ambient, hemisphere, directional, point and spot
// lights rebuilds no node material (ours, three's, lit or unlit). The light data has the WebGL
// classes' layout (src/materials/lighting/packLights.ts).
import type { Object3D } from 'three';
import { Lighting, LightsNode } from 'three/webgpu';
import { PackedLightsNode } from './PackedLightsNode';

const noLights = /*@__PURE__*/ new LightsNode();

export class PackedLighting extends Lighting {
  private readonly nodes = new WeakMap<Object3D, LightsNode>();

  override createNode(lights: Parameters<LightsNode['setLights']>[0] = []): LightsNode {
    return new PackedLightsNode().setLights(lights) as unknown as LightsNode;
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
