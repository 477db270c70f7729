// The TypeScript twins of src/glsl: the runnable specification of every shader function.
// Lighting (and the vector/colour helpers) at the top level; the other families by name.
export * from './vec3';
export * from './output';
export * from './lighting/index';
export * as pattern from './pattern/index';
export * as aa from './aa/index';
export * as texture from './texture/index';
