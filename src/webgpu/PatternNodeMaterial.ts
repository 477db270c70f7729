// PatternMaterial for three's WebGPURenderer: the same options, defaults, validation, errors and
// JSON (PATTERN_SCHEMA, src/params/pattern.ts), as a MeshBasicNodeMaterial whose colour is the
// filtered pattern, composed from the TSL library (src/tsl). Fog, clipping, tone mapping and the
// output conversion are three's nodes, untouched: the pattern is mixed in linear RGB.
import { Color, Material, type MaterialJSON, type Texture } from 'three';
import { mix, uniform, uv, vec3, vec4 } from 'three/tsl';
import { MeshBasicNodeMaterial, type Node, type NodeBuilder, type UniformNode } from 'three/webgpu';
import { PATTERN_SCHEMA } from '../params/pattern';
import { hasOwn, validateOptions, validateParam, type ParamValue } from '../params/schema';
import { threeFieldsFromJSON } from '../params/threeJSON';
import { assignThreeParameter, MATERIAL_PARAMETERS } from '../params/threeParameters';
import type { ValuesOf } from '../params/types';
import type { PatternOptions } from '../materials/PatternMaterial';
import { OPTIONS_KEY, optionsFromJSON, optionsToJSON, type JSONMeta } from '../materials/optionsJSON';
import type { AntialiasMode, PatternName } from '../reference/pattern/names';
import { patternCoverage } from './pattern/patternCoverage';
import { installSchemaProperties, optionName, splitOptions, type SchemaHost } from './schemaOptions';

const OWNER = 'PatternNodeMaterial';
const NUMBERS = ['frequency', 'width', 'blur'] as const;

export type { PatternOptions };

// The options as properties, typed from the schema.
export interface PatternNodeMaterial extends ValuesOf<typeof PATTERN_SCHEMA> {}

/**
 * Procedural patterns (stripes, checker, grid, dots, rings) that stay anti-aliased when magnified
 * and when minified, for WebGPURenderer: every pattern in every mode ('none', 'blur', 'fwidth',
 * 'box', 'supersample'), on the geometry's uv, drawing what PatternMaterial draws under WebGLRenderer.
 * `lit: true` (the pattern as the lighting model's diffuse colour) is not drawn yet: it warns once
 * and draws unlit.
 */
export class PatternNodeMaterial extends MeshBasicNodeMaterial implements SchemaHost {
  declare readonly isPatternNodeMaterial: true;
  declare readonly params: Record<string, ParamValue>;
  declare private readonly slUniforms: {
    color1: UniformNode<'color', Color>;
    color2: UniformNode<'color', Color>;
    frequency: UniformNode<'float', number>;
    width: UniformNode<'float', number>;
    blur: UniformNode<'float', number>;
    samples: UniformNode<'int', number>;
  };
  readonly owner = OWNER;
  readonly schema = PATTERN_SCHEMA;
  readonly threeParameters = MATERIAL_PARAMETERS;

  static readonly schema = PATTERN_SCHEMA;

  // A node material's `type` is its class's (NodeMaterial's getter): what toJSON writes and MaterialLoader reads.
  static override get type(): string {
    return OWNER;
  }

  // null and undefined are no options, as three's materials take them.
  constructor(options: PatternOptions | null = {}) {
    installSchemaProperties(new.target, PATTERN_SCHEMA);
    super();
    Object.defineProperty(this, 'isPatternNodeMaterial', { value: true });
    // Everything validated before any state is touched: a bad option leaves nothing half-built.
    const { own, three } = splitOptions(this, options);
    const values = { ...validateOptions(OWNER, PATTERN_SCHEMA, {}, '', true), ...own };
    Object.defineProperty(this, 'params', { value: {}, enumerable: false });
    Object.defineProperty(this, 'slUniforms', {
      value: {
        color1: uniform(new Color()),
        color2: uniform(new Color()),
        frequency: uniform(10),
        width: uniform(0.5),
        blur: uniform(0.03),
        samples: uniform(4, 'int'),
      },
    });
    for (const [key, value] of Object.entries(values)) this.storeParam(key, value);
    for (const [key, value] of Object.entries(three)) assignThreeParameter(this as unknown as Record<string, unknown>, key, value);
    // Unlit, PatternMaterial adds no emissive. three's NodeMaterial would add material.emissive ×
    // emissiveIntensity (our `emissive` option is a Color), and a MeshBasicMaterial has no
    // emissiveIntensity: undefined makes the sum NaN, drawn black.
    (this as unknown as { emissiveNode: Node | null }).emissiveNode = vec3(0); // NodeMaterial's field, missing from MeshBasicNodeMaterial's typings
  }

  /** Validates and applies one option: the path every property setter takes. */
  setParam(name: string, value: unknown): void {
    const option = optionName(this, name, value);
    this.storeParam(option, validateParam(OWNER, name, PATTERN_SCHEMA[option as keyof typeof PATTERN_SCHEMA], value));
  }

  getParam(name: string): ParamValue {
    return this.params[optionName(this, name, undefined)];
  }

  /** Sets several options (ours and three's) at once; all are validated before any is applied. */
  setOptions(options: PatternOptions | null | undefined): this {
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
    const u = this.slUniforms;
    // The option's Color is the uniform's value: material.color1.set(…) works in place.
    if (name === 'color1' || name === 'color2') u[name].value = value as Color;
    else if ((NUMBERS as readonly string[]).includes(name)) u[name as (typeof NUMBERS)[number]].value = value as number;
    else if (name === 'samples') u.samples.value = value as number;
    else if (name === 'lit' && value === true) warnLit();
    const spec = PATTERN_SCHEMA[name as keyof typeof PATTERN_SCHEMA];
    if ('program' in spec && spec.program && before !== value) this.needsUpdate = true;
  }

  // The surface colour: three's diffuseColor is the pattern (opacity kept), as PatternMaterial's
  // unlit surface replaces diffuseColor.rgb.
  override setupDiffuseColor(builder: NodeBuilder): void {
    const u = this.slUniforms;
    const coverage = patternCoverage(this.params.pattern as PatternName, this.params.antialias as AntialiasMode, uv(), u);
    this.colorNode = vec4(mix(u.color2, u.color1, coverage), 1) as unknown as Node<'vec4'>;
    try {
      super.setupDiffuseColor(builder);
    } finally {
      this.colorNode = null;
    }
  }

  /** Every option and three parameter of `source`; textures are shared, as three's copy does. */
  override copy(source: PatternNodeMaterial): this {
    super.copy(source);
    // MeshBasicMaterial.copy assigned `color` (our alias of diffuse) from the source: set again below.
    if (source.params) for (const [key, value] of Object.entries(source.params)) this.setParam(key, value instanceof Color ? value.clone() : value);
    return this;
  }

  /** three's material JSON plus our options (the same block as PatternMaterial's). */
  override toJSON(meta?: JSONMeta): MaterialJSON {
    const data = super.toJSON(meta as never) as MaterialJSON & Record<string, unknown>;
    return Object.assign(data, { [OPTIONS_KEY]: optionsToJSON(PATTERN_SCHEMA, this.params, meta) });
  }

  /** Restores what toJSON wrote, every field checked first (as PatternMaterial.fromJSON). */
  override fromJSON(json: MaterialJSON, textures: Record<string, Texture>): this {
    const data = json as unknown as Record<string, unknown>;
    const ours = optionsFromJSON(OWNER, PATTERN_SCHEMA, hasOwn(data, OPTIONS_KEY) ? data[OPTIONS_KEY] : undefined, textures);
    const three = threeFieldsFromJSON(OWNER, MATERIAL_PARAMETERS, data, textures);
    // three's fields (uuid among them) through three's own reader, as SchemaMaterial does; ours through the schema.
    Material.prototype.fromJSON.call(this, three as unknown as MaterialJSON, textures);
    this.setOptions(ours as PatternOptions);
    return this;
  }
}

let litWarned = false;
function warnLit(): void {
  if (litWarned) return;
  litWarned = true;
  console.warn('shading-lab: PatternNodeMaterial does not draw lit: true yet (docs/webgpu-patterns.md); it is kept, and drawn unlit.');
}
