// shading-lab/webgpu, the pattern area: the node materials of the procedural patterns (and, to
// come, of image textures). The lead adds `export * from './pattern/index';` to src/webgpu/index.ts.
export { PatternNodeMaterial, type PatternOptions } from '../PatternNodeMaterial';
