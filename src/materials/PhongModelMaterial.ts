import type { MeshPhongMaterial, MeshPhongMaterialParameters } from 'three';
import { FIXED_LIGHT_SCHEMA, PHONG_MODEL_SCHEMA } from '../params/lighting';
import type { ParamValue } from '../params/schema';
import { MATERIAL_PARAMETERS, PHONG_PARAMETERS } from '../params/threeParameters';
import type { ColorInput, OptionsOf, ValuesOf } from '../params/types';
import { installSchemaProperties } from './SchemaMaterial';
import { LitMaterial } from './lighting/LitMaterial';

/** Every MeshPhongMaterial parameter (three's names, types and defaults), and the lecture's options on top. */
export type PhongModelOptions = OptionsOf<typeof PHONG_MODEL_SCHEMA> & Omit<MeshPhongMaterialParameters, keyof typeof PHONG_MODEL_SCHEMA>;
export type FixedLightInput = OptionsOf<typeof FIXED_LIGHT_SCHEMA>;
export type { ColorInput };

const PARAMETERS = { ...MATERIAL_PARAMETERS, ...PHONG_PARAMETERS };

/**
 * The classic local lighting model of the lecture as a three.js material, and a drop-in
 * superset of MeshPhongMaterial:
 *   color = c_e + c_a·l_a + Σ [ max(n·l,0)·c_light·c_d + s·c_light·c_s ]
 * with its own ambient colour, Phong or Blinn-Phong highlights, per-fragment or
 * per-vertex (Gouraud) shading, view- or world-space lighting, two-sided lighting,
 * and three's scene lights read without ever recompiling when they change.
 * Every MeshPhongMaterial parameter works by three's name (color, map, normalMap, side,
 * transparent, fog …); with `brdf: 'three'` the same parameters draw what
 * MeshPhongMaterial draws.
 */
// The options as properties (installSchemaProperties), typed from the schema; three's as MeshPhongMaterial has them.
export interface PhongModelMaterial extends ValuesOf<typeof PHONG_MODEL_SCHEMA>, Pick<MeshPhongMaterial, keyof typeof PHONG_PARAMETERS> {}

export class PhongModelMaterial extends LitMaterial {
  declare readonly isPhongModelMaterial: true;

  static readonly schema = PHONG_MODEL_SCHEMA;

  constructor(options: PhongModelOptions = {}) {
    super('PhongModelMaterial', PHONG_MODEL_SCHEMA, options, PARAMETERS);
    Object.defineProperty(this, 'isPhongModelMaterial', { value: true });
  }

  protected surface() {
    // three's map_fragment reads `map` (the uniform of three's name, set from this.map)
    return { chunks: {}, uniforms: {} };
  }

  protected isLit(): boolean {
    return true;
  }

  protected applySurfaceParam(_name: string, _value: ParamValue): void {
    // map and vertexColors need nothing here: three defines USE_MAP and USE_COLOR from the properties.
  }
}

installSchemaProperties(PhongModelMaterial, PHONG_MODEL_SCHEMA);
