// shading-lab/webgpu: the materials and the lighting for three's WebGPURenderer (node materials).
// Nothing here is imported by 'shading-lab' (src/index.ts): WebGL users pay nothing for it.
// One line per area; `three/webgpu` and `three/tsl` stay bare imports.
export * from './lighting';
export * from './pattern/index';
export { convertToPhongModelNode, toPhongModelNode, type ToPhongModelOptions } from './convertToPhongModelNode';
