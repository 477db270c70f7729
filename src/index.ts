// shading-lab's public API: the materials, their options (types and schemas), the converter,
// the lighting limits, the GLSL as strings, and textures made in code. Every name is listed
// here on purpose (no `export *`): what is not here is internal, and test/package/api.test.ts
// holds the list. The TypeScript twins of the GLSL are the subpath 'shading-lab/reference'
// (src/reference/index.ts); the lab, the CLI and the URL helpers are not part of the package.

// The materials and their options
export { PhongModelMaterial, type PhongModelOptions, type FixedLightInput, type ColorInput } from './materials/PhongModelMaterial';
export { PatternMaterial, type PatternOptions, type PatternName, type AntialiasMode } from './materials/PatternMaterial';
export { PatternGroundTruthMaterial, type GroundTruthOptions } from './materials/pattern/PatternGroundTruthMaterial';
export { TextureMaterial, type TextureMaterialOptions, type MagFilterOption, type MinFilterOption, type WrapOption } from './materials/TextureMaterial';

// Loaded models (glTF's MeshStandardMaterial, …) to PhongModelMaterial
export { toPhongModel, convertToPhongModel, type ToPhongModelOptions } from './materials/convert/toPhongModel';

// The schemas: every option's type, default, range and doc, as data (e.g. to build a GUI)
export { LIGHTING_SCHEMA, PHONG_MODEL_SCHEMA, FIXED_LIGHT_SCHEMA, INLINE_LIGHTS, CLUSTER_THRESHOLD, SHADOW_BUDGET } from './params/lighting';
export { LIGHT_COUNT_RAMP } from './materials/lighting/lightCountView';
export { lightPackCount } from './materials/lighting/packPool';
export { PATTERN_SCHEMA, GROUND_TRUTH_SCHEMA } from './params/pattern';
export { TEXTURE_SCHEMA, TEXTURE_SAMPLER_SCHEMA } from './params/texture';
export { OptionError, type Schema, type ParamSpec, type ParamValue } from './params/schema';
export type { OptionsOf, ValuesOf } from './params/types';

// The GLSL, as strings: each function file by name (…_SOURCES) and the libraries a shader can include
export { LIGHTING_SOURCES, PATTERN_SOURCES, AA_SOURCES, TEXTURE_SOURCES } from './materials/glslSources';
export { LIGHTING_GLSL } from './materials/lighting/litShaders';
export { PATTERN_GLSL, AA_GLSL, GROUND_TRUTH_GLSL } from './materials/pattern/patternGlsl';
/** `slPatternCoverage(uv, dx, dy)` for the pattern and mode selected by the SL_PATTERN_* and SL_AA_* defines. */
export { PATTERN_COVERAGE_GLSL } from './materials/pattern/patternChunk';
export { TEXTURE_GLSL } from './materials/texture/textureShaders';
/** The GLSL library as three.js shader chunks: `#include <sl_blinnSpecular>` in any ShaderMaterial, once registered. */
export { registerShadingLabChunks, expandShadingLabChunks } from './materials/glslChunks';

// Textures made in code: a pattern baked into mip levels, and test images
export { bakePattern, type BakeSource } from './textures/bakePattern';
export { checkerboardTexture, type CheckerboardOptions } from './textures/checkerboard';
export type { DataTextureOptions } from './textures/dataTexture';
export { uvGridTexture } from './textures/uvGrid';
export { zonePlateTexture } from './textures/zonePlate';
export { siemensStarTexture } from './textures/siemensStar';
export { mipColorTexture } from './textures/mipColors';
export { hillsTexture } from './textures/heightMap';
