// TypeScript twins of src/glsl/texture, and models of what the sampler hardware does
// (wrap, nearest, bilinear, level selection, box mip chain) for the tests to predict pixels.
export * from './image';
export * from './wrap';
export * from './sampleNearest';
export * from './sampleBilinear';
export * from './mipLevelFromGradients';
export * from './selectMipLevel';
export * from './boxDownsample';
export * from './levelColor';
export * from './displaceByHeight';
export * from './sampleLevel';
