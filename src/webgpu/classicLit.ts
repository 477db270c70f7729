// The lighting of our node materials, written once: PhongModelNodeMaterial and the lit
// PatternNodeMaterial / TextureNodeMaterial (`lit: true`) call these from their setup hooks, so
// the lecture's model (ClassicLightingModel; per vertex: gouraud.ts), brdf 'three'
// (ThreeLightingModel) and the fixed lights (PackedLightsData) are the same nodes in every class.
// Each reads the material's LIGHTING_SCHEMA options (src/params/lighting.ts) from `params`.
import { materialReference, materialShininess, materialSpecular, shininess, specularColor } from 'three/tsl';
import type { LightingModel, LightsNode, Node, NodeBuilder } from 'three/webgpu';
import { PHONG_MODEL_SCHEMA } from '../params/lighting';
import type { ParamValue } from '../params/schema';
import type { FixedLight } from '../materials/lighting/lightPack';
import { ClassicLightingModel, type ClassicModelOptions } from './ClassicLightingModel';
import { ThreeLightingModel } from './ThreeLightingModel';
import { buildVertexLighting, gouraudColor } from './gouraud';
import { PackedLightsData } from './PackedLightsData';

type V3 = Node<'vec3'>;
type Params = Record<string, ParamValue>;
/** The schema's most fixed lights: the fixed-light data's capacity. */
const FIXED_LIGHTS_MAX = PHONG_MODEL_SCHEMA.fixedLights.max;
// not a property: three's render objects hash a material's enumerable properties into their cache key
const fixedData = new WeakMap<object, PackedLightsData>();

export const hasFixedLights = (v: ParamValue | undefined): boolean => Array.isArray(v) && v.length > 0;

/** c_d (three's `color`), c_a (c_d where the material has none) and the model's switches. */
export function classicOptions(params: Params): Omit<ClassicModelOptions, 'sums'> {
  const diffuse = materialReference('color', 'color') as unknown as V3;
  const ambient = params.ambient === null ? diffuse : (materialReference('ambient', 'color') as unknown as V3);
  return { specularModel: params.specularModel as 'blinn' | 'phong', twoSided: params.twoSided === true, diffuse, ambient };
}

/** Our lighting model: three's diffuseColor is then the surface colour alone, which c_d and c_a multiply. */
export function ownLightingModel(params: Params): LightingModel {
  return params.brdf === 'three' ? new ThreeLightingModel(classicOptions(params)) : new ClassicLightingModel(classicOptions(params));
}

export const isGouraud = (params: Params): boolean => params.shading === 'vertex' && params.brdf === 'classic';

/** three's shininess and specular colour, as MeshPhongNodeMaterial's setupVariants assigns them. */
export function assignPhongVariants(): void {
  shininess.assign((materialShininess as unknown as Node<'float'>).max(1e-4));
  specularColor.assign(materialSpecular as unknown as V3);
}

/** The material's fixed lights, as data read by one loop (one node a material), or null. */
export function fixedLightsNode(material: object, params: Params): PackedLightsData | null {
  if (!hasFixedLights(params.fixedLights)) return null;
  let node = fixedData.get(material);
  if (!node) fixedData.set(material, (node = new PackedLightsData(FIXED_LIGHTS_MAX, () => params.fixedLights as unknown as FixedLight[])));
  return node;
}

/** setupMaterialLightings: three's, then the fixed lights. */
export function withFixedLights<T>(lightings: T[], material: object, params: Params): T[] {
  const fixed = fixedLightsNode(material, params);
  return fixed ? [...lightings, fixed as unknown as T] : lightings;
}

/** In setupVertex, for Gouraud: the lights at the vertices, into varyings (gouraud.ts). */
export function setupGouraudVertex(builder: NodeBuilder, material: { lightsNode: LightsNode | null }, params: Params): void {
  const fixed = fixedLightsNode(material, params);
  const lights = material.lightsNode ?? (builder as unknown as { lightsNode: LightsNode }).lightsNode;
  buildVertexLighting(builder, lights, classicOptions(params), fixed ? [fixed] : []);
}

/** In setupLighting, for Gouraud: the vertex sums coloured by the surface, plus the emissive colour. */
export function gouraudLighting(params: Params, surface: V3, emissive: V3): Node {
  return gouraudColor(classicOptions(params), surface).add(emissive);
}
