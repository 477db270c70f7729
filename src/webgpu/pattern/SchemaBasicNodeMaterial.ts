// The schema side of our unlit node materials (PatternNodeMaterial, TextureNodeMaterial): a
// MeshBasicNodeMaterial whose options are a src/params schema, with SchemaMaterial's
// validation, errors, aliases, clone/copy and JSON (src/materials/SchemaMaterial.ts), for
// WebGPURenderer. Subclasses push each validated value into their uniform nodes in applyParam.
import { Color, Material, type MaterialJSON, type Texture } from 'three';
import { vec3 } from 'three/tsl';
import { MeshBasicNodeMaterial, type Node } from 'three/webgpu';
import { hasOwn, validateOptions, validateParam, type ParamValue, type Schema } from '../../params/schema';
import { threeFieldsFromJSON } from '../../params/threeJSON';
import { assignThreeParameter, MATERIAL_PARAMETERS } from '../../params/threeParameters';
import { OPTIONS_KEY, optionsFromJSON, optionsToJSON, type JSONMeta } from '../../materials/optionsJSON';
import { installSchemaProperties, optionName, splitOptions, type SchemaHost } from '../schemaOptions';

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
    const { own, three } = splitOptions(this, options);
    const values = { ...validateOptions(owner, schema, {}, '', true), ...own };
    Object.defineProperty(this, 'params', { value: {}, enumerable: false });
    this.initNodes();
    for (const [key, value] of Object.entries(values)) this.storeParam(key, value);
    for (const [key, value] of Object.entries(three)) assignThreeParameter(this as unknown as Record<string, unknown>, key, value);
    // Unlit, our WebGL classes add no emissive. three's NodeMaterial would add material.emissive ×
    // emissiveIntensity (our `emissive` option is a Color), and a MeshBasicMaterial has no
    // emissiveIntensity: undefined makes the sum NaN, drawn black.
    (this as unknown as { emissiveNode: Node | null }).emissiveNode = vec3(0); // NodeMaterial's field, missing from MeshBasicNodeMaterial's typings
  }

  /** Creates the uniform nodes; runs before the first applyParam. */
  protected abstract initNodes(): void;
  /** Pushes one validated value into the uniform nodes (program options rebuild by themselves). */
  protected abstract applyParam(name: string, value: ParamValue): void;

  /** Validates and applies one option: the path every property setter takes. */
  setParam(name: string, value: unknown): void {
    const option = optionName(this, name, value);
    this.storeParam(option, validateParam(this.owner, name, this.schema[option], value));
  }

  getParam(name: string): ParamValue {
    return this.params[optionName(this, name, undefined)];
  }

  /** Sets several options (ours and three's) at once; all are validated before any is applied. */
  setOptions(options: Options | null | undefined): this {
    const { own, three } = splitOptions(this, options);
    for (const [key, value] of Object.entries(own)) this.storeParam(key, value);
    for (const [key, value] of Object.entries(three)) assignThreeParameter(this as unknown as Record<string, unknown>, key, value);
    return this;
  }

  /** The current options as a plain object (colours as THREE.Color). */
  getOptions(): Record<string, ParamValue> {
    return { ...this.params };
  }

  private storeParam(name: string, value: ParamValue): void {
    const before = this.params[name];
    this.params[name] = value;
    this.applyParam(name, value);
    const spec = this.schema[name];
    if ('program' in spec && spec.program && before !== value) this.needsUpdate = true;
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
