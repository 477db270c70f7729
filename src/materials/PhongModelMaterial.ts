import { Matrix4, type Camera, type Matrix3, type MeshPhongMaterial, type MeshPhongMaterialParameters, type Object3D, type Scene, type Texture, type WebGLRenderer } from 'three';
import { FIXED_LIGHT_SCHEMA, PHONG_MODEL_SCHEMA } from '../params/lighting';
import type { ParamValue } from '../params/schema';
import { MATERIAL_PARAMETERS, PHONG_PARAMETERS } from '../params/threeParameters';
import type { ColorInput, OptionsOf, ValuesOf } from '../params/types';
import { LitMaterial } from './lighting/LitMaterial';
import { environmentPMREM } from './lighting/sceneEnvironment';
import type { JSONMeta } from './optionsJSON';

/** Every MeshPhongMaterial parameter (three's names, types and defaults), and the lecture's options on top. */
export type PhongModelOptions = OptionsOf<typeof PHONG_MODEL_SCHEMA> & Omit<MeshPhongMaterialParameters, keyof typeof PHONG_MODEL_SCHEMA>;
export type FixedLightInput = OptionsOf<typeof FIXED_LIGHT_SCHEMA>;
export type { ColorInput };

const PARAMETERS = { ...MATERIAL_PARAMETERS, ...PHONG_PARAMETERS };
const _m4 = new Matrix4();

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
// The options as properties (installed by SchemaMaterial on first construction), typed from the schema; three's as MeshPhongMaterial has them.
export interface PhongModelMaterial extends ValuesOf<typeof PHONG_MODEL_SCHEMA>, Pick<MeshPhongMaterial, keyof typeof PHONG_PARAMETERS> {}

export class PhongModelMaterial extends LitMaterial<PhongModelOptions> {
  declare readonly isPhongModelMaterial: true;
  // The envMap given, and scene.environment's PMREM when none is (as MeshPhongMaterial uses it).
  declare private ownEnvMap: Texture | null;
  declare private sceneEnvMap: Texture | null;

  static readonly schema = PHONG_MODEL_SCHEMA;

  // null and undefined are no options, as three's materials take them.
  constructor(options: PhongModelOptions | null = {}) {
    super('PhongModelMaterial', PHONG_MODEL_SCHEMA, options ?? {}, PARAMETERS);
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

  /** three's envMap; when null, the renderer's scene.environment is used, as MeshPhongMaterial uses it. */
  get envMap(): Texture | null {
    return this.ownEnvMap ?? this.sceneEnvMap ?? null;
  }
  set envMap(texture: Texture | null) {
    this.ownEnvMap = texture;
  }

  override onBeforeRender(renderer: WebGLRenderer, scene: Object3D, camera: Camera): void {
    const s = scene as Scene;
    this.sceneEnvMap = this.ownEnvMap ? null : environmentPMREM(renderer, s.environment ?? null);
    super.onBeforeRender(renderer, scene, camera);
    if (!this.sceneEnvMap) return;
    // WebGLMaterials: the scene's rotation and intensity, no cube-map flip (a PMREM is a render target)
    (this.uniforms.envMapRotation.value as Matrix3).setFromMatrix4(_m4.makeRotationFromEuler(s.environmentRotation)).transpose();
    this.uniforms.envMapIntensity.value = s.environmentIntensity;
  }

  override copy(source: PhongModelMaterial): this {
    super.copy(source);
    this.ownEnvMap = source.ownEnvMap ?? null;
    this.sceneEnvMap = null;
    return this;
  }

  override toJSON(meta?: JSONMeta) {
    const scene = this.sceneEnvMap;
    this.sceneEnvMap = null; // the scene's environment is not the material's
    try {
      return super.toJSON(meta);
    } finally {
      this.sceneEnvMap = scene;
    }
  }
}

