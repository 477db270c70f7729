// The image-texture part of the public API (issue 4).
export { TextureMaterial, type TextureMaterialOptions, type MagFilterOption, type MinFilterOption, type WrapOption } from '../materials/TextureMaterial';
/** GLSL sources: each function file by name (the chunks sl_<name>), and the library written out for a fragment shader. */
export { TEXTURE_SOURCES } from '../materials/glslSources';
export { TEXTURE_GLSL } from '../materials/texture/textureShaders';
export { TEXTURE_SCHEMA, TEXTURE_SAMPLER_SCHEMA } from '../params/texture';
export { createDataTexture, type DataTextureOptions } from '../textures/dataTexture';
export { checkerboardImage, checkerboardTexture, type CheckerboardOptions } from '../textures/checkerboard';
export { uvGridImage, uvGridTexture } from '../textures/uvGrid';
export { zonePlateImage, zonePlateTexture } from '../textures/zonePlate';
export { siemensStarImage, siemensStarTexture } from '../textures/siemensStar';
export { mipColorChain, mipColorTexture } from '../textures/mipColors';
export { hillsImage, hillsTexture } from '../textures/heightMap';
export { textureFromFile, ImageFileError, IMAGE_TYPES } from '../textures/imageFile';
export { bakePattern, bakePatternLevels, type BakeSource, type BakedLevel } from '../textures/bakePattern';
/** The TypeScript twins of src/glsl/texture and the models of the sampler hardware (wrap, nearest, bilinear, level selection, box mip chain). */
