// The schema side of our unlit node materials (PatternNodeMaterial, TextureNodeMaterial): a
// MeshBasicNodeMaterial whose options are a src/params schema, with SchemaMaterial's
// validation, errors, aliases, clone/copy and JSON (src/materials/SchemaMaterial.ts), for
// WebGPURenderer. Subclasses push each validated value into their uniform nodes in applyParam.
// With `lit: true` the surface colour (three's diffuseColor, set up by the subclass) is lit by
// PhongModelNodeMaterial's lighting (classicLit.ts), as the WebGL classes light it through LitMaterial.
import { Color, Material, type MaterialJSON, type Texture } from 'three';
import { diffuseColor, materialReference, vec3 } from 'three/tsl';
import { MeshBasicNodeMaterial, type LightingNode, type Node, type NodeBuilder } from 'three/webgpu';
import { hasOwn, type ParamValue, type Schema } from '../../params/schema';
import { threeFieldsFromJSON } from '../../params/threeJSON';
import { MATERIAL_PARAMETERS } from '../../params/threeParameters';
import { OPTIONS_KEY, optionsFromJSON, optionsToJSON, type JSONMeta } from '../../materials/optionsJSON';
import { initOptions, installSchemaProperties, optionName, setOption, setOptions, type SchemaHost } from '../schemaOptions';
import { srgbFog } from '../srgbFog';
import { warnUnsupported } from '../unsupported';
import { assignPhongVariants, gouraudLighting, isGouraud, ownLightingModel, setupGouraudVertex, withFixedLights } from '../classicLit';

type V3 = Node<'vec3'>;
/** NodeMaterial's fields missing from MeshBasicNodeMaterial's typings. */
type NodeFields = { emissiveNode: Node | null };
const UNLIT_EMISSIVE = vec3(0);
type BasicModel = ReturnType<MeshBasicNodeMaterial['setupLightingModel']>;

export abstract class SchemaBasicNodeMaterial<Options extends object> extends MeshBasicNodeMaterial implements SchemaHost {
  declare readonly params: Record<string, ParamValue>;
  declare readonly owner: string;
  declare readonly schema: Schema;
  readonly threeParameters = MATERIAL_PARAMETERS;

  protected constructor(owner: string, schema: Schema, options: Options | null | undefined) {
    installSchemaProperties(new.target, schema);
    super();
    Object.defineProperty(this, 'owner', { value: owner });
    Object.defineProperty(this, 'schema', { value: schema });
    // Everything validated before any state is touched: a bad option leaves nothing half-built.
    this.initNodes();
    initOptions(this, options, this.applyOption);
    // Unlit, our WebGL classes add no emissive. three's NodeMaterial would add material.emissive ×
    // emissiveIntensity (our `emissive` option is a Color), and a MeshBasicMaterial has no
    // emissiveIntensity: undefined makes the sum NaN, drawn black.
    (this as unknown as NodeFields).emissiveNode = UNLIT_EMISSIVE;
  }

  /** Whether the surface colour is lit by the lighting model (the `lit` option). */
  protected isLitSurface(): boolean {
    return this.params?.lit === true;
  }

  /** Creates the uniform nodes; runs before the first applyParam. */
  protected abstract initNodes(): void;
  /** Pushes one validated value into the uniform nodes (program options rebuild by themselves). */
  protected abstract applyParam(name: string, value: ParamValue): void;

  /** Validates and applies one option: the path every property setter takes. */
  setParam(name: string, value: unknown): void {
    setOption(this, name, value, this.applyOption);
  }

  getParam(name: string): ParamValue {
    return this.params[optionName(this, name, undefined)];
  }

  /** Sets several options (ours and three's) at once; all are validated before any is applied. */
  setOptions(options: Options | null | undefined): this {
    setOptions(this, options, this.applyOption);
    return this;
  }

  /** The current options as a plain object (colours as THREE.Color). */
  getOptions(): Record<string, ParamValue> {
    return { ...this.params };
  }

  // What a stored value does besides being stored: the subclass's uniforms, the warnings.
  private get applyOption() {
    return (name: string, value: ParamValue): void => {
      this.applyParam(name, value);
      warnUnsupported(name, value, this.owner);
    };
  }

  // Lit: nothing but the lights (and c_e) is seen; unlit, MeshBasicNodeMaterial's surface colour.
  override setupOutgoingLight(): V3 {
    return this.isLitSurface() ? vec3(0) : (super.setupOutgoingLight() as unknown as V3);
  }

  // Typed as MeshBasicNodeMaterial's; three only calls the LightingModel interface.
  override setupLightingModel(): BasicModel {
    return this.isLitSurface() ? (ownLightingModel(this.params) as BasicModel) : super.setupLightingModel();
  }

  override setupVariants(): void {
    if (this.isLitSurface()) assignPhongVariants();
  }

  override setupMaterialLightings(builder: NodeBuilder): LightingNode[] {
    const lightings = super.setupMaterialLightings(builder) as LightingNode[];
    return this.isLitSurface() ? withFixedLights(lightings, this, this.params) : lightings;
  }

  // Gouraud: the lights at the vertices (gouraud.ts), after the subclass's vertex stage (a height map).
  override setupVertex(builder: NodeBuilder) {
    const mvp = super.setupVertex(builder);
    if (this.isLitSurface() && isGouraud(this.params)) setupGouraudVertex(builder, this, this.params);
    return mvp;
  }

  // Lit, the emissive colour c_e is added, as the WebGL classes add it (our option, no emissiveIntensity).
  override setupLighting(builder: NodeBuilder): Node {
    if (!this.isLitSurface()) return super.setupLighting(builder);
    const ce = materialReference('emissive', 'color') as unknown as V3;
    if (isGouraud(this.params)) return gouraudLighting(this.params, (diffuseColor as unknown as Node<'vec4'>).rgb, ce);
    const fields = this as unknown as NodeFields;
    fields.emissiveNode = ce;
    try {
      return super.setupLighting(builder);
    } finally {
      fields.emissiveNode = UNLIT_EMISSIVE;
    }
  }

  // Fog in the output's sRGB, as the WebGL classes (three's meshphong chunks) mix it (srgbFog.ts).
  override setupFog(builder: NodeBuilder, outputNode: Node): Node {
    return srgbFog(builder, outputNode as Node<'vec4'>) ?? super.setupFog(builder, outputNode);
  }

  /** Every option and three parameter of `source`; textures are shared, as three's copy does. */
  override copy(source: this): this {
    super.copy(source);
    // MeshBasicMaterial.copy assigned `color` (our alias of diffuse) from the source: every option is set again here.
    if (source.params) for (const [key, value] of Object.entries(source.params)) this.setParam(key, value instanceof Color ? value.clone() : value);
    return this;
  }

  /** three's material JSON plus our options (the same block as the WebGL class's). */
  override toJSON(meta?: JSONMeta): MaterialJSON {
    const data = super.toJSON(meta as never) as MaterialJSON & Record<string, unknown>;
    return Object.assign(data, { [OPTIONS_KEY]: optionsToJSON(this.schema, this.params, meta) });
  }

  /** Restores what toJSON wrote, every field checked first (as the WebGL class's fromJSON). */
  override fromJSON(json: MaterialJSON, textures: Record<string, Texture>): this {
    const data = json as unknown as Record<string, unknown>;
    const ours = optionsFromJSON(this.owner, this.schema, hasOwn(data, OPTIONS_KEY) ? data[OPTIONS_KEY] : undefined, textures);
    const three = threeFieldsFromJSON(this.owner, MATERIAL_PARAMETERS, data, textures);
    // three's fields (uuid among them) through three's own reader, as SchemaMaterial does; ours through the schema.
    Material.prototype.fromJSON.call(this, three as unknown as MaterialJSON, textures);
    this.setOptions(ours as Options);
    return this;
  }
}
