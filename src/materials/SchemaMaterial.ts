import { ShaderMaterial } from 'three';
import { validateOptions, validateParam, type ParamValue, type Schema } from '../params/schema';

/**
 * A ShaderMaterial whose options are declared by a schema. Every option becomes a
 * property (like three's own materials): setting it validates the value and calls
 * `applyParam`, which writes a uniform, or a define and `needsUpdate` for options
 * that need another program.
 *
 * Subclasses declare their option properties with `declare` (no class fields: the
 * base constructor already sets them) and must not rely on their own fields in
 * `applyParam`, which runs during construction.
 */
export abstract class SchemaMaterial extends ShaderMaterial {
  declare protected params: Record<string, ParamValue>;
  declare readonly schema: Schema;
  declare readonly owner: string;

  protected constructor(owner: string, schema: Schema, options: object) {
    super();
    Object.defineProperty(this, 'owner', { value: owner });
    Object.defineProperty(this, 'schema', { value: schema });
    this.type = owner;
    // Validate everything before touching any state, so a bad option leaves nothing half-built.
    const values = { ...validateOptions(owner, schema, {}, '', true), ...validateOptions(owner, schema, options as Record<string, unknown>) };
    this.params = {};
    this.initShader();
    for (const [key, value] of Object.entries(values)) this.storeParam(key, value);
    this.needsUpdate = true;
  }

  /** Creates uniforms, defines and shader sources; runs before the first applyParam. */
  protected abstract initShader(): void;
  /** Pushes one validated value into uniforms or defines. */
  protected abstract applyParam(name: string, value: ParamValue): void;

  /** Validates and applies one option: the path every property setter takes. */
  setParam(name: string, value: unknown): void {
    const spec = this.schema[name];
    this.storeParam(name, validateParam(this.owner, name, spec, value));
  }

  getParam(name: string): ParamValue {
    return this.params[name];
  }

  /** Sets several options at once; all are validated before any is applied. */
  setOptions(options: object): this {
    const values = validateOptions(this.owner, this.schema, options as Record<string, unknown>);
    for (const [key, value] of Object.entries(values)) this.storeParam(key, value);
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

  override copy(source: SchemaMaterial): this {
    super.copy(source);
    if (source.params) {
      this.initShader();
      for (const [key, value] of Object.entries(source.params)) this.setParam(key, value);
    }
    return this;
  }
}

/**
 * Turns every schema option into an accessor on the class prototype.
 * Three's Material constructor assigns a few properties (vertexColors, …) before
 * the schema state exists; those assignments are ignored, the defaults follow.
 */
export function installSchemaProperties(cls: { prototype: object }, schema: Schema): void {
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
