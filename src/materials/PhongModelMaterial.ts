import type { Texture } from 'three';
import { FIXED_LIGHT_SCHEMA, PHONG_MODEL_SCHEMA } from '../params/lighting';
import type { ParamValue } from '../params/schema';
import type { ColorInput, OptionsOf, ValuesOf } from '../params/types';
import { installSchemaProperties } from './SchemaMaterial';
import { LitMaterial } from './lighting/LitMaterial';

export type PhongModelOptions = OptionsOf<typeof PHONG_MODEL_SCHEMA>;
export type FixedLightInput = OptionsOf<typeof FIXED_LIGHT_SCHEMA>;
export type { ColorInput };

const SURFACE = /* glsl */ `
#ifdef SL_MAP
uniform sampler2D slMap;
uniform mat3 slMapTransform;
#endif
vec4 slSurfaceColor() {
#ifdef SL_MAP
  return texture(slMap, (slMapTransform * vec3(vSlUv, 1.0)).xy);
#else
  return vec4(1.0);
#endif
}
`;

/**
 * The classic local lighting model of the lecture as a three.js material:
 *   color = c_e + c_a·l_a + Σ [ max(n·l,0)·c_light·c_d + s·c_light·c_s ]
 * with its own ambient colour, Phong or Blinn-Phong highlights, per-fragment or
 * per-vertex (Gouraud) shading, view- or world-space lighting, two-sided lighting,
 * and three's scene lights read without ever recompiling when they change.
 */
// The options as properties (installSchemaProperties), typed from the schema.
export interface PhongModelMaterial extends ValuesOf<typeof PHONG_MODEL_SCHEMA> {}

export class PhongModelMaterial extends LitMaterial {
  declare readonly isPhongModelMaterial: true;

  static readonly schema = PHONG_MODEL_SCHEMA;

  constructor(options: PhongModelOptions = {}) {
    super('PhongModelMaterial', PHONG_MODEL_SCHEMA, options);
    Object.defineProperty(this, 'isPhongModelMaterial', { value: true });
  }

  protected surface() {
    return {
      chunks: { fragment: SURFACE },
      uniforms: { slMap: { value: null }, slMapTransform: { value: null } },
    };
  }

  protected isLit(): boolean {
    return true;
  }

  protected applySurfaceParam(name: string, value: ParamValue): void {
    if (name === 'map') {
      const map = value as Texture | null;
      this.uniforms.slMap.value = map;
      this.uniforms.slMapTransform.value = map ? map.matrix : null;
      this.setDefine('SL_MAP', map !== null);
    }
    // vertexColors needs nothing here: three defines USE_COLOR from material.vertexColors.
  }

  override onBeforeRender(...args: Parameters<LitMaterial['onBeforeRender']>): void {
    const map = this.params.map as Texture | null;
    if (map?.matrixAutoUpdate) map.updateMatrix();
    super.onBeforeRender(...args);
  }
}

installSchemaProperties(PhongModelMaterial, PHONG_MODEL_SCHEMA);
