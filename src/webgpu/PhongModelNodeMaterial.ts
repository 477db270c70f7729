// PhongModelMaterial for three's WebGPURenderer: the same options, defaults, validation, errors
// and JSON (the schema in src/params/lighting.ts), as a MeshPhongNodeMaterial whose lighting
// model is the lecture's (ClassicLightingModel; per vertex: gouraud.ts) or, with brdf 'three',
// three's own PhongLightingModel, so that it draws what MeshPhongNodeMaterial draws
// (ThreeLightingModel where an option of ours goes past it). Clipping, shadows, maps and the output
// conversion are three's nodes, untouched; fog is mixed as WebGL mixes it (srgbFog.ts).
import { Color, DoubleSide, Material, type MaterialJSON, type MeshPhongMaterial, type Texture } from 'three';
import { diffuseColor, emissive, materialEmissive, materialReference, vec3, vec4 } from 'three/tsl';
import { MeshPhongNodeMaterial, PhongLightingModel, type LightingModel, type Node, type NodeBuilder } from 'three/webgpu';
import { PHONG_MODEL_SCHEMA } from '../params/lighting';
import { hasOwn, type ParamValue } from '../params/schema';
import { threeFieldsFromJSON } from '../params/threeJSON';
import { assignThreeParameter, MATERIAL_PARAMETERS, PHONG_PARAMETERS } from '../params/threeParameters';
import type { ValuesOf } from '../params/types';
import type { PhongModelOptions } from '../materials/PhongModelMaterial';
import { OPTIONS_KEY, optionsFromJSON, optionsToJSON, type JSONMeta } from '../materials/optionsJSON';
import { gouraudLighting, isGouraud, ownLightingModel, setupGouraudVertex, withFixedLights } from './classicLit';
import { srgbFog } from './srgbFog';
import { initOptions, installSchemaProperties, optionName, setOption, setOptions, type SchemaHost } from './schemaOptions';
import { warnUnsupported, warnUnsupportedCombination } from './unsupported';

const PARAMETERS = { ...MATERIAL_PARAMETERS, ...PHONG_PARAMETERS };
const OWNER = 'PhongModelNodeMaterial';
type V3 = Node<'vec3'>;

export type { PhongModelOptions };

// The options as properties, typed from the schema; three's as MeshPhongMaterial has them.
export interface PhongModelNodeMaterial extends ValuesOf<typeof PHONG_MODEL_SCHEMA>, Pick<MeshPhongMaterial, keyof typeof PHONG_PARAMETERS> {}

/**
 * The classic local lighting model of the lecture for WebGPURenderer:
 *   color = c_e + c_a·l_a + Σ [ max(n·l,0)·c_light·c_d + s·c_light·c_s ]
 * Phong or Blinn-Phong highlights, two-sided lighting, colour from the uniform, the vertex
 * colours or the map. Every MeshPhongMaterial parameter works by three's name.
 */
export class PhongModelNodeMaterial extends MeshPhongNodeMaterial implements SchemaHost {
  declare readonly isPhongModelNodeMaterial: true;
  declare readonly params: Record<string, ParamValue>;
  readonly owner = OWNER;
  readonly schema = PHONG_MODEL_SCHEMA;
  readonly threeParameters = PARAMETERS;

  static readonly schema = PHONG_MODEL_SCHEMA;

  // three's node materials take their `type` from this (the JSON's and the loaders' name)
  static override get type(): string {
    return OWNER;
  }

  constructor(options: PhongModelOptions | null = {}) {
    installSchemaProperties(new.target, PHONG_MODEL_SCHEMA);
    super();
    Object.defineProperty(this, 'isPhongModelNodeMaterial', { value: true });
    // Everything validated before any state is touched: a bad option leaves nothing half-built.
    initOptions(this, options, this.applyOption);
  }

  /** Validates and applies one option: the path every property setter takes. */
  setParam(name: string, value: unknown): void {
    setOption(this, name, value, this.applyOption);
  }

  getParam(name: string): ParamValue {
    return this.params[optionName(this, name, undefined)];
  }

  /** Sets several options (ours and three's) at once; all are validated before any is applied. */
  setOptions(options: PhongModelOptions | null | undefined): this {
    setOptions(this, options, this.applyOption);
    return this;
  }

  /** The current options as a plain object (colours as THREE.Color). */
  getOptions(): Record<string, ParamValue> {
    return { ...this.params };
  }

  // What a stored value does besides being stored (an arrow: initOptions calls it before the class's fields exist).
  private get applyOption() {
    return (name: string, value: ParamValue): void => {
      if (name === 'twoSided' && value === true) this.side = DoubleSide;
      warnUnsupported(name, value);
      warnUnsupportedCombination(this.params);
    };
  }

  // Our models: three's diffuseColor is the surface colour alone (map × vertex colour × opacity),
  // so that c_d and c_a can each multiply it in the lighting model.
  override setupDiffuseColor(builder: NodeBuilder): void {
    if (!this.ownModel() || this.colorNode !== null) return super.setupDiffuseColor(builder);
    this.colorNode = this.map ? (materialReference('map', 'texture') as unknown as Node<'vec4'>) : vec4(1);
    try {
      super.setupDiffuseColor(builder);
    } finally {
      this.colorNode = null;
    }
  }

  // Typed as three's PhongLightingModel (MeshPhongNodeMaterial's typings ask for it); three only calls the LightingModel interface.
  override setupLightingModel(): PhongLightingModel {
    if (!this.ownModel()) return new PhongLightingModel();
    const model: LightingModel = ownLightingModel(this.params);
    return model as PhongLightingModel;
  }

  /** Whether the lighting is ours: the classic model, or brdf 'three' with what MeshPhongMaterial lacks (ThreeLightingModel.ts). */
  private ownModel(): boolean {
    const p = this.params;
    return p.brdf === 'classic' || p.ambient !== null || p.twoSided === true || p.specularModel === 'phong';
  }

  override setupMaterialLightings(builder: NodeBuilder) {
    return withFixedLights(super.setupMaterialLightings(builder), this, this.params);
  }

  // Gouraud: the lights at the vertices (gouraud.ts).
  override setupVertex(builder: NodeBuilder) {
    const mvp = super.setupVertex(builder);
    if (isGouraud(this.params)) setupGouraudVertex(builder, this, this.params);
    return mvp;
  }

  override setupLighting(builder: NodeBuilder): Node {
    if (!isGouraud(this.params)) return super.setupLighting(builder);
    emissive.assign(this.emissiveNode ? vec3(this.emissiveNode as V3) : (materialEmissive as unknown as V3));
    return gouraudLighting(this.params, (diffuseColor as unknown as Node<'vec4'>).rgb, emissive as unknown as V3);
  }

  // Fog in the output's sRGB, as PhongModelMaterial and three's WebGL materials mix it (srgbFog.ts).
  override setupFog(builder: NodeBuilder, outputNode: Node): Node {
    return srgbFog(builder, outputNode as Node<'vec4'>) ?? super.setupFog(builder, outputNode);
  }

  /** Every option and three parameter of `source`; textures are shared, as three's copy does. */
  override copy(source: PhongModelNodeMaterial): this {
    super.copy(source);
    if (source.params) for (const [key, value] of Object.entries(source.params)) this.setParam(key, value instanceof Color ? value.clone() : value);
    for (const key of Object.keys(PHONG_PARAMETERS)) {
      assignThreeParameter(this as unknown as Record<string, unknown>, key, (source as unknown as Record<string, unknown>)[key]);
    }
    return this;
  }

  /** three's material JSON plus our options (the same block as PhongModelMaterial's). */
  override toJSON(meta?: JSONMeta): MaterialJSON & { [OPTIONS_KEY]: Record<string, unknown> } {
    const data = super.toJSON(meta as never);
    return Object.assign(data, { [OPTIONS_KEY]: optionsToJSON(PHONG_MODEL_SCHEMA, this.params, meta) });
  }

  /** Restores what toJSON wrote, every field checked first (as PhongModelMaterial.fromJSON). */
  override fromJSON(json: MaterialJSON, textures: Record<string, Texture>): this {
    const data = json as unknown as Record<string, unknown>;
    const ours = optionsFromJSON(OWNER, PHONG_MODEL_SCHEMA, hasOwn(data, OPTIONS_KEY) ? data[OPTIONS_KEY] : undefined, textures);
    const three = threeFieldsFromJSON(OWNER, PARAMETERS, data, textures);
    Material.prototype.fromJSON.call(this, three as unknown as MaterialJSON, textures);
    this.setOptions(ours as PhongModelOptions);
    return this;
  }
}
