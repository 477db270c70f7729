// shading-lab/webgpu, the pattern and texture area: the node materials of the procedural patterns
// and of image textures. The lead adds `export * from './pattern/index';` to src/webgpu/index.ts.
export { PatternNodeMaterial, type PatternOptions } from '../PatternNodeMaterial';
export { TextureNodeMaterial, type TextureMaterialOptions } from '../TextureNodeMaterial';
