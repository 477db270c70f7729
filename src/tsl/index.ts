// shading-lab/tsl: the GLSL library's functions (src/glsl) as TSL Fns, for node materials of your
// own under three's WebGPURenderer. One line per area; `three/tsl` stays a bare import.
export * from './lighting';
export * from './aa/index';
export * from './pattern/index';
export * from './texture/index';
