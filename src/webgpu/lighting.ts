// The lighting area of shading-lab/webgpu.
export { PhongModelNodeMaterial, type PhongModelOptions } from './PhongModelNodeMaterial';
export { ClassicLightingModel, type ClassicModelOptions } from './ClassicLightingModel';
export { PackedLighting } from './PackedLighting';
export { PackedLightsNode, MAX_PACKED_LIGHTS } from './PackedLightsNode';
export { webglShadowFilter } from './webglShadowFilter';
