import { Color } from 'three';
import { PATTERN_SCHEMA } from '../params/pattern';
import type { ParamValue } from '../params/schema';
import { registerChunks } from './glslChunks';
import { AA_SOURCES, PATTERN_SOURCES } from './glslSources';
import { LitMaterial } from './lighting/LitMaterial';
import { SURFACE_COLOR_MAP } from './lighting/litShaders';
import type { OptionsOf, ValuesOf } from '../params/types';
import { MODES, modeDefine, PATTERN_SURFACE_GLSL, PATTERNS, patternDefine } from './pattern/patternChunk';

export type PatternName = (typeof PATTERNS)[number];
export type AntialiasMode = (typeof MODES)[number];

export type PatternOptions = OptionsOf<typeof PATTERN_SCHEMA>;

const UNIFORMS: Record<string, string> = { frequency: 'slFrequency', width: 'slWidth', blur: 'slBlur', samples: 'slSamples' };

/**
 * Procedural patterns (stripes, checker, grid, dots, rings) that stay anti-aliased when
 * magnified and when minified: every pattern in every mode of src/glsl/aa ('none', 'blur',
 * 'fwidth', 'box', 'supersample'), evaluated on the geometry's uv. Unlit by default; with
 * `lit: true` the filtered pattern is the diffuse colour of the classic lighting model
 * (the same GLSL as PhongModelMaterial, through LitMaterial).
 */
// The options as properties (installed by SchemaMaterial on first construction), typed from the schema.
export interface PatternMaterial extends ValuesOf<typeof PATTERN_SCHEMA> {}

export class PatternMaterial extends LitMaterial<PatternOptions> {
  declare readonly isPatternMaterial: true;

  static readonly schema = PATTERN_SCHEMA;

  // null and undefined are no options, as three's materials take them.
  constructor(options: PatternOptions | null = {}) {
    super('PatternMaterial', PATTERN_SCHEMA, options ?? {});
    Object.defineProperty(this, 'isPatternMaterial', { value: true });
    registerChunks(AA_SOURCES, PATTERN_SOURCES); // the surface includes the pattern chunks, which include the AA ones
  }

  protected surface() {
    return {
      chunks: { fragmentPars: PATTERN_SURFACE_GLSL, fragmentMap: SURFACE_COLOR_MAP },
      uniforms: {
        slColor1: { value: new Color() },
        slColor2: { value: new Color() },
        slFrequency: { value: 10 },
        slWidth: { value: 0.5 },
        slBlur: { value: 0.03 },
        slSamples: { value: 4 },
      },
    };
  }

  protected isLit(): boolean {
    // Runs once before the options exist (LitMaterial.initShader): unlit until 'lit' is applied.
    return this.params?.lit === true;
  }

  protected applySurfaceParam(name: string, value: ParamValue): void {
    if (name === 'color1' || name === 'color2') {
      // The property's Color is the uniform's value: material.color1.set(…) works in place.
      this.uniforms[name === 'color1' ? 'slColor1' : 'slColor2'].value = value;
    } else if (name in UNIFORMS) {
      this.uniforms[UNIFORMS[name]].value = value;
    } else if (name === 'pattern') {
      for (const p of PATTERNS) this.setDefine(patternDefine(p), p === value);
    } else if (name === 'antialias') {
      for (const m of MODES) this.setDefine(modeDefine(m), m === value);
    } else if (name === 'lit') {
      this.setDefine('SL_LIT', value as boolean);
    }
  }
}

