export * from './vec3';
export * from './output';
export * from './lighting/index';
