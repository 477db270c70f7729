// shading-lab's public API.
export { PhongModelMaterial, type PhongModelOptions, type FixedLightInput, type ColorInput } from './materials/PhongModelMaterial';
export type { OptionsOf, ValuesOf } from './params/types';
export { LitMaterial } from './materials/lighting/LitMaterial';
export { SchemaMaterial } from './materials/SchemaMaterial';
export { LIGHTING_GLSL, LIGHTING_SOURCES, type SurfaceChunks } from './materials/lighting/litShaders';
export { LIGHTING_SCHEMA, PHONG_MODEL_SCHEMA, FIXED_LIGHT_SCHEMA, MAX_LIGHTS } from './params/lighting';
export * from './params/schema';
export * from './params/url';
export * as reference from './reference/index';
export * from './exports/pattern';
export * from './exports/texture';
