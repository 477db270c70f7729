import { Material, MeshPhongMaterial, ShaderMaterial, type MaterialJSON, type ShaderMaterialJSON, type Texture } from 'three';
import { hasOwn, OptionError, optionsArgument, ownEntries, validateOptions, validateParam, type ParamValue, type Schema } from '../params/schema';
import { threeFieldsFromJSON } from '../params/threeJSON';
import { assignThreeParameter, checkThreeParameter, MATERIAL_PARAMETERS, type Kind } from '../params/threeParameters';
import { OPTIONS_KEY, optionsFromJSON, optionsToJSON, type JSONMeta } from './optionsJSON';

type ThreeTable = Record<string, Kind>;

// three's defaults, read from three itself (never re-typed): one MeshPhongMaterial, made on first use.
let reference: MeshPhongMaterial | null = null;
function threeDefault(name: string): unknown {
  reference ??= new MeshPhongMaterial();
  const v = (reference as unknown as Record<string, unknown>)[name];
  if (v && typeof v === 'object') return typeof (v as { clone?: () => unknown }).clone === 'function' ? (v as { clone: () => unknown }).clone() : structuredClone(v);
  return v;
}

/**
 * A ShaderMaterial whose options are declared by a schema. Every option becomes a
 * property (like three's own materials): setting it validates the value and calls
 * `applyParam`, which writes a uniform, or a define and `needsUpdate` for options
 * that need another program. It also takes three's own parameters (`threeParameters`:
 * side, transparent, normalMap …) by three's names and defaults, as plain properties.
 *
 * Subclasses declare their option properties with `declare` (no class fields: the
 * base constructor already sets them) and must not rely on their own fields in
 * `applyParam`, which runs during construction.
 */
export abstract class SchemaMaterial<Options extends object = object> extends ShaderMaterial {
  declare protected params: Record<string, ParamValue>;
  declare readonly schema: Schema;
  declare readonly owner: string;
  declare readonly threeParameters: ThreeTable;

  protected constructor(owner: string, schema: Schema, options: object | null | undefined, threeParameters: ThreeTable = {}) {
    // Before super(): three's Material constructor assigns some options (vertexColors …), which the accessors must catch.
    installSchemaProperties(new.target, schema);
    super();
    Object.defineProperty(this, 'owner', { value: owner });
    Object.defineProperty(this, 'schema', { value: schema });
    Object.defineProperty(this, 'threeParameters', { value: threeParameters });
    this.type = owner;
    // Validate everything before touching any state, so a bad option leaves nothing half-built.
    const { own, three } = this.splitOptions(optionsArgument(owner, options));
    const values = { ...validateOptions(owner, schema, {}, '', true), ...validateOptions(owner, schema, own) };
    this.params = {};
    for (const name of Object.keys(threeParameters)) (this as unknown as Record<string, unknown>)[name] = threeDefault(name);
    this.initShader();
    for (const [key, value] of Object.entries(values)) this.storeParam(key, value);
    this.setThreeParameters(three);
    this.needsUpdate = true;
  }

  /**
   * Read by WebGPURenderer only: its render objects read every getter of a material's
   * prototype chain for their cache key, which WebGLRenderer never does. So a GLSL material
   * drawn by WebGPURenderer is an error that names the node class to use, where three would
   * only log "not compatible" and draw something else.
   */
  get webGPUNodeMaterial(): never {
    const node = this.owner.replace(/Material$/, 'NodeMaterial');
    throw new Error(`shading-lab: ${this.owner} is a GLSL material for WebGLRenderer. With WebGPURenderer use ${node} from 'shading-lab/webgpu': it takes the same options (new ${node}(options)).`);
  }

  /** Creates uniforms, defines and shader sources; runs before the first applyParam. */
  protected abstract initShader(): void;
  /** Pushes one validated value into uniforms or defines. */
  protected abstract applyParam(name: string, value: ParamValue): void;

  /** Other names of options (three's `color` for `diffuse`). */
  protected static readonly aliases: Record<string, string> = { color: 'diffuse' };

  // Options of ours and three's parameters, each checked; three's `color` is our `diffuse`.
  // Own keys only, looked up as own properties: '__proto__' or 'toString' is an unknown option like any other.
  private splitOptions(options: Record<string, unknown>): { own: Record<string, unknown>; three: Record<string, unknown> } {
    // No prototype: own['__proto__'] = x must be a key (an unknown option), not a prototype.
    const own: Record<string, unknown> = Object.create(null);
    const three: Record<string, unknown> = Object.create(null);
    const entries = ownEntries(this.owner, options);
    for (const [key, value] of entries) {
      if (value === undefined) continue;
      const alias = this.aliasOf(key);
      if (alias) {
        if (entries.some(([k, v]) => k === alias && v !== undefined)) throw new OptionError(this.owner, key, value, `only one of "${key}" and "${alias}" (the same colour)`);
        own[alias] = validateParam(this.owner, key, this.schema[alias], value); // a bad value is named as it was written
      } else if (!hasOwn(this.schema, key) && hasOwn(this.threeParameters, key)) {
        checkThreeParameter(this.owner, this.threeParameters, key, value);
        three[key] = value;
      } else {
        own[key] = value;
      }
    }
    return { own, three };
  }

  private setThreeParameters(three: Record<string, unknown>): void {
    for (const [key, value] of Object.entries(three)) assignThreeParameter(this as unknown as Record<string, unknown>, key, value);
  }

  // The option an alias names (three's `color` → `diffuse`), where this material has that option.
  private aliasOf(key: string): string | undefined {
    const alias = hasOwn(SchemaMaterial.aliases, key) ? SchemaMaterial.aliases[key] : undefined;
    return alias !== undefined && hasOwn(this.schema, alias) ? alias : undefined;
  }

  // The option a name stands for, or an OptionError listing the known ones (as the constructor gives).
  private optionName(name: string, value: unknown): string {
    if (typeof name === 'string' && hasOwn(this.schema, name)) return name;
    const alias = typeof name === 'string' ? this.aliasOf(name) : undefined;
    if (alias) return alias;
    throw new OptionError(this.owner, String(name), value, `a known option: ${Object.keys(this.schema).join(', ')}`);
  }

  /** Validates and applies one option: the path every property setter takes. */
  setParam(name: string, value: unknown): void {
    const option = this.optionName(name, value);
    this.storeParam(option, validateParam(this.owner, name, this.schema[option], value));
  }

  getParam(name: string): ParamValue {
    return this.params[this.optionName(name, undefined)];
  }

  /** Sets several options (ours and three's) at once; all are validated before any is applied. null and undefined set none, as in three. */
  setOptions(options: Options | null | undefined): this {
    const { own, three } = this.splitOptions(optionsArgument(this.owner, options));
    const values = validateOptions(this.owner, this.schema, own);
    for (const [key, value] of Object.entries(values)) this.storeParam(key, value);
    this.setThreeParameters(three);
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
    if (spec.program && before !== value) this.needsUpdate = true;
  }

  /** Every option and base property of `source` (side included); textures are shared, as three's copy does. */
  override copy(source: SchemaMaterial<object>): this {
    // Material's copy, not ShaderMaterial's: that one clones every uniform (shadow maps
    // included, which cannot be cloned), and initShader makes ours afresh anyway.
    Material.prototype.copy.call(this, source);
    for (const key of ['fog', 'wireframe', 'wireframeLinewidth', 'glslVersion'] as const) (this as unknown as Record<string, unknown>)[key] = source[key];
    this.extensions = { ...source.extensions };
    if (source.params) {
      this.initShader();
      for (const [key, value] of Object.entries(source.params)) this.setParam(key, value);
      for (const key of Object.keys(this.threeParameters)) {
        if (hasOwn(MATERIAL_PARAMETERS, key)) continue; // Material.copy did those
        assignThreeParameter(this as unknown as Record<string, unknown>, key, (source as unknown as Record<string, unknown>)[key]);
      }
    }
    return this;
  }

  /** three's material JSON (what Material.toJSON writes) plus our options; no uniforms, no shader text. */
  // Typed as three's ShaderMaterialJSON because ShaderMaterial declares it, though its shader fields are left out on purpose.
  override toJSON(meta?: JSONMeta): ShaderMaterialJSON {
    const data = Material.prototype.toJSON.call(this, meta as never);
    return Object.assign(data, { shadingLab: optionsToJSON(this.schema, this.params, meta) }) as unknown as ShaderMaterialJSON;
  }

  /**
   * Restores what toJSON wrote; MaterialLoader calls it after `MaterialLoader.registerMaterial(type, Class)`.
   * Every field read is checked first (an OptionError names the first bad one, and the material
   * is left as it was): our options from the shadingLab block, three's fields of this material's
   * parameters from the rest. Three's fields for our options (color, shininess, map …) are left
   * to the block, which holds them all.
   */
  override fromJSON(json: MaterialJSON, textures: Record<string, Texture>): this {
    const data = optionsArgument(this.owner, json);
    const ours = optionsFromJSON(this.owner, this.schema, hasOwn(data, OPTIONS_KEY) ? data[OPTIONS_KEY] : undefined, textures);
    const three = threeFieldsFromJSON(this.owner, this.threeParameters, data, textures);
    Material.prototype.fromJSON.call(this, three as unknown as MaterialJSON, textures);
    this.setOptions(ours as Options);
    return this;
  }
}

const installed = new WeakSet<object>();

/**
 * Turns every schema option into an accessor on the class prototype, once per class, on
 * its first construction (not at module load: the package has no top-level side effects,
 * so a bundler drops the materials an app does not use).
 * Three's Material constructor assigns a few properties (vertexColors, …) before
 * the schema state exists; those assignments are ignored, the defaults follow.
 */
function installSchemaProperties(cls: { prototype: object }, schema: Schema): void {
  if (installed.has(cls)) return;
  installed.add(cls);
  for (const name of Object.keys(schema)) {
    Object.defineProperty(cls.prototype, name, {
      configurable: true,
      enumerable: true,
      get(this: SchemaMaterial) {
        return this.params?.[name];
      },
      set(this: SchemaMaterial, value: unknown) {
        if (this.params) this.setParam(name, value);
      },
    });
  }
}
