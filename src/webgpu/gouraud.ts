// Gouraud shading for PhongModelNodeMaterial (shading 'vertex'): the light sums built in the vertex
// stage and handed to the fragment stage as varyings, where the material's colours (c_a, c_d, the
// surface colour from map and vertex colours, c_s) multiply them, as the WebGL class does. The
// lights are built inside setupVertex: a lighting context built with vertexStage() would share
// its property nodes with the fragment stage and yield the emissive colour alone.
import { lightingContext, materialSpecular, varyingProperty, vec3 } from 'three/tsl';
import type { LightingNode, LightsNode, Node, NodeBuilder } from 'three/webgpu';
import type { SlLightSums } from '../tsl/lighting/phongLight';
import { ClassicLightingModel, type ClassicModelOptions } from './ClassicLightingModel';

type V3 = Node<'vec3'>;

/** The varyings the sums travel in (one set per shader: the names are the material's own). */
export const gouraudVaryings = (): SlLightSums => ({
  ambient: varyingProperty('vec3', 'slGouraudAmbient') as unknown as V3,
  diffuse: varyingProperty('vec3', 'slGouraudDiffuse') as unknown as V3,
  specular: varyingProperty('vec3', 'slGouraudSpecular') as unknown as V3,
});

/** In setupVertex: the scene's lights at the vertex, into the varyings. */
export function buildVertexLighting(builder: NodeBuilder, lightsNode: LightsNode, options: Omit<ClassicModelOptions, 'sums'>, materialLightings: Node[] = []): void {
  const sums: SlLightSums = { ambient: vec3(0).toVar('slVertexAmbient'), diffuse: vec3(0).toVar('slVertexDiffuse'), specular: vec3(0).toVar('slVertexSpecular') };
  const stack = (builder as unknown as { stack: { addToStack(node: Node): void } }).stack;
  stack.addToStack(lightingContext(lightsNode, new ClassicLightingModel({ ...options, sums }), materialLightings as unknown as LightingNode[]) as unknown as Node);
  const out = gouraudVaryings();
  out.ambient.assign(sums.ambient);
  out.diffuse.assign(sums.diffuse);
  out.specular.assign(sums.specular);
}

/** In the fragment stage: c_a·l_a·surface + c_d·Σdiffuse·surface + c_s·Σspecular. */
export function gouraudColor(options: Pick<ClassicModelOptions, 'ambient' | 'diffuse'>, surface: V3): V3 {
  const v = gouraudVaryings();
  return v.ambient.mul(options.ambient).add(v.diffuse.mul(options.diffuse)).mul(surface).add(v.specular.mul(materialSpecular as unknown as V3));
}
