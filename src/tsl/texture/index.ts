// The texture helpers of src/glsl/texture as TSL (same names, same twins).
export { slSampleBias, slSampleLevel, slSampleGrad } from './sample';
export { slMipLevelFromGradients } from './mipLevelFromGradients';
export { slLevelColor } from './levelColor';
export { slDisplaceByHeight } from './displaceByHeight';
