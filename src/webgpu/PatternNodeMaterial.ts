// PatternMaterial for three's WebGPURenderer: the same options, defaults, validation, errors and
// JSON (PATTERN_SCHEMA, src/params/pattern.ts), as a MeshBasicNodeMaterial whose colour is the
// filtered pattern, composed from the TSL library (src/tsl). Fog, clipping, tone mapping and the
// output conversion are three's nodes, untouched: the pattern is mixed in linear RGB.
import { Color } from 'three';
import { mix, uniform, uv, vec4 } from 'three/tsl';
import type { Node, NodeBuilder, UniformNode } from 'three/webgpu';
import { PATTERN_SCHEMA } from '../params/pattern';
import type { ParamValue } from '../params/schema';
import type { ValuesOf } from '../params/types';
import type { PatternOptions } from '../materials/PatternMaterial';
import type { AntialiasMode, PatternName } from '../reference/pattern/names';
import { patternCoverage } from './pattern/patternCoverage';
import { SchemaBasicNodeMaterial } from './pattern/SchemaBasicNodeMaterial';

const OWNER = 'PatternNodeMaterial';
const NUMBERS = ['frequency', 'width', 'blur'] as const;

export type { PatternOptions };

// The options as properties, typed from the schema.
export interface PatternNodeMaterial extends ValuesOf<typeof PATTERN_SCHEMA> {}

/**
 * Procedural patterns (stripes, checker, grid, dots, rings) that stay anti-aliased when magnified
 * and when minified, for WebGPURenderer: every pattern in every mode ('none', 'blur', 'fwidth',
 * 'box', 'supersample'), on the geometry's uv, drawing what PatternMaterial draws under WebGLRenderer.
 * With `lit: true` the filtered pattern is the diffuse (and ambient) colour of PhongModelNodeMaterial's
 * lighting model, as PatternMaterial lights it.
 */
export class PatternNodeMaterial extends SchemaBasicNodeMaterial<PatternOptions> {
  declare readonly isPatternNodeMaterial: true;
  declare private readonly slUniforms: {
    color1: UniformNode<'color', Color>;
    color2: UniformNode<'color', Color>;
    frequency: UniformNode<'float', number>;
    width: UniformNode<'float', number>;
    blur: UniformNode<'float', number>;
    samples: UniformNode<'int', number>;
  };

  static readonly schema = PATTERN_SCHEMA;

  // A node material's `type` is its class's (NodeMaterial's getter): what toJSON writes and MaterialLoader reads.
  static override get type(): string {
    return OWNER;
  }

  // null and undefined are no options, as three's materials take them.
  constructor(options: PatternOptions | null = {}) {
    super(OWNER, PATTERN_SCHEMA, options);
    Object.defineProperty(this, 'isPatternNodeMaterial', { value: true });
  }

  protected initNodes(): void {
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
  }

  protected applyParam(name: string, value: ParamValue): void {
    const u = this.slUniforms;
    // The option's Color is the uniform's value: material.color1.set(…) works in place.
    if (name === 'color1' || name === 'color2') u[name].value = value as Color;
    else if ((NUMBERS as readonly string[]).includes(name)) u[name as (typeof NUMBERS)[number]].value = value as number;
    else if (name === 'samples') u.samples.value = value as number;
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
}
